<mujoco model="bedroom_train_16">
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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.35 0.05 1.25" material="wall" pos="1.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.05 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.05 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.38 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.425 0.05 1.25" material="wall" pos="3.925 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.9006 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.641 0.526 0.311 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.866 0.855 0.946 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.432 0.522 0.388 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.641 0.526 0.311 1"/>
    </body>
    <body name="SideTable_0" pos="1.9716 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.614" rgba="0.667 0.509 0.309 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2945" pos="-0.201 0 0.2945" rgba="0.667 0.509 0.309 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2945" pos="0.201 0 0.2945" rgba="0.667 0.509 0.309 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.529" rgba="0.752 0.637 0.493 1"/>
    </body>
    <body name="Desk_0" pos="3.94 1.6314 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.548 0.3 0.025" pos="0 0 0.725" rgba="0.518 0.373 0.211 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.518 0 0.35" rgba="0.518 0.373 0.211 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.518 0 0.35" rgba="0.518 0.373 0.211 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.498 0.01 0.06" pos="0 0.27 0.64" rgba="0.799 0.647 0.477 1"/>
    </body>
    <body name="Chair_0" pos="3.52 1.6314 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.406 0.305 0.153 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.406 0.305 0.153 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.406 0.305 0.153 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.406 0.305 0.153 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.406 0.305 0.153 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.406 0.305 0.153 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.9258 3.51 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.526 0.555 0.612 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.5047 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.886 0.875 0.801 1"/>
    </body>
    <body name="Shelf_0" pos="1.1632 3.75 1.3699" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.68 0.534 0.329 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0 0.7806 1.0191" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.31989" pos="0 0.012 0.31989" rgba="0.702 0.674 0.755 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.28989" pos="0 0.026 0.31989" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 2.015 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.695 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.645 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.735 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.015 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.685 0.03 0.025" pos="0 0.07 0.63" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.943 0.918 0.913 1"/>
    </body>
    <body name="Window_1" pos="2.34 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.39 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.34 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.43 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.34 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.38 0.03 0.025" pos="0 0.07 0.63" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.836 0.788 0.719 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.7 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.8699 3.3955 0.5199" quat="0.04799 0.00443 -0.00355 -0.99883">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.967 0.894 0.906 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.967 0.894 0.906 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.9417 1.7587 0.75" quat="0.45424 -2e-05 -2e-05 -0.89088">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.154 0.188 0.168 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.154 0.188 0.168 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.287 0.417 0.374 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.9196 2.0215 0.75" quat="0.02437 0 -0.00011 0.9997">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.812 0.223 0.198 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.954 3.4723 0.639" quat="0.93206 0 0 -0.3623">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.278 0.66 0.346 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.4327 3.3581 0.52" quat="0.63832 -0.00027 0.00023 0.76977">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CellPhone_0" pos="0.3942 3.2841 0.52" quat="0.42083 0 0 -0.90714">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.078 0.06 0.073 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Pen_0" pos="3.8304 1.3189 0.75" quat="0.97425 0 0 -0.22548">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.795 0.09 0.106 1"/>
    </body>
    <body name="BasketBall_0" pos="4.0683 1.4602 0.7498" quat="0.08426 0 0 0.99644">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Mug_0" pos="0.2776 3.5397 0.52" quat="0.94924 -9e-05 0.00011 0.31456">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.187 0.199 0.221 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.187 0.199 0.221 1"/>
    </body>
    <body name="Candle_0" pos="1.3523 3.7134 1.3999" quat="0.79645 -2e-05 -7e-05 -0.6047">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.911 0.833 0.497 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
  </worldbody>
</mujoco>
