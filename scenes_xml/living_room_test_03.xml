<mujoco model="living_room_test_03">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 2.025 0.05" material="floor" pos="2.5 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 2.025 0.05" material="wall" pos="2.5 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="5.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.27 0.05 1.25" material="wall" pos="-0.05 2.58 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.86 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.86 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.53 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.255 0.05 1.25" material="wall" pos="-0.05 0.155 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="3.5073 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.96449 0.43 0.2" pos="0 0 0.2" rgba="0.26 0.309 0.459 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.86449 0.33 0.06" pos="0 0.08 0.46" rgba="0.317 0.377 0.559 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.96449 0.09 0.2" pos="0 -0.34 0.6" rgba="0.26 0.309 0.459 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.91449 0 0.52" rgba="0.26 0.309 0.459 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.91449 0 0.52" rgba="0.26 0.309 0.459 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.5073 1.624 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.584 0.304 0.025" pos="0 0 0.395" rgba="0.572 0.354 0.209 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.524 -0.244 0.185" rgba="0.572 0.354 0.209 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.524 0.244 0.185" rgba="0.572 0.354 0.209 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.524 -0.244 0.185" rgba="0.572 0.354 0.209 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.524 0.244 0.185" rgba="0.572 0.354 0.209 1"/>
    </body>
    <body name="TVStand_0" pos="1.1209 3.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.63712 0.22 0.25" pos="0 0 0.25" rgba="0.682 0.497 0.341 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.60712 0.006 0.105" pos="0 0.223 0.125" rgba="0.663 0.503 0.334 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.60712 0.006 0.105" pos="0 0.223 0.375" rgba="0.663 0.503 0.334 1"/>
    </body>
    <body name="ArmChair_0" pos="1.9689 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.47457 0.43 0.2" pos="0 0 0.2" rgba="0.257 0.341 0.472 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.37457 0.33 0.06" pos="0 0.08 0.46" rgba="0.314 0.415 0.576 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.47457 0.09 0.2" pos="0 -0.34 0.6" rgba="0.257 0.341 0.472 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.42457 0 0.52" rgba="0.257 0.341 0.472 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.42457 0 0.52" rgba="0.257 0.341 0.472 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="4.81 2.2438 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39259 0 0.9" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39259 0 0.9" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.40759 0.01 0.9" pos="0 -0.17 0.9" rgba="0.467 0.294 0.166 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.37759 0.17 0.015" pos="0 0.01 0.04" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.37759 0.17 0.015" pos="0 0.01 0.5" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.37759 0.17 0.015" pos="0 0.01 0.95" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.37759 0.17 0.015" pos="0 0.01 1.4" rgba="0.583 0.367 0.208 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.37759 0.17 0.015" pos="0 0.01 1.78" rgba="0.583 0.367 0.208 1"/>
    </body>
    <body name="SideTable_0" pos="2.9465 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.272 0.225 0.025" pos="0 0 0.558" rgba="0.791 0.671 0.526 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2665" pos="-0.242 0 0.2665" rgba="0.791 0.671 0.526 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2665" pos="0.242 0 0.2665" rgba="0.791 0.671 0.526 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.222 0.01 0.06" pos="0 0.195 0.473" rgba="0.55 0.38 0.22 1"/>
    </body>
    <body name="HousePlant_0" pos="4.4335 3.52 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.96 0.897 0.89 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.144 0.396 0.239 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.144 0.396 0.239 1"/>
    </body>
    <body name="Painting_0" pos="2.996 0 1.5438" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.43303 0.015 0.31651" pos="0 0.015 0.31651" rgba="0.067 0.124 0.085 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.38303 0.003 0.26651" pos="0 0.032 0.31651" rgba="0.344 0.3 0.614 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17236 0.003 0.1066" pos="-0.11491 0.036 0.37981" rgba="0.881 0.178 0.184 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11491 0.003 0.09328" pos="0.13406 0.036 0.25321" rgba="0.847 0.221 0.182 1"/>
    </body>
    <body name="Painting_1" pos="5 3.1175 1.354" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.30834 0.015 0.34905" pos="0 0.015 0.34905" rgba="0.577 0.404 0.226 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.25834 0.003 0.29905" pos="0 0.032 0.34905" rgba="0.579 0.251 0.178 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.11625 0.003 0.11962" pos="-0.0775 0.036 0.41886" rgba="0.607 0.286 0.682 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.0775 0.003 0.10467" pos="0.09042 0.036 0.27924" rgba="0.279 0.687 0.377 1"/>
    </body>
    <body name="Shelf_0" pos="2.4985 3.75 1.2068" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.539 0.41 0.195 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.43 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.39 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.34 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.43 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.21 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.068 3.4945 0.4997" quat="0.9987 2e-05 0 0.05089">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.50493 0.025 0.29286" pos="0 -0.02 0.43286" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.48493 0.004 0.27286" pos="0 0.007 0.43286" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="3.0062 0.5255 0.5197" quat="0.29751 2e-05 5e-05 0.95472">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.848 0.835 0.91 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.848 0.835 0.91 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.973 1.4578 0.4197" quat="0.6452 0 0 0.76401">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.7886 0.5702 0.5197" quat="0.09648 1e-05 0 -0.99533">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.937 0.961 0.929 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.269 0.729 0.37 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.585 0.263 0.692 1"/>
    </body>
    <body name="TissueBox_0" pos="3.6741 1.5705 0.4197" quat="0.93032 0 0 -0.36674">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0565" pos="0 0 0.0565" rgba="0.919 0.906 0.911 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.113" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Newspaper_0" pos="4.0408 0.5204 0.5197" quat="0.89985 0 0 -0.43619">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1449 0.2113 0.0046" pos="0 0 0.0046" rgba="0.855 0.857 0.791 1"/>
    </body>
    <body name="CreditCard_0" pos="4.7519 2.0997 0.0547" quat="0.38562 0 0 0.92266">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.888 0.176 0.18 1"/>
    </body>
    <body name="Box_0" pos="3.222 1.5606 0.4197" quat="0.53985 0 0 -0.84176">
      <geom name="Box_0_g0" type="box" group="1" size="0.1221 0.1338 0.1191" pos="0 0 0.1191" rgba="0.84 0.667 0.454 1"/>
    </body>
    <body name="CellPhone_0" pos="2.1431 0.4165 0.5197" quat="0.99954 0 0 0.03018">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.146 0.167 0.233 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Statue_0" pos="3.1152 3.3962 0.5827" quat="0.95166 0 0 -0.30715">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.575 0.417 0.313 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.575 0.417 0.313 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.575 0.417 0.313 1"/>
    </body>
    <body name="KeyChain_0" pos="3.3364 0.4268 0.5197" quat="0.91095 -3e-05 -3e-05 0.41251">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Watch_0" pos="4.8708 2.2533 0.9647" quat="0.96793 0 0 -0.25122">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.054 0.072 0.073 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="4.8073 2.2358 1.4147" quat="0.92133 0 0 0.38879">
      <geom name="Book_0_g0" type="box" group="1" size="0.0835 0.1087 0.0116" pos="0 0 0.0116" rgba="0.979 0.786 0.188 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1037 0.0086" pos="0.084 0 0.0116" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="WateringCan_0" pos="4.7698 2.1702 0.5147" quat="0.7745 -1e-05 2e-05 -0.63257">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.769 0.329 0.225 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.769 0.329 0.225 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.769 0.329 0.225 1"/>
    </body>
    <body name="Bowl_0" pos="4.8375 2.2917 0.0547" quat="0.56651 -4e-05 -7e-05 -0.82405">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.951 0.917 0.941 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.7194 2.0719 0.9647" quat="0.15067 0 0 -0.98858">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
