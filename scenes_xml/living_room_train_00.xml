<mujoco model="living_room_train_00">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.4 0.05" material="floor" pos="2.875 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.4 0.05" material="wall" pos="2.875 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="5.8 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.55 0.05 1.25" material="wall" pos="5.3 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.8 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="0.64 0.05 1.25" material="wall" pos="4.21 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel4_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.12 4.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door4_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.12 4.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle4_0" type="box" size="0.06 0.02 0.012" pos="2.79 4.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall4_1" type="box" size="1.385 0.05 1.25" material="wall" pos="1.285 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="3.0423 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.06014 0.43 0.2" pos="0 0 0.2" rgba="0.566 0.561 0.465 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.96014 0.33 0.06" pos="0 0.08 0.46" rgba="0.69 0.685 0.567 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.06014 0.09 0.2" pos="0 -0.34 0.6" rgba="0.566 0.561 0.465 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.01014 0 0.52" rgba="0.566 0.561 0.465 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.01014 0 0.52" rgba="0.566 0.561 0.465 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.0423 1.595 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.532 0.275 0.025" pos="0 0 0.395" rgba="0.781 0.659 0.518 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.472 -0.215 0.185" rgba="0.781 0.659 0.518 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.472 0.215 0.185" rgba="0.781 0.659 0.518 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.472 -0.215 0.185" rgba="0.781 0.659 0.518 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.472 0.215 0.185" rgba="0.781 0.659 0.518 1"/>
    </body>
    <body name="TVStand_0" pos="1.3545 4.27 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.77016 0.22 0.25" pos="0 0 0.25" rgba="0.63 0.461 0.37 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.74016 0.006 0.105" pos="0 0.223 0.125" rgba="0.782 0.642 0.502 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.74016 0.006 0.105" pos="0 0.223 0.375" rgba="0.782 0.642 0.502 1"/>
    </body>
    <body name="ArmChair_0" pos="4.31 3.667 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.47448 0.43 0.2" pos="0 0 0.2" rgba="0.573 0.572 0.464 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.37448 0.33 0.06" pos="0 0.08 0.46" rgba="0.698 0.697 0.565 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.47448 0.09 0.2" pos="0 -0.34 0.6" rgba="0.573 0.572 0.464 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.42448 0 0.52" rgba="0.573 0.572 0.464 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.42448 0 0.52" rgba="0.573 0.572 0.464 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.2359 2.56 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.42669 0 0.9" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.42669 0 0.9" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.44169 0.01 0.9" pos="0 -0.17 0.9" rgba="0.653 0.519 0.393 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.41169 0.17 0.015" pos="0 0.01 0.04" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.41169 0.17 0.015" pos="0 0.01 0.5" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.41169 0.17 0.015" pos="0 0.01 0.95" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.41169 0.17 0.015" pos="0 0.01 1.4" rgba="0.816 0.648 0.492 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.41169 0.17 0.015" pos="0 0.01 1.78" rgba="0.816 0.648 0.492 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 0.4343 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.192 0.184 0.178 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.171 0.495 0.217 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.171 0.495 0.217 1"/>
    </body>
    <body name="Painting_0" pos="0 2.8165 1.3124" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32772 0.015 0.3356" pos="0 0.015 0.3356" rgba="0.443 0.272 0.152 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27772 0.003 0.2856" pos="0 0.032 0.3356" rgba="0.694 0.245 0.183 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12498 0.003 0.11424" pos="-0.08332 0.036 0.40272" rgba="0.208 0.529 0.862 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08332 0.003 0.09996" pos="0.0972 0.036 0.26848" rgba="0.954 0.78 0.207 1"/>
    </body>
    <body name="Shelf_0" pos="5.75 0.5158 1.4633" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.575 0.362 0.195 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.35 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.67 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.62 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.71 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.75 3.64 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.42 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.37 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.46 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.47 4.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.1501 4.2471 0.5" quat="0.99996 3e-05 0 0.00918">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.43505 0.025 0.25233" pos="0 -0.02 0.39233" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.41505 0.004 0.23233" pos="0 0.007 0.39233" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="3.7222 0.5193 0.52" quat="0.99853 0.0001 -1e-05 -0.05412">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.882 0.89 0.849 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.882 0.89 0.849 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.0809 3.9077 0.52" quat="0.72545 0 0 0.68828">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.6941 1.7313 0.42" quat="0.27333 -2e-05 1e-05 0.96192">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.302 0.665 0.387 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.276 0.694 0.338 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.273 0.716 0.314 1"/>
    </body>
    <body name="CreditCard_0" pos="2.4145 0.717 0.52" quat="0.57547 0 0 -0.81783">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.295 0.727 0.346 1"/>
    </body>
    <body name="Candle_0" pos="4.1149 3.8289 0.52" quat="0.04486 5e-05 -9e-05 0.99899">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.945 0.942 0.875 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Newspaper_0" pos="3.287 0.5055 0.52" quat="0.99999 0 0 -0.00347">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1549 0.2043 0.0046" pos="0 0 0.0046" rgba="0.853 0.863 0.831 1"/>
    </body>
    <body name="Watch_0" pos="5.0477 2.5076 0.055" quat="0.99756 0 0 -0.06982">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.436 0.3 0.209 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="2.9517 0.5015 0.52" quat="0.59351 0 -1e-05 0.80483">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.676 0.701 0.701 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.676 0.701 0.701 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.676 0.701 0.701 1"/>
    </body>
    <body name="TissueBox_0" pos="3.0324 1.5162 0.42" quat="0.55684 0 0 0.83062">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.057" pos="0 0 0.057" rgba="0.914 0.82 0.868 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.114" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="4.2036 3.6169 0.52" quat="0.16536 0 -2e-05 0.98623">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.918 0.947 0.92 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.918 0.947 0.92 1"/>
    </body>
  </worldbody>
</mujoco>
