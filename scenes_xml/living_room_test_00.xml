<mujoco model="living_room_test_00">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.35 0.05 1.25" material="wall" pos="4.3 1.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.55 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="2.8 3.175 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.375 0.05 1.25" material="wall" pos="-0.05 3.475 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.65 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.65 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.32 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="1.15 0.05 1.25" material="wall" pos="-0.05 1.05 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.6126 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.9701 0.43 0.2" pos="0 0 0.2" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.8701 0.33 0.06" pos="0 0.08 0.46" rgba="0.707 0.691 0.525 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.9701 0.09 0.2" pos="0 -0.34 0.6" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9201 0 0.52" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9201 0 0.52" rgba="0.58 0.567 0.431 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.6126 1.581 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.466 0.261 0.025" pos="0 0 0.395" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 -0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 -0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 0.201 0.185" rgba="0.694 0.518 0.327 1"/>
    </body>
    <body name="TVStand_0" pos="1.0705 3.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60187 0.22 0.25" pos="0 0 0.25" rgba="0.541 0.361 0.226 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57187 0.006 0.105" pos="0 0.223 0.125" rgba="0.423 0.288 0.194 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57187 0.006 0.105" pos="0 0.223 0.375" rgba="0.423 0.288 0.194 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 0.5385 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44106 0.43 0.2" pos="0 0 0.2" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34106 0.33 0.06" pos="0 0.08 0.46" rgba="0.335 0.365 0.595 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44106 0.09 0.2" pos="0 -0.34 0.6" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39106 0 0.52" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39106 0 0.52" rgba="0.275 0.299 0.488 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.56 3.1662 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45746 0 0.9" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45746 0 0.9" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.47246 0.01 0.9" pos="0 -0.17 0.9" rgba="0.537 0.399 0.242 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.04" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.5" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.95" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 1.4" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 1.78" rgba="0.671 0.499 0.302 1"/>
    </body>
    <body name="SideTable_0" pos="4.015 1.7981 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.245 0.225 0.025" pos="0 0 0.554" rgba="0.661 0.479 0.333 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2645" pos="-0.215 0 0.2645" rgba="0.661 0.479 0.333 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2645" pos="0.215 0 0.2645" rgba="0.661 0.479 0.333 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.195 0.01 0.06" pos="0 0.195 0.469" rgba="0.661 0.508 0.298 1"/>
    </body>
    <body name="FloorLamp_0" pos="3.4596 2.35 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.905 0.891 0.871 1"/>
    </body>
    <body name="Painting_0" pos="1.4122 0 1.4217" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.40355 0.015 0.27816" pos="0 0.015 0.27816" rgba="0.532 0.346 0.189 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.35355 0.003 0.22816" pos="0 0.032 0.27816" rgba="0.456 0.417 0.651 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1591 0.003 0.09126" pos="-0.10606 0.036 0.33379" rgba="0.631 0.308 0.69 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10606 0.003 0.07985" pos="0.12374 0.036 0.22253" rgba="0.599 0.305 0.686 1"/>
    </body>
    <body name="Painting_1" pos="0 0.4073 1.3309" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.35057 0.015 0.2468" pos="0 0.015 0.2468" rgba="0.383 0.304 0.181 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.30057 0.003 0.1968" pos="0 0.032 0.2468" rgba="0.27 0.305 0.676 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13526 0.003 0.07872" pos="-0.09017 0.036 0.29616" rgba="0.58 0.317 0.68 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09017 0.003 0.06888" pos="0.1052 0.036 0.19744" rgba="0.841 0.173 0.183 1"/>
    </body>
    <body name="Painting_2" pos="0 1.3682 1.4439" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.36652 0.015 0.24249" pos="0 0.015 0.24249" rgba="0.743 0.622 0.532 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.31652 0.003 0.19249" pos="0 0.032 0.24249" rgba="0.636 0.421 0.66 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.14243 0.003 0.077" pos="-0.09496 0.036 0.29099" rgba="0.94 0.777 0.196 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.09496 0.003 0.06737" pos="0.11078 0.036 0.19399" rgba="0.837 0.17 0.171 1"/>
    </body>
    <body name="Window_0" pos="2.99 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.49 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.44 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.53 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.25 1.545 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.425 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.375 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.465 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.075 3.5229 0.4997" quat="0.99858 2e-05 0 -0.05334">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.5492 0.025 0.31854" pos="0 -0.02 0.45854" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.5292 0.004 0.29854" pos="0 0.007 0.45854" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.0839 0.4694 0.5197" quat="0.78312 4e-05 3e-05 0.62187">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.666 0.702 0.763 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.666 0.702 0.763 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.5689 1.5613 0.4197" quat="0.04061 0 0 -0.99918">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.0139 0.6192 0.5197" quat="0.52411 -1e-05 1e-05 0.85165">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.316 0.719 0.321 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.899 0.529 0.126 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.236 0.515 0.814 1"/>
    </body>
    <body name="Cup_0" pos="2.224 1.4716 0.4197" quat="0.98095 -5e-05 -3e-05 0.19425">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.634 0.314 0.731 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Newspaper_0" pos="0.5059 0.5457 0.5197" quat="0.23883 0 0 0.97106">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1571 0.2077 0.0051" pos="0 0 0.0051" rgba="0.848 0.891 0.834 1"/>
    </body>
    <body name="TissueBox_0" pos="2.5635 2.9782 1.4147" quat="0.16976 0 0 0.98549">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0534" pos="0 0 0.0534" rgba="0.581 0.748 0.865 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1068" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="3.9922 1.784 0.5787" quat="0.94134 0 0 -0.33746">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.914 0.938 0.9 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.914 0.938 0.9 1"/>
    </body>
    <body name="Book_0" pos="2.5841 3.3738 0.0547" quat="0.06903 0 0 -0.99761">
      <geom name="Book_0_g0" type="box" group="1" size="0.0965 0.1225 0.0115" pos="0 0 0.0115" rgba="0.315 0.298 0.352 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1175 0.0085" pos="0.097 0 0.0115" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Box_0" pos="2.827 1.5946 0.4197" quat="0.90411 0 0 0.42731">
      <geom name="Box_0_g0" type="box" group="1" size="0.146 0.1173 0.1018" pos="0 0 0.1018" rgba="0.834 0.63 0.447 1"/>
    </body>
    <body name="Statue_0" pos="2.5771 3.4219 1.4147" quat="0.70787 0 0 0.70635">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.575 0.459 0.295 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.575 0.459 0.295 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.575 0.459 0.295 1"/>
    </body>
    <body name="CellPhone_0" pos="2.4135 1.4864 0.4197" quat="0.56624 0 0 -0.82424">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.891 0.928 0.912 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Laptop_1" pos="2.6743 0.5459 0.5197" quat="0.91249 5e-05 -2e-05 -0.40911">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.647 0.725 0.729 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.647 0.725 0.729 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Vase_1" pos="2.3135 1.6542 0.4197" quat="0.06853 1e-05 0 -0.99765">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.986 0.717 0.231 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.958 0.76 0.224 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.339 0.695 0.364 1"/>
    </body>
  </worldbody>
</mujoco>
