<mujoco model="living_room_train_13">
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
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 2.15 0.05" material="floor" pos="2.5 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 2.15 0.05" material="wall" pos="2.5 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="5.05 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.5 0.05 1.25" material="wall" pos="4.6 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.65 4.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.65 4.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.32 3.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.65 0.05 1.25" material="wall" pos="1.55 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.8269 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.9939 0.43 0.2" pos="0 0 0.2" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.8939 0.33 0.06" pos="0 0.08 0.46" rgba="0.511 0.463 0.608 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.9939 0.09 0.2" pos="0 -0.34 0.6" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9439 0 0.52" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9439 0 0.52" rgba="0.419 0.379 0.499 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.8269 1.629 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.549 0.309 0.025" pos="0 0 0.395" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.489 -0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.489 0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.489 -0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.489 0.249 0.185" rgba="0.623 0.516 0.359 1"/>
    </body>
    <body name="TVStand_0" pos="2.1865 3.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60978 0.22 0.25" pos="0 0 0.25" rgba="0.664 0.501 0.33 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57978 0.006 0.105" pos="0 0.223 0.125" rgba="0.556 0.392 0.25 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57978 0.006 0.105" pos="0 0.223 0.375" rgba="0.556 0.392 0.25 1"/>
    </body>
    <body name="ArmChair_0" pos="4.56 1.8368 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.46702 0.43 0.2" pos="0 0 0.2" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.36702 0.33 0.06" pos="0 0.08 0.46" rgba="0.295 0.351 0.341 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.46702 0.09 0.2" pos="0 -0.34 0.6" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.41702 0 0.52" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.41702 0 0.52" rgba="0.242 0.288 0.28 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="4.81 3.2687 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45246 0 0.9" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45246 0 0.9" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46746 0.01 0.9" pos="0 -0.17 0.9" rgba="0.324 0.232 0.123 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43746 0.17 0.015" pos="0 0.01 0.04" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43746 0.17 0.015" pos="0 0.01 0.5" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43746 0.17 0.015" pos="0 0.01 0.95" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43746 0.17 0.015" pos="0 0.01 1.4" rgba="0.405 0.291 0.154 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43746 0.17 0.015" pos="0 0.01 1.78" rgba="0.405 0.291 0.154 1"/>
    </body>
    <body name="SideTable_0" pos="4.765 0.3516 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.27 0.225 0.025" pos="0 0 0.552" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2635" pos="-0.24 0 0.2635" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2635" pos="0.24 0 0.2635" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.22 0.01 0.06" pos="0 0.195 0.467" rgba="0.82 0.693 0.464 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.1657 3.85 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.948 0.897 0.787 1"/>
    </body>
    <body name="HousePlant_0" pos="1.1199 3.77 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.151 0.166 0.177 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.17 0.403 0.223 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.17 0.403 0.223 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 2.6092 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.148 0.164 0.2 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 0.6463 1.2808" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3331 0.015 0.28614" pos="0 0.015 0.28614" rgba="0.817 0.686 0.461 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.2831 0.003 0.23614" pos="0 0.032 0.28614" rgba="0.524 0.363 0.22 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1274 0.003 0.09446" pos="-0.08493 0.036 0.34337" rgba="0.879 0.219 0.174 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08493 0.003 0.08265" pos="0.09909 0.036 0.22891" rgba="0.281 0.694 0.358 1"/>
    </body>
    <body name="Painting_1" pos="4.007 0 1.4395" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.33642 0.015 0.29196" pos="0 0.015 0.29196" rgba="0.78 0.622 0.512 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.28642 0.003 0.24196" pos="0 0.032 0.29196" rgba="0.805 0.599 0.559 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.12889 0.003 0.09678" pos="-0.08593 0.036 0.35035" rgba="0.327 0.73 0.344 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08593 0.003 0.08468" pos="0.10025 0.036 0.23357" rgba="0.884 0.509 0.188 1"/>
    </body>
    <body name="Painting_2" pos="1.1481 4 1.3059" quat="0 0 0 -1">
      <geom name="Painting_2_g0" type="box" group="1" size="0.33968 0.015 0.22598" pos="0 0.015 0.22598" rgba="0.657 0.461 0.295 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.28968 0.003 0.17598" pos="0 0.032 0.22598" rgba="0.463 0.543 0.541 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.13036 0.003 0.07039" pos="-0.0869 0.036 0.27118" rgba="0.902 0.481 0.18 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.0869 0.003 0.06159" pos="0.10139 0.036 0.18078" rgba="0.204 0.568 0.874 1"/>
    </body>
    <body name="Shelf_0" pos="0 3.5494 1.2133" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.412 0.285 0.159 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.945 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.445 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.395 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.485 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 1.675 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3 4 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.2181 3.8491 0.4997" quat="0.99999 2e-05 0 -0.0032">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.53144 0.025 0.30823" pos="0 -0.02 0.44823" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.51144 0.004 0.28823" pos="0 0.007 0.44823" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.4282 0.5473 0.5197" quat="0.05111 0 -6e-05 -0.99869">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.836 0.82 0.836 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.836 0.82 0.836 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.4005 1.851 0.5197" quat="0.91425 0 0 0.40516">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.0401 1.6957 0.4197" quat="0.89818 0 1e-05 0.43962">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.563 0.324 0.711 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.178 0.545 0.878 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.633 0.328 0.693 1"/>
    </body>
    <body name="Newspaper_0" pos="2.3604 0.4616 0.5197" quat="0.76428 0 0 -0.64489">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1575 0.2014 0.0053" pos="0 0 0.0053" rgba="0.858 0.857 0.799 1"/>
    </body>
    <body name="Watch_0" pos="4.7626 3.3103 0.0547" quat="0.01309 0 0 0.99991">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.44 0.275 0.186 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="4.7574 3.4473 0.5147" quat="0.53186 0 0 0.84683">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.934 0.508 0.126 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Statue_0" pos="1.1222 0.5609 0.5197" quat="0.43846 0 0 -0.89875">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.6 0.443 0.306 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.6 0.443 0.306 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.6 0.443 0.306 1"/>
    </body>
    <body name="Book_0" pos="4.7905 3.122 1.4147" quat="0.98233 0 0 -0.18718">
      <geom name="Book_0_g0" type="box" group="1" size="0.0797 0.1132 0.0136" pos="0 0 0.0136" rgba="0.812 0.176 0.209 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1082 0.0106" pos="0.0802 0 0.0136" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="KeyChain_0" pos="4.7516 2.8742 0.5147" quat="0.99696 3e-05 -1e-05 0.07787">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="1.5786 1.6708 0.4197" quat="0.99624 1e-05 1e-05 0.08666">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.659 0.682 0.701 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.659 0.682 0.701 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.659 0.682 0.701 1"/>
    </body>
    <body name="Candle_0" pos="4.706 0.5099 0.5767" quat="0.03443 -3e-05 3e-05 -0.99941">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.916 0.916 0.832 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="4.7984 3.1271 0.9647" quat="0.10363 0 0 -0.99462">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0582" pos="0 0 0.0582" rgba="0.94 0.932 0.946 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1164" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="4.615 1.8585 0.5197" quat="0.3946 0 0 -0.91885">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.95 0.91 0.903 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
