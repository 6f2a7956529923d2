<mujoco model="bedroom_train_04">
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
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 1.775 0.05" material="floor" pos="1.75 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 1.775 0.05" material="wall" pos="1.75 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.78 0.05 1.25" material="wall" pos="3.55 0.68 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.55 1.91 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.53 1.91 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.485 2.24 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.495 0.05 1.25" material="wall" pos="3.55 2.855 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.7243 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.798 0.675 0.468 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.839 0.866 0.976 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.324 0.427 0.616 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.798 0.675 0.468 1"/>
    </body>
    <body name="SideTable_0" pos="1.7023 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.238 0.225 0.025" pos="0 0 0.589" rgba="0.805 0.643 0.479 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.282" pos="-0.208 0 0.282" rgba="0.805 0.643 0.479 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.282" pos="0.208 0 0.282" rgba="0.805 0.643 0.479 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.188 0.01 0.06" pos="0 0.195 0.504" rgba="0.41 0.3 0.2 1"/>
    </body>
    <body name="Desk_0" pos="2.5248 2.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.541 0.3 0.025" pos="0 0 0.725" rgba="0.802 0.661 0.502 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.511 0 0.35" rgba="0.802 0.661 0.502 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.511 0 0.35" rgba="0.802 0.661 0.502 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.491 0.01 0.06" pos="0 0.27 0.64" rgba="0.749 0.684 0.478 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.4135 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.895 0.893 0.884 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 2.8019 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.333 0.458 0.592 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0.9327 3.25 1.2818" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.458 0.275 0.143 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.045 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.435 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.385 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.475 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.045 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.425 0.03 0.025" pos="0 0.07 0.63" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.405 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.86 0.82 0.693 1"/>
    </body>
    <body name="Window_1" pos="2.6 3.25 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.45 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.4 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.49 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.6 3.25 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.44 0.03 0.025" pos="0 0.07 0.63" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.42 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.602 0.616 0.626 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.5 2.56 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.7906 0.3538 0.5198" quat="0.99799 6e-05 0.00016 -0.06338">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.972 0.934 0.945 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.972 0.934 0.945 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.7015 2.8251 0.75" quat="0.62344 -3e-05 1e-05 -0.78187">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.703 0.695 0.75 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.703 0.695 0.75 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.909 0.92 0.908 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.1061 3.1182 0.75" quat="0.21107 -2e-05 0.00011 -0.97747">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.335 0.733 0.379 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.6748 0.2907 0.614" quat="0.9932 0 0 0.11638">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.202 0.202 0.179 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BasketBall_0" pos="2.4131 2.8503 0.7498" quat="0.04829 0 0 0.99883">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Candle_0" pos="0.373 0.2476 0.52" quat="0.18065 5e-05 -4e-05 0.98355">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.811 0.166 0.164 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Bowl_0" pos="0.2582 0.4411 0.52" quat="0.99382 7e-05 -0.00011 0.11101">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.31 0.734 0.373 1"/>
    </body>
    <body name="Pen_0" pos="2.5746 3.0857 0.75" quat="0.80187 0 0 0.59749">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.09 0.16 0.733 1"/>
    </body>
    <body name="KeyChain_0" pos="0.1821 0.1545 0.52" quat="0.61736 -1e-05 -6e-05 0.78668">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="2.7476 3.0725 0.75" quat="0.67468 0 0 0.73811">
      <geom name="Book_0_g0" type="box" group="1" size="0.0875 0.1214 0.0135" pos="0 0 0.0135" rgba="0.404 0.526 0.414 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1164 0.0105" pos="0.088 0 0.0135" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Watch_0" pos="0.5265 3.1527 1.3118" quat="0.6722 0 0 0.74037">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.055 0.038 0.112 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="DeskLamp_1" pos="2.146 2.795 0.75" quat="0.99212 0 0 0.12533">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.661 0.704 0.756 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.661 0.704 0.756 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.289 0.424 0.414 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.9046 2.7544 0.75" quat="0.99288 -0.00011 1e-05 -0.11913">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.317 0.705 0.39 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
