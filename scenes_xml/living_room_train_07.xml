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
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.875 1.575 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.375 3.675 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.275 2.775 0.05" material="floor" pos="3.125 2.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.275 2.775 0.05" material="wall" pos="3.125 2.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.225 0.05 1.25" material="wall" pos="3.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="6.3 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.215 0.05 1.25" material="wall" pos="6.135 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.47 3.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.47 3.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="5.14 3.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.51 0.05 1.25" material="wall" pos="4.51 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.05 4.425 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 5.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.725 0.05 1.25" material="wall" pos="-0.05 2.625 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.0059 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.0475 0.43 0.2" pos="0 0 0.2" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.9475 0.33 0.06" pos="0 0.08 0.46" rgba="0.348 0.423 0.594 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.0475 0.09 0.2" pos="0 -0.34 0.6" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9975 0 0.52" rgba="0.285 0.347 0.487 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9975 0 0.52" rgba="0.285 0.347 0.487 1"/>
    </body>
    <body name="CoffeeTable_0" pos="5.0059 1.642 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.543 0.322 0.025" pos="0 0 0.395" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.483 -0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.483 0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.483 -0.262 0.185" rgba="0.664 0.501 0.331 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.483 0.262 0.185" rgba="0.664 0.501 0.331 1"/>
    </body>
    <body name="TVStand_0" pos="2.7856 5.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.66748 0.22 0.25" pos="0 0 0.25" rgba="0.785 0.687 0.525 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.63748 0.006 0.105" pos="0 0.223 0.125" rgba="0.674 0.522 0.341 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.63748 0.006 0.105" pos="0 0.223 0.375" rgba="0.674 0.522 0.341 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 1.724 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4239 0.43 0.2" pos="0 0 0.2" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3239 0.33 0.06" pos="0 0.08 0.46" rgba="0.571 0.483 0.571 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4239 0.09 0.2" pos="0 -0.34 0.6" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.3739 0 0.52" rgba="0.468 0.396 0.468 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.3739 0 0.52" rgba="0.468 0.396 0.468 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="6.06 1.6946 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46854 0 0.9" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46854 0 0.9" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.48354 0.01 0.9" pos="0 -0.17 0.9" rgba="0.46 0.303 0.164 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.04" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.5" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 0.95" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 1.4" rgba="0.574 0.378 0.204 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.45354 0.17 0.015" pos="0 0.01 1.78" rgba="0.574 0.378 0.204 1"/>
    </body>
    <body name="SideTable_0" pos="1.8383 5.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.25 0.225 0.025" pos="0 0 0.598" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2865" pos="-0.22 0 0.2865" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2865" pos="0.22 0 0.2865" rgba="0.545 0.369 0.254 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.2 0.01 0.06" pos="0 0.195 0.513" rgba="0.667 0.467 0.313 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 0.2384 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.962 0.901 0.883 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.177 0.442 0.246 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.177 0.442 0.246 1"/>
    </body>
    <body name="Painting_0" pos="6.25 2.8055 1.5436" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41962 0.015 0.29572" pos="0 0.015 0.29572" rgba="0.812 0.64 0.525 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36962 0.003 0.24572" pos="0 0.032 0.29572" rgba="0.403 0.383 0.607 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16633 0.003 0.09829" pos="-0.11089 0.036 0.35486" rgba="0.911 0.507 0.116 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11089 0.003 0.086" pos="0.12937 0.036 0.23658" rgba="0.927 0.471 0.131 1"/>
    </body>
    <body name="Painting_1" pos="0 3.6665 1.3328" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.32851 0.015 0.23774" pos="0 0.015 0.23774" rgba="0.835 0.694 0.369 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.27851 0.003 0.18774" pos="0 0.032 0.23774" rgba="0.377 0.342 0.379 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.12533 0.003 0.0751" pos="-0.08355 0.036 0.28529" rgba="0.872 0.166 0.163 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08355 0.003 0.06571" pos="0.09748 0.036 0.19019" rgba="0.24 0.534 0.819 1"/>
    </body>
    <body name="Painting_2" pos="2.2701 0 1.4411" quat="1 0 0 0">
      <geom name="Painting_2_g0" type="box" group="1" size="0.41872 0.015 0.26892" pos="0 0.015 0.26892" rgba="0.109 0.066 0.086 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.36872 0.003 0.21892" pos="0 0.032 0.26892" rgba="0.606 0.379 0.512 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.16592 0.003 0.08757" pos="-0.11061 0.036 0.32271" rgba="0.926 0.524 0.161 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.11061 0.003 0.07662" pos="0.12905 0.036 0.21514" rgba="0.879 0.529 0.162 1"/>
    </body>
    <body name="Window_0" pos="4 4.305 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="1.45 5.25 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.44 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.39 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.48 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.82 3.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.8934 5.0618 0.4997" quat="0.99935 2e-05 0 -0.03612">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.50873 0.025 0.29507" pos="0 -0.02 0.43507" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.48873 0.004 0.27507" pos="0 0.007 0.43507" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.9628 1.614 0.4197" quat="0.91336 5e-05 -2e-05 -0.40715">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.85 0.832 0.857 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.85 0.832 0.857 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.6568 0.3308 0.5197" quat="0.81876 0 0 -0.57414">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.59 1.793 0.5197" quat="0.64653 -1e-05 1e-05 0.76289">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.922 0.912 0.925 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.88 0.238 0.225 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.627 0.268 0.728 1"/>
    </body>
    <body name="Book_0" pos="4.2551 0.5101 0.5197" quat="0.02281 1e-05 0 -0.99974">
      <geom name="Book_0_g0" type="box" group="1" size="0.0719 0.1076 0.0206" pos="0 0 0.0206" rgba="0.352 0.424 0.567 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1026 0.0176" pos="0.0724 0 0.0206" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Candle_0" pos="6.033 1.7968 1.4147" quat="0.80779 -5e-05 3e-05 -0.58947">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.89 0.784 0.523 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="5.7655 0.677 0.5197" quat="0.99897 0 0 0.04538">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.091 0.046 0.114 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="5.4342 1.5837 0.4197" quat="0.5592 0 0 -0.82903">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.957 0.898 0.917 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="KeyChain_0" pos="0.7356 1.9528 0.5197" quat="0.13565 -1e-05 -2e-05 -0.99076">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TissueBox_0" pos="6.0616 1.4132 1.4147" quat="0.95636 0 0 -0.29218">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0594" pos="0 0 0.0594" rgba="0.564 0.74 0.864 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1188" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="6.0499 1.6718 0.0547" quat="0.99718 0 0 0.07508">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.928 0.928 0.904 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.928 0.928 0.904 1"/>
    </body>
    <body name="Statue_0" pos="5.4289 0.6125 0.5197" quat="0.77523 0 0 -0.63167">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.834 0.807 0.811 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.834 0.807 0.811 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.834 0.807 0.811 1"/>
    </body>
  </worldbody>
</mujoco>
