<mujoco model="bedroom_val_02">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.55 0.42 0.3 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.95 0.05 1.25" material="wall" pos="3.4 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2 3.8 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2 3.78 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.67 3.735 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.825 0.05 1.25" material="wall" pos="0.725 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 1.9472 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.765 0.651 0.53 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.868 0.864 0.961 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.74 0.641 0.554 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.765 0.651 0.53 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 2.9232 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.236 0.225 0.025" pos="0 0 0.527" rgba="0.79 0.68 0.477 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.251" pos="-0.206 0 0.251" rgba="0.79 0.68 0.477 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.251" pos="0.206 0 0.251" rgba="0.79 0.68 0.477 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.186 0.01 0.06" pos="0 0.195 0.442" rgba="0.514 0.391 0.223 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 0.9762 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.623" rgba="0.626 0.482 0.29 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.299" pos="-0.201 0 0.299" rgba="0.626 0.482 0.29 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.299" pos="0.201 0 0.299" rgba="0.626 0.482 0.29 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.538" rgba="0.752 0.666 0.492 1"/>
    </body>
    <body name="Desk_0" pos="3.94 2.7877 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.541 0.3 0.025" pos="0 0 0.725" rgba="0.439 0.301 0.152 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.511 0 0.35" rgba="0.439 0.301 0.152 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.511 0 0.35" rgba="0.439 0.301 0.152 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.491 0.01 0.06" pos="0 0.27 0.64" rgba="0.456 0.281 0.18 1"/>
    </body>
    <body name="Chair_0" pos="3.52 2.7877 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.691 0.514 0.294 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.691 0.514 0.294 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.691 0.514 0.294 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.691 0.514 0.294 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.691 0.514 0.294 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.691 0.514 0.294 1"/>
    </body>
    <body name="Dresser_0" pos="2.3139 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62075 0.25 0.4122" pos="0 0 0.4122" rgba="0.527 0.393 0.2 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.1374" rgba="0.756 0.674 0.509 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.4122" rgba="0.756 0.674 0.509 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.687" rgba="0.756 0.674 0.509 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1 0.183 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.965 0.949 0.92 1"/>
    </body>
    <body name="Shelf_0" pos="4.25 0.6685 1.1748" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.809 0.629 0.483 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="4.25 1.7263 1.2346" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.30846" pos="0 0.012 0.30846" rgba="0.522 0.38 0.193 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.27846" pos="0 0.026 0.30846" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0.975 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0.975 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.395 0.03 0.025" pos="0 0.07 0.63" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.61 0.604 0.601 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.35 3.75 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3571 1.9563 0.5198" quat="0.76028 1e-05 -9e-05 -0.6496">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.742 0.698 0.562 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.742 0.698 0.562 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.184 0.9815 0.648" quat="0.42707 0 -3e-05 -0.90422">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.712 0.72 0.762 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.712 0.72 0.762 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.332 0.416 0.392 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.8805 2.8014 0.75" quat="0.77227 -9e-05 7e-05 -0.6353">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.263 0.695 0.359 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.9697 3.1801 0.75" quat="0.76542 0 0 0.64353">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.605 0.311 0.71 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Candle_0" pos="0.2523 2.8347 0.552" quat="0.92849 4e-05 -6e-05 -0.37135">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.962 0.969 0.861 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="2.83 0.3 0.8244" quat="0.99316 0 0 0.11672">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.684 0.72 0.737 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Box_0" pos="2.0586 0.251 0.8244" quat="0.99659 0 0 -0.08253">
      <geom name="Box_0_g0" type="box" group="1" size="0.1469 0.1229 0.0626" pos="0 0 0.0626" rgba="0.782 0.628 0.483 1"/>
    </body>
    <body name="Laptop_0" pos="2.5131 0.2859 0.8244" quat="0.77741 7e-05 6e-05 0.629">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.687 0.724 0.746 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.687 0.724 0.746 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="CellPhone_0" pos="0.2191 3.0402 0.552" quat="0.94207 0 0 -0.33541">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.96 0.914 0.92 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Bowl_0" pos="3.8391 2.4358 0.75" quat="0.94162 0.0001 -9e-05 0.33667">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.211 0.559 0.879 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.1969 2.4368 0.52" quat="0.42103 -5e-05 0.0001 -0.90705">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.907 0.49 0.177 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
