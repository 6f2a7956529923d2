<mujoco model="bedroom_train_05">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.34 0.05 1.25" material="wall" pos="0.24 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.03 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.03 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.36 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.31 0.05 1.25" material="wall" pos="2.79 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.1323 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.45 0.25 0.161 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.944 0.896 0.883 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.692 0.62 0.522 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.45 0.25 0.161 1"/>
    </body>
    <body name="SideTable_0" pos="2.1173 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.275 0.225 0.025" pos="0 0 0.602" rgba="0.562 0.345 0.204 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2885" pos="-0.245 0 0.2885" rgba="0.562 0.345 0.204 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2885" pos="0.245 0 0.2885" rgba="0.562 0.345 0.204 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.225 0.01 0.06" pos="0 0.195 0.517" rgba="0.384 0.3 0.191 1"/>
    </body>
    <body name="Desk_0" pos="3.69 3.0541 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.549 0.3 0.025" pos="0 0 0.725" rgba="0.741 0.682 0.494 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.519 0 0.35" rgba="0.741 0.682 0.494 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.519 0 0.35" rgba="0.741 0.682 0.494 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.499 0.01 0.06" pos="0 0.27 0.64" rgba="0.642 0.479 0.353 1"/>
    </body>
    <body name="Chair_0" pos="3.27 3.0541 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.526 0.345 0.25 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.526 0.345 0.25 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.526 0.345 0.25 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.526 0.345 0.25 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.526 0.345 0.25 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.526 0.345 0.25 1"/>
    </body>
    <body name="Dresser_0" pos="1.5624 3.49 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.646 0.25 0.45231" pos="0 0 0.45231" rgba="0.538 0.344 0.21 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.616 0.006 0.13077" pos="0 0.253 0.15077" rgba="0.694 0.471 0.357 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.616 0.006 0.13077" pos="0 0.253 0.45231" rgba="0.694 0.471 0.357 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.616 0.006 0.13077" pos="0 0.253 0.75385" rgba="0.694 0.471 0.357 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 1.8946 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.14 0.145 0.203 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="2.3168 3.75 1.2198" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.413 0.243 0.174 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="3.5562 0 1.0534" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.35685" pos="0 0.012 0.35685" rgba="0.54 0.379 0.196 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.32685" pos="0 0.026 0.35685" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="4 1.2709 1.2446" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3548 0.015 0.28936" pos="0 0.015 0.28936" rgba="0.623 0.461 0.294 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.3048 0.003 0.23936" pos="0 0.032 0.28936" rgba="0.256 0.46 0.597 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13716 0.003 0.09574" pos="-0.09144 0.036 0.34723" rgba="0.883 0.54 0.148 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09144 0.003 0.08378" pos="0.10668 0.036 0.23149" rgba="0.601 0.3 0.685 1"/>
    </body>
    <body name="Window_0" pos="4 2.83 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.42 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.37 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.46 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4 2.83 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.41 0.03 0.025" pos="0 0.07 0.63" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.603 0.598 0.614 1"/>
    </body>
    <body name="Window_1" pos="0 2.395 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.505 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.455 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.545 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 2.395 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.495 0.03 0.025" pos="0 0.07 0.63" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.933 0.924 0.891 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.68 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.9902 0.386 0.5198" quat="0.99826 0.00024 -0.00029 0.05896">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.565 0.423 0.595 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.565 0.423 0.595 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.7961 3.4079 0.75" quat="0.46531 -3e-05 0 -0.88515">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.194 0.181 0.21 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.194 0.181 0.21 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.924 0.966 0.875 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.6199 2.9836 0.75" quat="0.94313 -0.0001 4e-05 -0.33242">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.889 0.183 0.212 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.6166 3.512 0.9046" quat="0.49242 0 0 -0.87036">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.144 0.171 0.218 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TissueBox_0" pos="1.1409 3.5514 0.9046" quat="0.72131 0 0 0.69261">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0506" pos="0 0 0.0506" rgba="0.944 0.958 0.908 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1012" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="2.2057 0.3833 0.627" quat="0.99163 0 0 0.12909">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.879 0.465 0.14 1"/>
    </body>
    <body name="Box_0" pos="2.0202 3.5388 0.9046" quat="0.7144 0 0 0.69974">
      <geom name="Box_0_g0" type="box" group="1" size="0.1612 0.094 0.0831" pos="0 0 0.0831" rgba="0.709 0.579 0.415 1"/>
    </body>
    <body name="Vase_0" pos="2.1456 0.169 0.627" quat="0.87025 2e-05 2e-05 -0.49262">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.321 0.511 0.588 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.564 0.325 0.666 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.574 0.266 0.67 1"/>
    </body>
    <body name="BasketBall_0" pos="3.516 0.2824 0.5198" quat="0.36963 0 0 0.92918">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="CellPhone_0" pos="3.5986 0.5442 0.52" quat="0.01931 0 0 0.99981">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.058 0.09 0.109 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="KeyChain_0" pos="1.6392 3.339 0.9046" quat="0.15604 4e-05 6e-05 0.98775">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Pen_0" pos="2.0385 3.7067 1.2498" quat="0.97313 0 0 -0.23025">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.053 0.048 0.094 1"/>
    </body>
    <body name="Bowl_0" pos="3.8356 3.0233 0.75" quat="0.89525 0.00011 -8e-05 0.44557">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.309 0.67 0.357 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.8075 2.7749 0.75" quat="0.91547 -0.0001 -4e-05 0.40238">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.852 0.162 0.18 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="1.3797 3.4982 0.9046" quat="0.21068 0 0 0.97755">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.231 0.528 0.82 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
