<mujoco model="living_room_train_03">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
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
    <geom name="shell_wall2_0" type="box" size="1.665 0.05 1.25" material="wall" pos="4.185 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.07 5.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.07 5.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.74 4.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.86 0.05 1.25" material="wall" pos="0.76 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.023 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.00779 0.43 0.2" pos="0 0 0.2" rgba="0.471 0.39 0.51 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.90779 0.33 0.06" pos="0 0.08 0.46" rgba="0.575 0.476 0.621 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.00779 0.09 0.2" pos="0 -0.34 0.6" rgba="0.471 0.39 0.51 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.95779 0 0.52" rgba="0.471 0.39 0.51 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.95779 0 0.52" rgba="0.471 0.39 0.51 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.023 1.584 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.502 0.264 0.025" pos="0 0 0.395" rgba="0.805 0.631 0.495 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.442 -0.204 0.185" rgba="0.805 0.631 0.495 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.442 0.204 0.185" rgba="0.805 0.631 0.495 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.442 -0.204 0.185" rgba="0.805 0.631 0.495 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.442 0.204 0.185" rgba="0.805 0.631 0.495 1"/>
    </body>
    <body name="TVStand_0" pos="3.4006 4.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.74619 0.22 0.25" pos="0 0 0.25" rgba="0.63 0.501 0.312 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.71619 0.006 0.105" pos="0 0.223 0.125" rgba="0.644 0.532 0.368 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.71619 0.006 0.105" pos="0 0.223 0.375" rgba="0.644 0.532 0.368 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 2.4108 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.46744 0.43 0.2" pos="0 0 0.2" rgba="0.241 0.36 0.5 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.36744 0.33 0.06" pos="0 0.08 0.46" rgba="0.294 0.439 0.609 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.46744 0.09 0.2" pos="0 -0.34 0.6" rgba="0.241 0.36 0.5 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.41744 0 0.52" rgba="0.241 0.36 0.5 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.41744 0 0.52" rgba="0.241 0.36 0.5 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 1.2511 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.907 0.897 0.893 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.305 0.513 0.29 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.305 0.513 0.29 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.6762 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.934 0.922 0.895 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 3.6228 1.5079" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36079 0.015 0.34534" pos="0 0.015 0.34534" rgba="0.653 0.479 0.36 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31079 0.003 0.29534" pos="0 0.032 0.34534" rgba="0.666 0.572 0.565 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13986 0.003 0.11814" pos="-0.09324 0.036 0.41441" rgba="0.86 0.163 0.167 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09324 0.003 0.10337" pos="0.10878 0.036 0.27627" rgba="0.289 0.707 0.32 1"/>
    </body>
    <body name="Painting_1" pos="0.7084 5 1.4567" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.40052 0.015 0.33268" pos="0 0.015 0.33268" rgba="0.383 0.258 0.159 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.35052 0.003 0.28268" pos="0 0.032 0.33268" rgba="0.647 0.702 0.644 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.15774 0.003 0.11307" pos="-0.10516 0.036 0.39921" rgba="0.825 0.207 0.235 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10516 0.003 0.09894" pos="0.12268 0.036 0.26614" rgba="0.916 0.509 0.123 1"/>
    </body>
    <body name="Window_0" pos="2.21 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="5.75 3.1 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.36 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.31 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.4 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.42 5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.5991 4.7998 0.4997" quat="0.99793 2e-05 0 -0.06429">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.45255 0.025 0.26248" pos="0 -0.02 0.40248" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.43255 0.004 0.24248" pos="0 0.007 0.40248" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.4641 0.5303 0.5197" quat="0.6164 3e-05 -4e-05 -0.78743">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.846 0.837 0.836 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.846 0.837 0.836 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.9665 1.7005 0.4197" quat="0.99987 0 0 0.01582">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.8731 4.8286 0.4997" quat="0.98531 0 1e-05 -0.17077">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.597 0.312 0.714 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.916 0.751 0.2 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.872 0.461 0.141 1"/>
    </body>
    <body name="Watch_0" pos="0.4558 0.41 0.5197" quat="0.2152 0 0 -0.97657">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.69 0.676 0.739 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="0.5455 2.4507 0.5197" quat="0.5391 1e-05 -5e-05 -0.84224">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="0.716 0.4025 0.5197" quat="0.94659 -1e-05 0 0.32243">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.806 0.335 0.202 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.806 0.335 0.202 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.806 0.335 0.202 1"/>
    </body>
    <body name="CellPhone_0" pos="1.2166 1.4434 0.4197" quat="0.31986 0 0 -0.94747">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.106 0.071 0.047 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="0.6761 2.6084 0.5197" quat="0.72934 0 0 -0.68415">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.914 0.898 0.833 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Statue_0" pos="0.3667 2.2946 0.5197" quat="0.52781 0 0 -0.84936">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.322 0.315 0.317 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.322 0.315 0.317 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.322 0.315 0.317 1"/>
    </body>
    <body name="Book_0" pos="0.7397 1.5783 0.4197" quat="0.15011 0 0 0.98867">
      <geom name="Book_0_g0" type="box" group="1" size="0.0979 0.1149 0.0137" pos="0 0 0.0137" rgba="0.924 0.784 0.176 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1099 0.0107" pos="0.0984 0 0.0137" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="1.2386 1.665 0.4197" quat="0.1768 8e-05 2e-05 0.98425">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.92 0.918 0.881 1"/>
    </body>
    <body name="Cup_0" pos="1.098 0.6393 0.5197" quat="0.54202 0 0 0.84036">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.315 0.672 0.35 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="RemoteControl_1" pos="0.4522 0.6548 0.5197" quat="0.99772 0 0 0.0675">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
