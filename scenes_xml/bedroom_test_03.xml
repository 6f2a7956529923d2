<mujoco model="bedroom_test_03">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.15 0.05 1.25" material="wall" pos="1.05 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.65 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.65 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.98 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.75 0.05 1.25" material="wall" pos="3.85 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.55 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.46 2.6316 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.583 0.367 0.199 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.895 0.926 0.916 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.315 0.334 0.312 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.583 0.367 0.199 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 1.5606 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.546" rgba="0.447 0.276 0.202 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2605" pos="-0.201 0 0.2605" rgba="0.447 0.276 0.202 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2605" pos="0.201 0 0.2605" rgba="0.447 0.276 0.202 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.461" rgba="0.555 0.342 0.183 1"/>
    </body>
    <body name="SideTable_1" pos="4.265 3.7206 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.249 0.225 0.025" pos="0 0 0.557" rgba="0.681 0.512 0.32 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.266" pos="-0.219 0 0.266" rgba="0.681 0.512 0.32 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.266" pos="0.219 0 0.266" rgba="0.681 0.512 0.32 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.199 0.01 0.06" pos="0 0.195 0.472" rgba="0.801 0.665 0.526 1"/>
    </body>
    <body name="Desk_0" pos="1.7366 3.69 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.533 0.3 0.025" pos="0 0 0.725" rgba="0.678 0.493 0.309 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.503 0 0.35" rgba="0.678 0.493 0.309 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.503 0 0.35" rgba="0.678 0.493 0.309 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.483 0.01 0.06" pos="0 0.27 0.64" rgba="0.804 0.649 0.471 1"/>
    </body>
    <body name="Chair_0" pos="1.7366 3.27 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.787 0.681 0.496 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.787 0.681 0.496 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.787 0.681 0.496 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.787 0.681 0.496 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.787 0.681 0.496 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.787 0.681 0.496 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 0.7576 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62676 0.25 0.47381" pos="0 0 0.47381" rgba="0.534 0.41 0.258 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59676 0.006 0.13794" pos="0 0.253 0.15794" rgba="0.444 0.275 0.193 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59676 0.006 0.13794" pos="0 0.253 0.47381" rgba="0.444 0.275 0.193 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59676 0.006 0.13794" pos="0 0.253 0.78968" rgba="0.444 0.275 0.193 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.8221 3.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.159 0.218 0.183 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0.5926 0 1.2048" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.547 0.389 0.25 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0.6007 4 1.3438" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32205 0.015 0.23515" pos="0 0.015 0.23515" rgba="0.628 0.498 0.321 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27205 0.003 0.18515" pos="0 0.032 0.23515" rgba="0.492 0.389 0.692 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12242 0.003 0.07406" pos="-0.08162 0.036 0.28218" rgba="0.828 0.164 0.197 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08162 0.003 0.0648" pos="0.09522 0.036 0.18812" rgba="0.577 0.308 0.702 1"/>
    </body>
    <body name="Window_0" pos="3.19 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.19 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.5 0.03 0.025" pos="0 0.07 0.63" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.946 0.923 0.922 1"/>
    </body>
    <body name="Window_1" pos="0 2.955 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.525 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.475 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.565 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 2.955 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.515 0.03 0.025" pos="0 0.07 0.63" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.495 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.836 0.785 0.682 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.3 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="4.1515 2.6906 0.5198" quat="0.67786 -8e-05 1e-05 0.73519">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.333 0.322 0.369 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.333 0.322 0.369 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.1003 3.5846 0.75" quat="0.19728 1e-05 1e-05 0.98035">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.808 0.679 0.34 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.808 0.679 0.34 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.924 0.931 0.766 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.4146 0.4624 0.9476" quat="0.28326 -3e-05 0.00011 -0.95904">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.17 0.519 0.818 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.3648 3.5321 0.75" quat="0.8142 0 0 -0.58059">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.201 0.585 0.822 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BaseballBat_0" pos="0.1826 0.566 0.9475" quat="0.72447 -4e-05 -4e-05 -0.68931">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.628 0.468 0.29 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.628 0.468 0.29 1"/>
    </body>
    <body name="Dumbbell_0" pos="4.2808 1.5777 0.571" quat="0.88407 0 0 0.46736">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Watch_0" pos="0.3821 1.1599 0.9476" quat="0.98983 0 0 0.14228">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.441 0.266 0.226 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="3.9835 3.0675 0.52" quat="0.2656 0 0 0.96408">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.956 0.741 0.18 1"/>
    </body>
    <body name="TissueBox_0" pos="4.2078 3.6769 0.582" quat="0.10661 0 0 0.9943">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0563" pos="0 0 0.0563" rgba="0.608 0.771 0.836 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1126" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="4.0907 3.2423 0.52" quat="0.96121 0 0 0.2758">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.136 0.223 0.704 1"/>
    </body>
    <body name="TeddyBear_0" pos="1.8745 3.7246 0.8276" quat="0.23429 -0.11957 0.72519 -0.63633">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.892 0.871 0.844 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.892 0.871 0.844 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.892 0.871 0.844 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.892 0.871 0.844 1"/>
    </body>
    <body name="Bowl_0" pos="1.4554 3.7541 0.75" quat="0.88262 -1e-05 -0.00013 -0.47009">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.282 0.692 0.319 1"/>
    </body>
    <body name="KeyChain_0" pos="0.3008 0.0566 1.2348" quat="0.93689 4e-05 -5e-05 -0.34963">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Mug_0" pos="0.2103 1.0458 0.9476" quat="0.9516 -5e-05 6e-05 0.30735">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.916 0.921 0.887 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.916 0.921 0.887 1"/>
    </body>
    <body name="CD_1" pos="4.042 2.2135 0.52" quat="0.96834 0 0 -0.24964">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.184 0.557 0.87 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
