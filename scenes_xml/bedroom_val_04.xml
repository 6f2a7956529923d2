<mujoco model="bedroom_val_04">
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
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.495 0.05 1.25" material="wall" pos="3.8 0.395 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.8 1.34 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.78 1.34 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.735 1.67 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.405 0.05 1.25" material="wall" pos="3.8 2.195 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.05 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="2.3 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.225 0.05 1.25" material="wall" pos="1.125 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 3.19 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.81 0.668 0.484 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.835 0.872 0.924 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.731 0.682 0.575 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.81 0.668 0.484 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 2.121 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.229 0.225 0.025" pos="0 0 0.546" rgba="0.397 0.317 0.154 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2605" pos="-0.199 0 0.2605" rgba="0.397 0.317 0.154 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2605" pos="0.199 0 0.2605" rgba="0.397 0.317 0.154 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.179 0.01 0.06" pos="0 0.195 0.461" rgba="0.562 0.417 0.257 1"/>
    </body>
    <body name="Desk_0" pos="3.0766 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.557 0.3 0.025" pos="0 0 0.725" rgba="0.645 0.528 0.353 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.527 0 0.35" rgba="0.645 0.528 0.353 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.527 0 0.35" rgba="0.645 0.528 0.353 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.507 0.01 0.06" pos="0 0.27 0.64" rgba="0.764 0.671 0.519 1"/>
    </body>
    <body name="Dresser_0" pos="3.1019 2.24 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.55609 0.25 0.42297" pos="0 0 0.42297" rgba="0.63 0.529 0.363 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.52609 0.006 0.12099" pos="0 0.253 0.14099" rgba="0.697 0.475 0.352 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.52609 0.006 0.12099" pos="0 0.253 0.42297" rgba="0.697 0.475 0.352 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.52609 0.006 0.12099" pos="0 0.253 0.70494" rgba="0.697 0.475 0.352 1"/>
    </body>
    <body name="FloorLamp_0" pos="2.0858 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.989 0.876 0.766 1"/>
    </body>
    <body name="Mirror_0" pos="2.25 3.2421 1.2032" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.3058" pos="0 0.012 0.3058" rgba="0.698 0.68 0.697 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.2758" pos="0 0.026 0.3058" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0.975 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.465 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.415 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.505 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0.975 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.455 0.03 0.025" pos="0 0.07 0.63" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.435 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.938 0.945 0.909 1"/>
    </body>
    <body name="Window_1" pos="1.21 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.57 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.52 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.61 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.21 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.56 0.03 0.025" pos="0 0.07 0.63" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.604 0.619 0.611 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.75 1.99 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3536 2.9422 0.5197" quat="0.66141 0.00037 0 -0.75003">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.58 0.488 0.622 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.58 0.488 0.622 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.7458 0.3874 0.7497" quat="0.82155 1e-05 -1e-05 -0.57013">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.151 0.186 0.229 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.151 0.186 0.229 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.945 0.918 0.879 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.2902 2.1717 0.5707" quat="0.98709 -6e-05 1e-05 -0.16015">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.888 0.174 0.22 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.2131 0.2603 0.7497" quat="0.90869 0 0 -0.41746">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.623 0.291 0.692 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Cloth_0" pos="3.2969 2.3033 0.8457" quat="0.07332 0 0 0.99731">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1354 0.1082 0.0045" pos="0 0 0.0045" rgba="0.32 0.346 0.334 1"/>
    </body>
    <body name="TissueBox_0" pos="2.8619 2.3232 0.8457" quat="0.87829 0 0 -0.47813">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0575" pos="0 0 0.0575" rgba="0.934 0.762 0.822 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.115" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="BaseballBat_0" pos="3.1835 0.1041 0.7497" quat="0.00829 -3e-05 0 -0.99997">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.581 0.362 0.187 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.581 0.362 0.187 1"/>
    </body>
    <body name="TennisRacket_0" pos="0.3656 3.6528 0.5197" quat="0.94466 -7e-05 0.00019 0.32806">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="KeyChain_0" pos="0.1627 2.0096 0.5707" quat="0.04802 -1e-05 -1e-05 -0.99885">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Mug_0" pos="3.5335 2.2375 0.8457" quat="0.76375 2e-05 4e-05 -0.64552">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.869 0.475 0.123 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.869 0.475 0.123 1"/>
    </body>
    <body name="Bowl_0" pos="2.986 0.3877 0.7497" quat="0.71226 7e-05 -3e-05 0.70192">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.587 0.26 0.726 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.5298 0.5141 0.7497" quat="0.76163 -5e-05 4e-05 -0.64801">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.938 0.78 0.164 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
