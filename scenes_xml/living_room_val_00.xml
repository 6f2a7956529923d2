<mujoco model="living_room_val_00">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.025 0.05" material="floor" pos="2.75 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.025 0.05" material="wall" pos="2.75 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.04 0.05 1.25" material="wall" pos="5.55 0.94 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.55 2.43 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.53 2.43 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.485 2.76 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.485 0.05 1.25" material="wall" pos="5.55 3.365 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 0.9504 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.93578 0.43 0.2" pos="0 0 0.2" rgba="0.254 0.297 0.443 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.83578 0.33 0.06" pos="0 0.08 0.46" rgba="0.31 0.362 0.54 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.93578 0.09 0.2" pos="0 -0.34 0.6" rgba="0.254 0.297 0.443 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.88578 0 0.52" rgba="0.254 0.297 0.443 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.88578 0 0.52" rgba="0.254 0.297 0.443 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.611 0.9504 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.491 0.291 0.025" pos="0 0 0.395" rgba="0.537 0.359 0.239 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.431 -0.231 0.185" rgba="0.537 0.359 0.239 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.431 0.231 0.185" rgba="0.537 0.359 0.239 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.431 -0.231 0.185" rgba="0.537 0.359 0.239 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.431 0.231 0.185" rgba="0.537 0.359 0.239 1"/>
    </body>
    <body name="TVStand_0" pos="5.27 1.0374 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.64252 0.22 0.25" pos="0 0 0.25" rgba="0.457 0.298 0.167 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.61252 0.006 0.105" pos="0 0.223 0.125" rgba="0.443 0.242 0.165 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.61252 0.006 0.105" pos="0 0.223 0.375" rgba="0.443 0.242 0.165 1"/>
    </body>
    <body name="ArmChair_0" pos="1.437 3.31 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.45346 0.43 0.2" pos="0 0 0.2" rgba="0.587 0.524 0.477 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.35346 0.33 0.06" pos="0 0.08 0.46" rgba="0.716 0.639 0.582 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.45346 0.09 0.2" pos="0 -0.34 0.6" rgba="0.587 0.524 0.477 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.40346 0 0.52" rgba="0.587 0.524 0.477 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.40346 0 0.52" rgba="0.587 0.524 0.477 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.5816 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.4552 0 0.9" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.4552 0 0.9" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.4702 0.01 0.9" pos="0 -0.17 0.9" rgba="0.344 0.25 0.16 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.4402 0.17 0.015" pos="0 0.01 0.04" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.4402 0.17 0.015" pos="0 0.01 0.5" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.4402 0.17 0.015" pos="0 0.01 0.95" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.4402 0.17 0.015" pos="0 0.01 1.4" rgba="0.429 0.313 0.2 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.4402 0.17 0.015" pos="0 0.01 1.78" rgba="0.429 0.313 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="3.3543 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.902 0.873 0.765 1"/>
    </body>
    <body name="HousePlant_0" pos="0.3387 3.52 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.953 0.904 0.947 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.125 0.448 0.232 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.125 0.448 0.232 1"/>
    </body>
    <body name="GarbageCan_0" pos="4.7758 3.58 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.678 0.679 0.692 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.7397 3.75 1.3906" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.35889 0.015 0.30047" pos="0 0.015 0.30047" rgba="0.767 0.631 0.478 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.30889 0.003 0.25047" pos="0 0.032 0.30047" rgba="0.796 0.754 0.536 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.139 0.003 0.10019" pos="-0.09267 0.036 0.36057" rgba="0.226 0.579 0.887 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09267 0.003 0.08767" pos="0.10811 0.036 0.24038" rgba="0.576 0.295 0.724 1"/>
    </body>
    <body name="Painting_1" pos="0 1.6101 1.5166" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.45037 0.015 0.33781" pos="0 0.015 0.33781" rgba="0.419 0.24 0.136 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.40037 0.003 0.28781" pos="0 0.032 0.33781" rgba="0.742 0.737 0.501 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18017 0.003 0.11512" pos="-0.12011 0.036 0.40537" rgba="0.583 0.268 0.665 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12011 0.003 0.10073" pos="0.14013 0.036 0.27025" rgba="0.925 0.769 0.211 1"/>
    </body>
    <body name="Window_0" pos="1.165 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.525 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.475 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.565 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.5 3.08 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.1979 1.0631 0.4997" quat="0.69992 1e-05 1e-05 0.71422">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.49728 0.025 0.28842" pos="0 -0.02 0.42842" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.47728 0.004 0.26842" pos="0 0.007 0.42842" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5621 1.3968 0.5197" quat="0.89024 5e-05 -3e-05 -0.45548">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.72 0.702 0.752 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.72 0.702 0.752 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.2587 0.2847 0.5147" quat="0.65157 0 0 -0.75859">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.552 1.2402 0.4197" quat="0.22232 -1e-05 1e-05 0.97497">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.886 0.466 0.173 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.904 0.466 0.168 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.876 0.182 0.188 1"/>
    </body>
    <body name="Bowl_0" pos="1.6135 0.7818 0.4197" quat="0.39312 8e-05 0 0.91949">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.902 0.951 0.889 1"/>
    </body>
    <body name="Watch_0" pos="2.4114 0.2011 0.9647" quat="0.97375 0 0 -0.22762">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.103 0.057 0.093 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="1.7483 1.1694 0.4197" quat="0.17708 0 0 -0.9842">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.864 0.204 0.234 1"/>
    </body>
    <body name="Newspaper_0" pos="1.5395 3.2443 0.5197" quat="0.12452 0 0 0.99222">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1476 0.2119 0.0057" pos="0 0 0.0057" rgba="0.911 0.874 0.813 1"/>
    </body>
    <body name="Statue_0" pos="0.3976 0.474 0.5197" quat="0.8104 0 0 -0.58587">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.318 0.329 0.357 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.318 0.329 0.357 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.318 0.329 0.357 1"/>
    </body>
    <body name="Book_0" pos="2.7913 0.1876 0.5147" quat="0.74439 0 0 -0.66774">
      <geom name="Book_0_g0" type="box" group="1" size="0.0758 0.1243 0.023" pos="0 0 0.023" rgba="0.309 0.295 0.375 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1193 0.02" pos="0.0763 0 0.023" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Cup_0" pos="1.4225 0.6142 0.4197" quat="0.32209 2e-05 6e-05 -0.94671">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.922 0.469 0.122 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="2.4981 0.2555 1.4147" quat="0.5827 0 6e-05 -0.81268">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.835 0.213 0.211 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="KeyChain_0" pos="2.8263 0.2129 0.0547" quat="0.35712 1e-05 -2e-05 0.93406">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="1.6495 1.0267 0.4197" quat="0.309 0 0 0.95106">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.935 0.953 0.899 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Laptop_1" pos="0.443 0.9389 0.5197" quat="0.84462 5e-05 3e-05 0.53537">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.888 0.844 0.85 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.888 0.844 0.85 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
