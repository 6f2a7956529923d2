<mujoco model="living_room_train_12">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.15 0.05" material="floor" pos="2.75 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.15 0.05" material="wall" pos="2.75 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="5.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.05 0.05 1.25" material="wall" pos="4.55 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.55 3.425 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.735 0.05 1.25" material="wall" pos="-0.05 3.365 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.18 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.18 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.85 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.915 0.05 1.25" material="wall" pos="-0.05 0.815 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.06 1.3592 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92017 0.43 0.2" pos="0 0 0.2" rgba="0.509 0.249 0.236 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82017 0.33 0.06" pos="0 0.08 0.46" rgba="0.621 0.303 0.288 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92017 0.09 0.2" pos="0 -0.34 0.6" rgba="0.509 0.249 0.236 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87017 0 0.52" rgba="0.509 0.249 0.236 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87017 0 0.52" rgba="0.509 0.249 0.236 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.899 1.3592 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.592 0.281 0.025" pos="0 0 0.395" rgba="0.584 0.414 0.227 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.532 -0.221 0.185" rgba="0.584 0.414 0.227 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.532 0.221 0.185" rgba="0.584 0.414 0.227 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.532 -0.221 0.185" rgba="0.584 0.414 0.227 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.532 0.221 0.185" rgba="0.584 0.414 0.227 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 0.7786 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.7576 0.22 0.25" pos="0 0 0.25" rgba="0.758 0.634 0.479 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.7276 0.006 0.105" pos="0 0.223 0.125" rgba="0.74 0.633 0.53 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.7276 0.006 0.105" pos="0 0.223 0.375" rgba="0.74 0.633 0.53 1"/>
    </body>
    <body name="ArmChair_0" pos="3.06 3.4538 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.45992 0.43 0.2" pos="0 0 0.2" rgba="0.268 0.262 0.265 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.35992 0.33 0.06" pos="0 0.08 0.46" rgba="0.327 0.32 0.323 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.45992 0.09 0.2" pos="0 -0.34 0.6" rgba="0.268 0.262 0.265 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.40992 0 0.52" rgba="0.268 0.262 0.265 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.40992 0 0.52" rgba="0.268 0.262 0.265 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="3.3957 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44402 0 0.9" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44402 0 0.9" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.45902 0.01 0.9" pos="0 -0.17 0.9" rgba="0.542 0.384 0.234 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.42902 0.17 0.015" pos="0 0.01 0.04" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.42902 0.17 0.015" pos="0 0.01 0.5" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.42902 0.17 0.015" pos="0 0.01 0.95" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.42902 0.17 0.015" pos="0 0.01 1.4" rgba="0.678 0.48 0.292 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.42902 0.17 0.015" pos="0 0.01 1.78" rgba="0.678 0.48 0.292 1"/>
    </body>
    <body name="SideTable_0" pos="0.7966 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.585" rgba="0.776 0.666 0.472 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.28" pos="-0.232 0 0.28" rgba="0.776 0.666 0.472 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.28" pos="0.232 0 0.28" rgba="0.776 0.666 0.472 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.5" rgba="0.792 0.668 0.52 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.5796 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.964 0.906 0.912 1"/>
    </body>
    <body name="Painting_0" pos="1.0802 0 1.4185" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36554 0.015 0.28345" pos="0 0.015 0.28345" rgba="0.584 0.41 0.242 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31554 0.003 0.23345" pos="0 0.032 0.28345" rgba="0.692 0.742 0.585 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.142 0.003 0.09338" pos="-0.09466 0.036 0.34014" rgba="0.911 0.491 0.185 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09466 0.003 0.08171" pos="0.11044 0.036 0.22676" rgba="0.58 0.319 0.7 1"/>
    </body>
    <body name="Painting_1" pos="3.5 3.4345 1.503" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.47249 0.015 0.27889" pos="0 0.015 0.27889" rgba="0.411 0.268 0.138 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.42249 0.003 0.22889" pos="0 0.032 0.27889" rgba="0.45 0.47 0.659 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.19012 0.003 0.09156" pos="-0.12675 0.036 0.33467" rgba="0.87 0.175 0.227 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12675 0.003 0.08011" pos="0.14787 0.036 0.22311" rgba="0.182 0.554 0.823 1"/>
    </body>
    <body name="Painting_2" pos="5.5 2.2386 1.4825" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.33667 0.015 0.27455" pos="0 0.015 0.27455" rgba="0.131 0.066 0.075 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.28667 0.003 0.22455" pos="0 0.032 0.27455" rgba="0.676 0.663 0.522 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.129 0.003 0.08982" pos="-0.086 0.036 0.32946" rgba="0.192 0.537 0.834 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.086 0.003 0.07859" pos="0.10034 0.036 0.21964" rgba="0.943 0.779 0.224 1"/>
    </body>
    <body name="Shelf_0" pos="3.5 3.4283 1.3092" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.797 0.649 0.507 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="4.48 2.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.52 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.47 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.56 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.53 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2119 0.7469 0.4997" quat="0.75192 2e-05 -1e-05 -0.65925">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.53657 0.025 0.31121" pos="0 -0.02 0.45121" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.51657 0.004 0.29121" pos="0 0.007 0.45121" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="5.0954 1.6603 0.5197" quat="0.7659 4e-05 -4e-05 -0.64296">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.185 0.142 0.179 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.185 0.142 0.179 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.116 0.2694 0.9647" quat="0.77424 0 0 -0.63289">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.7293 3.7496 0.6097" quat="0.97267 0 1e-05 0.23218">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.562 0.3 0.734 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.289 0.733 0.326 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.935 0.476 0.149 1"/>
    </body>
    <body name="TissueBox_0" pos="3.0718 3.4724 0.5197" quat="0.96418 0 0 -0.26525">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0586" pos="0 0 0.0586" rgba="0.563 0.762 0.853 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1172" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pillow_0" pos="4.9844 0.9232 0.5197" quat="0.71541 0.0002 0.00014 -0.69871">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.698 0.698 0.536 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.698 0.698 0.536 1"/>
    </body>
    <body name="KeyChain_0" pos="3.4186 0.1859 0.0547" quat="0.98475 0 -2e-05 0.17396">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="3.8494 1.3989 0.4197" quat="0.88084 -1e-05 2e-05 -0.47342">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.768 0.267 0.225 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.768 0.267 0.225 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.768 0.267 0.225 1"/>
    </body>
    <body name="CellPhone_0" pos="3.6809 0.1451 0.9647" quat="0.98186 0 0 -0.18962">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.949 0.931 0.885 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Bowl_0" pos="3.1208 0.1703 0.0547" quat="0.81436 7e-05 -4e-05 0.58037">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.903 0.942 0.93 1"/>
    </body>
    <body name="CreditCard_0" pos="3.3193 0.1535 0.5147" quat="0.99617 0 0 -0.0874">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.316 0.685 0.342 1"/>
    </body>
    <body name="Candle_0" pos="3.4568 0.2086 1.4147" quat="0.99376 0 0 -0.11157">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.943 0.96 0.87 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Plate_0" pos="3.9876 1.7039 0.4197" quat="0.51514 0 0 0.85711">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.703 0.812 0.906 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.703 0.812 0.906 1"/>
    </body>
    <body name="Statue_0" pos="3.0867 0.145 0.5147" quat="0.09905 0 0 -0.99508">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.64 0.446 0.325 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.64 0.446 0.325 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.64 0.446 0.325 1"/>
    </body>
    <body name="Watch_0" pos="3.658 0.149 0.0547" quat="0.44662 0 0 -0.89472">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.683 0.674 0.738 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="RemoteControl_1" pos="0.2987 0.1087 0.4997" quat="0.53905 0 0 -0.84227">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="3.8241 1.0085 0.4197" quat="0.93872 1e-05 1e-05 -0.34468">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.623 0.338 0.676 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.308 0.712 0.354 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.334 0.699 0.326 1"/>
    </body>
  </worldbody>
</mujoco>
