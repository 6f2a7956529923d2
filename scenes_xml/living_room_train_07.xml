<mujoco model="living_room_train_07">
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
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.65 0.05" material="floor" pos="2.75 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.65 0.05" material="wall" pos="2.75 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="5.55 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.21 0.05 1.25" material="wall" pos="5.39 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.73 3.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.73 3.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="4.4 3.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.39 0.05 1.25" material="wall" pos="3.89 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="3.55 4.175 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.2914 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.0475 0.43 0.2" pos="0 0 0.2" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.9475 0.33 0.06" pos="0 0.08 0.46" rgba="0.348 0.423 0.594 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.0475 0.09 0.2" pos="0 -0.34 0.6" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9975 0 0.52" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9975 0 0.52" rgba="0.285 0.347 0.487 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.2914 1.642 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.543 0.322 0.025" pos="0 0 0.395" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.483 -0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.483 0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.483 -0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.483 0.262 0.185" rgba="0.664 0.501 0.331 1"/>
    </body>
    <body name="TVStand_0" pos="2.3882 4.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.66748 0.22 0.25" pos="0 0 0.25" rgba="0.785 0.687 0.525 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.63748 0.006 0.105" pos="0 0.223 0.125" rgba="0.674 0.522 0.341 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.63748 0.006 0.105" pos="0 0.223 0.375" rgba="0.674 0.522 0.341 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 1.6502 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4239 0.43 0.2" pos="0 0 0.2" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3239 0.33 0.06" pos="0 0.08 0.46" rgba="0.571 0.483 0.571 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4239 0.09 0.2" pos="0 -0.34 0.6" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.3739 0 0.52" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.3739 0 0.52" rgba="0.468 0.396 0.468 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.31 1.575 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46854 0 0.9" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46854 0 0.9" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.48354 0.01 0.9" pos="0 -0.17 0.9" rgba="0.46 0.303 0.164 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.04" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.5" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.95" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 1.4" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 1.78" rgba="0.574 0.378 0.204 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 4.104 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.25 0.225 0.025" pos="0 0 0.598" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2865" pos="-0.22 0 0.2865" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2865" pos="0.22 0 0.2865" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.2 0.01 0.06" pos="0 0.195 0.513" rgba="0.667 0.467 0.313 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 3.6567 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.961 0.97 0.936 1"/>
    </body>
    <body name="Painting_0" pos="3.4134 0 1.4723" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.4272 0.015 0.3027" pos="0 0.015 0.3027" rgba="0.746 0.639 0.527 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.3772 0.003 0.2527" pos="0 0.032 0.3027" rgba="0.647 0.614 0.632 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16974 0.003 0.10108" pos="-0.11316 0.036 0.36324" rgba="0.629 0.271 0.671 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11316 0.003 0.08844" pos="0.13202 0.036 0.24216" rgba="0.635 0.294 0.669 1"/>
    </body>
    <body name="Painting_1" pos="0 3.0161 1.4078" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.30821 0.015 0.25576" pos="0 0.015 0.25576" rgba="0.59 0.364 0.189 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.25821 0.003 0.20576" pos="0 0.032 0.25576" rgba="0.694 0.252 0.321 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.11619 0.003 0.0823" pos="-0.07746 0.036 0.30691" rgba="0.165 0.582 0.847 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.07746 0.003 0.07202" pos="0.09037 0.036 0.20461" rgba="0.298 0.722 0.331 1"/>
    </body>
    <body name="Painting_2" pos="5.5 2.5795 1.3486" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.37527 0.015 0.3453" pos="0 0.015 0.3453" rgba="0.066 0.086 0.122 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.32527 0.003 0.2953" pos="0 0.032 0.3453" rgba="0.649 0.572 0.602 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.14637 0.003 0.11812" pos="-0.09758 0.036 0.41436" rgba="0.224 0.561 0.829 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.09758 0.003 0.10335" pos="0.11384 0.036 0.27624" rgba="0.929 0.512 0.118 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.0099 1.5184" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.521 0.398 0.182 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.5 4.055 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="1.32 5 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.44 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.39 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.48 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.08 3.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.4019 4.7687 0.4997" quat="0.10966 0 -2e-05 -0.99397">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.41722 0.025 0.24199" pos="0 -0.02 0.38199" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.39722 0.004 0.22199" pos="0 0.007 0.38199" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.5462 1.6542 0.4197" quat="0.17328 1e-05 5e-05 0.98487">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.699 0.717 0.749 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.699 0.717 0.749 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.4472 0.5957 0.5197" quat="0.09433 0 0 0.99554">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.5752 1.8287 0.5197" quat="0.61009 1e-05 1e-05 -0.79234">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.326 0.704 0.317 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.614 0.334 0.717 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.835 0.221 0.165 1"/>
    </body>
    <body name="Watch_0" pos="5.2581 1.4992 0.9647" quat="0.62599 0 0 0.77983">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.671 0.673 0.698 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Box_0" pos="4.7714 0.4771 0.5197" quat="0.89699 0 0 -0.44206">
      <geom name="Box_0_g0" type="box" group="1" size="0.1217 0.1211 0.1115" pos="0 0 0.1115" rgba="0.758 0.585 0.407 1"/>
    </body>
    <body name="CreditCard_0" pos="5.2361 1.9009 0.0547" quat="0.7347 0 0 -0.67839">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.874 0.494 0.185 1"/>
    </body>
    <body name="TissueBox_0" pos="4.1141 0.5667 0.5197" quat="0.27094 0 0 -0.9626">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0594" pos="0 0 0.0594" rgba="0.64 0.738 0.877 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1188" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="2.9108 4.7581 0.4997" quat="0.99321 0 0 -0.11637">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.205 0.208 0.209 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Book_0" pos="0.1959 4.0521 0.6227" quat="0.90845 0 0 -0.41799">
      <geom name="Book_0_g0" type="box" group="1" size="0.0834 0.1283 0.0107" pos="0 0 0.0107" rgba="0.32 0.414 0.613 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1233 0.0077" pos="0.0839 0 0.0107" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Statue_0" pos="0.7035 1.4456 0.5197" quat="0.04419 0 0 0.99902">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.847 0.818 0.798 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.847 0.818 0.798 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.847 0.818 0.798 1"/>
    </body>
    <body name="Bowl_0" pos="5.3145 1.2738 0.9647" quat="0.94913 5e-05 -6e-05 0.31488">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.276 0.729 0.341 1"/>
    </body>
    <body name="Cup_0" pos="5.3564 1.3181 1.4147" quat="0.29913 0 -4e-05 0.95421">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.297 0.684 0.327 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="5.2169 1.797 0.5147" quat="0.52073 -6e-05 2e-05 -0.85372">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.951 0.915 0.837 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Plate_0" pos="4.1135 1.7269 0.4197" quat="0.55999 0 2e-05 -0.8285">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.934 0.932 0.924 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.934 0.932 0.924 1"/>
    </body>
    <body name="Vase_1" pos="0.4785 1.518 0.5197" quat="0.58602 1e-05 1e-05 -0.8103">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.613 0.291 0.668 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.209 0.512 0.835 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.976 0.783 0.226 1"/>
    </body>
  </worldbody>
</mujoco>
