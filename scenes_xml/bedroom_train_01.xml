<mujoco model="bedroom_train_01">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 2.15 0.05" material="floor" pos="2.375 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 2.15 0.05" material="wall" pos="2.375 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.245 0.05 1.25" material="wall" pos="1.145 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.84 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.84 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.17 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.78 0.05 1.25" material="wall" pos="4.07 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.35 0.05 1.25" material="wall" pos="4.8 1.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.05 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.3 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.725 0.05 1.25" material="wall" pos="1.625 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 1.4542 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.439 0.244 0.21 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.823 0.898 0.967 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.296 0.357 0.336 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.439 0.244 0.21 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 0.2732 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.241 0.225 0.025" pos="0 0 0.544" rgba="0.453 0.275 0.205 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2595" pos="-0.211 0 0.2595" rgba="0.453 0.275 0.205 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2595" pos="0.211 0 0.2595" rgba="0.453 0.275 0.205 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.191 0.01 0.06" pos="0 0.195 0.459" rgba="0.679 0.523 0.343 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 2.6522 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.258 0.225 0.025" pos="0 0 0.527" rgba="0.437 0.3 0.189 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.251" pos="-0.228 0 0.251" rgba="0.437 0.3 0.189 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.251" pos="0.228 0 0.251" rgba="0.437 0.3 0.189 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.208 0.01 0.06" pos="0 0.195 0.442" rgba="0.765 0.66 0.517 1"/>
    </body>
    <body name="Desk_0" pos="2.94 3.3831 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.604 0.3 0.025" pos="0 0 0.725" rgba="0.418 0.289 0.134 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.574 0 0.35" rgba="0.418 0.289 0.134 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.574 0 0.35" rgba="0.418 0.289 0.134 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.554 0.01 0.06" pos="0 0.27 0.64" rgba="0.67 0.498 0.302 1"/>
    </body>
    <body name="Chair_0" pos="2.52 3.3831 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.766 0.62 0.48 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.766 0.62 0.48 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.766 0.62 0.48 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.766 0.62 0.48 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.766 0.62 0.48 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.766 0.62 0.48 1"/>
    </body>
    <body name="Dresser_0" pos="4.1679 2.24 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.53528 0.25 0.46046" pos="0 0 0.46046" rgba="0.78 0.644 0.503 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.50528 0.006 0.13349" pos="0 0.253 0.15349" rgba="0.445 0.248 0.186 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.50528 0.006 0.13349" pos="0 0.253 0.46046" rgba="0.445 0.248 0.186 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.50528 0.006 0.13349" pos="0 0.253 0.76744" rgba="0.445 0.248 0.186 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.2889 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.738 0.688 0.483 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="3.652 2.5 1.0754" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.38126" pos="0 0.012 0.38126" rgba="0.939 0.962 0.894 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.35126" pos="0 0.026 0.38126" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="4.75 1.17 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.54 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.49 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.58 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.75 1.17 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.53 0.03 0.025" pos="0 0.07 0.63" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.591 0.605 0.63 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.49 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3928 1.7359 0.5197" quat="0.68843 6e-05 -0.00024 -0.7253">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.303 0.273 0.315 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.303 0.273 0.315 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.1734 2.7721 0.5517" quat="0.9851 0 0 -0.17197">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.163 0.178 0.168 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.163 0.178 0.168 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.928 0.916 0.884 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.9084 3.4761 0.7497" quat="0.90204 -6e-05 -3e-05 0.43165">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.194 0.553 0.82 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.1345 0.3412 0.5687" quat="0.99404 0 0 -0.10906">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.852 0.206 0.213 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="0.4787 1.117 0.5197" quat="0.17753 0 0 -0.98412">
      <geom name="Book_0_g0" type="box" group="1" size="0.0796 0.1014 0.0142" pos="0 0 0.0142" rgba="0.648 0.319 0.296 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0964 0.0112" pos="0.0801 0 0.0142" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TeddyBear_0" pos="4.2932 2.1572 0.9206" quat="0.99367 5e-05 8e-05 0.11231">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.633 0.417 0.248 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.633 0.417 0.248 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.633 0.417 0.248 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.633 0.417 0.248 1"/>
    </body>
    <body name="TissueBox_0" pos="4.1723 2.372 0.9206" quat="0.04004 0 0 -0.9992">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0535" pos="0 0 0.0535" rgba="0.872 0.762 0.87 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.107" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Dumbbell_0" pos="2.8602 3.0132 0.7497" quat="0.60047 0 0 -0.79965">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Watch_0" pos="4.4186 2.3805 0.9206" quat="0.79191 0 0 -0.61064">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.067 0.103 0.098 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="3.754 2.3286 0.9207" quat="0.88883 -3e-05 -3e-05 0.45823">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="4.088 2.0947 0.9206" quat="0.76611 0 0 0.64271">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.043 0.099 0.114 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="0.2532 0.722 0.5197" quat="0.41361 0 0 0.91045">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.884 0.472 0.11 1"/>
    </body>
    <body name="TennisRacket_0" pos="2.9726 3.7703 0.7497" quat="0.05395 0.00021 0 -0.99854">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
  </worldbody>
</mujoco>
