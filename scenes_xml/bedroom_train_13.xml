<mujoco model="bedroom_train_13">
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
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 1.9 0.05" material="floor" pos="2.375 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 1.9 0.05" material="wall" pos="2.375 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.88 0.05 1.25" material="wall" pos="0.78 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.11 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.11 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.44 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.145 0.05 1.25" material="wall" pos="3.705 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="4.8 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.05 0.05 1.25" material="wall" pos="3.8 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="2.8 2.925 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.0601 2.46 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.814 0.67 0.483 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.868 0.85 0.965 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.308 0.34 0.322 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.814 0.67 0.483 1"/>
    </body>
    <body name="SideTable_0" pos="2.2421 3.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.242 0.225 0.025" pos="0 0 0.595" rgba="0.4 0.242 0.2 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.285" pos="-0.212 0 0.285" rgba="0.4 0.242 0.2 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.285" pos="0.212 0 0.285" rgba="0.4 0.242 0.2 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.192 0.01 0.06" pos="0 0.195 0.51" rgba="0.412 0.281 0.142 1"/>
    </body>
    <body name="Desk_0" pos="0.31 0.756 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.574 0.3 0.025" pos="0 0 0.725" rgba="0.663 0.49 0.34 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.544 0 0.35" rgba="0.663 0.49 0.34 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.544 0 0.35" rgba="0.663 0.49 0.34 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.524 0.01 0.06" pos="0 0.27 0.64" rgba="0.693 0.532 0.342 1"/>
    </body>
    <body name="Chair_0" pos="0.73 0.756 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.57 0.373 0.182 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.57 0.373 0.182 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.57 0.373 0.182 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.57 0.373 0.182 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.57 0.373 0.182 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.57 0.373 0.182 1"/>
    </body>
    <body name="GarbageCan_0" pos="2.9152 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.307 0.479 0.603 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="4.75 1.4617 1.1766" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.37971" pos="0 0.012 0.37971" rgba="0.911 0.894 0.907 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.34971" pos="0 0.026 0.37971" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="3.775 2.25 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.375 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.325 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.415 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.775 2.25 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.365 0.03 0.025" pos="0 0.07 0.63" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.345 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.592 0.598 0.622 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.76 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.572 3.155 0.5197" quat="0.0283 -6e-05 8e-05 0.9996">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.358 0.359 0.369 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.358 0.359 0.369 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.2442 3.2989 0.6197" quat="0.44566 0 0 0.8952">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.811 0.661 0.38 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.811 0.661 0.38 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.911 0.917 0.792 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.4977 0.3962 0.7497" quat="0.22551 -1e-05 6e-05 -0.97424">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.264 0.684 0.362 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.3318 1.1686 0.7497" quat="0.06904 0 0 -0.99761">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.912 0.766 0.165 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Cloth_0" pos="1.5461 3.0922 0.5197" quat="0.93752 0 0 -0.34794">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1502 0.1324 0.004" pos="0 0 0.004" rgba="0.402 0.537 0.403 1"/>
    </body>
    <body name="Candle_0" pos="0.9701 3.2515 0.5197" quat="0.76978 -5e-05 0 -0.6383">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.923 0.905 0.848 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="0.3408 0.613 0.7497" quat="0.21772 0.00011 0 -0.97601">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.174 0.515 0.845 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.174 0.515 0.845 1"/>
    </body>
    <body name="KeyChain_0" pos="1.1908 3.1627 0.5197" quat="0.97912 -3e-05 -2e-05 0.20328">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.2907 0.9307 0.7497" quat="0.18071 0 0 0.98354">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Watch_0" pos="0.1459 0.3967 0.7497" quat="0.00073 0 0 -1">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.411 0.319 0.16 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
