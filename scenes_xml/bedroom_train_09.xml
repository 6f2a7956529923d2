<mujoco model="bedroom_train_09">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="4.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.8 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.05 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="0.705 0.05 1.25" material="wall" pos="2.395 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel4_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.24 3.8 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door4_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.24 3.78 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle4_0" type="box" size="0.06 0.02 0.012" pos="0.91 3.735 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall4_1" type="box" size="0.445 0.05 1.25" material="wall" pos="0.345 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 1.9367 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.551 0.394 0.197 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.914 0.947 0.927 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.703 0.644 0.543 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.551 0.394 0.197 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 0.9587 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.238 0.225 0.025" pos="0 0 0.546" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2605" pos="-0.208 0 0.2605" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2605" pos="0.208 0 0.2605" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.188 0.01 0.06" pos="0 0.195 0.461" rgba="0.641 0.507 0.34 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 2.9427 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.266 0.225 0.025" pos="0 0 0.545" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.26" pos="-0.236 0 0.26" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.26" pos="0.236 0 0.26" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.216 0.01 0.06" pos="0 0.195 0.46" rgba="0.817 0.678 0.491 1"/>
    </body>
    <body name="Desk_0" pos="0.7638 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.52 0.3 0.025" pos="0 0 0.725" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.49 0 0.35" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.49 0 0.35" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.47 0.01 0.06" pos="0 0.27 0.64" rgba="0.562 0.391 0.185 1"/>
    </body>
    <body name="Chair_0" pos="0.7638 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
    </body>
    <body name="Dresser_0" pos="2.768 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.52353 0.25 0.46871" pos="0 0 0.46871" rgba="0.585 0.413 0.228 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.15624" rgba="0.568 0.407 0.206 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.46871" rgba="0.568 0.407 0.206 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.78119" rgba="0.568 0.407 0.206 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.26 1.0775 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.915 0.893 0.902 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="4.0968 2.58 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.276 0.479 0.567 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="2.85 3.609 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.927 0.834 0.805 1"/>
    </body>
    <body name="Shelf_0" pos="1.0888 0 1.1434" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.429 0.258 0.171 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="2.9477 0 1.0174" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.30554" pos="0 0.012 0.30554" rgba="0.513 0.418 0.212 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.27554" pos="0 0.026 0.30554" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="4.5 1.015 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.595 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.545 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.635 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.5 1.015 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.585 0.03 0.025" pos="0 0.07 0.63" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.846 0.796 0.705 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.59 3.75 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3218 1.6556 0.5198" quat="0.6988 0.00019 -5e-05 -0.71532">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.423 0.523 0.364 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.423 0.523 0.364 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.6745 0.2708 0.75" quat="0.96645 0 -2e-05 0.25684">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.695 0.737 0.728 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.695 0.737 0.728 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.965 0.899 0.927 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.3596 0.1207 0.9374" quat="0.18068 -2e-05 0.00011 -0.98354">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.978 0.741 0.181 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.6556 0.2894 0.9374" quat="0.48629 0 0 -0.8738">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.92 0.771 0.207 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Candle_0" pos="0.1364 1.104 0.571" quat="0.94647 0 0 0.32279">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.869 0.787 0.465 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="BasketBall_0" pos="0.3992 2.3859 0.5198" quat="0.65891 0 0 -0.75222">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Pencil_0" pos="3.1356 0.3028 0.9374" quat="0.21993 0 0 -0.97552">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.953 0.762 0.22 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.3167 3.0545 0.57" quat="0.46402 0 0 0.88583">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CellPhone_0" pos="0.4549 0.1544 0.75" quat="0.80541 0 0 -0.59272">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.894 0.9 0.927 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="TissueBox_0" pos="0.9905 0.3468 0.75" quat="0.56987 0 0 0.82174">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0597" pos="0 0 0.0597" rgba="0.878 0.826 0.842 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1194" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cloth_0" pos="0.4146 0.4009 0.75" quat="0.69302 0 0 -0.72092">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1391 0.1081 0.0078" pos="0 0 0.0078" rgba="0.333 0.428 0.59 1"/>
    </body>
    <body name="CreditCard_0" pos="0.7538 0.0927 0.75" quat="0.89103 0 0 -0.45395">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.951 0.784 0.212 1"/>
    </body>
    <body name="DeskLamp_1" pos="0.3056 0.871 0.571" quat="0.99406 -2e-05 0 -0.1088">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.664 0.733 0.691 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.664 0.733 0.691 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.292 0.454 0.407 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.8756 0.2346 0.9374" quat="0.99763 -0.00011 -1e-05 0.06878">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.969 0.742 0.198 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="1.2629 0.0954 1.1732" quat="0.99856 0.00017 0.00053 0.0537">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.88 0.528 0.123 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
