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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.525 0.05" material="floor" pos="2.625 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.525 0.05" material="wall" pos="2.625 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.445 0.05 1.25" material="wall" pos="1.345 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.24 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.24 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.57 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.83 0.05 1.25" material="wall" pos="4.52 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="5.3 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.425 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.55 4.175 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.475 0.05 1.25" material="wall" pos="-0.05 2.375 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.659 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92461 0.43 0.2" pos="0 0 0.2" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82461 0.33 0.06" pos="0 0.08 0.46" rgba="0.327 0.317 0.388 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92461 0.09 0.2" pos="0 -0.34 0.6" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87461 0 0.52" rgba="0.268 0.26 0.319 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87461 0 0.52" rgba="0.268 0.26 0.319 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.573 2.659 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.457 0.253 0.025" pos="0 0 0.395" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.397 -0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.397 0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.397 -0.193 0.185" rgba="0.663 0.537 0.309 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.397 0.193 0.185" rgba="0.663 0.537 0.309 1"/>
    </body>
    <body name="TVStand_0" pos="5.02 1.123 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.74052 0.22 0.25" pos="0 0 0.25" rgba="0.633 0.531 0.352 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.71052 0.006 0.105" pos="0 0.223 0.125" rgba="0.454 0.25 0.145 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.71052 0.006 0.105" pos="0 0.223 0.375" rgba="0.454 0.25 0.145 1"/>
    </body>
    <body name="ArmChair_0" pos="0.7354 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43191 0.43 0.2" pos="0 0 0.2" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33191 0.33 0.06" pos="0 0.08 0.46" rgba="0.354 0.332 0.349 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43191 0.09 0.2" pos="0 -0.34 0.6" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38191 0 0.52" rgba="0.29 0.272 0.287 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38191 0 0.52" rgba="0.29 0.272 0.287 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.5919 4.56 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46436 0 0.9" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46436 0 0.9" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.47936 0.01 0.9" pos="0 -0.17 0.9" rgba="0.364 0.239 0.152 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.04" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.5" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 0.95" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 1.4" rgba="0.455 0.299 0.191 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.44936 0.17 0.015" pos="0 0.01 1.78" rgba="0.455 0.299 0.191 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 4.4539 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.593" rgba="0.779 0.683 0.482 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.284" pos="-0.202 0 0.284" rgba="0.779 0.683 0.482 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.284" pos="0.202 0 0.284" rgba="0.779 0.683 0.482 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.508" rgba="0.556 0.353 0.206 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.1461 4.6 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.918 0.904 0.772 1"/>
    </body>
    <body name="Ottoman_0" pos="2.7762 2.6573 0" quat="1 0 0 0">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.352 0.454 0.334 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.414 0.535 0.392 1"/>
    </body>
    <body name="Painting_0" pos="4.2787 3.5 1.3381" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.4435 0.015 0.26447" pos="0 0.015 0.26447" rgba="0.68 0.518 0.317 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.3935 0.003 0.21447" pos="0 0.032 0.26447" rgba="0.355 0.604 0.413 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17707 0.003 0.08579" pos="-0.11805 0.036 0.31736" rgba="0.567 0.324 0.668 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11805 0.003 0.07506" pos="0.13772 0.036 0.21157" rgba="0.819 0.239 0.164 1"/>
    </body>
    <body name="Painting_1" pos="0 1.0667 1.5373" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.45142 0.015 0.2317" pos="0 0.015 0.2317" rgba="0.101 0.068 0.099 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.40142 0.003 0.1817" pos="0 0.032 0.2317" rgba="0.603 0.223 0.335 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18064 0.003 0.07268" pos="-0.12043 0.036 0.27804" rgba="0.202 0.569 0.888 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12043 0.003 0.0636" pos="0.1405 0.036 0.18536" rgba="0.616 0.282 0.724 1"/>
    </body>
    <body name="Shelf_0" pos="3.5 3.874 1.283" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.422 0.266 0.205 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 2.84 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.56 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.51 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.6 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.89 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.9831 1.0972 0.4997" quat="0.67409 1e-05 1e-05 0.73865">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.54853 0.025 0.31815" pos="0 -0.02 0.45815" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.52853 0.004 0.29815" pos="0 0.007 0.45815" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.5008 2.5391 0.5197" quat="1 6e-05 0 -0.00021">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.836 0.822 0.861 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.836 0.822 0.861 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.6391 2.5799 0.4397" quat="0.3328 0 0 0.943">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.3404 4.3596 0.6177" quat="0.68514 1e-05 1e-05 -0.72841">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.182 0.542 0.855 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.875 0.462 0.147 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.332 0.715 0.339 1"/>
    </body>
    <body name="KeyChain_0" pos="2.3129 4.6134 0.9647" quat="0.51207 1e-05 -4e-05 -0.85894">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Bowl_0" pos="2.6651 4.5524 1.4147" quat="0.99999 3e-05 -7e-05 0.00343">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.964 0.718 0.217 1"/>
    </body>
    <body name="CreditCard_0" pos="1.5729 2.3161 0.4197" quat="0.87566 0 0 -0.48293">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.958 0.74 0.222 1"/>
    </body>
    <body name="Newspaper_0" pos="0.5086 2.896 0.5197" quat="0.68162 0 0 -0.73171">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1481 0.2182 0.0055" pos="0 0 0.0055" rgba="0.903 0.904 0.807 1"/>
    </body>
    <body name="CellPhone_0" pos="1.4487 2.5796 0.4197" quat="0.9916 0 0 -0.12937">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.201 0.185 0.226 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Statue_0" pos="2.5788 4.5754 0.0547" quat="0.9999 0 0 0.01393">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.579 0.481 0.326 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.579 0.481 0.326 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.579 0.481 0.326 1"/>
    </body>
    <body name="Plate_0" pos="2.6458 4.544 0.5147" quat="0.69706 1e-05 0 0.71702">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.687 0.781 0.901 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.687 0.781 0.901 1"/>
    </body>
    <body name="Box_0" pos="1.536 2.8996 0.4197" quat="0.73 0 0 0.68345">
      <geom name="Box_0_g0" type="box" group="1" size="0.1498 0.1219 0.1028" pos="0 0 0.1028" rgba="0.712 0.585 0.351 1"/>
    </body>
    <body name="WateringCan_0" pos="0.5971 1.9925 0.5197" quat="0.60931 -1e-05 -1e-05 0.79293">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.658 0.726 0.747 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.658 0.726 0.747 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.658 0.726 0.747 1"/>
    </body>
    <body name="Cup_0" pos="0.6298 0.4513 0.5197" quat="0.40291 4e-05 -3e-05 0.91524">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.926 0.745 0.224 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Watch_0" pos="2.7629 4.6349 0.9647" quat="0.8132 0 0 0.58198">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.039 0.048 0.096 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
