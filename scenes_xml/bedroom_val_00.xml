<mujoco model="bedroom_val_00">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 0.9 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.1 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.65 0.05" material="floor" pos="2.25 1.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.65 0.05" material="wall" pos="2.25 1.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.55 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.385 0.05 1.25" material="wall" pos="4.215 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.38 3.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.38 3.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.05 2.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.515 0.05 1.25" material="wall" pos="1.415 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.6 0.05 1.25" material="wall" pos="-0.05 1.5 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.6888 1.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.676 0.517 0.341 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.944 0.941 0.896 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.296 0.403 0.568 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.676 0.517 0.341 1"/>
    </body>
    <body name="SideTable_0" pos="0.6168 2.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.581" rgba="0.778 0.63 0.502 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.278" pos="-0.202 0 0.278" rgba="0.778 0.63 0.502 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.278" pos="0.202 0 0.278" rgba="0.778 0.63 0.502 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.496" rgba="0.587 0.369 0.231 1"/>
    </body>
    <body name="Desk_0" pos="0.31 1.3398 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.552 0.3 0.025" pos="0 0 0.725" rgba="0.443 0.254 0.14 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.522 0 0.35" rgba="0.443 0.254 0.14 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.522 0 0.35" rgba="0.443 0.254 0.14 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.502 0.01 0.06" pos="0 0.27 0.64" rgba="0.54 0.347 0.224 1"/>
    </body>
    <body name="Mirror_0" pos="0.91 0 1.0121" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.32874" pos="0 0.012 0.32874" rgba="0.922 0.951 0.885 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.29874" pos="0 0.026 0.32874" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 1.11 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.42 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.37 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.46 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.11 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.41 0.03 0.025" pos="0 0.07 0.63" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.39 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.867 0.796 0.698 1"/>
    </body>
    <body name="Window_1" pos="4.5 1.88 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.65 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.6 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.69 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="4.5 1.88 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.64 0.03 0.025" pos="0 0.07 0.63" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.83 0.809 0.713 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.73 3 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.4158 2.6032 0.5197" quat="0.03823 5e-05 -8e-05 -0.99927">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.475 0.546 0.354 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.475 0.546 0.354 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.3063 1.6258 0.7497" quat="0.51087 0 0 0.85966">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.185 0.158 0.229 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.185 0.158 0.229 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.985 0.884 0.75 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.158 1.2141 0.7497" quat="0.6476 -4e-05 -5e-05 0.76198">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.638 0.288 0.715 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.3455 1.4043 0.7497" quat="0.57649 0 0 0.8171">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.816 0.2 0.164 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.1014 1.7368 0.7497" quat="0.70641 0 0 0.7078">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mug_0" pos="1.9476 2.4577 0.5197" quat="0.99568 -3e-05 6e-05 -0.09287">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.967 0.736 0.22 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.967 0.736 0.22 1"/>
    </body>
    <body name="Candle_0" pos="2.0223 2.5625 0.5197" quat="0.75909 0 6e-05 0.65098">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.931 0.89 0.854 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Bowl_0" pos="2.0818 2.7637 0.5197" quat="0.16253 7e-05 2e-05 0.9867">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.835 0.178 0.21 1"/>
    </body>
    <body name="Pen_0" pos="0.4444 1.0496 0.7497" quat="0.96249 0 0 0.27133">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.079 0.08 0.043 1"/>
    </body>
    <body name="BasketBall_0" pos="0.6156 2.7805 0.6057" quat="0.91896 0 0 -0.39435">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
