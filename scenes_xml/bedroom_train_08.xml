<mujoco model="bedroom_train_08">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.9 0.05" material="floor" pos="2.25 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.9 0.05" material="wall" pos="2.25 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="4.55 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.945 0.05 1.25" material="wall" pos="3.655 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.26 3.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.26 3.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.93 3.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.955 0.05 1.25" material="wall" pos="0.855 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.3593 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.779 0.689 0.512 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.821 0.896 0.959 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.364 0.364 0.586 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.779 0.689 0.512 1"/>
    </body>
    <body name="SideTable_0" pos="2.1573 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.618" rgba="0.679 0.535 0.315 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2965" pos="-0.232 0 0.2965" rgba="0.679 0.535 0.315 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2965" pos="0.232 0 0.2965" rgba="0.679 0.535 0.315 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.533" rgba="0.579 0.388 0.259 1"/>
    </body>
    <body name="Desk_0" pos="4.19 2.7577 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.631 0.3 0.025" pos="0 0 0.725" rgba="0.544 0.412 0.194 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.601 0 0.35" rgba="0.544 0.412 0.194 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.601 0 0.35" rgba="0.544 0.412 0.194 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.581 0.01 0.06" pos="0 0.27 0.64" rgba="0.759 0.689 0.537 1"/>
    </body>
    <body name="Chair_0" pos="3.77 2.7577 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.641 0.496 0.352 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.641 0.496 0.352 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.641 0.496 0.352 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.641 0.496 0.352 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.641 0.496 0.352 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.641 0.496 0.352 1"/>
    </body>
    <body name="Dresser_0" pos="1.0141 3.24 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.58512 0.25 0.46181" pos="0 0 0.46181" rgba="0.417 0.291 0.193 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.55512 0.006 0.13394" pos="0 0.253 0.15394" rgba="0.414 0.275 0.139 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.55512 0.006 0.13394" pos="0 0.253 0.46181" rgba="0.414 0.275 0.139 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.55512 0.006 0.13394" pos="0 0.253 0.76969" rgba="0.414 0.275 0.139 1"/>
    </body>
    <body name="Shelf_0" pos="1.184 0 1.3135" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.788 0.651 0.533 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.855 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.855 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.395 0.03 0.025" pos="0 0.07 0.63" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.617 0.585 0.638 1"/>
    </body>
    <body name="Window_1" pos="4.5 2.42 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.6 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.55 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.64 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="4.5 2.42 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.59 0.03 0.025" pos="0 0.07 0.63" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.929 0.914 0.897 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.61 3.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.5369 0.3428 0.5198" quat="0.99962 -2e-05 9e-05 0.02743">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.914 0.961 0.925 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.914 0.961 0.925 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.2005 0.3054 0.643" quat="0.34586 0 4e-05 -0.93829">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.197 0.19 0.183 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.197 0.19 0.183 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.902 0.968 0.929 1"/>
    </body>
    <body name="AlarmClock_0" pos="4.3208 2.3881 0.75" quat="0.11855 -1e-05 -0.00011 0.99295">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.916 0.729 0.18 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.1763 2.7341 0.75" quat="0.25795 0 0 0.96616">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.217 0.157 0.221 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="3.0093 0.4678 0.52" quat="0.98509 0 1e-05 0.17203">
      <geom name="Book_0_g0" type="box" group="1" size="0.084 0.1006 0.0168" pos="0 0 0.0168" rgba="0.607 0.296 0.249 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0956 0.0138" pos="0.0845 0 0.0168" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.1575 3.1839 0.9236" quat="0.08576 0.00035 5e-05 -0.99632">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pencil_0" pos="2.9224 0.2873 0.52" quat="0.0142 0 0 -0.9999">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.936 0.822 0.224 1"/>
    </body>
    <body name="BasketBall_0" pos="0.6875 3.2253 0.9235" quat="0.97217 0 0 0.23429">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="TissueBox_0" pos="4.0798 2.2821 0.75" quat="0.96949 0 0 -0.24512">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0589" pos="0 0 0.0589" rgba="0.592 0.732 0.871 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1178" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="2.7025 0.3896 0.52" quat="0.96133 0 3e-05 0.27541">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.963 0.926 0.915 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.592 0.305 0.67 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.593 0.302 0.689 1"/>
    </body>
    <body name="Box_0" pos="4.0212 0.3771 0.52" quat="0.60926 0 0 -0.79297">
      <geom name="Box_0_g0" type="box" group="1" size="0.1707 0.083 0.0682" pos="0 0 0.0682" rgba="0.718 0.576 0.369 1"/>
    </body>
    <body name="KeyChain_0" pos="1.3489 0.0504 1.3435" quat="0.99703 7e-05 -3e-05 -0.077">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Watch_0" pos="4.3889 2.548 0.75" quat="0.05378 0 0 0.99855">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.097 0.045 0.097 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="AlarmClock_1" pos="4.1673 3.0629 0.75" quat="0.18366 -2e-05 0.00011 -0.98299">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.621 0.268 0.734 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
