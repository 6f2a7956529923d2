<mujoco model="living_room_train_16">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.65 0.05" material="floor" pos="2.75 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.65 0.05" material="wall" pos="2.75 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.6 0.05 1.25" material="wall" pos="5.55 2.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.475 0.05 1.25" material="wall" pos="-0.05 3.625 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.7 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.7 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.37 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.675 0.05 1.25" material="wall" pos="-0.05 0.575 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.06 3.0632 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.94927 0.43 0.2" pos="0 0 0.2" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.84927 0.33 0.06" pos="0 0.08 0.46" rgba="0.293 0.294 0.356 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.94927 0.09 0.2" pos="0 -0.34 0.6" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.89927 0 0.52" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.89927 0 0.52" rgba="0.24 0.241 0.292 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.884 3.0632 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.455 0.296 0.025" pos="0 0 0.395" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.395 -0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.395 0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.395 -0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.395 0.236 0.185" rgba="0.671 0.476 0.332 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 3.3527 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.68143 0.22 0.25" pos="0 0 0.25" rgba="0.457 0.25 0.2 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.65143 0.006 0.105" pos="0 0.223 0.125" rgba="0.633 0.526 0.32 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.65143 0.006 0.105" pos="0 0.223 0.375" rgba="0.633 0.526 0.32 1"/>
    </body>
    <body name="ArmChair_0" pos="3.17 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.45525 0.43 0.2" pos="0 0 0.2" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.35525 0.33 0.06" pos="0 0.08 0.46" rgba="0.287 0.324 0.357 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.45525 0.09 0.2" pos="0 -0.34 0.6" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.40525 0 0.52" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.40525 0 0.52" rgba="0.235 0.265 0.292 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.6429 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39926 0 0.9" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39926 0 0.9" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.41426 0.01 0.9" pos="0 -0.17 0.9" rgba="0.62 0.5 0.423 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.04" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.5" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.95" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 1.4" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 1.78" rgba="0.775 0.626 0.529 1"/>
    </body>
    <body name="FloorLamp_0" pos="2.2936 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.884 0.883 0.777 1"/>
    </body>
    <body name="Ottoman_0" pos="1.9014 1.4023 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.3 0.362 0.5 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.352 0.426 0.588 1"/>
    </body>
    <body name="Painting_0" pos="5.5 2.372 1.507" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.35998 0.015 0.29718" pos="0 0.015 0.29718" rgba="0.778 0.722 0.413 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.30998 0.003 0.24718" pos="0 0.032 0.29718" rgba="0.464 0.406 0.617 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13949 0.003 0.09887" pos="-0.09299 0.036 0.35661" rgba="0.196 0.553 0.832 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09299 0.003 0.08651" pos="0.10849 0.036 0.23774" rgba="0.639 0.276 0.684 1"/>
    </body>
    <body name="Window_0" pos="3.185 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.635 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.585 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.675 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.05 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2476 3.3156 0.4997" quat="0.72077 1e-05 1e-05 0.69317">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.47919 0.025 0.27793" pos="0 -0.02 0.41793" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.45919 0.004 0.25793" pos="0 0.007 0.41793" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.9198 1.4871 0.4397" quat="0.99991 6e-05 0 -0.01319">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.699 0.734 0.769 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.699 0.734 0.769 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.0275 2.4546 0.5197" quat="0.9611 0 0 -0.2762">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.9621 2.9406 0.4197" quat="0.72394 1e-05 1e-05 -0.68986">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.323 0.727 0.323 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.338 0.691 0.366 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.17 0.562 0.816 1"/>
    </body>
    <body name="WateringCan_0" pos="3.8805 3.1483 0.4197" quat="0.97229 1e-05 3e-05 0.23377">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.65 0.67 0.749 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.65 0.67 0.749 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.65 0.67 0.749 1"/>
    </body>
    <body name="KeyChain_0" pos="3.4333 0.6098 0.5197" quat="0.58816 -3e-05 2e-05 -0.80874">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Plate_0" pos="4.993 3.6264 0.5197" quat="0.85521 0 0 -0.51829">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.929 0.939 0.922 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.929 0.939 0.922 1"/>
    </body>
    <body name="Watch_0" pos="0.7208 0.1719 0.5147" quat="0.99011 0 0 -0.14031">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.439 0.278 0.174 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Newspaper_0" pos="4.9837 2.814 0.5197" quat="0.38171 0 0 -0.92428">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1514 0.2041 0.0046" pos="0 0 0.0046" rgba="0.92 0.869 0.8 1"/>
    </body>
    <body name="TissueBox_0" pos="0.9009 0.1754 0.9647" quat="0.72771 0 0 -0.68589">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0595" pos="0 0 0.0595" rgba="0.911 0.936 0.92 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.119" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3781 0.2603 0.0547" quat="0.99988 0 0 0.01548">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.861 0.162 0.167 1"/>
    </body>
    <body name="Box_0" pos="3.058 0.6096 0.5197" quat="0.99976 0 0 -0.02177">
      <geom name="Box_0_g0" type="box" group="1" size="0.1325 0.1048 0.0642" pos="0 0 0.0642" rgba="0.705 0.541 0.4 1"/>
    </body>
    <body name="Candle_0" pos="0.8826 0.1328 0.0547" quat="0.84204 0 0 -0.53942">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.815 0.175 0.216 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Statue_0" pos="0.4526 0.249 1.4147" quat="0.42209 0 0 0.90655">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.623 0.449 0.277 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.623 0.449 0.277 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.623 0.449 0.277 1"/>
    </body>
    <body name="RemoteControl_1" pos="0.4391 0.2368 0.9647" quat="0.08765 0 0 0.99615">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
