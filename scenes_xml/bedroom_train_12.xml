<mujoco model="bedroom_train_12">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.4 0.05" material="floor" pos="2.125 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.4 0.05" material="wall" pos="2.125 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.3 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.695 0.05 1.25" material="wall" pos="3.655 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.51 4.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.51 4.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.18 4.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.08 0.05 1.25" material="wall" pos="0.98 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 1.92 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.789 0.654 0.503 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.949 0.89 0.882 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.684 0.698 0.569 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.789 0.654 0.503 1"/>
    </body>
    <body name="SideTable_0" pos="4.015 0.845 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.235 0.225 0.025" pos="0 0 0.55" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2625" pos="-0.205 0 0.2625" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2625" pos="0.205 0 0.2625" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.185 0.01 0.06" pos="0 0.195 0.465" rgba="0.742 0.66 0.523 1"/>
    </body>
    <body name="SideTable_1" pos="4.015 3.033 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.273 0.225 0.025" pos="0 0 0.54" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.243 0 0.2575" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.243 0 0.2575" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.223 0.01 0.06" pos="0 0.195 0.455" rgba="0.557 0.391 0.234 1"/>
    </body>
    <body name="Desk_0" pos="2.4109 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.632 0.3 0.025" pos="0 0 0.725" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.602 0 0.35" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.602 0 0.35" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.582 0.01 0.06" pos="0 0.27 0.64" rgba="0.79 0.639 0.477 1"/>
    </body>
    <body name="Chair_0" pos="2.4109 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.511 0.387 0.197 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.511 0.387 0.197 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.511 0.387 0.197 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.511 0.387 0.197 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.511 0.387 0.197 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.511 0.387 0.197 1"/>
    </body>
    <body name="Dresser_0" pos="1.0331 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.57745 0.25 0.40317" pos="0 0 0.40317" rgba="0.814 0.647 0.474 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.13439" rgba="0.403 0.307 0.132 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.40317" rgba="0.403 0.307 0.132 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.67195" rgba="0.403 0.307 0.132 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.1046 4.26 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.904 0.864 0.861 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="1.7687 4.33 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.154 0.208 0.196 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="1.4183 4.5 1.4334" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.437 0.303 0.208 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 1.9374 1.4846" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39596 0.015 0.26838" pos="0 0.015 0.26838" rgba="0.781 0.7 0.418 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34596 0.003 0.21838" pos="0 0.032 0.26838" rgba="0.326 0.289 0.308 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15568 0.003 0.08735" pos="-0.10379 0.036 0.32206" rgba="0.968 0.726 0.168 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10379 0.003 0.07643" pos="0.12108 0.036 0.21471" rgba="0.919 0.722 0.213 1"/>
    </body>
    <body name="Window_0" pos="2.455 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.495 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.445 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.535 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.455 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.485 0.03 0.025" pos="0 0.07 0.63" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.922 0.932 0.895 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.86 4.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8777 1.8608 0.5198" quat="0.63544 7e-05 3e-05 0.77215">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.899 0.939 0.927 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.899 0.939 0.927 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.314 0.3127 0.75" quat="0.90054 0 0 0.43477">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.209 0.174 0.201 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.209 0.174 0.201 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.299 0.431 0.406 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.8972 3.0693 0.565" quat="0.5502 -6e-05 9e-05 -0.83503">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.636 0.266 0.706 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.9243 0.7431 0.575" quat="0.8802 0 0 0.4746">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.851 0.235 0.22 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="CreditCard_0" pos="3.926 2.4804 0.52" quat="0.43048 0 0 0.9026">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.867 0.162 0.205 1"/>
    </body>
    <body name="Box_0" pos="1.12 0.2741 0.8063" quat="0.79851 0 0 0.60198">
      <geom name="Box_0_g0" type="box" group="1" size="0.15 0.1076 0.1131" pos="0 0 0.1131" rgba="0.73 0.587 0.353 1"/>
    </body>
    <body name="Pen_0" pos="0.5217 0.3155 0.8063" quat="0.55567 0 0 0.83141">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.789 0.114 0.091 1"/>
    </body>
    <body name="Mug_0" pos="4.0337 1.376 0.52" quat="0.99435 -8e-05 0.00014 0.10613">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.936 0.742 0.2 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.936 0.742 0.2 1"/>
    </body>
    <body name="BasketBall_0" pos="2.0448 0.277 0.7498" quat="0.66253 0 0 0.74904">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Book_0" pos="0.7454 0.2309 0.8063" quat="0.99215 0 1e-05 0.12509">
      <geom name="Book_0_g0" type="box" group="1" size="0.0972 0.1158 0.0217" pos="0 0 0.0217" rgba="0.579 0.332 0.715 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1108 0.0187" pos="0.0977 0 0.0217" rgba="0.95 0.93 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
