<mujoco model="living_room_train_14">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.55 0.42 0.3 1"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.275 0.05" material="floor" pos="2.125 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.275 0.05" material="wall" pos="2.125 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.69 0.05 1.25" material="wall" pos="4.3 0.59 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 1.73 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 1.73 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.235 2.06 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.085 0.05 1.25" material="wall" pos="4.3 3.265 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.9966 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.09926 0.43 0.2" pos="0 0 0.2" rgba="0.484 0.232 0.186 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.99926 0.33 0.06" pos="0 0.08 0.46" rgba="0.59 0.282 0.227 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.09926 0.09 0.2" pos="0 -0.34 0.6" rgba="0.484 0.232 0.186 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.04926 0 0.52" rgba="0.484 0.232 0.186 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.04926 0 0.52" rgba="0.484 0.232 0.186 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.613 1.9966 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.489 0.293 0.025" pos="0 0 0.395" rgba="0.741 0.654 0.482 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.429 -0.233 0.185" rgba="0.741 0.654 0.482 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.429 0.233 0.185" rgba="0.741 0.654 0.482 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.429 -0.233 0.185" rgba="0.741 0.654 0.482 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.429 0.233 0.185" rgba="0.741 0.654 0.482 1"/>
    </body>
    <body name="TVStand_0" pos="4.02 3.3218 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.65361 0.22 0.25" pos="0 0 0.25" rgba="0.524 0.399 0.239 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.62361 0.006 0.105" pos="0 0.223 0.125" rgba="0.397 0.287 0.193 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.62361 0.006 0.105" pos="0 0.223 0.375" rgba="0.397 0.287 0.193 1"/>
    </body>
    <body name="ArmChair_0" pos="3.0092 3.81 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41757 0.43 0.2" pos="0 0 0.2" rgba="0.595 0.568 0.443 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31757 0.33 0.06" pos="0 0.08 0.46" rgba="0.725 0.692 0.54 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41757 0.09 0.2" pos="0 -0.34 0.6" rgba="0.595 0.568 0.443 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36757 0 0.52" rgba="0.595 0.568 0.443 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36757 0 0.52" rgba="0.595 0.568 0.443 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.9172 4.06 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.47646 0 0.9" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.47646 0 0.9" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.49146 0.01 0.9" pos="0 -0.17 0.9" rgba="0.627 0.515 0.417 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.46146 0.17 0.015" pos="0 0.01 0.04" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.46146 0.17 0.015" pos="0 0.01 0.5" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.46146 0.17 0.015" pos="0 0.01 0.95" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.46146 0.17 0.015" pos="0 0.01 1.4" rgba="0.784 0.644 0.521 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.46146 0.17 0.015" pos="0 0.01 1.78" rgba="0.784 0.644 0.521 1"/>
    </body>
    <body name="SideTable_0" pos="1.6685 4.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.252 0.225 0.025" pos="0 0 0.551" rgba="0.754 0.65 0.481 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.263" pos="-0.222 0 0.263" rgba="0.754 0.65 0.481 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.263" pos="0.222 0 0.263" rgba="0.754 0.65 0.481 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.202 0.01 0.06" pos="0 0.195 0.466" rgba="0.426 0.309 0.182 1"/>
    </body>
    <body name="Painting_0" pos="2.8319 0 1.5483" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3505 0.015 0.22986" pos="0 0.015 0.22986" rgba="0.559 0.378 0.184 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.3005 0.003 0.17986" pos="0 0.032 0.22986" rgba="0.399 0.573 0.363 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13523 0.003 0.07194" pos="-0.09015 0.036 0.27583" rgba="0.593 0.31 0.705 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09015 0.003 0.06295" pos="0.10518 0.036 0.18388" rgba="0.616 0.332 0.687 1"/>
    </body>
    <body name="Painting_1" pos="4.25 3.405 1.5142" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.31657 0.015 0.23238" pos="0 0.015 0.23238" rgba="0.56 0.343 0.25 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.26657 0.003 0.18238" pos="0 0.032 0.23238" rgba="0.633 0.363 0.643 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.11996 0.003 0.07295" pos="-0.07997 0.036 0.27885" rgba="0.97 0.722 0.171 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.07997 0.003 0.06383" pos="0.0933 0.036 0.1859" rgba="0.211 0.548 0.878 1"/>
    </body>
    <body name="Painting_2" pos="0 1.0721 1.2708" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.47526 0.015 0.30397" pos="0 0.015 0.30397" rgba="0.644 0.496 0.352 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.42526 0.003 0.25397" pos="0 0.032 0.30397" rgba="0.34 0.223 0.34 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.19137 0.003 0.10159" pos="-0.12758 0.036 0.36477" rgba="0.86 0.215 0.232 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.12758 0.003 0.08889" pos="0.14884 0.036 0.24318" rgba="0.267 0.693 0.371 1"/>
    </body>
    <body name="Shelf_0" pos="2.2373 4.25 1.3317" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.42 0.308 0.182 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.695 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 3.26 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.55 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.5 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.59 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 2.38 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.0122 3.3471 0.4997" quat="0.67985 1e-05 -1e-05 -0.73335">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.52719 0.025 0.30577" pos="0 -0.02 0.44577" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.50719 0.004 0.28577" pos="0 0.007 0.44577" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.5655 1.9563 0.4197" quat="0.93959 5e-05 2e-05 0.3423">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.641 0.697 0.702 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.641 0.697 0.702 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.6362 1.4182 0.5197" quat="0.49695 0 0 -0.86778">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.9666 3.6016 0.5197" quat="0.82964 -1e-05 1e-05 0.5583">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.625 0.273 0.715 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.876 0.481 0.112 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.836 0.234 0.194 1"/>
    </body>
    <body name="Plate_0" pos="0.9271 4.0541 1.4147" quat="0.11314 0 0 -0.99358">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.947 0.922 0.926 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.947 0.922 0.926 1"/>
    </body>
    <body name="Book_0" pos="0.5908 2.758 0.5197" quat="0.43005 1e-05 0 -0.90281">
      <geom name="Book_0_g0" type="box" group="1" size="0.0712 0.1167 0.0232" pos="0 0 0.0232" rgba="0.35 0.324 0.38 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1117 0.0202" pos="0.0717 0 0.0232" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Box_0" pos="0.557 1.703 0.5197" quat="0.93681 0 0 -0.34984">
      <geom name="Box_0_g0" type="box" group="1" size="0.1787 0.1095 0.0616" pos="0 0 0.0616" rgba="0.787 0.656 0.468 1"/>
    </body>
    <body name="Watch_0" pos="1.7672 2.3046 0.4197" quat="0.80324 0 0 -0.59566">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.681 0.68 0.739 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="1.0018 4.0876 0.9647" quat="0.67973 7e-05 -2e-05 0.73346">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.634 0.309 0.688 1"/>
    </body>
    <body name="KeyChain_0" pos="1.7862 4.0654 0.5757" quat="0.15396 2e-05 4e-05 0.98808">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Cup_0" pos="0.6565 4.094 1.4147" quat="0.79786 -5e-05 1e-05 -0.60284">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.855 0.228 0.234 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="WateringCan_0" pos="0.5293 2.1303 0.5197" quat="0.43796 -1e-05 -1e-05 0.899">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.818 0.285 0.226 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.818 0.285 0.226 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.818 0.285 0.226 1"/>
    </body>
    <body name="TissueBox_0" pos="1.117 4.0718 0.5147" quat="0.07534 0 0 0.99716">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0549" pos="0 0 0.0549" rgba="0.925 0.816 0.866 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1098" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Statue_0" pos="0.7604 4.1158 0.5147" quat="0.41307 0 0 0.9107">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.88 0.845 0.767 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.88 0.845 0.767 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.88 0.845 0.767 1"/>
    </body>
  </worldbody>
</mujoco>
