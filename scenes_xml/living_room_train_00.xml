<mujoco model="living_room_train_00">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.8 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.2 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.15 2.15 0.05" material="floor" pos="3 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.15 2.15 0.05" material="wall" pos="3 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.1 0.05 1.25" material="wall" pos="3 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="6.05 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="3.1 0.05 1.25" material="wall" pos="3 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.775 0.05 1.25" material="wall" pos="-0.05 3.325 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.1 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.1 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.77 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.875 0.05 1.25" material="wall" pos="-0.05 0.775 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.1678 3.56 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.02221 0.43 0.2" pos="0 0 0.2" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.92221 0.33 0.06" pos="0 0.08 0.46" rgba="0.622 0.319 0.255 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.02221 0.09 0.2" pos="0 -0.34 0.6" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.97221 0 0.52" rgba="0.51 0.262 0.209 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.97221 0 0.52" rgba="0.51 0.262 0.209 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.1678 2.381 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.572 0.299 0.025" pos="0 0 0.395" rgba="0.516 0.342 0.213 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.512 -0.239 0.185" rgba="0.516 0.342 0.213 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.512 0.239 0.185" rgba="0.516 0.342 0.213 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.512 -0.239 0.185" rgba="0.516 0.342 0.213 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.512 0.239 0.185" rgba="0.516 0.342 0.213 1"/>
    </body>
    <body name="TVStand_0" pos="0.9884 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.72876 0.22 0.25" pos="0 0 0.25" rgba="0.637 0.462 0.312 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.69876 0.006 0.105" pos="0 0.223 0.125" rgba="0.538 0.352 0.188 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.69876 0.006 0.105" pos="0 0.223 0.375" rgba="0.538 0.352 0.188 1"/>
    </body>
    <body name="ArmChair_0" pos="5.56 0.4984 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43941 0.43 0.2" pos="0 0 0.2" rgba="0.424 0.4 0.468 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33941 0.33 0.06" pos="0 0.08 0.46" rgba="0.518 0.488 0.571 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43941 0.09 0.2" pos="0 -0.34 0.6" rgba="0.424 0.4 0.468 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38941 0 0.52" rgba="0.424 0.4 0.468 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38941 0 0.52" rgba="0.424 0.4 0.468 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="1.9715 3.81 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44551 0 0.9" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44551 0 0.9" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46051 0.01 0.9" pos="0 -0.17 0.9" rgba="0.619 0.509 0.397 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43051 0.17 0.015" pos="0 0.01 0.04" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43051 0.17 0.015" pos="0 0.01 0.5" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43051 0.17 0.015" pos="0 0.01 0.95" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43051 0.17 0.015" pos="0 0.01 1.4" rgba="0.773 0.636 0.496 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43051 0.17 0.015" pos="0 0.01 1.78" rgba="0.773 0.636 0.496 1"/>
    </body>
    <body name="SideTable_0" pos="3.1446 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.243 0.225 0.025" pos="0 0 0.573" rgba="0.553 0.359 0.237 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.274" pos="-0.213 0 0.274" rgba="0.553 0.359 0.237 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.274" pos="0.213 0 0.274" rgba="0.553 0.359 0.237 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.193 0.01 0.06" pos="0 0.195 0.488" rgba="0.814 0.685 0.489 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 1.2326 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.894 0.965 0.915 1"/>
    </body>
    <body name="Ottoman_0" pos="4.2581 0.9002 0" quat="1 0 0 0">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.38 0.461 0.309 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.447 0.543 0.364 1"/>
    </body>
    <body name="Painting_0" pos="3.4463 4 1.4892" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41091 0.015 0.23974" pos="0 0.015 0.23974" rgba="0.8 0.684 0.521 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36091 0.003 0.18974" pos="0 0.032 0.23974" rgba="0.35 0.525 0.314 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16241 0.003 0.0759" pos="-0.10827 0.036 0.28769" rgba="0.162 0.544 0.887 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10827 0.003 0.06641" pos="0.12632 0.036 0.19179" rgba="0.854 0.19 0.212 1"/>
    </body>
    <body name="Window_0" pos="6 2.69 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.68 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.63 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.72 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.45 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.2065 0.1751 0.4997" quat="0.99995 2e-05 0 -0.00972">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.44859 0.025 0.26018" pos="0 -0.02 0.40018" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.42859 0.004 0.24018" pos="0 0.007 0.40018" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.2742 3.4971 0.5197" quat="0.15353 1e-05 -5e-05 -0.98814">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.683 0.725 0.713 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.683 0.725 0.713 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.9114 2.3933 0.4197" quat="0.64348 0 0 0.76546">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.4882 3.438 0.5197" quat="0.99858 0 1e-05 -0.05332">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.324 0.715 0.313 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.836 0.219 0.201 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.224 0.574 0.867 1"/>
    </body>
    <body name="Box_0" pos="4.8059 3.528 0.5197" quat="0.02488 0 0 -0.99969">
      <geom name="Box_0_g0" type="box" group="1" size="0.1035 0.1299 0.0618" pos="0 0 0.0618" rgba="0.687 0.526 0.413 1"/>
    </body>
    <body name="TissueBox_0" pos="1.8845 3.8401 0.9647" quat="0.19981 0 0 0.97983">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0535" pos="0 0 0.0535" rgba="0.573 0.786 0.869 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.107" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="3.8378 3.3209 0.5197" quat="0.29937 0 0 -0.95414">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.097 0.09 0.078 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="3.8867 2.1959 0.4197" quat="0.46635 1e-05 -6e-05 -0.8846">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.926 0.958 0.87 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="WateringCan_0" pos="3.1811 0.2478 0.5977" quat="0.25385 2e-05 2e-05 -0.96724">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.31 0.574 0.365 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.31 0.574 0.365 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.31 0.574 0.365 1"/>
    </body>
    <body name="Plate_0" pos="4.181 2.4815 0.4197" quat="0.30581 0 0 -0.95209">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.935 0.918 0.91 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.935 0.918 0.91 1"/>
    </body>
    <body name="Watch_0" pos="1.8668 3.7474 0.5147" quat="0.64925 0 0 -0.76057">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.479 0.26 0.183 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
