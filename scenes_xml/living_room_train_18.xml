<mujoco model="living_room_train_18">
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
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.4 0.05" material="floor" pos="2.625 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.4 0.05" material="wall" pos="2.625 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.74 0.05 1.25" material="wall" pos="5.3 0.64 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.3 1.83 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.28 1.83 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.235 2.16 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.41 0.05 1.25" material="wall" pos="5.3 2.69 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.425 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.55 3.8 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.5843 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.91234 0.43 0.2" pos="0 0 0.2" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.81234 0.33 0.06" pos="0 0.08 0.46" rgba="0.32 0.347 0.32 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.91234 0.09 0.2" pos="0 -0.34 0.6" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.86234 0 0.52" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.86234 0 0.52" rgba="0.262 0.285 0.262 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.631 2.5843 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.545 0.311 0.025" pos="0 0 0.395" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.485 -0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.485 0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.485 -0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.485 0.251 0.185" rgba="0.578 0.382 0.215 1"/>
    </body>
    <body name="TVStand_0" pos="3.27 3.6835 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.62363 0.22 0.25" pos="0 0 0.25" rgba="0.657 0.475 0.346 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.59363 0.006 0.105" pos="0 0.223 0.125" rgba="0.756 0.644 0.5 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.59363 0.006 0.105" pos="0 0.223 0.375" rgba="0.756 0.644 0.5 1"/>
    </body>
    <body name="ArmChair_0" pos="2.0222 4.06 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40949 0.43 0.2" pos="0 0 0.2" rgba="0.58 0.511 0.431 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30949 0.33 0.06" pos="0 0.08 0.46" rgba="0.708 0.623 0.526 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40949 0.09 0.2" pos="0 -0.34 0.6" rgba="0.58 0.511 0.431 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35949 0 0.52" rgba="0.58 0.511 0.431 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35949 0 0.52" rgba="0.58 0.511 0.431 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="1.4313 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.47658 0 0.9" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.47658 0 0.9" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.49158 0.01 0.9" pos="0 -0.17 0.9" rgba="0.627 0.501 0.385 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.46158 0.17 0.015" pos="0 0.01 0.04" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.46158 0.17 0.015" pos="0 0.01 0.5" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.46158 0.17 0.015" pos="0 0.01 0.95" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.46158 0.17 0.015" pos="0 0.01 1.4" rgba="0.784 0.626 0.481 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.46158 0.17 0.015" pos="0 0.01 1.78" rgba="0.784 0.626 0.481 1"/>
    </body>
    <body name="FloorLamp_0" pos="5.1 0.502 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.897 0.865 0.836 1"/>
    </body>
    <body name="HousePlant_0" pos="4.6334 2.77 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.15 0.157 0.212 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.15 0.452 0.22 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.15 0.452 0.22 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 0.413 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.923 0.908 0.908 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.5 3.6113 1.477" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42968 0.015 0.31956" pos="0 0.015 0.31956" rgba="0.69 0.466 0.302 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37968 0.003 0.26956" pos="0 0.032 0.31956" rgba="0.275 0.31 0.343 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17086 0.003 0.10783" pos="-0.1139 0.036 0.38348" rgba="0.197 0.585 0.864 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1139 0.003 0.09435" pos="0.13289 0.036 0.25565" rgba="0.309 0.712 0.335 1"/>
    </body>
    <body name="Painting_1" pos="0 1.8371 1.2109" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.36054 0.015 0.30557" pos="0 0.015 0.30557" rgba="0.124 0.102 0.098 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.31054 0.003 0.25557" pos="0 0.032 0.30557" rgba="0.557 0.428 0.636 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13974 0.003 0.10223" pos="-0.09316 0.036 0.36668" rgba="0.973 0.762 0.227 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09316 0.003 0.08945" pos="0.10869 0.036 0.24446" rgba="0.838 0.202 0.197 1"/>
    </body>
    <body name="Window_0" pos="2.405 4.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="3.64 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.25 2.48 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.3216 3.7338 0.4997" quat="0.73198 1e-05 1e-05 0.68133">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.49346 0.025 0.2862" pos="0 -0.02 0.4262" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.47346 0.004 0.2662" pos="0 0.007 0.4262" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.6047 2.741 0.4197" quat="0.22786 1e-05 5e-05 0.97369">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.69 0.704 0.769 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.69 0.704 0.769 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.8014 2.2063 0.4197" quat="0.99989 0 0 -0.01475">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.4601 2.2449 0.5197" quat="0.93629 0 1e-05 0.35123">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.938 0.761 0.218 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.269 0.69 0.342 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.866 0.178 0.219 1"/>
    </body>
    <body name="Statue_0" pos="1.3703 0.266 1.4147" quat="0.40234 0 0 -0.91549">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.28 0.326 0.314 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.28 0.326 0.314 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.28 0.326 0.314 1"/>
    </body>
    <body name="CreditCard_0" pos="1.5869 0.2159 0.9647" quat="0.18546 0 0 0.98265">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.218 0.571 0.824 1"/>
    </body>
    <body name="Cup_0" pos="0.5945 3.0745 0.5197" quat="0.45168 -3e-05 -2e-05 0.89218">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.562 0.306 0.686 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="WateringCan_0" pos="1.6116 0.1834 0.0547" quat="0.99628 1e-05 0 -0.08618">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.837 0.32 0.225 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.837 0.32 0.225 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.837 0.32 0.225 1"/>
    </body>
    <body name="Newspaper_0" pos="1.9975 4.0386 0.5197" quat="0.75964 0 0 0.65034">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1561 0.2084 0.0045" pos="0 0 0.0045" rgba="0.858 0.857 0.82 1"/>
    </body>
    <body name="Watch_0" pos="0.592 2.7232 0.5197" quat="0.31057 0 0 -0.95055">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.649 0.706 0.761 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="0.449 1.9609 0.5197" quat="0.69708 0 0 -0.71699">
      <geom name="Book_0_g0" type="box" group="1" size="0.0866 0.123 0.0199" pos="0 0 0.0199" rgba="0.442 0.553 0.376 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.118 0.0169" pos="0.0871 0 0.0199" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="KeyChain_0" pos="1.3209 0.2098 0.5147" quat="0.6328 1e-05 -2e-05 0.77432">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Box_0" pos="1.6361 0.1814 1.4147" quat="0.99687 0 0 -0.07905">
      <geom name="Box_0_g0" type="box" group="1" size="0.1579 0.0938 0.1116" pos="0 0 0.1116" rgba="0.811 0.677 0.419 1"/>
    </body>
    <body name="Bowl_0" pos="1.2333 0.2084 0.0547" quat="0.35966 -5e-05 -6e-05 -0.93308">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.221 0.53 0.832 1"/>
    </body>
    <body name="Candle_0" pos="1.4495 0.1439 0.5147" quat="0.43168 3e-05 -3e-05 0.90203">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.974 0.92 0.85 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="1.2315 0.1731 0.9647" quat="0.99289 0 0 -0.11904">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0545" pos="0 0 0.0545" rgba="0.936 0.834 0.863 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.109" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
