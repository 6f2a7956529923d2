<mujoco model="living_room_val_03">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.82 0.05 1.25" material="wall" pos="4.55 0.72 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.55 1.99 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.53 1.99 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.485 2.32 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.83 0.05 1.25" material="wall" pos="4.55 3.27 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.9373 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.05686 0.43 0.2" pos="0 0 0.2" rgba="0.24 0.279 0.256 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.95686 0.33 0.06" pos="0 0.08 0.46" rgba="0.293 0.341 0.312 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.05686 0.09 0.2" pos="0 -0.34 0.6" rgba="0.24 0.279 0.256 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.00686 0 0.52" rgba="0.24 0.279 0.256 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.00686 0 0.52" rgba="0.24 0.279 0.256 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.595 1.9373 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.565 0.275 0.025" pos="0 0 0.395" rgba="0.792 0.686 0.529 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.505 -0.215 0.185" rgba="0.792 0.686 0.529 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.505 0.215 0.185" rgba="0.792 0.686 0.529 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.505 -0.215 0.185" rgba="0.792 0.686 0.529 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.505 0.215 0.185" rgba="0.792 0.686 0.529 1"/>
    </body>
    <body name="TVStand_0" pos="4.27 3.2777 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.61602 0.22 0.25" pos="0 0 0.25" rgba="0.817 0.678 0.533 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.58602 0.006 0.105" pos="0 0.223 0.125" rgba="0.695 0.508 0.291 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.58602 0.006 0.105" pos="0 0.223 0.375" rgba="0.695 0.508 0.291 1"/>
    </body>
    <body name="ArmChair_0" pos="0.5939 3.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.42047 0.43 0.2" pos="0 0 0.2" rgba="0.374 0.421 0.321 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.32047 0.33 0.06" pos="0 0.08 0.46" rgba="0.456 0.513 0.391 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.42047 0.09 0.2" pos="0 -0.34 0.6" rgba="0.374 0.421 0.321 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.37047 0 0.52" rgba="0.374 0.421 0.321 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.37047 0 0.52" rgba="0.374 0.421 0.321 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.3362 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.48138 0 0.9" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.48138 0 0.9" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.49638 0.01 0.9" pos="0 -0.17 0.9" rgba="0.6 0.53 0.383 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.46638 0.17 0.015" pos="0 0.01 0.04" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.46638 0.17 0.015" pos="0 0.01 0.5" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.46638 0.17 0.015" pos="0 0.01 0.95" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.46638 0.17 0.015" pos="0 0.01 1.4" rgba="0.751 0.662 0.479 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.46638 0.17 0.015" pos="0 0.01 1.78" rgba="0.751 0.662 0.479 1"/>
    </body>
    <body name="SideTable_0" pos="0.6014 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.269 0.225 0.025" pos="0 0 0.594" rgba="0.804 0.641 0.532 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2845" pos="-0.239 0 0.2845" rgba="0.804 0.641 0.532 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2845" pos="0.239 0 0.2845" rgba="0.804 0.641 0.532 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.219 0.01 0.06" pos="0 0.195 0.509" rgba="0.516 0.402 0.25 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1232 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.965 0.889 0.787 1"/>
    </body>
    <body name="Painting_0" pos="0 2.8841 1.3465" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39567 0.015 0.25164" pos="0 0.015 0.25164" rgba="0.804 0.7 0.405 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34567 0.003 0.20164" pos="0 0.032 0.25164" rgba="0.371 0.462 0.568 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15555 0.003 0.08066" pos="-0.1037 0.036 0.30197" rgba="0.18 0.586 0.854 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1037 0.003 0.07058" pos="0.12099 0.036 0.20132" rgba="0.95 0.732 0.193 1"/>
    </body>
    <body name="Painting_1" pos="2.2868 4 1.3505" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.44343 0.015 0.23655" pos="0 0.015 0.23655" rgba="0.063 0.138 0.088 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.39343 0.003 0.18655" pos="0 0.032 0.23655" rgba="0.671 0.698 0.619 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.17704 0.003 0.07462" pos="-0.11803 0.036 0.28386" rgba="0.186 0.533 0.881 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.11803 0.003 0.06529" pos="0.1377 0.036 0.18924" rgba="0.814 0.222 0.161 1"/>
    </body>
    <body name="Painting_2" pos="4.5 3.0044 1.2019" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.40121 0.015 0.3039" pos="0 0.015 0.3039" rgba="0.128 0.097 0.133 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.35121 0.003 0.2539" pos="0 0.032 0.3039" rgba="0.386 0.53 0.31 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.15804 0.003 0.10156" pos="-0.10536 0.036 0.36468" rgba="0.99 0.767 0.238 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.10536 0.003 0.08887" pos="0.12292 0.036 0.24312" rgba="0.313 0.672 0.326 1"/>
    </body>
    <body name="Shelf_0" pos="0.912 0 1.2772" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.763 0.639 0.524 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.42 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.49 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.44 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.53 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.5 1.34 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.32 3.3479 0.4997" quat="0.68875 1e-05 -1e-05 -0.725">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.48942 0.025 0.28386" pos="0 -0.02 0.42386" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.46942 0.004 0.26386" pos="0 0.007 0.42386" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5769 2.5611 0.5197" quat="0.98218 5e-05 -1e-05 -0.18793">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.713 0.705 0.697 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.713 0.705 0.697 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.1275 0.231 1.4147" quat="0.3502 0 0 0.93668">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.5445 1.8572 0.4197" quat="0.37126 -1e-05 1e-05 0.92853">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.881 0.463 0.132 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.624 0.333 0.69 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.863 0.482 0.143 1"/>
    </body>
    <body name="CellPhone_0" pos="2.6906 0.2565 1.4147" quat="0.0762 0 0 -0.99709">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.064 0.104 0.054 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Bowl_0" pos="2.4115 0.2027 0.0547" quat="0.91903 6e-05 -5e-05 0.39418">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.265 0.673 0.343 1"/>
    </body>
    <body name="KeyChain_0" pos="0.6081 1.4742 0.5197" quat="0.852 -2e-05 -1e-05 -0.52354">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="0.6389 0.2856 0.6187" quat="0.55007 0 0 -0.83512">
      <geom name="Book_0_g0" type="box" group="1" size="0.0881 0.1172 0.0205" pos="0 0 0.0205" rgba="0.92 0.492 0.151 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1122 0.0175" pos="0.0886 0 0.0205" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Box_0" pos="0.4361 2.1828 0.5197" quat="0.05463 0 0 -0.99851">
      <geom name="Box_0_g0" type="box" group="1" size="0.1585 0.1089 0.09" pos="0 0 0.09" rgba="0.837 0.633 0.477 1"/>
    </body>
    <body name="Newspaper_0" pos="0.5829 3.4946 0.5197" quat="0.89383 0 0 0.44841">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1508 0.2036 0.004" pos="0 0 0.004" rgba="0.864 0.842 0.789 1"/>
    </body>
    <body name="Plate_0" pos="0.5545 1.771 0.5197" quat="0.99526 0 0 0.09721">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.927 0.911 0.91 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.927 0.911 0.91 1"/>
    </body>
    <body name="Statue_0" pos="2.4466 0.2268 1.4147" quat="0.20701 0 0 0.97834">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.612 0.413 0.314 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.612 0.413 0.314 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.612 0.413 0.314 1"/>
    </body>
    <body name="CreditCard_0" pos="1.7363 1.5927 0.4197" quat="0.79708 0 0 0.60387">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.985 0.756 0.21 1"/>
    </body>
    <body name="TissueBox_0" pos="2.0162 0.1631 0.0547" quat="0.00223 0 0 1">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0536" pos="0 0 0.0536" rgba="0.604 0.715 0.81 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1072" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Watch_0" pos="0.3663 1.1661 0.5197" quat="0.34089 0 0 0.9401">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.718 0.731 0.74 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Laptop_1" pos="1.5574 2.1825 0.4197" quat="0.38657 2e-05 5e-05 0.92226">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.189 0.204 0.202 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.189 0.204 0.202 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
