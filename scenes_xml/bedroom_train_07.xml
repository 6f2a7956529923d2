<mujoco model="bedroom_train_07">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.15 0.05" material="floor" pos="2.125 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.15 0.05" material="wall" pos="2.125 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.76 0.05 1.25" material="wall" pos="4.3 0.66 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 1.87 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 1.87 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.235 2.2 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.89 0.05 1.25" material="wall" pos="4.3 3.21 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.386 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.534 0.367 0.244 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.877 0.884 0.923 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.599 0.317 0.237 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.534 0.367 0.244 1"/>
    </body>
    <body name="SideTable_0" pos="2.558 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.587" rgba="0.434 0.278 0.187 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.281" pos="-0.202 0 0.281" rgba="0.434 0.278 0.187 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.281" pos="0.202 0 0.281" rgba="0.434 0.278 0.187 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.502" rgba="0.581 0.38 0.194 1"/>
    </body>
    <body name="Desk_0" pos="0.31 1.2892 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.629 0.3 0.025" pos="0 0 0.725" rgba="0.381 0.284 0.151 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.599 0 0.35" rgba="0.381 0.284 0.151 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.599 0 0.35" rgba="0.381 0.284 0.151 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.579 0.01 0.06" pos="0 0.27 0.64" rgba="0.566 0.363 0.247 1"/>
    </body>
    <body name="Chair_0" pos="0.73 1.2892 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.667 0.487 0.32 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.667 0.487 0.32 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.667 0.487 0.32 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.667 0.487 0.32 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.667 0.487 0.32 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.667 0.487 0.32 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1 3.7265 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.96 0.881 0.744 1"/>
    </body>
    <body name="Shelf_0" pos="3.2959 4 1.2809" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.453 0.281 0.197 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.157 0 1.3708" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42633 0.015 0.30499" pos="0 0.015 0.30499" rgba="0.435 0.301 0.201 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37633 0.003 0.25499" pos="0 0.032 0.30499" rgba="0.674 0.631 0.495 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16935 0.003 0.102" pos="-0.1129 0.036 0.36599" rgba="0.884 0.22 0.177 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1129 0.003 0.08925" pos="0.13172 0.036 0.24399" rgba="0.309 0.683 0.37 1"/>
    </body>
    <body name="Window_0" pos="1.425 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.625 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.575 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.665 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.425 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.615 0.03 0.025" pos="0 0.07 0.63" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.595 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.916 0.94 0.893 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 2.52 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.4535 3.6274 0.5198" quat="0.08848 -1e-05 -8e-05 -0.99608">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.647 0.261 0.267 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.647 0.261 0.267 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.23 0.8599 0.75" quat="0.53498 -1e-05 -2e-05 0.84486">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.196 0.185 0.194 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.196 0.185 0.194 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.962 0.95 0.886 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.2428 1.1131 0.75" quat="0.61759 -7e-05 9e-05 -0.7865">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.872 0.487 0.179 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.5013 3.8358 0.612" quat="0.23707 0 0 0.97149">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.21 0.538 0.876 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pen_0" pos="0.2223 1.531 0.75" quat="0.15514 0 0 0.98789">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.069 0.228 0.689 1"/>
    </body>
    <body name="TissueBox_0" pos="0.3965 1.8102 0.75" quat="0.03651 0 0 -0.99933">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0512" pos="0 0 0.0512" rgba="0.883 0.824 0.877 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1024" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Candle_0" pos="3.5593 3.9374 1.3109" quat="0.13628 7e-05 8e-05 0.99067">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.937 0.893 0.888 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="0.3802 1.4267 0.75" quat="0.72543 0.0001 6e-05 -0.68829">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.16 0.213 0.188 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.16 0.213 0.188 1"/>
    </body>
    <body name="Cloth_0" pos="0.8136 3.6023 0.52" quat="0.54842 0 0 0.8362">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1693 0.1269 0.0071" pos="0 0 0.0071" rgba="0.634 0.33 0.263 1"/>
    </body>
    <body name="CreditCard_0" pos="0.1117 1.0918 0.75" quat="0.44551 0 0 -0.89528">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.297 0.706 0.384 1"/>
    </body>
    <body name="KeyChain_0" pos="0.124 1.8251 0.75" quat="0.60424 -1e-05 -6e-05 0.7968">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="3.329 3.9606 1.3109" quat="0.7071 0 0 -0.70712">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.093 0.056 0.099 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.1223 3.6766 0.52" quat="0.88101 -0.0001 5e-05 -0.47309">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.817 0.163 0.233 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
