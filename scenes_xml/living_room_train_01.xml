<mujoco model="living_room_train_01">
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
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.65 0.05" material="floor" pos="2.875 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.65 0.05" material="wall" pos="2.875 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.6 0.05 1.25" material="wall" pos="5.8 2.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.965 0.05 1.25" material="wall" pos="4.885 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.47 5.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.47 5.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.14 4.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.56 0.05 1.25" material="wall" pos="1.46 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.31 1.5072 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.98661 0.43 0.2" pos="0 0 0.2" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.88661 0.33 0.06" pos="0 0.08 0.46" rgba="0.582 0.482 0.606 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.98661 0.09 0.2" pos="0 -0.34 0.6" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.93661 0 0.52" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.93661 0 0.52" rgba="0.478 0.395 0.497 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.167 1.5072 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.453 0.263 0.025" pos="0 0 0.395" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 -0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 -0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 0.203 0.185" rgba="0.575 0.347 0.184 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 2.4272 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.75161 0.22 0.25" pos="0 0 0.25" rgba="0.746 0.692 0.497 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.72161 0.006 0.105" pos="0 0.223 0.125" rgba="0.399 0.31 0.157 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.72161 0.006 0.105" pos="0 0.223 0.375" rgba="0.399 0.31 0.157 1"/>
    </body>
    <body name="ArmChair_0" pos="2.5807 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40252 0.43 0.2" pos="0 0 0.2" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30252 0.33 0.06" pos="0 0.08 0.46" rgba="0.297 0.389 0.545 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40252 0.09 0.2" pos="0 -0.34 0.6" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35252 0 0.52" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35252 0 0.52" rgba="0.243 0.319 0.447 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 0.8667 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.246 0.225 0.025" pos="0 0 0.603" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.289" pos="-0.216 0 0.289" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.289" pos="0.216 0 0.289" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.196 0.01 0.06" pos="0 0.195 0.518" rgba="0.411 0.295 0.149 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.3716 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.93 0.87 0.775 1"/>
    </body>
    <body name="HousePlant_0" pos="5.0404 4.77 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.201 0.194 0.161 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.169 0.482 0.184 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.169 0.482 0.184 1"/>
    </body>
    <body name="Painting_0" pos="5.75 0.6235 1.2967" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.30275 0.015 0.25322" pos="0 0.015 0.25322" rgba="0.068 0.123 0.093 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.25275 0.003 0.20322" pos="0 0.032 0.25322" rgba="0.241 0.271 0.413 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.11374 0.003 0.08129" pos="-0.07583 0.036 0.30386" rgba="0.585 0.315 0.705 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.07583 0.003 0.07113" pos="0.08846 0.036 0.20257" rgba="0.583 0.306 0.689 1"/>
    </body>
    <body name="Painting_1" pos="0 2.7368 1.4681" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.3474 0.015 0.25159" pos="0 0.015 0.25159" rgba="0.423 0.32 0.143 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.2974 0.003 0.20159" pos="0 0.032 0.25159" rgba="0.355 0.23 0.37 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13383 0.003 0.08064" pos="-0.08922 0.036 0.30191" rgba="0.223 0.513 0.814 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08922 0.003 0.07056" pos="0.10409 0.036 0.20127" rgba="0.842 0.239 0.237 1"/>
    </body>
    <body name="Window_0" pos="3.54 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.41 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.36 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.45 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.82 5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2325 2.4506 0.4997" quat="0.71121 1e-05 1e-05 0.70298">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.42009 0.025 0.24365" pos="0 -0.02 0.38365" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.40009 0.004 0.22365" pos="0 0.007 0.38365" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.1543 1.5645 0.4197" quat="0.9792 5e-05 -1e-05 -0.2029">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.186 0.192 0.202 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.186 0.192 0.202 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.307 2.0007 0.5197" quat="0.25762 0 0 0.96625">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="5.1094 1.9769 0.5197" quat="0.8 1e-05 1e-05 -0.6">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.334 0.53 0.574 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.816 0.192 0.214 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.569 0.336 0.667 1"/>
    </body>
    <body name="Cup_0" pos="0.3811 0.7671 0.6277" quat="0.71305 -1e-05 -4e-05 0.70111">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.966 0.951 0.933 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Statue_0" pos="5.3408 0.946 0.5197" quat="0.76822 0 0 0.64019">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.863 0.808 0.753 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.863 0.808 0.753 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.863 0.808 0.753 1"/>
    </body>
    <body name="Bowl_0" pos="0.291 0.9566 0.6277" quat="0.2499 -6e-05 -5e-05 -0.96827">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.631 0.303 0.696 1"/>
    </body>
    <body name="KeyChain_0" pos="5.2307 1.0631 0.5197" quat="0.82551 4e-05 1e-05 0.56438">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Plate_0" pos="5.2544 1.672 0.5197" quat="0.9059 0 0 0.42348">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.925 0.944 0.914 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.925 0.944 0.914 1"/>
    </body>
    <body name="CreditCard_0" pos="5.0865 1.0516 0.5197" quat="0.44332 0 0 -0.89636">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.169 0.52 0.886 1"/>
    </body>
    <body name="TissueBox_0" pos="2.6926 0.3475 0.5197" quat="0.01715 0 0 0.99985">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0546" pos="0 0 0.0546" rgba="0.899 0.896 0.917 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1092" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Box_0" pos="2.5793 0.6119 0.5197" quat="0.68934 0 0 -0.72444">
      <geom name="Box_0_g0" type="box" group="1" size="0.1466 0.129 0.1189" pos="0 0 0.1189" rgba="0.83 0.642 0.421 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.2538 1.1833 0.4197" quat="0.81469 0 0 0.5799">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
