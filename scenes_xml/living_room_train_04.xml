<mujoco model="living_room_train_04">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 2.65 0.05" material="floor" pos="2.5 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 2.65 0.05" material="wall" pos="2.5 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.76 0.05 1.25" material="wall" pos="0.66 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.87 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.87 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.2 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.39 0.05 1.25" material="wall" pos="3.71 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.6 0.05 1.25" material="wall" pos="5.05 2.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="3.4651 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.04158 0.43 0.2" pos="0 0 0.2" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.94158 0.33 0.06" pos="0 0.08 0.46" rgba="0.652 0.28 0.253 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.04158 0.09 0.2" pos="0 -0.34 0.6" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.99158 0 0.52" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.99158 0 0.52" rgba="0.535 0.23 0.208 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.4651 1.637 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.539 0.317 0.025" pos="0 0 0.395" rgba="0.391 0.254 0.155 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 -0.257 0.185" rgba="0.391 0.254 0.155 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 0.257 0.185" rgba="0.391 0.254 0.155 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 -0.257 0.185" rgba="0.391 0.254 0.155 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 0.257 0.185" rgba="0.391 0.254 0.155 1"/>
    </body>
    <body name="TVStand_0" pos="2.2416 4.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.78137 0.22 0.25" pos="0 0 0.25" rgba="0.528 0.414 0.258 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.75137 0.006 0.105" pos="0 0.223 0.125" rgba="0.532 0.414 0.226 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.75137 0.006 0.105" pos="0 0.223 0.375" rgba="0.532 0.414 0.226 1"/>
    </body>
    <body name="ArmChair_0" pos="4.5099 4.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.45188 0.43 0.2" pos="0 0 0.2" rgba="0.259 0.275 0.273 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.35188 0.33 0.06" pos="0 0.08 0.46" rgba="0.316 0.336 0.333 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.45188 0.09 0.2" pos="0 -0.34 0.6" rgba="0.259 0.275 0.273 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.40188 0 0.52" rgba="0.259 0.275 0.273 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.40188 0 0.52" rgba="0.259 0.275 0.273 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="4.81 0.4751 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44622 0 0.9" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44622 0 0.9" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46122 0.01 0.9" pos="0 -0.17 0.9" rgba="0.42 0.293 0.189 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43122 0.17 0.015" pos="0 0.01 0.04" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43122 0.17 0.015" pos="0 0.01 0.5" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43122 0.17 0.015" pos="0 0.01 0.95" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43122 0.17 0.015" pos="0 0.01 1.4" rgba="0.525 0.367 0.236 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43122 0.17 0.015" pos="0 0.01 1.78" rgba="0.525 0.367 0.236 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 3.1657 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.191 0.212 0.194 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.154 0.444 0.28 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.154 0.444 0.28 1"/>
    </body>
    <body name="Ottoman_0" pos="1.5118 1.7675 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.292 0.282 0.284 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.343 0.332 0.335 1"/>
    </body>
    <body name="Painting_0" pos="5 1.5655 1.2957" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.38466 0.015 0.28222" pos="0 0.015 0.28222" rgba="0.119 0.072 0.073 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.33466 0.003 0.23222" pos="0 0.032 0.28222" rgba="0.492 0.593 0.368 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1506 0.003 0.09289" pos="-0.1004 0.036 0.33867" rgba="0.584 0.309 0.733 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1004 0.003 0.08128" pos="0.11713 0.036 0.22578" rgba="0.927 0.743 0.215 1"/>
    </body>
    <body name="Window_0" pos="0 0.855 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.52 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.1391 4.8284 0.4999" quat="0.01154 0 -3e-05 -0.99993">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.4967 0.025 0.28808" pos="0 -0.02 0.42808" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4767 0.004 0.26808" pos="0 0.007 0.42808" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.4505 4.4856 0.5199" quat="0.95793 9e-05 -3e-05 -0.28701">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.653 0.672 0.745 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.653 0.672 0.745 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.7612 0.2765 1.4149" quat="0.64506 0 0 0.76413">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.8631 0.4599 0.5199" quat="0.4923 2e-05 1e-05 -0.87042">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.989 0.739 0.161 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.606 0.315 0.681 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.272 0.711 0.344 1"/>
    </body>
    <body name="Pillow_0" pos="3.4803 1.6785 0.4198" quat="0.99998 -0.00048 -9e-05 -0.00699">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.298 0.347 0.31 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.298 0.347 0.31 1"/>
    </body>
    <body name="Book_0" pos="3.6144 0.5339 0.5199" quat="0.96626 0 1e-05 0.25758">
      <geom name="Book_0_g0" type="box" group="1" size="0.0826 0.119 0.0227" pos="0 0 0.0227" rgba="0.936 0.745 0.232 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.114 0.0197" pos="0.0831 0 0.0227" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="3.0603 1.5734 0.4199" quat="0.7207 0 0 -0.69325">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.912 0.521 0.166 1"/>
    </body>
    <body name="Watch_0" pos="4.7234 0.7284 0.0549" quat="0.13824 0 0 -0.9904">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.084 0.061 0.042 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="4.8402 0.2994 0.9649" quat="0.50436 1e-05 0 -0.86349">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.652 0.68 0.743 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.652 0.68 0.743 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.652 0.68 0.743 1"/>
    </body>
    <body name="Plate_0" pos="4.7957 0.7533 1.4149" quat="0.99963 0 0 -0.02707">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.938 0.93 0.915 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.938 0.93 0.915 1"/>
    </body>
    <body name="Bowl_0" pos="4.7823 0.399 0.0549" quat="0.48512 -8e-05 -0.00011 -0.87445">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.174 0.57 0.843 1"/>
    </body>
    <body name="Statue_0" pos="4.7469 4.4545 0.5199" quat="0.06014 0 0 -0.99819">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.601 0.442 0.271 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.601 0.442 0.271 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.601 0.442 0.271 1"/>
    </body>
    <body name="Cup_0" pos="4.7898 0.6525 0.5149" quat="0.1673 -6e-05 3e-05 -0.98591">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.879 0.478 0.175 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="3.4356 1.3972 0.4199" quat="0.62287 0 0 -0.78232">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.804 0.193 0.167 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CellPhone_0" pos="1.4604 1.8041 0.4399" quat="0.65146 0 0 -0.75868">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.066 0.063 0.051 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
