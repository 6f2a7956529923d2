<mujoco model="living_room_val_04">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.4 0.05" material="floor" pos="2.625 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.4 0.05" material="wall" pos="2.625 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.325 0.05 1.25" material="wall" pos="0.225 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.33 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.95 0.05 1.25" material="wall" pos="3.4 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="5.3 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.425 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.55 3.8 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.2921 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.03529 0.43 0.2" pos="0 0 0.2" rgba="0.446 0.339 0.468 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.93529 0.33 0.06" pos="0 0.08 0.46" rgba="0.544 0.413 0.571 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.03529 0.09 0.2" pos="0 -0.34 0.6" rgba="0.446 0.339 0.468 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.98529 0 0.52" rgba="0.446 0.339 0.468 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.98529 0 0.52" rgba="0.446 0.339 0.468 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.584 2.2921 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.495 0.264 0.025" pos="0 0 0.395" rgba="0.648 0.508 0.323 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.435 -0.204 0.185" rgba="0.648 0.508 0.323 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.435 0.204 0.185" rgba="0.648 0.508 0.323 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.435 -0.204 0.185" rgba="0.648 0.508 0.323 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.435 0.204 0.185" rgba="0.648 0.508 0.323 1"/>
    </body>
    <body name="TVStand_0" pos="5.02 0.7648 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.68554 0.22 0.25" pos="0 0 0.25" rgba="0.542 0.414 0.223 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.65554 0.006 0.105" pos="0 0.223 0.125" rgba="0.429 0.251 0.189 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.65554 0.006 0.105" pos="0 0.223 0.375" rgba="0.429 0.251 0.189 1"/>
    </body>
    <body name="ArmChair_0" pos="4.81 2.2236 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44603 0.43 0.2" pos="0 0 0.2" rgba="0.437 0.385 0.466 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34603 0.33 0.06" pos="0 0.08 0.46" rgba="0.533 0.469 0.568 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44603 0.09 0.2" pos="0 -0.34 0.6" rgba="0.437 0.385 0.466 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39603 0 0.52" rgba="0.437 0.385 0.466 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39603 0 0.52" rgba="0.437 0.385 0.466 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.5389 4.31 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.41406 0 0.9" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.41406 0 0.9" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.42906 0.01 0.9" pos="0 -0.17 0.9" rgba="0.617 0.55 0.407 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.39906 0.17 0.015" pos="0 0.01 0.04" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.39906 0.17 0.015" pos="0 0.01 0.5" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.39906 0.17 0.015" pos="0 0.01 0.95" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.39906 0.17 0.015" pos="0 0.01 1.4" rgba="0.771 0.688 0.508 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.39906 0.17 0.015" pos="0 0.01 1.78" rgba="0.771 0.688 0.508 1"/>
    </body>
    <body name="HousePlant_0" pos="2.9365 0.23 0" quat="1 0 0 0">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.911 0.928 0.877 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.118 0.425 0.241 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.118 0.425 0.241 1"/>
    </body>
    <body name="Painting_0" pos="4.1353 3 1.359" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.35526 0.015 0.27649" pos="0 0.015 0.27649" rgba="0.426 0.302 0.173 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.30526 0.003 0.22649" pos="0 0.032 0.27649" rgba="0.383 0.281 0.431 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13737 0.003 0.0906" pos="-0.09158 0.036 0.33179" rgba="0.984 0.733 0.193 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09158 0.003 0.07927" pos="0.10684 0.036 0.22119" rgba="0.564 0.277 0.697 1"/>
    </body>
    <body name="Shelf_0" pos="4.0544 0 1.2702" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.571 0.383 0.248 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="5.25 1.62 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.45 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.4 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.49 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 2.11 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.65 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.0237 0.6328 0.5" quat="0.68399 2e-05 -3e-05 -0.72949">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.44792 0.025 0.25979" pos="0 -0.02 0.39979" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.42792 0.004 0.23979" pos="0 0.007 0.39979" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.472 1.7351 0.52" quat="0.96953 9e-05 2e-05 0.24497">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.881 0.818 0.888 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.881 0.818 0.888 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.8942 0.0203 1.3002" quat="0.70606 0 0 -0.70815">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.4869 2.5747 0.52" quat="0.78009 -1e-05 2e-05 0.62567">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.24 0.522 0.835 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.862 0.215 0.227 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.98 0.784 0.23 1"/>
    </body>
    <body name="Book_0" pos="4.7209 2.1584 0.52" quat="0.95114 0 1e-05 -0.30876">
      <geom name="Book_0_g0" type="box" group="1" size="0.076 0.1174 0.0138" pos="0 0 0.0138" rgba="0.569 0.28 0.681 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1124 0.0108" pos="0.0765 0 0.0138" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Plate_0" pos="1.546 2.5492 0.42" quat="0.60813 0 0 -0.79383">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.941 0.911 0.929 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.941 0.911 0.929 1"/>
    </body>
    <body name="CreditCard_0" pos="0.7096 4.2966 0.515" quat="0.0661 0 0 -0.99781">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.619 0.314 0.727 1"/>
    </body>
    <body name="Statue_0" pos="5.0392 1.3018 0.5" quat="0.68713 0 0 -0.72654">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.636 0.483 0.327 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.636 0.483 0.327 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.636 0.483 0.327 1"/>
    </body>
    <body name="CellPhone_0" pos="0.5996 2.843 0.52" quat="0.35506 0 0 0.93484">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.054 0.064 0.062 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="WateringCan_0" pos="0.302 4.2755 0.055" quat="0.99447 -3e-05 0 0.105">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.821 0.311 0.186 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.821 0.311 0.186 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.821 0.311 0.186 1"/>
    </body>
    <body name="Bowl_0" pos="0.5858 3.0762 0.52" quat="0.99934 5e-05 -0.00012 -0.03621">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.871 0.473 0.113 1"/>
    </body>
    <body name="KeyChain_0" pos="4.3337 0.0152 1.3002" quat="0.99999 6e-05 -3e-05 0.00508">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Watch_0" pos="0.5127 4.3009 0.965" quat="0.90705 0 0 -0.42102">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.471 0.299 0.215 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="0.6355 2.2548 0.52" quat="0.68255 0 0 -0.73084">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0569" pos="0 0 0.0569" rgba="0.902 0.951 0.933 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1138" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Laptop_1" pos="1.5779 2.0929 0.42" quat="0.83356 8e-05 5e-05 0.55243">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.188 0.164 0.169 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.188 0.164 0.169 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.9472 2.0763 0.52" quat="0.08181 0 0 -0.99665">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="0.4174 2.228 0.52" quat="0.34616 -2e-05 1e-05 0.93818">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.895 0.463 0.142 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.267 0.688 0.387 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.933 0.498 0.17 1"/>
    </body>
  </worldbody>
</mujoco>
