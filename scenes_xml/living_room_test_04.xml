<mujoco model="living_room_test_04">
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
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.525 0.05" material="floor" pos="2.875 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.525 0.05" material="wall" pos="2.875 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.475 0.05 1.25" material="wall" pos="5.8 2.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.33 0.05 1.25" material="wall" pos="4.52 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.74 4.8 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.74 4.78 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.41 4.735 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.195 0.05 1.25" material="wall" pos="1.095 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.475 0.05 1.25" material="wall" pos="-0.05 2.375 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.9007 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.07612 0.43 0.2" pos="0 0 0.2" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.97612 0.33 0.06" pos="0 0.08 0.46" rgba="0.723 0.667 0.543 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.07612 0.09 0.2" pos="0 -0.34 0.6" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.02612 0 0.52" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.02612 0 0.52" rgba="0.593 0.547 0.445 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.9007 1.575 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.539 0.255 0.025" pos="0 0 0.395" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 -0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 -0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 0.195 0.185" rgba="0.788 0.664 0.5 1"/>
    </body>
    <body name="TVStand_0" pos="1.1059 4.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.78176 0.22 0.25" pos="0 0 0.25" rgba="0.515 0.349 0.233 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.75176 0.006 0.105" pos="0 0.223 0.125" rgba="0.548 0.346 0.225 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.75176 0.006 0.105" pos="0 0.223 0.375" rgba="0.548 0.346 0.225 1"/>
    </body>
    <body name="ArmChair_0" pos="5.31 2.0198 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44761 0.43 0.2" pos="0 0 0.2" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34761 0.33 0.06" pos="0 0.08 0.46" rgba="0.537 0.442 0.588 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44761 0.09 0.2" pos="0 -0.34 0.6" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39761 0 0.52" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39761 0 0.52" rgba="0.44 0.362 0.482 1"/>
    </body>
    <body name="SideTable_0" pos="5.515 3.5053 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.567" rgba="0.665 0.47 0.333 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.271" pos="-0.232 0 0.271" rgba="0.665 0.47 0.333 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.271" pos="0.232 0 0.271" rgba="0.665 0.47 0.333 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.482" rgba="0.55 0.402 0.235 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 3.1783 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.896 0.83 0.76 1"/>
    </body>
    <body name="HousePlant_0" pos="5.52 0.2746 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.944 0.927 0.932 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.209 0.522 0.182 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.209 0.522 0.182 1"/>
    </body>
    <body name="Desk_0" pos="4.1662 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.52 0.3 0.025" pos="0 0 0.725" rgba="0.574 0.414 0.255 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.49 0 0.35" rgba="0.574 0.414 0.255 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.49 0 0.35" rgba="0.574 0.414 0.255 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.47 0.01 0.06" pos="0 0.27 0.64" rgba="0.665 0.488 0.319 1"/>
    </body>
    <body name="Painting_0" pos="5.75 0.9469 1.3281" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.37135 0.015 0.24472" pos="0 0.015 0.24472" rgba="0.696 0.496 0.348 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.32135 0.003 0.19472" pos="0 0.032 0.24472" rgba="0.661 0.326 0.294 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.14461 0.003 0.07789" pos="-0.09641 0.036 0.29367" rgba="0.83 0.185 0.224 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09641 0.003 0.06815" pos="0.11247 0.036 0.19578" rgba="0.2 0.534 0.84 1"/>
    </body>
    <body name="Window_0" pos="0 3.925 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.415 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.365 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.455 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.09 4.75 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.3934 4.5517 0.4997" quat="0.99909 2e-05 0 -0.04267">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.42466 0.025 0.2463" pos="0 -0.02 0.3863" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.40466 0.004 0.2263" pos="0 0.007 0.3863" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.2191 0.3335 0.7497" quat="0.85474 5e-05 -3e-05 -0.51906">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.166 0.211 0.192 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.166 0.211 0.192 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.2178 0.4839 0.5197" quat="0.28789 0 0 -0.95766">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.7658 0.6876 0.5197" quat="0.68714 1e-05 1e-05 -0.72653">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.604 0.323 0.695 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.931 0.477 0.149 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.869 0.234 0.218 1"/>
    </body>
    <body name="Box_0" pos="2.0866 0.4341 0.5197" quat="0.9438 0 0 0.33053">
      <geom name="Box_0_g0" type="box" group="1" size="0.1379 0.0917 0.1046" pos="0 0 0.1046" rgba="0.702 0.544 0.345 1"/>
    </body>
    <body name="Bowl_0" pos="1.5122 0.6275 0.5197" quat="0.28188 8e-05 1e-05 0.95945">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.952 0.927 0.879 1"/>
    </body>
    <body name="CellPhone_0" pos="1.3596 0.3595 0.5197" quat="0.12832 0 0 -0.99173">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.891 0.932 0.917 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Newspaper_0" pos="0.6146 4.5337 0.4997" quat="0.72135 0 0 0.69257">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1565 0.2084 0.0051" pos="0 0 0.0051" rgba="0.85 0.863 0.821 1"/>
    </body>
    <body name="Statue_0" pos="2.2887 1.7304 0.4197" quat="0.62517 0 0 -0.78049">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.571 0.416 0.321 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.571 0.416 0.321 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.571 0.416 0.321 1"/>
    </body>
    <body name="Book_0" pos="2.0186 1.5701 0.4197" quat="0.96105 0 0 -0.27639">
      <geom name="Book_0_g0" type="box" group="1" size="0.0848 0.1013 0.0121" pos="0 0 0.0121" rgba="0.583 0.329 0.715 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0963 0.0091" pos="0.0853 0 0.0121" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Watch_0" pos="5.6024 3.6785 0.5917" quat="0.52775 0 0 0.8494">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.44 0.271 0.171 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="1.6468 1.5466 0.4197" quat="0.87951 0 0 0.47587">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.943 0.921 0.895 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.943 0.921 0.895 1"/>
    </body>
    <body name="RemoteControl_1" pos="5.2898 2.0573 0.5197" quat="0.13725 0 0 0.99054">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
