<mujoco model="living_room_train_09">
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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.4 0.05" material="floor" pos="2.125 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.4 0.05" material="wall" pos="2.125 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.3 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.585 0.05 1.25" material="wall" pos="3.765 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.73 4.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.73 4.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.4 4.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.19 0.05 1.25" material="wall" pos="1.09 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.9049 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.95222 0.43 0.2" pos="0 0 0.2" rgba="0.444 0.34 0.486 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.85222 0.33 0.06" pos="0 0.08 0.46" rgba="0.542 0.415 0.593 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.95222 0.09 0.2" pos="0 -0.34 0.6" rgba="0.444 0.34 0.486 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.90222 0 0.52" rgba="0.444 0.34 0.486 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.90222 0 0.52" rgba="0.444 0.34 0.486 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.614 1.9049 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.498 0.294 0.025" pos="0 0 0.395" rgba="0.46 0.277 0.167 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 -0.234 0.185" rgba="0.46 0.277 0.167 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 0.234 0.185" rgba="0.46 0.277 0.167 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 -0.234 0.185" rgba="0.46 0.277 0.167 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 0.234 0.185" rgba="0.46 0.277 0.167 1"/>
    </body>
    <body name="TVStand_0" pos="4.02 1.4234 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.7523 0.22 0.25" pos="0 0 0.25" rgba="0.635 0.469 0.301 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.7223 0.006 0.105" pos="0 0.223 0.125" rgba="0.41 0.295 0.148 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.7223 0.006 0.105" pos="0 0.223 0.375" rgba="0.41 0.295 0.148 1"/>
    </body>
    <body name="ArmChair_0" pos="3.81 3.1619 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41505 0.43 0.2" pos="0 0 0.2" rgba="0.477 0.378 0.466 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31505 0.33 0.06" pos="0 0.08 0.46" rgba="0.582 0.461 0.568 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41505 0.09 0.2" pos="0 -0.34 0.6" rgba="0.477 0.378 0.466 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36505 0 0.52" rgba="0.477 0.378 0.466 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36505 0 0.52" rgba="0.477 0.378 0.466 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.5833 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.47648 0 0.9" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.47648 0 0.9" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.49148 0.01 0.9" pos="0 -0.17 0.9" rgba="0.622 0.556 0.397 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.46148 0.17 0.015" pos="0 0.01 0.04" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.46148 0.17 0.015" pos="0 0.01 0.5" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.46148 0.17 0.015" pos="0 0.01 0.95" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.46148 0.17 0.015" pos="0 0.01 1.4" rgba="0.778 0.695 0.496 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.46148 0.17 0.015" pos="0 0.01 1.78" rgba="0.778 0.695 0.496 1"/>
    </body>
    <body name="SideTable_0" pos="0.4933 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.24 0.225 0.025" pos="0 0 0.556" rgba="0.759 0.645 0.507 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2655" pos="-0.21 0 0.2655" rgba="0.759 0.645 0.507 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2655" pos="0.21 0 0.2655" rgba="0.759 0.645 0.507 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.19 0.01 0.06" pos="0 0.195 0.471" rgba="0.684 0.532 0.331 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.7664 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.888 0.82 0.826 1"/>
    </body>
    <body name="HousePlant_0" pos="3.8014 4.27 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.19 0.163 0.213 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.182 0.523 0.224 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.182 0.523 0.224 1"/>
    </body>
    <body name="Painting_0" pos="4.25 0.8264 1.296" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.49769 0.015 0.28946" pos="0 0.015 0.28946" rgba="0.663 0.491 0.296 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.44769 0.003 0.23946" pos="0 0.032 0.28946" rgba="0.773 0.578 0.555 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.20146 0.003 0.09578" pos="-0.13431 0.036 0.34735" rgba="0.182 0.56 0.837 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.13431 0.003 0.08381" pos="0.15669 0.036 0.23156" rgba="0.901 0.506 0.116 1"/>
    </body>
    <body name="Painting_1" pos="4.25 2.0381 1.3962" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.44728 0.015 0.33609" pos="0 0.015 0.33609" rgba="0.797 0.709 0.389 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.39728 0.003 0.28609" pos="0 0.032 0.33609" rgba="0.597 0.506 0.529 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.17878 0.003 0.11444" pos="-0.11919 0.036 0.40331" rgba="0.907 0.509 0.133 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.11919 0.003 0.10013" pos="0.13905 0.036 0.26887" rgba="0.822 0.188 0.227 1"/>
    </body>
    <body name="Painting_2" pos="0 3.2696 1.3189" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.38825 0.015 0.25472" pos="0 0.015 0.25472" rgba="0.76 0.622 0.518 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.33825 0.003 0.20472" pos="0 0.032 0.25472" rgba="0.66 0.7 0.524 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.15221 0.003 0.08189" pos="-0.10147 0.036 0.30566" rgba="0.842 0.23 0.161 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.10147 0.003 0.07165" pos="0.11839 0.036 0.20377" rgba="0.632 0.33 0.672 1"/>
    </body>
    <body name="Window_0" pos="0 1.76 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.49 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.44 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.53 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="1.545 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.485 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.435 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.525 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.08 4.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.0499 1.5013 0.4997" quat="0.75233 2e-05 -1e-05 -0.65879">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.45956 0.025 0.26655" pos="0 -0.02 0.40655" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.43956 0.004 0.24655" pos="0 0.007 0.40655" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="3.7119 3.1793 0.5197" quat="0.90337 5e-05 2e-05 0.42886">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.704 0.681 0.75 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.704 0.681 0.75 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.5778 1.7097 0.4197" quat="0.32857 0 0 -0.94448">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.6469 1.6945 0.5197" quat="0.61946 -1e-05 1e-05 0.78503">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.18 0.567 0.828 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.949 0.728 0.199 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.894 0.514 0.112 1"/>
    </body>
    <body name="Watch_0" pos="4.0897 0.8351 0.4997" quat="0.48857 0 0 -0.87253">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.485 0.289 0.213 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.6398 1.9278 0.5197" quat="0.85753 0 0 -0.51443">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.034 0.057 0.088 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="0.5508 4.1927 0.5807" quat="0.91357 0 0 -0.40669">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.87 0.495 0.156 1"/>
    </body>
    <body name="Plate_0" pos="2.3187 0.1923 0.9647" quat="1 2e-05 -1e-05 0.00072">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.697 0.807 0.881 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.697 0.807 0.881 1"/>
    </body>
    <body name="Candle_0" pos="2.7414 0.0843 1.4147" quat="0.74982 -2e-05 5e-05 -0.66164">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.796 0.238 0.232 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Book_0" pos="2.8098 0.1846 0.5147" quat="0.99906 0 0 -0.0433">
      <geom name="Book_0_g0" type="box" group="1" size="0.0978 0.1262 0.0102" pos="0 0 0.0102" rgba="0.981 0.79 0.236 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1212 0.0072" pos="0.0983 0 0.0102" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TissueBox_0" pos="2.5072 0.1997 1.4147" quat="0.55072 0 0 0.83469">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0554" pos="0 0 0.0554" rgba="0.563 0.73 0.86 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1108" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Statue_0" pos="2.9183 0.2112 0.9647" quat="0.2767 0 0 -0.96096">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.852 0.833 0.747 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.852 0.833 0.747 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.852 0.833 0.747 1"/>
    </body>
    <body name="Laptop_1" pos="0.5428 2.4922 0.5197" quat="0.06394 0 6e-05 0.99795">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.812 0.832 0.86 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.812 0.832 0.86 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_1" pos="0.5115 1.4362 0.5197" quat="0.97859 0 0 -0.20582">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
