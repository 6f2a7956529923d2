<mujoco model="living_room_train_05">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.4 0.05" material="floor" pos="2.75 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.4 0.05" material="wall" pos="2.75 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.46 0.05 1.25" material="wall" pos="0.36 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.27 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.27 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.6 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.94 0.05 1.25" material="wall" pos="3.66 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="5.55 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.0602 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.99971 0.43 0.2" pos="0 0 0.2" rgba="0.451 0.356 0.48 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.89971 0.33 0.06" pos="0 0.08 0.46" rgba="0.549 0.434 0.586 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.99971 0.09 0.2" pos="0 -0.34 0.6" rgba="0.451 0.356 0.48 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.94971 0 0.52" rgba="0.451 0.356 0.48 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.94971 0 0.52" rgba="0.451 0.356 0.48 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.0602 1.595 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.486 0.275 0.025" pos="0 0 0.395" rgba="0.524 0.351 0.259 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.426 -0.215 0.185" rgba="0.524 0.351 0.259 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.426 0.215 0.185" rgba="0.524 0.351 0.259 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.426 -0.215 0.185" rgba="0.524 0.351 0.259 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.426 0.215 0.185" rgba="0.524 0.351 0.259 1"/>
    </body>
    <body name="TVStand_0" pos="2.2183 4.27 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.61719 0.22 0.25" pos="0 0 0.25" rgba="0.409 0.275 0.164 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.58719 0.006 0.105" pos="0 0.223 0.125" rgba="0.408 0.307 0.16 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.58719 0.006 0.105" pos="0 0.223 0.375" rgba="0.408 0.307 0.16 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 2.364 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4501 0.43 0.2" pos="0 0 0.2" rgba="0.256 0.332 0.446 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3501 0.33 0.06" pos="0 0.08 0.46" rgba="0.312 0.405 0.544 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4501 0.09 0.2" pos="0 -0.34 0.6" rgba="0.256 0.332 0.446 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.4001 0 0.52" rgba="0.256 0.332 0.446 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.4001 0 0.52" rgba="0.256 0.332 0.446 1"/>
    </body>
    <body name="GarbageCan_0" pos="5.33 3.6555 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.192 0.188 0.19 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4.7192 4.5 1.4924" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42001 0.015 0.28222" pos="0 0.015 0.28222" rgba="0.769 0.664 0.468 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37001 0.003 0.23222" pos="0 0.032 0.28222" rgba="0.258 0.25 0.306 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16651 0.003 0.09289" pos="-0.111 0.036 0.33866" rgba="0.264 0.702 0.386 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.111 0.003 0.08128" pos="0.1295 0.036 0.22578" rgba="0.878 0.223 0.187 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.915 1.5059" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.41 0.305 0.183 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.14 4.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.62 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.57 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.66 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="5.5 2.625 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.575 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.525 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.615 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.92 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.1653 4.2861 0.5" quat="0.00678 0 -3e-05 -0.99998">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.42965 0.025 0.2492" pos="0 -0.02 0.3892" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.40965 0.004 0.2292" pos="0 0.007 0.3892" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.1854 0.5124 0.52" quat="0.4065 4e-05 -9e-05 -0.91365">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.672 0.702 0.761 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.672 0.702 0.761 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="4.5839 0.4029 0.52" quat="0.84108 0 0 -0.54092">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.1891 1.4409 0.42" quat="0.08056 -2e-05 1e-05 0.99675">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.202 0.525 0.816 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.919 0.465 0.177 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.201 0.59 0.888 1"/>
    </body>
    <body name="CellPhone_0" pos="0.0783 2.912 1.5359" quat="0.05068 0.0001 -1e-05 -0.99872">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.077 0.074 0.083 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Plate_0" pos="3.851 1.6587 0.42" quat="0.49677 0 0 -0.86788">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.691 0.817 0.887 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.691 0.817 0.887 1"/>
    </body>
    <body name="Box_0" pos="0.4515 2.2778 0.52" quat="0.84239 0 0 0.53886">
      <geom name="Box_0_g0" type="box" group="1" size="0.1608 0.1135 0.0794" pos="0 0 0.0794" rgba="0.79 0.678 0.466 1"/>
    </body>
    <body name="Statue_0" pos="4.7685 0.6972 0.52" quat="0.52372 0 0 -0.85189">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.276 0.326 0.304 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.276 0.326 0.304 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.276 0.326 0.304 1"/>
    </body>
    <body name="TissueBox_0" pos="4.564 0.6096 0.52" quat="0.55989 0 0 0.82856">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0544" pos="0 0 0.0544" rgba="0.878 0.776 0.814 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1088" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Watch_0" pos="0.0476 3.1524 1.5359" quat="0.06477 -1e-05 0 -0.9979">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.709 0.713 0.76 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="3.7662 0.5846 0.52" quat="0.12389 -0.00011 -7e-05 -0.9923">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.819 0.187 0.19 1"/>
    </body>
    <body name="Cup_0" pos="4.1849 1.8032 0.42" quat="0.70035 0 0 0.7138">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.304 0.671 0.35 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Book_0" pos="3.4072 0.4556 0.52" quat="0.26187 -1e-05 0 0.9651">
      <geom name="Book_0_g0" type="box" group="1" size="0.0764 0.1215 0.013" pos="0 0 0.013" rgba="0.876 0.501 0.161 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1165 0.01" pos="0.0769 0 0.013" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Vase_1" pos="0.4178 2.5661 0.52" quat="0.72089 2e-05 2e-05 -0.69305">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.33 0.465 0.623 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.236 0.537 0.831 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.926 0.462 0.152 1"/>
    </body>
  </worldbody>
</mujoco>
