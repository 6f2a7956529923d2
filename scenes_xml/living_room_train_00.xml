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
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.025 0.05" material="floor" pos="2.625 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.025 0.05" material="wall" pos="2.625 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="5.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.715 0.05 1.25" material="wall" pos="-0.05 3.135 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.97 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.97 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.64 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.81 0.05 1.25" material="wall" pos="-0.05 0.71 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.81 1.4308 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.02221 0.43 0.2" pos="0 0 0.2" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.92221 0.33 0.06" pos="0 0.08 0.46" rgba="0.622 0.319 0.255 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.02221 0.09 0.2" pos="0 -0.34 0.6" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.97221 0 0.52" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.97221 0 0.52" rgba="0.51 0.262 0.209 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.636 1.4308 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.52 0.294 0.025" pos="0 0 0.395" rgba="0.543 0.392 0.193 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.46 -0.234 0.185" rgba="0.543 0.392 0.193 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.46 0.234 0.185" rgba="0.543 0.392 0.193 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.46 -0.234 0.185" rgba="0.543 0.392 0.193 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.46 0.234 0.185" rgba="0.543 0.392 0.193 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 0.7073 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.64338 0.22 0.25" pos="0 0 0.25" rgba="0.762 0.648 0.472 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.61338 0.006 0.105" pos="0 0.223 0.125" rgba="0.518 0.42 0.185 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.61338 0.006 0.105" pos="0 0.223 0.375" rgba="0.518 0.42 0.185 1"/>
    </body>
    <body name="ArmChair_0" pos="3.0906 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40989 0.43 0.2" pos="0 0 0.2" rgba="0.475 0.38 0.476 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30989 0.33 0.06" pos="0 0.08 0.46" rgba="0.579 0.463 0.581 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40989 0.09 0.2" pos="0 -0.34 0.6" rgba="0.475 0.38 0.476 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35989 0 0.52" rgba="0.475 0.38 0.476 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35989 0 0.52" rgba="0.475 0.38 0.476 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="1.7129 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.42674 0 0.9" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.42674 0 0.9" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.44174 0.01 0.9" pos="0 -0.17 0.9" rgba="0.525 0.393 0.283 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.41174 0.17 0.015" pos="0 0.01 0.04" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.41174 0.17 0.015" pos="0 0.01 0.5" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.41174 0.17 0.015" pos="0 0.01 0.95" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.41174 0.17 0.015" pos="0 0.01 1.4" rgba="0.656 0.491 0.353 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.41174 0.17 0.015" pos="0 0.01 1.78" rgba="0.656 0.491 0.353 1"/>
    </body>
    <body name="SideTable_0" pos="5.015 3.2224 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.236 0.225 0.025" pos="0 0 0.595" rgba="0.522 0.375 0.209 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.285" pos="-0.206 0 0.285" rgba="0.522 0.375 0.209 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.285" pos="0.206 0 0.285" rgba="0.522 0.375 0.209 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.186 0.01 0.06" pos="0 0.195 0.51" rgba="0.783 0.639 0.517 1"/>
    </body>
    <body name="Painting_0" pos="4.6671 3.75 1.3835" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3002 0.015 0.25664" pos="0 0.015 0.25664" rgba="0.427 0.303 0.134 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.2502 0.003 0.20664" pos="0 0.032 0.25664" rgba="0.516 0.545 0.452 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.11259 0.003 0.08266" pos="-0.07506 0.036 0.30797" rgba="0.919 0.754 0.172 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.07506 0.003 0.07232" pos="0.08757 0.036 0.20531" rgba="0.874 0.221 0.175 1"/>
    </body>
    <body name="Painting_1" pos="2.4646 3.75 1.2619" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.30538 0.015 0.27515" pos="0 0.015 0.27515" rgba="0.587 0.394 0.224 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.25538 0.003 0.22515" pos="0 0.032 0.27515" rgba="0.579 0.432 0.665 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.11492 0.003 0.09006" pos="-0.07662 0.036 0.33018" rgba="0.923 0.779 0.186 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.07662 0.003 0.0788" pos="0.08938 0.036 0.22012" rgba="0.969 0.72 0.203 1"/>
    </body>
    <body name="Shelf_0" pos="4.6231 0 1.265" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.779 0.65 0.524 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="5.25 2.47 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.68 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.63 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.72 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.32 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2251 0.7137 0.4999" quat="0.64348 2e-05 3e-05 0.76546">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.48156 0.025 0.27931" pos="0 -0.02 0.41931" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.46156 0.004 0.25931" pos="0 0.007 0.41931" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.7303 1.4332 0.5199" quat="0.52177 5e-05 8e-05 0.85309">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.815 0.874 0.885 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.815 0.874 0.885 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.8349 1.7856 0.5199" quat="0.81746 0 0 -0.57599">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.8431 0.6959 0.5199" quat="0.99072 0 2e-05 0.13589">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.232 0.545 0.85 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.912 0.789 0.166 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.192 0.555 0.822 1"/>
    </body>
    <body name="Statue_0" pos="4.9541 3.1787 0.6199" quat="0.6927 0 0 -0.72123">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.838 0.81 0.753 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.838 0.81 0.753 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.838 0.81 0.753 1"/>
    </body>
    <body name="KeyChain_0" pos="4.6289 1.7582 0.52" quat="0.30812 -4e-05 3e-05 -0.95135">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TissueBox_0" pos="3.6124 1.8092 0.4199" quat="0.97622 0 0 0.21679">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0542" pos="0 0 0.0542" rgba="0.929 0.807 0.834 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1084" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="1.7043 0.1808 0.9649" quat="0.19981 1e-05 0 0.97983">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.659 0.679 0.736 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.659 0.679 0.736 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.659 0.679 0.736 1"/>
    </body>
    <body name="CreditCard_0" pos="4.6507 0.6473 0.5199" quat="0.29937 0 0 -0.95414">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.227 0.57 0.848 1"/>
    </body>
    <body name="Watch_0" pos="4.595 1.0969 0.5199" quat="0.96147 0 0 0.27492">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.057 0.084 0.103 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="4.4864 0.0682 1.2949" quat="0.72198 -9e-05 -0.00011 -0.69192">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.064 0.105 0.112 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Box_0" pos="3.6159 1.1706 0.4199" quat="0.59639 0 0 0.8027">
      <geom name="Box_0_g0" type="box" group="1" size="0.1622 0.0931 0.0876" pos="0 0 0.0876" rgba="0.734 0.545 0.353 1"/>
    </body>
    <body name="Candle_0" pos="1.4459 0.1785 1.4149" quat="0.97151 8e-05 -2e-05 0.23698">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.776 0.185 0.182 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Newspaper_0" pos="3.0836 0.5197 0.5199" quat="0.59722 0 0 -0.80208">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1452 0.2159 0.0051" pos="0 0 0.0051" rgba="0.913 0.85 0.847 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.8086 1.0871 0.5199" quat="0.04901 0 0 -0.9988">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
