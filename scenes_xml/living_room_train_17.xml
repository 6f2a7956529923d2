<mujoco model="living_room_train_17">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.65 0.05" material="floor" pos="2.625 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.65 0.05" material="wall" pos="2.625 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.665 0.05 1.25" material="wall" pos="5.3 0.565 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.3 1.68 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.28 1.68 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.235 2.01 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.485 0.05 1.25" material="wall" pos="5.3 3.615 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.4258 4.56 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.023 0.43 0.2" pos="0 0 0.2" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.923 0.33 0.06" pos="0 0.08 0.46" rgba="0.291 0.401 0.554 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.023 0.09 0.2" pos="0 -0.34 0.6" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.973 0 0.52" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.973 0 0.52" rgba="0.239 0.329 0.454 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.4258 3.373 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.46 0.307 0.025" pos="0 0 0.395" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.4 -0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.4 0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.4 -0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.4 0.247 0.185" rgba="0.644 0.48 0.351 1"/>
    </body>
    <body name="TVStand_0" pos="3.1197 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60053 0.22 0.25" pos="0 0 0.25" rgba="0.449 0.256 0.154 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57053 0.006 0.105" pos="0 0.223 0.125" rgba="0.577 0.391 0.251 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57053 0.006 0.105" pos="0 0.223 0.375" rgba="0.577 0.391 0.251 1"/>
    </body>
    <body name="ArmChair_0" pos="2.0165 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4631 0.43 0.2" pos="0 0 0.2" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3631 0.33 0.06" pos="0 0.08 0.46" rgba="0.417 0.54 0.38 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4631 0.09 0.2" pos="0 -0.34 0.6" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.4131 0 0.52" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.4131 0 0.52" rgba="0.342 0.443 0.311 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.06 4.3701 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46773 0 0.9" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46773 0 0.9" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.48273 0.01 0.9" pos="0 -0.17 0.9" rgba="0.654 0.544 0.416 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.04" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.5" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.95" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 1.4" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 1.78" rgba="0.817 0.68 0.52 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 0.8173 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.257 0.225 0.025" pos="0 0 0.539" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.257" pos="-0.227 0 0.257" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.257" pos="0.227 0 0.257" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.207 0.01 0.06" pos="0 0.195 0.454" rgba="0.517 0.362 0.256 1"/>
    </body>
    <body name="FloorLamp_0" pos="5.1 3.7056 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.905 0.964 0.871 1"/>
    </body>
    <body name="HousePlant_0" pos="4.6884 0.23 0" quat="1 0 0 0">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.682 0.363 0.217 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.322 0.531 0.267 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.322 0.531 0.267 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.4095 4.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.219 0.185 0.167 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="1.311 0 1.281" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45678 0.015 0.27398" pos="0 0.015 0.27398" rgba="0.782 0.655 0.534 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40678 0.003 0.22398" pos="0 0.032 0.27398" rgba="0.423 0.451 0.386 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18305 0.003 0.08959" pos="-0.12203 0.036 0.32878" rgba="0.88 0.196 0.178 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12203 0.003 0.07839" pos="0.14237 0.036 0.21918" rgba="0.623 0.321 0.669 1"/>
    </body>
    <body name="Window_0" pos="0 2.395 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.25 2.33 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.1166 0.2467 0.4997" quat="0.99799 2e-05 0 0.06339">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.5411 0.025 0.31384" pos="0 -0.02 0.45384" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.5211 0.004 0.29384" pos="0 0.007 0.45384" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.0278 0.5381 0.5197" quat="0.84944 5e-05 -3e-05 -0.52768">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.682 0.693 0.769 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.682 0.693 0.769 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.0287 4.6133 0.5147" quat="0.22906 0 0 0.97341">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.5023 3.2541 0.4197" quat="0.99276 0 1e-05 0.12009">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.913 0.503 0.166 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.212 0.552 0.821 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.565 0.284 0.731 1"/>
    </body>
    <body name="KeyChain_0" pos="0.9953 4.2508 0.5197" quat="0.06621 2e-05 4e-05 0.99781">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="5.0537 4.3017 0.9647" quat="0.87891 0 0 -0.47699">
      <geom name="Book_0_g0" type="box" group="1" size="0.0969 0.1024 0.0199" pos="0 0 0.0199" rgba="0.982 0.734 0.188 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0974 0.0169" pos="0.0974 0 0.0199" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Plate_0" pos="1.4106 4.4131 0.5197" quat="0.2051 1e-05 2e-05 0.97874">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.919 0.95 0.924 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.919 0.95 0.924 1"/>
    </body>
    <body name="Bowl_0" pos="0.2996 0.9236 0.5637" quat="0.74945 -2e-05 -7e-05 -0.66206">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.955 0.936 0.883 1"/>
    </body>
    <body name="CellPhone_0" pos="0.9011 4.5792 0.5197" quat="0.47776 0 0 -0.87849">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.901 0.908 0.941 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Statue_0" pos="1.7093 3.4136 0.4197" quat="0.20906 0 0 -0.9779">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.316 0.332 0.342 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.316 0.332 0.342 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.316 0.332 0.342 1"/>
    </body>
    <body name="Box_0" pos="5.0619 4.601 1.4147" quat="0.64766 0 0 0.76193">
      <geom name="Box_0_g0" type="box" group="1" size="0.1605 0.108 0.075" pos="0 0 0.075" rgba="0.769 0.652 0.419 1"/>
    </body>
    <body name="WateringCan_0" pos="1.885 4.5597 0.5197" quat="0.22636 0 2e-05 0.97404">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.686 0.729 0.77 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.686 0.729 0.77 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.686 0.729 0.77 1"/>
    </body>
    <body name="Candle_0" pos="5.1271 4.4679 0.5147" quat="0.94683 -4e-05 3e-05 -0.32172">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.788 0.17 0.183 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CreditCard_0" pos="1.0965 3.544 0.4197" quat="0.96094 0 0 0.27677">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.919 0.512 0.148 1"/>
    </body>
    <body name="Cup_0" pos="4.9584 4.6614 0.0547" quat="0.12471 0 0 0.99219">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.882 0.223 0.187 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="RemoteControl_1" pos="1.2769 3.4307 0.4197" quat="0.9206 0 0 0.39051">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="2.1481 4.3844 0.5197" quat="0.98044 1e-05 1e-05 -0.1968">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.34 0.671 0.323 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.63 0.302 0.732 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.589 0.332 0.667 1"/>
    </body>
  </worldbody>
</mujoco>
