<mujoco model="living_room_test_05">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.525 0.05" material="floor" pos="2.25 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.525 0.05" material="wall" pos="2.25 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.475 0.05 1.25" material="wall" pos="4.55 2.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.855 0.05 1.25" material="wall" pos="-0.05 3.995 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.69 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.69 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.36 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.17 0.05 1.25" material="wall" pos="-0.05 1.07 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.279 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.04514 0.43 0.2" pos="0 0 0.2" rgba="0.514 0.275 0.22 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.94514 0.33 0.06" pos="0 0.08 0.46" rgba="0.627 0.336 0.269 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.04514 0.09 0.2" pos="0 -0.34 0.6" rgba="0.514 0.275 0.22 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.99514 0 0.52" rgba="0.514 0.275 0.22 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.99514 0 0.52" rgba="0.514 0.275 0.22 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.279 1.607 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.494 0.287 0.025" pos="0 0 0.395" rgba="0.801 0.656 0.533 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.434 -0.227 0.185" rgba="0.801 0.656 0.533 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.434 0.227 0.185" rgba="0.801 0.656 0.533 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.434 -0.227 0.185" rgba="0.801 0.656 0.533 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.434 0.227 0.185" rgba="0.801 0.656 0.533 1"/>
    </body>
    <body name="TVStand_0" pos="0.6759 4.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.64833 0.22 0.25" pos="0 0 0.25" rgba="0.409 0.243 0.162 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.61833 0.006 0.105" pos="0 0.223 0.125" rgba="0.531 0.352 0.198 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.61833 0.006 0.105" pos="0 0.223 0.375" rgba="0.531 0.352 0.198 1"/>
    </body>
    <body name="ArmChair_0" pos="4.06 1.837 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40729 0.43 0.2" pos="0 0 0.2" rgba="0.617 0.547 0.457 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30729 0.33 0.06" pos="0 0.08 0.46" rgba="0.753 0.666 0.558 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40729 0.09 0.2" pos="0 -0.34 0.6" rgba="0.617 0.547 0.457 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35729 0 0.52" rgba="0.617 0.547 0.457 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35729 0 0.52" rgba="0.617 0.547 0.457 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="3.5384 4.56 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.4592 0 0.9" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.4592 0 0.9" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.4742 0.01 0.9" pos="0 -0.17 0.9" rgba="0.356 0.247 0.132 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.4442 0.17 0.015" pos="0 0.01 0.04" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.4442 0.17 0.015" pos="0 0.01 0.5" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.4442 0.17 0.015" pos="0 0.01 0.95" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.4442 0.17 0.015" pos="0 0.01 1.4" rgba="0.445 0.309 0.165 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.4442 0.17 0.015" pos="0 0.01 1.78" rgba="0.445 0.309 0.165 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 3.6487 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.253 0.225 0.025" pos="0 0 0.609" rgba="0.682 0.505 0.304 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.292" pos="-0.223 0 0.292" rgba="0.682 0.505 0.304 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.292" pos="0.223 0 0.292" rgba="0.682 0.505 0.304 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.203 0.01 0.06" pos="0 0.195 0.524" rgba="0.799 0.635 0.489 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 1.6715 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.907 0.86 0.798 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 3.8932 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.669 0.695 0.758 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4.5 1.5214 1.461" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32939 0.015 0.3105" pos="0 0.015 0.3105" rgba="0.119 0.122 0.119 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27939 0.003 0.2605" pos="0 0.032 0.3105" rgba="0.399 0.55 0.417 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12572 0.003 0.1042" pos="-0.08382 0.036 0.3726" rgba="0.882 0.536 0.146 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08382 0.003 0.09117" pos="0.09779 0.036 0.2484" rgba="0.817 0.234 0.227 1"/>
    </body>
    <body name="Painting_1" pos="2.9984 0 1.286" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.40831 0.015 0.27143" pos="0 0.015 0.27143" rgba="0.389 0.289 0.191 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.35831 0.003 0.22143" pos="0 0.032 0.27143" rgba="0.786 0.757 0.475 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.16124 0.003 0.08857" pos="-0.10749 0.036 0.32571" rgba="0.218 0.528 0.841 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10749 0.003 0.0775" pos="0.12541 0.036 0.21714" rgba="0.835 0.234 0.191 1"/>
    </body>
    <body name="Painting_2" pos="0 0.6879 1.3232" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.3908 0.015 0.25514" pos="0 0.015 0.25514" rgba="0.661 0.462 0.323 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.3408 0.003 0.20514" pos="0 0.032 0.25514" rgba="0.402 0.55 0.413 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.15336 0.003 0.08206" pos="-0.10224 0.036 0.30617" rgba="0.57 0.333 0.66 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.10224 0.003 0.0718" pos="0.11928 0.036 0.20411" rgba="0.814 0.204 0.219 1"/>
    </body>
    <body name="Window_0" pos="1.66 4.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.35 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.3 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.39 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.5 3.435 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.685 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.635 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.725 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.04 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.7515 4.4555 0.4997" quat="0.99975 2e-05 0 0.02219">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.5176 0.025 0.30021" pos="0 -0.02 0.44021" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4976 0.004 0.28021" pos="0 0.007 0.44021" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.6474 0.5661 0.5197" quat="0.98791 5e-05 1e-05 0.15501">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.852 0.87 0.881 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.852 0.87 0.881 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.4062 4.5414 0.5147" quat="0.99828 0 0 0.0587">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.9655 1.6749 0.4197" quat="0.90375 0 1e-05 0.42806">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.927 0.945 0.87 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.93 0.728 0.208 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.271 0.689 0.32 1"/>
    </body>
    <body name="WateringCan_0" pos="1.4758 1.6633 0.4197" quat="0.85522 2e-05 2e-05 -0.51827">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.688 0.74 0.739 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.688 0.74 0.739 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.688 0.74 0.739 1"/>
    </body>
    <body name="Statue_0" pos="1.3937 0.3496 0.5197" quat="0.97896 0 0 -0.20405">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.818 0.814 0.786 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.818 0.814 0.786 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.818 0.814 0.786 1"/>
    </body>
    <body name="Cup_0" pos="1.8485 0.7235 0.5197" quat="0.73552 0 0 0.6775">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.172 0.169 0.171 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="0.2849 4.646 0.4997" quat="0.02648 4e-05 2e-05 0.99965">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.885 0.768 0.514 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="3.9239 1.885 0.5197" quat="0.96413 0 0 -0.26542">
      <geom name="Box_0_g0" type="box" group="1" size="0.1277 0.0959 0.062" pos="0 0 0.062" rgba="0.759 0.544 0.388 1"/>
    </body>
    <body name="KeyChain_0" pos="3.8221 4.429 0.5147" quat="0.99993 -4e-05 -1e-05 -0.01185">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="4.2541 3.5378 0.6337" quat="0.722 0 0 -0.69189">
      <geom name="Book_0_g0" type="box" group="1" size="0.074 0.1147 0.0184" pos="0 0 0.0184" rgba="0.354 0.435 0.541 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1097 0.0154" pos="0.0745 0 0.0184" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="3.7822 4.5885 0.0547" quat="0.2646 0 0 0.96436">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.879 0.502 0.18 1"/>
    </body>
    <body name="CellPhone_0" pos="3.3376 4.6085 0.0547" quat="0.39546 0 0 -0.91848">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.928 0.967 0.929 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="RemoteControl_1" pos="1.292 1.7545 0.4197" quat="0.02823 0 0 0.9996">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="1.0952 0.5671 0.5197" quat="0.89248 0 1e-05 0.45108">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.194 0.581 0.834 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.819 0.216 0.186 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.844 0.169 0.217 1"/>
    </body>
  </worldbody>
</mujoco>
