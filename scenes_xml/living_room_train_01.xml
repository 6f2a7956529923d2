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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.95 1.65 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.55 3.85 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.4 2.9 0.05" material="floor" pos="3.25 2.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.4 2.9 0.05" material="wall" pos="3.25 2.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.35 0.05 1.25" material="wall" pos="3.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.85 0.05 1.25" material="wall" pos="6.55 2.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.1 0.05 1.25" material="wall" pos="5.5 5.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.95 5.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.95 5.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.62 5.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.8 0.05 1.25" material="wall" pos="1.7 5.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.85 0.05 1.25" material="wall" pos="-0.05 2.75 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="6.06 1.5932 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.98661 0.43 0.2" pos="0 0 0.2" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.88661 0.33 0.06" pos="0 0.08 0.46" rgba="0.582 0.482 0.606 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.98661 0.09 0.2" pos="0 -0.34 0.6" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.93661 0 0.52" rgba="0.478 0.395 0.497 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.93661 0 0.52" rgba="0.478 0.395 0.497 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.917 1.5932 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.453 0.263 0.025" pos="0 0 0.395" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 -0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 -0.203 0.185" rgba="0.575 0.347 0.184 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 0.203 0.185" rgba="0.575 0.347 0.184 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 2.6668 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.75161 0.22 0.25" pos="0 0 0.25" rgba="0.746 0.692 0.497 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.72161 0.006 0.105" pos="0 0.223 0.125" rgba="0.399 0.31 0.157 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.72161 0.006 0.105" pos="0 0.223 0.375" rgba="0.399 0.31 0.157 1"/>
    </body>
    <body name="ArmChair_0" pos="2.9111 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40252 0.43 0.2" pos="0 0 0.2" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30252 0.33 0.06" pos="0 0.08 0.46" rgba="0.297 0.389 0.545 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40252 0.09 0.2" pos="0 -0.34 0.6" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35252 0 0.52" rgba="0.243 0.319 0.447 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35252 0 0.52" rgba="0.243 0.319 0.447 1"/>
    </body>
    <body name="SideTable_0" pos="6.265 0.3314 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.246 0.225 0.025" pos="0 0 0.603" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.289" pos="-0.216 0 0.289" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.289" pos="0.216 0 0.289" rgba="0.697 0.474 0.305 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.196 0.01 0.06" pos="0 0.195 0.518" rgba="0.411 0.295 0.149 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 4.3104 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.928 0.902 0.937 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 1.3952 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.908 0.928 0.879 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.33 0.57 0.225 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.33 0.57 0.225 1"/>
    </body>
    <body name="Desk_0" pos="6.19 3.558 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.586 0.3 0.025" pos="0 0 0.725" rgba="0.518 0.403 0.213 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.556 0 0.35" rgba="0.518 0.403 0.213 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.556 0 0.35" rgba="0.518 0.403 0.213 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.536 0.01 0.06" pos="0 0.27 0.64" rgba="0.748 0.64 0.525 1"/>
    </body>
    <body name="Painting_0" pos="6.5 4.0487 1.2112" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39718 0.015 0.25665" pos="0 0.015 0.25665" rgba="0.806 0.689 0.365 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34718 0.003 0.20665" pos="0 0.032 0.25665" rgba="0.526 0.397 0.549 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15623 0.003 0.08266" pos="-0.10415 0.036 0.30797" rgba="0.203 0.59 0.823 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10415 0.003 0.07233" pos="0.12151 0.036 0.20532" rgba="0.914 0.464 0.158 1"/>
    </body>
    <body name="Painting_1" pos="0 2.1429 1.2807" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.34452 0.015 0.27143" pos="0 0.015 0.27143" rgba="0.589 0.417 0.23 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.29452 0.003 0.22143" pos="0 0.032 0.27143" rgba="0.609 0.289 0.313 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13253 0.003 0.08857" pos="-0.08836 0.036 0.32572" rgba="0.329 0.671 0.37 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08836 0.003 0.0775" pos="0.10308 0.036 0.21715" rgba="0.272 0.665 0.344 1"/>
    </body>
    <body name="Shelf_0" pos="2.4349 5.5 1.4089" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.76 0.661 0.503 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="4.03 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.41 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.36 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.45 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.3 5.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2411 2.7993 0.5" quat="0.76537 3e-05 -2e-05 -0.6436">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.46145 0.025 0.26764" pos="0 -0.02 0.40764" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.44145 0.004 0.24764" pos="0 0.007 0.40764" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.9292 1.469 0.42" quat="0.5969 6e-05 8e-05 0.80232">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.203 0.186 0.199 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.203 0.186 0.199 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.5354 5.4728 1.4389" quat="0.68891 0 0 0.72485">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="6.2724 3.6662 0.75" quat="0.98188 1e-05 2e-05 -0.1895">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.873 0.461 0.128 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.222 0.521 0.881 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.846 0.238 0.206 1"/>
    </body>
    <body name="Book_0" pos="2.8133 0.4554 0.52" quat="0.99855 0 1e-05 0.0538">
      <geom name="Book_0_g0" type="box" group="1" size="0.0831 0.1013 0.0242" pos="0 0 0.0242" rgba="0.572 0.271 0.709 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0963 0.0212" pos="0.0836 0 0.0242" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="WateringCan_0" pos="5.8333 1.7337 0.52" quat="0.78973 2e-05 2e-05 0.61346">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.769 0.27 0.236 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.769 0.27 0.236 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.769 0.27 0.236 1"/>
    </body>
    <body name="Box_0" pos="6.2429 0.3466 0.628" quat="0.55988 0 0 -0.82857">
      <geom name="Box_0_g0" type="box" group="1" size="0.1365 0.1262 0.0668" pos="0 0 0.0668" rgba="0.807 0.625 0.461 1"/>
    </body>
    <body name="TissueBox_0" pos="5.8686 0.9997 0.52" quat="0.5088 0 0 -0.86088">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0587" pos="0 0 0.0587" rgba="0.949 0.93 0.948 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1174" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="6.1146 3.1281 0.75" quat="0.17488 -3e-05 0 -0.98459">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Plate_0" pos="6.08 3.3556 0.75" quat="0.99844 0 0 -0.0559">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.922 0.919 0.89 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.922 0.919 0.89 1"/>
    </body>
    <body name="Statue_0" pos="6.0568 4.0297 0.75" quat="0.55577 0 0 0.83134">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.623 0.47 0.321 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.623 0.47 0.321 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.623 0.47 0.321 1"/>
    </body>
    <body name="CellPhone_0" pos="6.3828 3.1232 0.75" quat="0.97595 0 0 0.21801">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.929 0.962 0.947 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Cup_0" pos="2.3545 5.4636 1.4389" quat="0.64848 -4e-05 8e-05 0.76123">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.96 0.944 0.879 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="CreditCard_0" pos="6.2407 3.1505 0.75" quat="0.13285 0 0 -0.99114">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.892 0.507 0.154 1"/>
    </body>
    <body name="Candle_0" pos="6.1157 2.1933 0.52" quat="0.341 6e-05 6e-05 0.94006">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.955 0.965 0.854 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
  </worldbody>
</mujoco>
