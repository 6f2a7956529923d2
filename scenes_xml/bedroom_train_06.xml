<mujoco model="bedroom_train_06">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 1.775 0.05" material="floor" pos="2.125 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 1.775 0.05" material="wall" pos="2.125 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="4.3 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.04 0.05 1.25" material="wall" pos="3.31 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.82 3.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.82 3.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.49 3.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.735 0.05 1.25" material="wall" pos="0.635 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.3102 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.624 0.499 0.364 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.829 0.896 0.97 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.405 0.481 0.421 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.624 0.499 0.364 1"/>
    </body>
    <body name="SideTable_0" pos="2.2272 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.243 0.225 0.025" pos="0 0 0.616" rgba="0.459 0.317 0.198 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2955" pos="-0.213 0 0.2955" rgba="0.459 0.317 0.198 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2955" pos="0.213 0 0.2955" rgba="0.459 0.317 0.198 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.193 0.01 0.06" pos="0 0.195 0.531" rgba="0.751 0.673 0.514 1"/>
    </body>
    <body name="Desk_0" pos="2.9893 2.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.616 0.3 0.025" pos="0 0 0.725" rgba="0.803 0.642 0.486 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.586 0 0.35" rgba="0.803 0.642 0.486 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.586 0 0.35" rgba="0.803 0.642 0.486 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.566 0.01 0.06" pos="0 0.27 0.64" rgba="0.389 0.298 0.172 1"/>
    </body>
    <body name="Chair_0" pos="2.9893 2.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.38 0.295 0.14 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.38 0.295 0.14 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.38 0.295 0.14 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.38 0.295 0.14 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.38 0.295 0.14 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.38 0.295 0.14 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 2.7221 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.50556 0.25 0.45128" pos="0 0 0.45128" rgba="0.564 0.381 0.238 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.47556 0.006 0.13043" pos="0 0.253 0.15043" rgba="0.408 0.268 0.205 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.47556 0.006 0.13043" pos="0 0.253 0.45128" rgba="0.408 0.268 0.205 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.47556 0.006 0.13043" pos="0 0.253 0.75214" rgba="0.408 0.268 0.205 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.4883 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.763 0.627 0.472 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="4.25 1.926 1.2469" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.38993" pos="0 0.012 0.38993" rgba="0.926 0.954 0.916 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.35993" pos="0 0.026 0.38993" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="3.4585 0 1.3707" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36335 0.015 0.30802" pos="0 0.015 0.30802" rgba="0.647 0.527 0.309 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31335 0.003 0.25802" pos="0 0.032 0.30802" rgba="0.681 0.711 0.482 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.14101 0.003 0.10321" pos="-0.09401 0.036 0.36962" rgba="0.9 0.488 0.132 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09401 0.003 0.09031" pos="0.10967 0.036 0.24641" rgba="0.216 0.575 0.862 1"/>
    </body>
    <body name="Window_0" pos="0 2.105 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.105 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.535 0.03 0.025" pos="0 0.07 0.63" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.515 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.842 0.8 0.688 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.17 3.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.2659 0.3422 0.5197" quat="0.99974 -4e-05 -7e-05 -0.02276">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.352 0.322 0.304 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.352 0.322 0.304 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.4955 2.7901 0.7497" quat="1 0 0 -0.002">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.835 0.705 0.333 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.835 0.705 0.333 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.287 0.46 0.381 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.4046 2.4786 0.9023" quat="0.93563 -6e-05 2e-05 -0.35299">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.597 0.31 0.708 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.172 0.1206 0.6407" quat="0.11036 0 0 0.99389">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.878 0.165 0.175 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2185 3.0195 0.9022" quat="0.91942 0 0 0.39328">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Vase_0" pos="2.6185 3.0074 0.7497" quat="0.37079 -1e-05 1e-05 0.92872">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.323 0.666 0.35 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.274 0.724 0.379 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.916 0.52 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="3.2045 2.9304 0.7497" quat="0.32613 2e-05 -5e-05 -0.94533">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.681 0.735 0.732 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.681 0.735 0.732 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Pen_0" pos="2.8245 0.3645 0.5197" quat="0.59979 0 0 0.80016">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.077 0.179 0.667 1"/>
    </body>
    <body name="Watch_0" pos="3.872 0.5057 0.5197" quat="0.21246 0 0 -0.97717">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.064 0.043 0.044 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.2771 2.729 0.9023" quat="0.9944 0 0 -0.10568">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.0977 2.7656 0.9023" quat="0.88249 -6e-05 -3e-05 0.47033">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.203 0.53 0.877 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="2.7122 0.2359 0.5197" quat="0.70091 0 0 -0.71325">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.27 0.709 0.324 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
