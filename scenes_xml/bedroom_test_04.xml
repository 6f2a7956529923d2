<mujoco model="bedroom_test_04">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 2.15 0.05" material="floor" pos="1.75 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 2.15 0.05" material="wall" pos="1.75 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.27 0.05 1.25" material="wall" pos="3.55 1.17 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.55 2.89 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.53 2.89 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.485 3.22 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.38 0.05 1.25" material="wall" pos="3.55 3.72 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.8986 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.548 0.382 0.246 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.901 0.925 0.871 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.348 0.4 0.545 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.548 0.382 0.246 1"/>
    </body>
    <body name="SideTable_0" pos="2.0036 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.265 0.225 0.025" pos="0 0 0.618" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2965" pos="-0.235 0 0.2965" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2965" pos="0.235 0 0.2965" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.215 0.01 0.06" pos="0 0.195 0.533" rgba="0.445 0.279 0.198 1"/>
    </body>
    <body name="Desk_0" pos="0.31 2.8155 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.604 0.3 0.025" pos="0 0 0.725" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.574 0 0.35" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.574 0 0.35" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.554 0.01 0.06" pos="0 0.27 0.64" rgba="0.666 0.511 0.309 1"/>
    </body>
    <body name="Chair_0" pos="0.73 2.8155 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.658 0.476 0.343 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.658 0.476 0.343 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.658 0.476 0.343 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.658 0.476 0.343 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.658 0.476 0.343 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.658 0.476 0.343 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.3993 1.4168" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.445 0.252 0.176 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.37 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.47 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.42 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.51 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.37 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.46 0.03 0.025" pos="0 0.07 0.63" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.617 0.582 0.624 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.5 3.54 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.765 0.3789 0.5198" quat="0.9986 8e-05 -4e-05 -0.05285">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.96 0.958 0.953 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.96 0.958 0.953 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2722 3.1198 0.75" quat="0.99649 -1e-05 -2e-05 0.08368">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.173 0.153 0.188 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.173 0.153 0.188 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.954 0.864 0.811 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3963 2.7014 0.75" quat="0.23711 -3e-05 0.00011 -0.97148">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.201 0.569 0.855 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.1082 1.2235 1.4466" quat="0.75074 -0.00014 0.00025 0.6606">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.977 0.784 0.164 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Laptop_0" pos="1.318 0.4129 0.52" quat="0.7085 7e-05 -7e-05 -0.70571">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.656 0.739 0.699 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.656 0.739 0.699 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Book_0" pos="0.2335 2.4148 0.75" quat="0.50408 1e-05 0 -0.86366">
      <geom name="Book_0_g0" type="box" group="1" size="0.0875 0.1186 0.0177" pos="0 0 0.0177" rgba="0.327 0.371 0.616 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1136 0.0147" pos="0.088 0 0.0177" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TissueBox_0" pos="0.1795 2.7391 0.75" quat="0.01443 0 0 -0.9999">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0555" pos="0 0 0.0555" rgba="0.911 0.942 0.901 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.111" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="0.2961 0.2074 0.52" quat="0.74671 2e-05 2e-05 -0.66515">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.87 0.206 0.164 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.824 0.165 0.204 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.194 0.56 0.818 1"/>
    </body>
    <body name="Pencil_0" pos="0.2956 3.2477 0.75" quat="0.99994 0 0 0.01108">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.951 0.769 0.178 1"/>
    </body>
    <body name="Mug_0" pos="0.0767 1.5649 1.4468" quat="0.44026 -0.00013 -2e-05 0.89787">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.903 0.49 0.128 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.903 0.49 0.128 1"/>
    </body>
    <body name="Pen_0" pos="0.4256 2.9834 0.75" quat="0.76091 0 0 0.64886">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.03 0.074 0.042 1"/>
    </body>
    <body name="CellPhone_0" pos="2.0952 0.2091 0.643" quat="0.80902 0 0 -0.58778">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.166 0.141 0.204 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.3275 0.5551 0.52" quat="0.99207 -0.00011 1e-05 -0.12568">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.917 0.527 0.126 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
