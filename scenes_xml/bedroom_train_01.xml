<mujoco model="bedroom_train_01">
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
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 1.775 0.05" material="floor" pos="1.875 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 1.775 0.05" material="wall" pos="1.875 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="3.8 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.5 0.05 1.25" material="wall" pos="3.35 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.4 3.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.4 3.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.07 3.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.025 0.05 1.25" material="wall" pos="0.925 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.8547 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.455 0.306 0.15 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.845 0.86 0.956 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.541 0.439 0.579 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.455 0.306 0.15 1"/>
    </body>
    <body name="SideTable_0" pos="1.8847 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.23 0.225 0.025" pos="0 0 0.566" rgba="0.576 0.37 0.217 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2705" pos="-0.2 0 0.2705" rgba="0.576 0.37 0.217 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2705" pos="0.2 0 0.2705" rgba="0.576 0.37 0.217 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.18 0.01 0.06" pos="0 0.195 0.481" rgba="0.669 0.513 0.369 1"/>
    </body>
    <body name="Desk_0" pos="0.31 0.7899 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.56 0.3 0.025" pos="0 0 0.725" rgba="0.743 0.627 0.51 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.53 0 0.35" rgba="0.743 0.627 0.51 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.53 0 0.35" rgba="0.743 0.627 0.51 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.51 0.01 0.06" pos="0 0.27 0.64" rgba="0.432 0.259 0.155 1"/>
    </body>
    <body name="Chair_0" pos="0.73 0.7899 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.557 0.393 0.239 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.557 0.393 0.239 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.557 0.393 0.239 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.557 0.393 0.239 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.557 0.393 0.239 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.557 0.393 0.239 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.5876 3.01 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.496 0.539 0.581 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0 0.6419 1.3031" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.698 0.476 0.338 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0.6912 3.25 1.0598" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.38468" pos="0 0.012 0.38468" rgba="0.584 0.414 0.248 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.35468" pos="0 0.026 0.38468" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="3.75 0.9687 1.2056" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.44133 0.015 0.30064" pos="0 0.015 0.30064" rgba="0.567 0.349 0.241 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.39133 0.003 0.25064" pos="0 0.032 0.30064" rgba="0.625 0.412 0.517 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1761 0.003 0.10026" pos="-0.1174 0.036 0.36077" rgba="0.851 0.224 0.178 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1174 0.003 0.08772" pos="0.13697 0.036 0.24051" rgba="0.596 0.267 0.718 1"/>
    </body>
    <body name="Window_0" pos="0 1.8 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.6 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.55 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.64 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.8 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.59 0.03 0.025" pos="0 0.07 0.63" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.57 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.837 0.79 0.707 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.75 3.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.8229 0.3725 0.5198" quat="0.9993 9e-05 -7e-05 -0.03736">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.97 0.931 0.879 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.97 0.931 0.879 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2131 0.678 0.75" quat="0.95026 3e-05 -3e-05 -0.31145">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.689 0.673 0.701 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.689 0.673 0.701 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.977 0.878 0.806 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.2828 0.3504 0.75" quat="0.4181 -5e-05 -0.0001 0.9084">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.592 0.304 0.705 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.866 0.3512 0.591" quat="0.7368 0 0 -0.67611">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.211 0.145 0.204 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pen_0" pos="2.3986 0.3299 0.52" quat="0.7781 0 0 0.62814">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.071 0.208 0.673 1"/>
    </body>
    <body name="Cloth_0" pos="0.2442 1.095 0.75" quat="0.64497 0 0 -0.76421">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1263 0.1484 0.0071" pos="0 0 0.0071" rgba="0.369 0.431 0.582 1"/>
    </body>
    <body name="Mug_0" pos="0.0401 0.5759 1.3331" quat="0.69129 -0.00011 4e-05 0.72258">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.933 0.738 0.163 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.933 0.738 0.163 1"/>
    </body>
    <body name="CellPhone_0" pos="0.4617 0.3991 0.75" quat="0.77151 0 0 -0.63622">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.168 0.154 0.223 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="DeskLamp_1" pos="3.2642 0.5059 0.52" quat="0.66671 -1e-05 -2e-05 0.74531">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.203 0.174 0.212 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.203 0.174 0.212 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.894 0.962 0.896 1"/>
    </body>
    <body name="AlarmClock_1" pos="1.8556 0.1608 0.591" quat="0.41125 -5e-05 -0.0001 0.91152">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.302 0.662 0.355 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
