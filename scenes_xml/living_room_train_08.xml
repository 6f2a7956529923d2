<mujoco model="living_room_train_08">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.575 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.675 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.775 0.05" material="floor" pos="2.875 2.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.775 0.05" material="wall" pos="2.875 2.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.61 0.05 1.25" material="wall" pos="1.51 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.57 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.57 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.9 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.915 0.05 1.25" material="wall" pos="4.935 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="5.8 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.05 0.05 1.25" material="wall" pos="4.8 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.8 4.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 5.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.725 0.05 1.25" material="wall" pos="-0.05 2.625 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.958 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92461 0.43 0.2" pos="0 0 0.2" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82461 0.33 0.06" pos="0 0.08 0.46" rgba="0.327 0.317 0.388 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92461 0.09 0.2" pos="0 -0.34 0.6" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87461 0 0.52" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87461 0 0.52" rgba="0.268 0.26 0.319 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.573 2.958 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.457 0.253 0.025" pos="0 0 0.395" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.397 -0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.397 0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.397 -0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.397 0.193 0.185" rgba="0.663 0.537 0.309 1"/>
    </body>
    <body name="TVStand_0" pos="5.52 1.2177 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.74052 0.22 0.25" pos="0 0 0.25" rgba="0.633 0.531 0.352 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.71052 0.006 0.105" pos="0 0.223 0.125" rgba="0.454 0.25 0.145 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.71052 0.006 0.105" pos="0 0.223 0.375" rgba="0.454 0.25 0.145 1"/>
    </body>
    <body name="ArmChair_0" pos="0.77 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43191 0.43 0.2" pos="0 0 0.2" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33191 0.33 0.06" pos="0 0.08 0.46" rgba="0.354 0.332 0.349 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43191 0.09 0.2" pos="0 -0.34 0.6" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38191 0 0.52" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38191 0 0.52" rgba="0.29 0.272 0.287 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.56 2.6687 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46436 0 0.9" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46436 0 0.9" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.47936 0.01 0.9" pos="0 -0.17 0.9" rgba="0.364 0.239 0.152 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.04" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.5" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.95" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 1.4" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 1.78" rgba="0.455 0.299 0.191 1"/>
    </body>
    <body name="SideTable_0" pos="1.9709 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.239 0.225 0.025" pos="0 0 0.621" rgba="0.752 0.674 0.499 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.298" pos="-0.209 0 0.298" rgba="0.752 0.674 0.499 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.298" pos="0.209 0 0.298" rgba="0.752 0.674 0.499 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.189 0.01 0.06" pos="0 0.195 0.536" rgba="0.402 0.249 0.176 1"/>
    </body>
    <body name="HousePlant_0" pos="3.52 4.6894 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.941 0.945 0.95 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.128 0.388 0.254 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.128 0.388 0.254 1"/>
    </body>
    <body name="Painting_0" pos="3.75 4.689 1.2315" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45063 0.015 0.31505" pos="0 0.015 0.31505" rgba="0.407 0.246 0.204 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40063 0.003 0.26505" pos="0 0.032 0.31505" rgba="0.233 0.318 0.64 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18029 0.003 0.10602" pos="-0.12019 0.036 0.37807" rgba="0.268 0.669 0.389 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12019 0.003 0.09277" pos="0.14022 0.036 0.25204" rgba="0.942 0.756 0.168 1"/>
    </body>
    <body name="Painting_1" pos="4.9478 4 1.5296" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.40282 0.015 0.23358" pos="0 0.015 0.23358" rgba="0.402 0.273 0.139 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.35282 0.003 0.18358" pos="0 0.032 0.23358" rgba="0.515 0.524 0.448 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.15877 0.003 0.07343" pos="-0.10585 0.036 0.28029" rgba="0.99 0.766 0.182 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10585 0.003 0.06425" pos="0.12349 0.036 0.18686" rgba="0.624 0.328 0.737 1"/>
    </body>
    <body name="Painting_2" pos="5.75 1.313 1.2153" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.49127 0.015 0.22566" pos="0 0.015 0.22566" rgba="0.589 0.378 0.184 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.44127 0.003 0.17566" pos="0 0.032 0.22566" rgba="0.529 0.363 0.299 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.19857 0.003 0.07027" pos="-0.13238 0.036 0.2708" rgba="0.196 0.589 0.829 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.13238 0.003 0.06148" pos="0.15444 0.036 0.18053" rgba="0.325 0.668 0.342 1"/>
    </body>
    <body name="Window_0" pos="0 3.17 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.56 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.51 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.6 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.22 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.5686 1.0992 0.4997" quat="0.71995 1e-05 1e-05 0.69403">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.44814 0.025 0.25992" pos="0 -0.02 0.39992" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.42814 0.004 0.23992" pos="0 0.007 0.39992" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5042 3.4051 0.5197" quat="0.12073 1e-05 5e-05 0.99269">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.672 0.705 0.705 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.672 0.705 0.705 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.6001 2.8406 0.0547" quat="0.40817 0 0 0.91291">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="5.5574 1.6919 0.4997" quat="0.95204 0 1e-05 0.30596">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.919 0.778 0.23 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.589 0.297 0.727 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.187 0.567 0.834 1"/>
    </body>
    <body name="Cup_0" pos="5.6419 2.547 0.5147" quat="0.7943 0 0 -0.60752">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.595 0.307 0.708 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Newspaper_0" pos="0.7643 0.5064 0.5197" quat="0.85377 0 0 -0.52066">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1576 0.2124 0.0048" pos="0 0 0.0048" rgba="0.861 0.842 0.839 1"/>
    </body>
    <body name="Bowl_0" pos="0.5742 2.6186 0.5197" quat="0.35345 8e-05 1e-05 0.93545">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.9 0.483 0.187 1"/>
    </body>
    <body name="TissueBox_0" pos="1.5291 3.0339 0.4197" quat="0.27312 0 0 -0.96198">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0512" pos="0 0 0.0512" rgba="0.953 0.93 0.919 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1024" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.6692 3.1207 0.5197" quat="0.59391 0 0 0.80453">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.955 0.901 0.893 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="5.5965 2.602 0.9647" quat="0.76853 0 0 -0.63981">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.438 0.315 0.182 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="5.4891 2.9692 0.5147" quat="0.97362 1e-05 -1e-05 0.22819">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Statue_0" pos="5.552 2.7133 1.4147" quat="0.96357 0 0 0.26747">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.285 0.336 0.345 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.285 0.336 0.345 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.285 0.336 0.345 1"/>
    </body>
    <body name="Book_0" pos="1.621 2.662 0.4197" quat="0.74345 0 0 0.6688">
      <geom name="Book_0_g0" type="box" group="1" size="0.0989 0.1241 0.019" pos="0 0 0.019" rgba="0.276 0.734 0.372 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1191 0.016" pos="0.0994 0 0.019" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="5.4886 2.9209 1.4147" quat="0.40793 0 0 0.91301">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.235 0.533 0.886 1"/>
    </body>
    <body name="Plate_0" pos="1.9984 0.218 0.6457" quat="0.86373 0 0 -0.50396">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.714 0.82 0.917 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.714 0.82 0.917 1"/>
    </body>
  </worldbody>
</mujoco>
