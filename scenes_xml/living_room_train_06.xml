<mujoco model="living_room_train_06">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.95 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.55 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.4 2.15 0.05" material="floor" pos="3.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.4 2.15 0.05" material="wall" pos="3.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.35 0.05 1.25" material="wall" pos="3.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="6.55 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="3.35 0.05 1.25" material="wall" pos="3.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.47 0.05 1.25" material="wall" pos="-0.05 3.63 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.71 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.71 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.38 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.18 0.05 1.25" material="wall" pos="-0.05 1.08 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.3942 3.56 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.00516 0.43 0.2" pos="0 0 0.2" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.90516 0.33 0.06" pos="0 0.08 0.46" rgba="0.614 0.306 0.294 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.00516 0.09 0.2" pos="0 -0.34 0.6" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.95516 0 0.52" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.95516 0 0.52" rgba="0.504 0.251 0.241 1"/>
    </body>
    <body name="CoffeeTable_0" pos="5.3942 2.377 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.572 0.303 0.025" pos="0 0 0.395" rgba="0.517 0.387 0.191 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.512 -0.243 0.185" rgba="0.517 0.387 0.191 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.512 0.243 0.185" rgba="0.517 0.387 0.191 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.512 -0.243 0.185" rgba="0.517 0.387 0.191 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.512 0.243 0.185" rgba="0.517 0.387 0.191 1"/>
    </body>
    <body name="TVStand_0" pos="5.716 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.77213 0.22 0.25" pos="0 0 0.25" rgba="0.81 0.643 0.486 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.74213 0.006 0.105" pos="0 0.223 0.125" rgba="0.756 0.696 0.484 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.74213 0.006 0.105" pos="0 0.223 0.375" rgba="0.756 0.696 0.484 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 1.4205 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41132 0.43 0.2" pos="0 0 0.2" rgba="0.301 0.328 0.497 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31132 0.33 0.06" pos="0 0.08 0.46" rgba="0.368 0.4 0.606 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41132 0.09 0.2" pos="0 -0.34 0.6" rgba="0.301 0.328 0.497 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36132 0 0.52" rgba="0.301 0.328 0.497 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36132 0 0.52" rgba="0.301 0.328 0.497 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="6.31 2.0242 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39651 0 0.9" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39651 0 0.9" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.41151 0.01 0.9" pos="0 -0.17 0.9" rgba="0.497 0.371 0.282 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.38151 0.17 0.015" pos="0 0.01 0.04" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.38151 0.17 0.015" pos="0 0.01 0.5" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.38151 0.17 0.015" pos="0 0.01 0.95" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.38151 0.17 0.015" pos="0 0.01 1.4" rgba="0.622 0.463 0.352 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.38151 0.17 0.015" pos="0 0.01 1.78" rgba="0.622 0.463 0.352 1"/>
    </body>
    <body name="SideTable_0" pos="2.0483 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.267 0.225 0.025" pos="0 0 0.564" rgba="0.513 0.388 0.189 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2695" pos="-0.237 0 0.2695" rgba="0.513 0.388 0.189 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2695" pos="0.237 0 0.2695" rgba="0.513 0.388 0.189 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.217 0.01 0.06" pos="0 0.195 0.479" rgba="0.575 0.367 0.224 1"/>
    </body>
    <body name="HousePlant_0" pos="1.1429 3.77 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.962 0.936 0.876 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.168 0.535 0.199 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.168 0.535 0.199 1"/>
    </body>
    <body name="Ottoman_0" pos="2.1316 1.3584 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.586 0.592 0.435 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.689 0.697 0.512 1"/>
    </body>
    <body name="Painting_0" pos="0.5003 4 1.3997" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.38484 0.015 0.29446" pos="0 0.015 0.29446" rgba="0.076 0.14 0.109 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.33484 0.003 0.24446" pos="0 0.032 0.29446" rgba="0.271 0.473 0.568 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15068 0.003 0.09779" pos="-0.10045 0.036 0.35336" rgba="0.588 0.3 0.663 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10045 0.003 0.08556" pos="0.11719 0.036 0.23557" rgba="0.845 0.17 0.165 1"/>
    </body>
    <body name="Painting_1" pos="0 1.1674 1.3488" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.3819 0.015 0.22867" pos="0 0.015 0.22867" rgba="0.139 0.084 0.111 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.3319 0.003 0.17867" pos="0 0.032 0.22867" rgba="0.392 0.303 0.367 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.14936 0.003 0.07147" pos="-0.09957 0.036 0.2744" rgba="0.636 0.325 0.711 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09957 0.003 0.06253" pos="0.11617 0.036 0.18294" rgba="0.193 0.574 0.848 1"/>
    </body>
    <body name="Painting_2" pos="6.5 2.9679 1.4597" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.44694 0.015 0.33613" pos="0 0.015 0.33613" rgba="0.638 0.496 0.308 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.39694 0.003 0.28613" pos="0 0.032 0.33613" rgba="0.346 0.481 0.483 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.17862 0.003 0.11445" pos="-0.11908 0.036 0.40336" rgba="0.887 0.517 0.121 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.11908 0.003 0.10015" pos="0.13893 0.036 0.26891" rgba="0.597 0.294 0.723 1"/>
    </body>
    <body name="Window_0" pos="1.975 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="2.695 4 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.06 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.9364 0.2184 0.4997" quat="0.04806 0 2e-05 0.99884">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.50822 0.025 0.29477" pos="0 -0.02 0.43477" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.48822 0.004 0.27477" pos="0 0.007 0.43477" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="5.3752 3.4899 0.5197" quat="0.87931 5e-05 3e-05 0.47624">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.195 0.2 0.174 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.195 0.2 0.174 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.6646 1.3468 0.5197" quat="0.77154 0 0 0.63618">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.5587 1.5006 0.5197" quat="0.86097 -1e-05 1e-05 0.50866">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.971 0.738 0.203 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.26 0.687 0.328 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.923 0.477 0.179 1"/>
    </body>
    <body name="Book_0" pos="4.8603 3.5471 0.5197" quat="0.56521 0 0 0.82495">
      <geom name="Book_0_g0" type="box" group="1" size="0.0911 0.1205 0.0116" pos="0 0 0.0116" rgba="0.983 0.731 0.216 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1155 0.0086" pos="0.0916 0 0.0116" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Watch_0" pos="6.3197 1.8477 1.4147" quat="0.63964 0 0 0.76867">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.671 0.682 0.734 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="5.2719 2.1883 0.4197" quat="0.98062 -1e-05 -2e-05 0.19591">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CreditCard_0" pos="5.7922 2.3926 0.4197" quat="0.92068 0 0 -0.39031">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.273 0.709 0.39 1"/>
    </body>
    <body name="Bowl_0" pos="5.7755 3.36 0.5197" quat="0.17618 7e-05 2e-05 0.98436">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.957 0.954 0.876 1"/>
    </body>
    <body name="Box_0" pos="2.0754 0.2086 0.5887" quat="0.16115 0 0 0.98693">
      <geom name="Box_0_g0" type="box" group="1" size="0.1388 0.1178 0.1182" pos="0 0 0.1182" rgba="0.814 0.648 0.441 1"/>
    </body>
    <body name="Statue_0" pos="5.65 2.4829 0.4197" quat="0.51697 0 0 0.856">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.888 0.813 0.751 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.888 0.813 0.751 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.888 0.813 0.751 1"/>
    </body>
    <body name="RemoteControl_1" pos="1.9848 1.4143 0.4397" quat="0.408 0 0 0.91298">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
