<mujoco model="living_room_val_01">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.525 0.05" material="floor" pos="2.875 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.525 0.05" material="wall" pos="2.875 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="5.8 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="5.05 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.215 0.05 1.25" material="wall" pos="4.3 3.215 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 3.88 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 3.88 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="4.235 4.21 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.26 0.05 1.25" material="wall" pos="4.3 4.59 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.475 0.05 1.25" material="wall" pos="-0.05 2.375 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.2299 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.08428 0.43 0.2" pos="0 0 0.2" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.98428 0.33 0.06" pos="0 0.08 0.46" rgba="0.354 0.332 0.38 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.08428 0.09 0.2" pos="0 -0.34 0.6" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.03428 0 0.52" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.03428 0 0.52" rgba="0.29 0.272 0.311 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.595 1.2299 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.498 0.275 0.025" pos="0 0 0.395" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 -0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 -0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 0.215 0.185" rgba="0.409 0.316 0.146 1"/>
    </body>
    <body name="TVStand_0" pos="5.52 1.3414 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.70952 0.22 0.25" pos="0 0 0.25" rgba="0.531 0.398 0.253 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.67952 0.006 0.105" pos="0 0.223 0.125" rgba="0.382 0.296 0.138 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.67952 0.006 0.105" pos="0 0.223 0.375" rgba="0.382 0.296 0.138 1"/>
    </body>
    <body name="ArmChair_0" pos="5.1408 2.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41932 0.43 0.2" pos="0 0 0.2" rgba="0.357 0.45 0.358 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31932 0.33 0.06" pos="0 0.08 0.46" rgba="0.435 0.549 0.436 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41932 0.09 0.2" pos="0 -0.34 0.6" rgba="0.357 0.45 0.358 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36932 0 0.52" rgba="0.357 0.45 0.358 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36932 0 0.52" rgba="0.357 0.45 0.358 1"/>
    </body>
    <body name="SideTable_0" pos="2.4254 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.246 0.225 0.025" pos="0 0 0.605" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.29" pos="-0.216 0 0.29" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.29" pos="0.216 0 0.29" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.196 0.01 0.06" pos="0 0.195 0.52" rgba="0.515 0.413 0.252 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.4683 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.949 0.936 0.803 1"/>
    </body>
    <body name="HousePlant_0" pos="1.5359 4.52 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.201 0.214 0.203 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.184 0.385 0.252 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.184 0.385 0.252 1"/>
    </body>
    <body name="Desk_0" pos="3.5617 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.504 0.3 0.025" pos="0 0 0.725" rgba="0.667 0.486 0.302 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.474 0 0.35" rgba="0.667 0.486 0.302 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.474 0 0.35" rgba="0.667 0.486 0.302 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.454 0.01 0.06" pos="0 0.27 0.64" rgba="0.775 0.622 0.509 1"/>
    </body>
    <body name="Painting_0" pos="5.1367 3 1.3191" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.47135 0.015 0.24096" pos="0 0.015 0.24096" rgba="0.787 0.67 0.427 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.42135 0.003 0.19096" pos="0 0.032 0.24096" rgba="0.526 0.384 0.639 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18961 0.003 0.07638" pos="-0.12641 0.036 0.28915" rgba="0.272 0.74 0.321 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12641 0.003 0.06683" pos="0.14747 0.036 0.19276" rgba="0.17 0.556 0.829 1"/>
    </body>
    <body name="Painting_1" pos="1.6358 0 1.3021" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.39126 0.015 0.32824" pos="0 0.015 0.32824" rgba="0.065 0.077 0.113 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.34126 0.003 0.27824" pos="0 0.032 0.32824" rgba="0.741 0.594 0.484 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.15357 0.003 0.1113" pos="-0.10238 0.036 0.39389" rgba="0.196 0.583 0.836 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10238 0.003 0.09738" pos="0.11944 0.036 0.26259" rgba="0.308 0.694 0.374 1"/>
    </body>
    <body name="Window_0" pos="5.75 1.9 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.53 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.48 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.57 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 4.53 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.5086 1.1662 0.4997" quat="0.72204 1e-05 -1e-05 -0.69185">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.45416 0.025 0.26341" pos="0 -0.02 0.40341" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.43416 0.004 0.24341" pos="0 0.007 0.40341" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5291 1.2477 0.5197" quat="0.24747 1e-05 -5e-05 -0.9689">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.69 0.728 0.735 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.69 0.728 0.735 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.5849 1.6515 0.5197" quat="0.97603 0 0 0.21764">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.9236 0.2377 0.7497" quat="0.50674 1e-05 1e-05 -0.8621">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.322 0.523 0.568 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.877 0.196 0.195 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.877 0.165 0.23 1"/>
    </body>
    <body name="TissueBox_0" pos="1.6749 1.1163 0.4197" quat="0.96824 0 0 -0.25003">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0589" pos="0 0 0.0589" rgba="0.583 0.753 0.877 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1178" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Box_0" pos="5.0912 2.5691 0.5197" quat="0.79069 0 0 0.61221">
      <geom name="Box_0_g0" type="box" group="1" size="0.1441 0.1135 0.0794" pos="0 0 0.0794" rgba="0.728 0.577 0.343 1"/>
    </body>
    <body name="CreditCard_0" pos="0.498 2.0887 0.5197" quat="0.25006 0 0 0.96823">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.177 0.569 0.834 1"/>
    </body>
    <body name="WateringCan_0" pos="1.535 1.4603 0.4197" quat="0.99306 -1e-05 0 0.11762">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.786 0.289 0.165 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.786 0.289 0.165 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.786 0.289 0.165 1"/>
    </body>
    <body name="Candle_0" pos="0.7198 0.7474 0.5197" quat="0.38938 0 -4e-05 0.92108">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.825 0.234 0.205 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Newspaper_0" pos="3.5316 0.29 0.7497" quat="0.88101 0 0 -0.47309">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1473 0.2157 0.0054" pos="0 0 0.0054" rgba="0.888 0.886 0.828 1"/>
    </body>
    <body name="KeyChain_0" pos="2.2584 0.0619 0.6297" quat="0.7757 -2e-05 -4e-05 0.6311">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="5.545 1.8312 0.4997" quat="0.8998 0 0 0.43631">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.045 0.101 0.085 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Cup_0" pos="2.3691 0.2284 0.6297" quat="0.26149 4e-05 -3e-05 0.96521">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.954 0.735 0.232 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Book_0" pos="0.4461 0.796 0.5197" quat="0.89294 0 0 0.45017">
      <geom name="Book_0_g0" type="box" group="1" size="0.0743 0.1051 0.0202" pos="0 0 0.0202" rgba="0.587 0.273 0.258 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1001 0.0172" pos="0.0748 0 0.0202" rgba="0.95 0.93 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
