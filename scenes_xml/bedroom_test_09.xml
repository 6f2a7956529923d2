<mujoco model="bedroom_test_09">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.1 0.05 1.25" material="wall" pos="3.8 1 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.8 2.55 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.78 2.55 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.735 2.88 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.55 0.05 1.25" material="wall" pos="3.8 3.55 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.3285 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.791 0.684 0.502 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.891 0.917 0.905 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.478 0.492 0.41 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.791 0.684 0.502 1"/>
    </body>
    <body name="SideTable_0" pos="2.4965 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.228 0.225 0.025" pos="0 0 0.591" rgba="0.555 0.376 0.209 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.283" pos="-0.198 0 0.283" rgba="0.555 0.376 0.209 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.283" pos="0.198 0 0.283" rgba="0.555 0.376 0.209 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.178 0.01 0.06" pos="0 0.195 0.506" rgba="0.436 0.294 0.2 1"/>
    </body>
    <body name="Desk_0" pos="2.6645 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.577 0.3 0.025" pos="0 0 0.725" rgba="0.522 0.348 0.201 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.547 0 0.35" rgba="0.522 0.348 0.201 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.547 0 0.35" rgba="0.522 0.348 0.201 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.527 0.01 0.06" pos="0 0.27 0.64" rgba="0.636 0.522 0.354 1"/>
    </body>
    <body name="Chair_0" pos="2.6645 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.75 0.685 0.537 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.75 0.685 0.537 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.75 0.685 0.537 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.75 0.685 0.537 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.75 0.685 0.537 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.75 0.685 0.537 1"/>
    </body>
    <body name="Dresser_0" pos="1.2953 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.64465 0.25 0.4473" pos="0 0 0.4473" rgba="0.759 0.628 0.489 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.61465 0.006 0.1291" pos="0 0.253 0.1491" rgba="0.814 0.64 0.503 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.61465 0.006 0.1291" pos="0 0.253 0.4473" rgba="0.814 0.64 0.503 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.61465 0.006 0.1291" pos="0 0.253 0.7455" rgba="0.814 0.64 0.503 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 1.8054 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.934 0.924 0.929 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.6022 1.3447" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.812 0.652 0.468 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.12 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.39 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.34 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.43 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.12 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.38 0.03 0.025" pos="0 0.07 0.63" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.36 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.584 0.612 0.601 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.75 3.2 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.4141 3.6248 0.5198" quat="0.0924 1e-05 -6e-05 0.99572">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.352 0.391 0.531 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.352 0.391 0.531 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.4773 3.8333 0.616" quat="0.50608 -4e-05 -1e-05 0.86249">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.191 0.172 0.212 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.191 0.172 0.212 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.92 0.961 0.898 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.0918 0.4642 0.75" quat="0.98389 -0.00011 -2e-05 0.17878">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.187 0.213 0.214 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.0056 3.6281 0.52" quat="0.72417 0 0 0.68963">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.214 0.582 0.849 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pen_0" pos="0.0303 2.7394 1.3747" quat="0.82567 0 0 -0.56415">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.132 0.163 0.662 1"/>
    </body>
    <body name="Book_0" pos="0.7663 3.7666 0.52" quat="0.63164 0 0 -0.77526">
      <geom name="Book_0_g0" type="box" group="1" size="0.0965 0.105 0.024" pos="0 0 0.024" rgba="0.716 0.66 0.518 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1 0.021" pos="0.097 0 0.024" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.0679 0.2732 0.8295" quat="0.66067 0.49568 0.51106 -0.23799">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.905 0.916 0.904 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.905 0.916 0.904 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.905 0.916 0.904 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.905 0.916 0.904 1"/>
    </body>
    <body name="CreditCard_0" pos="0.882 0.1949 0.8946" quat="0.83114 0 0 -0.55606">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.814 0.223 0.179 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.204 0.2934 0.8946" quat="0.99492 4e-05 0.00035 -0.10065">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="1.6132 0.3082 0.8946" quat="0.79138 0 0 -0.61132">
      <geom name="Box_0_g0" type="box" group="1" size="0.139 0.0893 0.0721" pos="0 0 0.0721" rgba="0.757 0.524 0.413 1"/>
    </body>
    <body name="Pencil_0" pos="2.6922 0.3873 0.75" quat="0.40173 0 0 0.91576">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.918 0.826 0.197 1"/>
    </body>
    <body name="DeskLamp_1" pos="0.8748 3.5059 0.52" quat="0.85822 -3e-05 0 -0.51328">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.172 0.19 0.19 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.172 0.19 0.19 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.971 0.869 0.796 1"/>
    </body>
  </worldbody>
</mujoco>
