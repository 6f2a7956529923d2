<mujoco model="bedroom_train_17">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.4 0.05" material="floor" pos="1.875 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.4 0.05" material="wall" pos="1.875 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.71 0.05 1.25" material="wall" pos="0.61 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.77 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.77 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.1 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.815 0.05 1.25" material="wall" pos="3.035 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="3.8 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.7284 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.79 0.637 0.49 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.93 0.914 0.876 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.305 0.397 0.585 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.79 0.637 0.49 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.7344 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.254 0.225 0.025" pos="0 0 0.58" rgba="0.561 0.402 0.25 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2775" pos="-0.224 0 0.2775" rgba="0.561 0.402 0.25 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2775" pos="0.224 0 0.2775" rgba="0.561 0.402 0.25 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.204 0.01 0.06" pos="0 0.195 0.495" rgba="0.52 0.374 0.258 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 3.7214 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.253 0.225 0.025" pos="0 0 0.624" rgba="0.446 0.28 0.175 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2995" pos="-0.223 0 0.2995" rgba="0.446 0.28 0.175 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2995" pos="0.223 0 0.2995" rgba="0.446 0.28 0.175 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.203 0.01 0.06" pos="0 0.195 0.539" rgba="0.666 0.475 0.348 1"/>
    </body>
    <body name="Desk_0" pos="3.44 2.226 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.612 0.3 0.025" pos="0 0 0.725" rgba="0.385 0.244 0.138 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.582 0 0.35" rgba="0.385 0.244 0.138 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.582 0 0.35" rgba="0.385 0.244 0.138 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.562 0.01 0.06" pos="0 0.27 0.64" rgba="0.424 0.311 0.141 1"/>
    </body>
    <body name="Chair_0" pos="3.02 2.226 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.424 0.243 0.17 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.424 0.243 0.17 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.424 0.243 0.17 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.424 0.243 0.17 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.424 0.243 0.17 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.424 0.243 0.17 1"/>
    </body>
    <body name="Dresser_0" pos="0.9996 4.24 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.5991 0.25 0.45672" pos="0 0 0.45672" rgba="0.448 0.255 0.209 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.5691 0.006 0.13224" pos="0 0.253 0.15224" rgba="0.805 0.64 0.489 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.5691 0.006 0.13224" pos="0 0.253 0.45672" rgba="0.805 0.64 0.489 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.5691 0.006 0.13224" pos="0 0.253 0.7612" rgba="0.805 0.64 0.489 1"/>
    </body>
    <body name="LaundryHamper_0" pos="3.4676 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.497 0.558 0.628 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.75 1.16 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.59 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.54 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.63 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.75 1.16 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.58 0.03 0.025" pos="0 0.07 0.63" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.865 0.785 0.681 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.42 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3449 2.8254 0.5197" quat="0.73181 -8e-05 -0.00019 -0.68151">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.592 0.341 0.291 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.592 0.341 0.291 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.1398 3.6373 0.6487" quat="0.68719 1e-05 -2e-05 -0.72648">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.145 0.143 0.211 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.145 0.143 0.211 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.916 0.958 0.884 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.6033 2.2639 0.7497" quat="0.46092 -3e-05 6e-05 -0.88744">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.273 0.698 0.312 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.6594 4.2808 0.9132" quat="0.84403 0 0 -0.53629">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.211 0.556 0.862 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BaseballBat_0" pos="3.428 1.9947 0.7497" quat="0.74973 -2e-05 -2e-05 -0.66175">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.408 0.313 0.174 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.408 0.313 0.174 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.331 1.7161 0.6047" quat="0.66621 0 0 0.74576">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.19 4.2421 0.9132" quat="0.27624 0.00019 6e-05 -0.96109">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.492 2.6358 0.7497" quat="0.97204 0 0 -0.2348">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.86 0.898 0.852 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.86 0.898 0.852 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.86 0.898 0.852 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.86 0.898 0.852 1"/>
    </body>
    <body name="Watch_0" pos="0.4336 2.3642 0.5197" quat="0.99742 0 0 0.07183">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.71 0.669 0.767 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.3552 3.7167 0.6487" quat="0.96828 0 0 -0.24987">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.06 0.037 0.114 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
