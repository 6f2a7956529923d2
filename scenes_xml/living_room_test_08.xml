<mujoco model="living_room_test_08">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.15 0.05" material="floor" pos="2.125 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.15 0.05" material="wall" pos="2.125 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.3 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.565 0.05 1.25" material="wall" pos="-0.05 3.535 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.52 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.52 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.19 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.085 0.05 1.25" material="wall" pos="-0.05 0.985 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.6606 3.56 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.05346 0.43 0.2" pos="0 0 0.2" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.95346 0.33 0.06" pos="0 0.08 0.46" rgba="0.642 0.292 0.265 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.05346 0.09 0.2" pos="0 -0.34 0.6" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.00346 0 0.52" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.00346 0 0.52" rgba="0.526 0.239 0.217 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.6606 2.386 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.474 0.294 0.025" pos="0 0 0.395" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.414 -0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.414 0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.414 -0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.414 0.234 0.185" rgba="0.791 0.667 0.53 1"/>
    </body>
    <body name="TVStand_0" pos="2.7979 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.76435 0.22 0.25" pos="0 0 0.25" rgba="0.447 0.27 0.142 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.73435 0.006 0.105" pos="0 0.223 0.125" rgba="0.416 0.314 0.188 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.73435 0.006 0.105" pos="0 0.223 0.375" rgba="0.416 0.314 0.188 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 0.9757 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41413 0.43 0.2" pos="0 0 0.2" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31413 0.33 0.06" pos="0 0.08 0.46" rgba="0.403 0.487 0.387 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41413 0.09 0.2" pos="0 -0.34 0.6" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36413 0 0.52" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36413 0 0.52" rgba="0.331 0.4 0.317 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.716 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.882 0.861 0.787 1"/>
    </body>
    <body name="HousePlant_0" pos="4.02 3.4222 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.719 0.394 0.252 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.184 0.397 0.227 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.184 0.397 0.227 1"/>
    </body>
    <body name="Ottoman_0" pos="3.3998 2.2247 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.584 0.571 0.496 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.687 0.672 0.584 1"/>
    </body>
    <body name="Painting_0" pos="0.4672 0 1.3195" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39357 0.015 0.22865" pos="0 0.015 0.22865" rgba="0.524 0.345 0.23 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34357 0.003 0.17865" pos="0 0.032 0.22865" rgba="0.477 0.426 0.423 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15461 0.003 0.07146" pos="-0.10307 0.036 0.27438" rgba="0.876 0.479 0.158 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10307 0.003 0.06253" pos="0.12025 0.036 0.18292" rgba="0.237 0.52 0.84 1"/>
    </body>
    <body name="Painting_1" pos="2.9672 0 1.4117" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.48594 0.015 0.25104" pos="0 0.015 0.25104" rgba="0.68 0.481 0.34 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.43594 0.003 0.20104" pos="0 0.032 0.25104" rgba="0.274 0.443 0.527 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.19617 0.003 0.08041" pos="-0.13078 0.036 0.30124" rgba="0.889 0.509 0.165 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.13078 0.003 0.07036" pos="0.15258 0.036 0.20083" rgba="0.811 0.192 0.219 1"/>
    </body>
    <body name="Painting_2" pos="4.25 0.9307 1.2757" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.43417 0.015 0.32614" pos="0 0.015 0.32614" rgba="0.764 0.685 0.42 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.38417 0.003 0.27614" pos="0 0.032 0.32614" rgba="0.511 0.539 0.686 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.17287 0.003 0.11045" pos="-0.11525 0.036 0.39136" rgba="0.322 0.69 0.345 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.11525 0.003 0.09665" pos="0.13446 0.036 0.26091" rgba="0.958 0.719 0.219 1"/>
    </body>
    <body name="Window_0" pos="4.25 2.15 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.87 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.8972 0.2053 0.4997" quat="0.00559 0 -2e-05 -0.99998">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.48372 0.025 0.28056" pos="0 -0.02 0.42056" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.46372 0.004 0.26056" pos="0 0.007 0.42056" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.9824 3.4495 0.5197" quat="0.76088 4e-05 -4e-05 -0.64889">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.672 0.679 0.741 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.672 0.679 0.741 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.4141 1.1742 0.5197" quat="0.87723 0 0 0.48007">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.4986 2.224 0.4397" quat="0.93011 1e-05 1e-05 -0.36729">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.954 0.897 0.917 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.212 0.538 0.888 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.956 0.739 0.217 1"/>
    </body>
    <body name="Bowl_0" pos="1.6331 2.4308 0.4197" quat="0.88903 0 -8e-05 -0.45786">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.91 0.907 0.945 1"/>
    </body>
    <body name="Newspaper_0" pos="1.0445 3.4476 0.5197" quat="0.76608 0 0 0.64275">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1434 0.2073 0.0046" pos="0 0 0.0046" rgba="0.887 0.842 0.859 1"/>
    </body>
    <body name="CellPhone_0" pos="0.6547 0.9173 0.5197" quat="0.61208 0 0 0.79079">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.091 0.046 0.088 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="1.3852 3.4695 0.5197" quat="0.62128 0 0 0.78359">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.673 0.687 0.694 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="1.3066 2.2603 0.4197" quat="0.75273 0 0 -0.65833">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.06" pos="0 0 0.06" rgba="0.578 0.716 0.843 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.12" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="1.7056 3.4095 0.5197" quat="0.77314 -3e-05 -2e-05 -0.63423">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.918 0.935 0.934 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="KeyChain_0" pos="2.1746 0.1667 0.4997" quat="0.90287 2e-05 -3e-05 -0.42991">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Box_0" pos="2.387 3.547 0.5197" quat="0.99916 0 0 0.04099">
      <geom name="Box_0_g0" type="box" group="1" size="0.1264 0.1326 0.1151" pos="0 0 0.1151" rgba="0.76 0.639 0.425 1"/>
    </body>
    <body name="Book_0" pos="1.8911 2.4008 0.4197" quat="0.76446 0 0 -0.64468">
      <geom name="Book_0_g0" type="box" group="1" size="0.0768 0.1091 0.0191" pos="0 0 0.0191" rgba="0.328 0.687 0.348 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1041 0.0161" pos="0.0773 0 0.0191" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="1.3382 3.6179 0.5197" quat="0.92088 0 0 -0.38985">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.61 0.269 0.703 1"/>
    </body>
    <body name="RemoteControl_1" pos="3.2504 2.2349 0.4397" quat="0.27713 0 0 0.96083">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="0.4286 0.9663 0.5197" quat="0.36539 1e-05 0 -0.93085">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.892 0.904 0.948 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.839 0.224 0.171 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.849 0.189 0.195 1"/>
    </body>
  </worldbody>
</mujoco>
