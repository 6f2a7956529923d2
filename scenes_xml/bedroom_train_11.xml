<mujoco model="bedroom_train_11">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.715 0.05 1.25" material="wall" pos="4.55 0.615 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.55 1.78 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.53 1.78 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.485 2.11 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.81 0.05 1.25" material="wall" pos="4.55 3.04 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.9816 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.512 0.401 0.246 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.88 0.88 0.969 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.472 0.509 0.395 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.512 0.401 0.246 1"/>
    </body>
    <body name="SideTable_0" pos="3.0836 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.554" rgba="0.782 0.652 0.48 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2645" pos="-0.232 0 0.2645" rgba="0.782 0.652 0.48 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2645" pos="0.232 0 0.2645" rgba="0.782 0.652 0.48 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.469" rgba="0.403 0.245 0.158 1"/>
    </body>
    <body name="SideTable_1" pos="0.8926 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.249 0.225 0.025" pos="0 0 0.612" rgba="0.753 0.699 0.523 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2935" pos="-0.219 0 0.2935" rgba="0.753 0.699 0.523 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2935" pos="0.219 0 0.2935" rgba="0.753 0.699 0.523 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.199 0.01 0.06" pos="0 0.195 0.527" rgba="0.68 0.495 0.362 1"/>
    </body>
    <body name="Desk_0" pos="4.19 3.019 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.582 0.3 0.025" pos="0 0 0.725" rgba="0.627 0.468 0.325 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.552 0 0.35" rgba="0.627 0.468 0.325 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.552 0 0.35" rgba="0.627 0.468 0.325 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.532 0.01 0.06" pos="0 0.27 0.64" rgba="0.443 0.272 0.163 1"/>
    </body>
    <body name="Chair_0" pos="3.77 3.019 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.545 0.419 0.208 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.545 0.419 0.208 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.545 0.419 0.208 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.545 0.419 0.208 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.545 0.419 0.208 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.545 0.419 0.208 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 3.022 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.63619 0.25 0.41223" pos="0 0 0.41223" rgba="0.789 0.645 0.463 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.60619 0.006 0.11741" pos="0 0.253 0.13741" rgba="0.414 0.25 0.18 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.60619 0.006 0.11741" pos="0 0.253 0.41223" rgba="0.414 0.25 0.18 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.60619 0.006 0.11741" pos="0 0.253 0.68706" rgba="0.414 0.25 0.18 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.615 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.934 0.894 0.872 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4.5 0.6107 1.4471" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.383 0.265 0.209 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4.5 2.784 1.3931" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.30769 0.015 0.248" pos="0 0.015 0.248" rgba="0.086 0.065 0.132 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.25769 0.003 0.198" pos="0 0.032 0.248" rgba="0.475 0.536 0.521 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.11596 0.003 0.0792" pos="-0.07731 0.036 0.2976" rgba="0.824 0.237 0.193 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.07731 0.003 0.0693" pos="0.09019 0.036 0.1984" rgba="0.203 0.525 0.863 1"/>
    </body>
    <body name="Window_0" pos="0 2.5 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.57 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.52 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.61 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.5 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.56 0.03 0.025" pos="0 0.07 0.63" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.846 0.784 0.71 1"/>
    </body>
    <body name="Window_1" pos="1.355 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.355 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.525 0.03 0.025" pos="0 0.07 0.63" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.948 0.924 0.912 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.5 2.43 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.7082 3.4227 0.5198" quat="0.01165 -0.00022 0.00017 0.99993">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.714 0.707 0.538 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.714 0.707 0.538 1"/>
    </body>
    <body name="DeskLamp_0" pos="4.3425 2.8198 0.75" quat="0.09433 -1e-05 2e-05 -0.99554">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.686 0.712 0.765 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.686 0.712 0.765 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.935 0.922 0.891 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.139 2.9576 0.8244" quat="0.67594 -8e-05 8e-05 -0.73696">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.921 0.76 0.198 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.7781 3.4237 0.637" quat="0.97233 0 0 -0.23362">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.225 0.558 0.869 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Laptop_0" pos="2.2943 3.3458 0.52" quat="0.68314 7e-05 7e-05 0.73029">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.887 0.861 0.836 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.887 0.861 0.836 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Dumbbell_0" pos="4.2368 3.387 0.75" quat="0.99202 0 0 -0.12608">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cloth_0" pos="3.0071 3.5031 0.579" quat="0.7437 0 0 -0.66851">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1585 0.1173 0.0044" pos="0 0 0.0044" rgba="0.299 0.426 0.607 1"/>
    </body>
    <body name="Candle_0" pos="0.2062 3.2156 0.8244" quat="0.56347 0 -8e-05 -0.82613">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.957 0.947 0.864 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="0.2199 2.7641 0.8244" quat="0.63973 0 0 0.7686">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.054 0.063 0.086 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="BasketBall_0" pos="0.3063 3.475 0.8243" quat="0.80713 0 0 0.59037">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Box_0" pos="4.265 3.127 0.75" quat="0.5316 0 0 0.847">
      <geom name="Box_0_g0" type="box" group="1" size="0.1174 0.1124 0.0739" pos="0 0 0.0739" rgba="0.819 0.642 0.423 1"/>
    </body>
    <body name="Pen_0" pos="2.5609 3.1923 0.52" quat="0.39429 0 0 0.91899">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.761 0.065 0.085 1"/>
    </body>
    <body name="DeskLamp_1" pos="0.224 2.5654 0.8244" quat="0.74755 0 0 -0.66421">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.78 0.685 0.388 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.78 0.685 0.388 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.899 0.933 0.899 1"/>
    </body>
    <body name="CD_1" pos="4.2007 2.5734 0.75" quat="0.9617 0 0 0.27409">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.846 0.219 0.226 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
