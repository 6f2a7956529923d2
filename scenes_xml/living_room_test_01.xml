<mujoco model="living_room_test_01">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.275 0.05" material="floor" pos="2.875 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.275 0.05" material="wall" pos="2.875 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="5.8 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.665 0.05 1.25" material="wall" pos="-0.05 3.685 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.57 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.57 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.24 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.11 0.05 1.25" material="wall" pos="-0.05 1.01 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.5593 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92191 0.43 0.2" pos="0 0 0.2" rgba="0.291 0.347 0.485 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82191 0.33 0.06" pos="0 0.08 0.46" rgba="0.355 0.423 0.592 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92191 0.09 0.2" pos="0 -0.34 0.6" rgba="0.291 0.347 0.485 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87191 0 0.52" rgba="0.291 0.347 0.485 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87191 0 0.52" rgba="0.291 0.347 0.485 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.5593 1.603 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.462 0.283 0.025" pos="0 0 0.395" rgba="0.779 0.624 0.508 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.402 -0.223 0.185" rgba="0.779 0.624 0.508 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.402 0.223 0.185" rgba="0.779 0.624 0.508 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.402 -0.223 0.185" rgba="0.779 0.624 0.508 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.402 0.223 0.185" rgba="0.779 0.624 0.508 1"/>
    </body>
    <body name="TVStand_0" pos="4.3402 4.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.72949 0.22 0.25" pos="0 0 0.25" rgba="0.554 0.392 0.212 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.69949 0.006 0.105" pos="0 0.223 0.125" rgba="0.818 0.646 0.512 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.69949 0.006 0.105" pos="0 0.223 0.375" rgba="0.818 0.646 0.512 1"/>
    </body>
    <body name="ArmChair_0" pos="1.0499 3.81 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40241 0.43 0.2" pos="0 0 0.2" rgba="0.24 0.35 0.485 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30241 0.33 0.06" pos="0 0.08 0.46" rgba="0.293 0.427 0.591 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40241 0.09 0.2" pos="0 -0.34 0.6" rgba="0.24 0.35 0.485 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35241 0 0.52" rgba="0.24 0.35 0.485 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35241 0 0.52" rgba="0.24 0.35 0.485 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.1943 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.40596 0 0.9" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.40596 0 0.9" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.42096 0.01 0.9" pos="0 -0.17 0.9" rgba="0.354 0.247 0.162 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.39096 0.17 0.015" pos="0 0.01 0.04" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.39096 0.17 0.015" pos="0 0.01 0.5" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.39096 0.17 0.015" pos="0 0.01 0.95" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.39096 0.17 0.015" pos="0 0.01 1.4" rgba="0.442 0.308 0.203 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.39096 0.17 0.015" pos="0 0.01 1.78" rgba="0.442 0.308 0.203 1"/>
    </body>
    <body name="SideTable_0" pos="5.515 2.3295 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.237 0.225 0.025" pos="0 0 0.571" rgba="0.773 0.655 0.46 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.273" pos="-0.207 0 0.273" rgba="0.773 0.655 0.46 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.273" pos="0.207 0 0.273" rgba="0.773 0.655 0.46 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.187 0.01 0.06" pos="0 0.195 0.486" rgba="0.767 0.654 0.506 1"/>
    </body>
    <body name="GarbageCan_0" pos="5.58 3.3963 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.936 0.925 0.911 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 0.5494 1.3557" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41126 0.015 0.27406" pos="0 0.015 0.27406" rgba="0.781 0.739 0.415 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36126 0.003 0.22406" pos="0 0.032 0.27406" rgba="0.505 0.465 0.381 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16257 0.003 0.08962" pos="-0.10838 0.036 0.32887" rgba="0.626 0.286 0.716 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10838 0.003 0.07842" pos="0.12644 0.036 0.21925" rgba="0.336 0.738 0.339 1"/>
    </body>
    <body name="Painting_1" pos="5.75 1.9922 1.3886" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.4564 0.015 0.29093" pos="0 0.015 0.29093" rgba="0.692 0.521 0.345 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.4064 0.003 0.24093" pos="0 0.032 0.29093" rgba="0.304 0.286 0.444 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18288 0.003 0.09637" pos="-0.12192 0.036 0.34911" rgba="0.989 0.72 0.224 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12192 0.003 0.08432" pos="0.14224 0.036 0.23274" rgba="0.837 0.186 0.207 1"/>
    </body>
    <body name="Window_0" pos="2.93 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.65 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.6 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.69 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.92 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.3852 4.026 0.4997" quat="0.09626 0 -2e-05 -0.99536">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.43504 0.025 0.25232" pos="0 -0.02 0.39232" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.41504 0.004 0.23232" pos="0 0.007 0.39232" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.1211 3.7527 0.5197" quat="0.85636 5e-05 -3e-05 -0.51638">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.683 0.712 0.691 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.683 0.712 0.691 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.5793 2.2245 0.5957" quat="0.42476 0 0 0.90531">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.4629 1.5659 0.4197" quat="0.93508 1e-05 1e-05 -0.35444">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.322 0.679 0.316 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.563 0.333 0.726 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.842 0.208 0.217 1"/>
    </body>
    <body name="Watch_0" pos="4.9216 0.2119 0.0547" quat="0.94846 0 0 -0.31691">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.463 0.29 0.211 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="5.1444 0.2233 0.5147" quat="0.25084 0 0 0.96803">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0515" pos="0 0 0.0515" rgba="0.91 0.948 0.935 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.103" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Box_0" pos="1.7537 1.5855 0.4197" quat="0.78416 0 0 0.62056">
      <geom name="Box_0_g0" type="box" group="1" size="0.1436 0.1047 0.1083" pos="0 0 0.1083" rgba="0.751 0.539 0.406 1"/>
    </body>
    <body name="Newspaper_0" pos="1.5118 0.4687 0.5197" quat="0.59289 0 0 0.80529">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1479 0.2165 0.0051" pos="0 0 0.0051" rgba="0.902 0.883 0.84 1"/>
    </body>
    <body name="Cup_0" pos="1.2501 1.4299 0.4197" quat="0.51873 2e-05 -5e-05 0.85494">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.85 0.21 0.201 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Bowl_0" pos="1.0001 0.6478 0.5197" quat="0.98875 4e-05 -6e-05 0.14961">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.839 0.191 0.202 1"/>
    </body>
    <body name="Candle_0" pos="1.209 1.6455 0.4197" quat="0.42138 0 0 -0.90688">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.833 0.172 0.23 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="WateringCan_0" pos="1.9975 0.3697 0.5197" quat="0.51861 -1e-05 -1e-05 0.85501">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.767 0.27 0.199 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.767 0.27 0.199 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.767 0.27 0.199 1"/>
    </body>
    <body name="RemoteControl_1" pos="5.3903 0.2477 0.9647" quat="0.99993 0 0 -0.01154">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
