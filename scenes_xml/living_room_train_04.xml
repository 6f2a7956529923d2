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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 2.4 0.05" material="floor" pos="2.375 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 2.4 0.05" material="wall" pos="2.375 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.72 0.05 1.25" material="wall" pos="0.62 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.79 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.79 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.12 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.305 0.05 1.25" material="wall" pos="3.545 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.8 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.8841 4.06 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.04158 0.43 0.2" pos="0 0 0.2" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.94158 0.33 0.06" pos="0 0.08 0.46" rgba="0.652 0.28 0.253 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.04158 0.09 0.2" pos="0 -0.34 0.6" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.99158 0 0.52" rgba="0.535 0.23 0.208 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.99158 0 0.52" rgba="0.535 0.23 0.208 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.8841 2.881 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.541 0.299 0.025" pos="0 0 0.395" rgba="0.405 0.313 0.138 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.481 -0.239 0.185" rgba="0.405 0.313 0.138 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.481 0.239 0.185" rgba="0.405 0.313 0.138 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.481 -0.239 0.185" rgba="0.405 0.313 0.138 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.481 0.239 0.185" rgba="0.405 0.313 0.138 1"/>
    </body>
    <body name="TVStand_0" pos="3.0465 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.64436 0.22 0.25" pos="0 0 0.25" rgba="0.818 0.642 0.534 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.61436 0.006 0.105" pos="0 0.223 0.125" rgba="0.786 0.671 0.506 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.61436 0.006 0.105" pos="0 0.223 0.375" rgba="0.786 0.671 0.506 1"/>
    </body>
    <body name="ArmChair_0" pos="4.31 2.9807 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.42175 0.43 0.2" pos="0 0 0.2" rgba="0.293 0.237 0.282 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.32175 0.33 0.06" pos="0 0.08 0.46" rgba="0.357 0.29 0.344 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.42175 0.09 0.2" pos="0 -0.34 0.6" rgba="0.293 0.237 0.282 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.37175 0 0.52" rgba="0.293 0.237 0.282 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.37175 0 0.52" rgba="0.293 0.237 0.282 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.19 2.5427 0" quat="0.70711 0 0 -0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.38534 0 0.9" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.38534 0 0.9" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.40034 0.01 0.9" pos="0 -0.17 0.9" rgba="0.636 0.538 0.404 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.37034 0.17 0.015" pos="0 0.01 0.04" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.37034 0.17 0.015" pos="0 0.01 0.5" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.37034 0.17 0.015" pos="0 0.01 0.95" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.37034 0.17 0.015" pos="0 0.01 1.4" rgba="0.796 0.673 0.504 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.37034 0.17 0.015" pos="0 0.01 1.78" rgba="0.796 0.673 0.504 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 1.6329 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.925 0.944 0.884 1"/>
    </body>
    <body name="HousePlant_0" pos="4.52 3.752 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.68 0.396 0.277 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.305 0.53 0.246 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.305 0.53 0.246 1"/>
    </body>
    <body name="Painting_0" pos="4.75 3.7417 1.3023" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.40539 0.015 0.33096" pos="0 0.015 0.33096" rgba="0.685 0.479 0.315 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.35539 0.003 0.28096" pos="0 0.032 0.33096" rgba="0.535 0.446 0.648 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15993 0.003 0.11239" pos="-0.10662 0.036 0.39716" rgba="0.873 0.528 0.171 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10662 0.003 0.09834" pos="0.12439 0.036 0.26477" rgba="0.879 0.187 0.184 1"/>
    </body>
    <body name="Painting_1" pos="4.75 0.5733 1.5295" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.34276 0.015 0.27294" pos="0 0.015 0.27294" rgba="0.402 0.262 0.136 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.29276 0.003 0.22294" pos="0 0.032 0.27294" rgba="0.357 0.349 0.319 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13174 0.003 0.08918" pos="-0.08783 0.036 0.32753" rgba="0.206 0.518 0.844 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08783 0.003 0.07803" pos="0.10246 0.036 0.21836" rgba="0.578 0.289 0.705 1"/>
    </body>
    <body name="Window_0" pos="0 0.845 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.44 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.0153 0.188 0.4997" quat="0.99886 2e-05 0 -0.04764">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.49546 0.025 0.28736" pos="0 -0.02 0.42736" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.47546 0.004 0.26736" pos="0 0.007 0.42736" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.2585 3.0018 0.5197" quat="0.21788 1e-05 5e-05 0.97598">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.186 0.195 0.181 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.186 0.195 0.181 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.6326 2.9438 0.4197" quat="0.93739 0 0 -0.34827">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.8182 4.1318 0.5197" quat="0.97422 0 1e-05 0.22561">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.586 0.273 0.705 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.88 0.209 0.236 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.968 0.724 0.182 1"/>
    </body>
    <body name="Statue_0" pos="2.1807 4.0104 0.5197" quat="0.34406 0 0 -0.93895">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.273 0.305 0.286 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.273 0.305 0.286 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.273 0.305 0.286 1"/>
    </body>
    <body name="TissueBox_0" pos="0.2149 2.3361 0.5147" quat="0.50436 0 0 -0.86349">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0548" pos="0 0 0.0548" rgba="0.909 0.909 0.89 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1096" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="3.4888 3.9741 0.5197" quat="0.77273 0 0 0.63473">
      <geom name="Book_0_g0" type="box" group="1" size="0.0912 0.1151 0.0195" pos="0 0 0.0195" rgba="0.291 0.73 0.377 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1101 0.0165" pos="0.0917 0 0.0195" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="0.1776 2.6584 1.4147" quat="0.3458 8e-05 1e-05 0.93831">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.983 0.789 0.18 1"/>
    </body>
    <body name="WateringCan_0" pos="2.943 3.0056 0.4197" quat="0.44769 0 2e-05 -0.89419">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.293 0.588 0.313 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.293 0.588 0.313 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.293 0.588 0.313 1"/>
    </body>
    <body name="Candle_0" pos="0.2066 2.4952 0.9647" quat="0.79347 2e-05 -3e-05 -0.6086">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.769 0.212 0.212 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CreditCard_0" pos="0.1629 2.6773 0.0547" quat="0.11185 0 0 0.99373">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.267 0.681 0.313 1"/>
    </body>
    <body name="Cup_0" pos="2.5895 3.9715 0.5197" quat="0.55039 -4e-05 3e-05 -0.83491">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.892 0.899 0.929 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Box_0" pos="3.1527 4.0388 0.5197" quat="0.73295 0 0 0.68029">
      <geom name="Box_0_g0" type="box" group="1" size="0.1093 0.1128 0.0635" pos="0 0 0.0635" rgba="0.739 0.554 0.392 1"/>
    </body>
    <body name="Watch_0" pos="2.5425 2.6892 0.4197" quat="0.48707 0 0 -0.87336">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.066 0.049 0.041 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
