<mujoco model="living_room_train_19">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 2.275 0.05" material="floor" pos="2.5 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 2.275 0.05" material="wall" pos="2.5 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.825 0.05 1.25" material="wall" pos="1.725 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="4 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="4.33 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.325 0.05 1.25" material="wall" pos="4.775 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="5.05 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.7028 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92206 0.43 0.2" pos="0 0 0.2" rgba="0.61 0.528 0.466 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82206 0.33 0.06" pos="0 0.08 0.46" rgba="0.743 0.644 0.568 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92206 0.09 0.2" pos="0 -0.34 0.6" rgba="0.61 0.528 0.466 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87206 0 0.52" rgba="0.61 0.528 0.466 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87206 0 0.52" rgba="0.61 0.528 0.466 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.7028 1.577 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.595 0.257 0.025" pos="0 0 0.395" rgba="0.788 0.652 0.53 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.535 -0.197 0.185" rgba="0.788 0.652 0.53 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.535 0.197 0.185" rgba="0.788 0.652 0.53 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.535 -0.197 0.185" rgba="0.788 0.652 0.53 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.535 0.197 0.185" rgba="0.788 0.652 0.53 1"/>
    </body>
    <body name="TVStand_0" pos="3.6456 4.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.62537 0.22 0.25" pos="0 0 0.25" rgba="0.664 0.497 0.304 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.59537 0.006 0.105" pos="0 0.223 0.125" rgba="0.514 0.402 0.204 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.59537 0.006 0.105" pos="0 0.223 0.375" rgba="0.514 0.402 0.204 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 1.9807 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.42104 0.43 0.2" pos="0 0 0.2" rgba="0.476 0.236 0.207 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.32104 0.33 0.06" pos="0 0.08 0.46" rgba="0.58 0.288 0.252 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.42104 0.09 0.2" pos="0 -0.34 0.6" rgba="0.476 0.236 0.207 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.37104 0 0.52" rgba="0.476 0.236 0.207 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.37104 0 0.52" rgba="0.476 0.236 0.207 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="4.81 1.2392 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.41417 0 0.9" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.41417 0 0.9" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.42917 0.01 0.9" pos="0 -0.17 0.9" rgba="0.329 0.217 0.117 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.39917 0.17 0.015" pos="0 0.01 0.04" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.39917 0.17 0.015" pos="0 0.01 0.5" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.39917 0.17 0.015" pos="0 0.01 0.95" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.39917 0.17 0.015" pos="0 0.01 1.4" rgba="0.411 0.271 0.147 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.39917 0.17 0.015" pos="0 0.01 1.78" rgba="0.411 0.271 0.147 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 3.8133 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.951 0.931 0.807 1"/>
    </body>
    <body name="Painting_0" pos="1.0168 0 1.4853" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.49643 0.015 0.24907" pos="0 0.015 0.24907" rgba="0.431 0.302 0.172 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.44643 0.003 0.19907" pos="0 0.032 0.24907" rgba="0.644 0.735 0.473 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.20089 0.003 0.07963" pos="-0.13393 0.036 0.29888" rgba="0.228 0.556 0.861 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.13393 0.003 0.06967" pos="0.15625 0.036 0.19925" rgba="0.987 0.768 0.2 1"/>
    </body>
    <body name="Painting_1" pos="0 2.299 1.4142" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.45056 0.015 0.26315" pos="0 0.015 0.26315" rgba="0.655 0.495 0.32 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.40056 0.003 0.21315" pos="0 0.032 0.26315" rgba="0.809 0.644 0.516 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18025 0.003 0.08526" pos="-0.12017 0.036 0.31578" rgba="0.335 0.681 0.314 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12017 0.003 0.0746" pos="0.1402 0.036 0.21052" rgba="0.627 0.33 0.682 1"/>
    </body>
    <body name="Shelf_0" pos="0 0.9701 1.2535" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.658 0.513 0.366 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.36 4.25 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="5 2.475 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.625 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.575 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.665 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.65 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.588 4.0426 0.5" quat="0.99971 4e-05 0 0.02403">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.52834 0.025 0.30644" pos="0 -0.02 0.44644" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.50834 0.004 0.28644" pos="0 0.007 0.44644" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5379 1.9803 0.52" quat="0.97367 9e-05 -2e-05 -0.22797">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.661 0.707 0.704 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.661 0.707 0.704 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.7661 1.0473 0.055" quat="0.16637 0 0 -0.98606">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.8178 1.4933 0.42" quat="0.05359 3e-05 0 -0.99856">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.219 0.546 0.844 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.868 0.198 0.176 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.926 0.517 0.159 1"/>
    </body>
    <body name="Plate_0" pos="1.7758 0.4219 0.52" quat="0.80502 3e-05 2e-05 -0.59324">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.93 0.929 0.894 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.93 0.929 0.894 1"/>
    </body>
    <body name="Box_0" pos="1.1914 0.4441 0.52" quat="0.32327 0 0 0.94631">
      <geom name="Box_0_g0" type="box" group="1" size="0.1332 0.11 0.1135" pos="0 0 0.1135" rgba="0.818 0.626 0.435 1"/>
    </body>
    <body name="CreditCard_0" pos="1.5391 1.6643 0.42" quat="0.4922 0 0 -0.87048">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.842 0.198 0.168 1"/>
    </body>
    <body name="Statue_0" pos="1.6024 0.6728 0.52" quat="0.77603 0 0 0.63069">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.611 0.422 0.329 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.611 0.422 0.329 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.611 0.422 0.329 1"/>
    </body>
    <body name="Bowl_0" pos="4.8159 1.071 0.965" quat="0.85454 -1e-05 -0.00013 -0.51939">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.87 0.205 0.185 1"/>
    </body>
    <body name="Watch_0" pos="4.7776 1.3865 0.515" quat="0.95473 0 0 0.29747">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.68 0.716 0.732 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Newspaper_0" pos="2.1715 0.4984 0.52" quat="0.99929 0 0 0.03763">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1573 0.211 0.0048" pos="0 0 0.0048" rgba="0.919 0.833 0.834 1"/>
    </body>
    <body name="TissueBox_0" pos="4.7976 1.2998 0.055" quat="0.94566 0 0 -0.32515">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0527" pos="0 0 0.0527" rgba="0.922 0.787 0.849 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1054" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="4.8352 1.0734 1.415" quat="0.99979 0 1e-05 0.0205">
      <geom name="Book_0_g0" type="box" group="1" size="0.0895 0.1076 0.0104" pos="0 0 0.0104" rgba="0.867 0.194 0.165 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1026 0.0074" pos="0.09 0 0.0104" rgba="0.95 0.93 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
