<mujoco model="bedroom_val_01">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.15 0.05" material="floor" pos="2 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.15 0.05" material="wall" pos="2 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.05 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.06 0.05 1.25" material="wall" pos="-0.05 3.04 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.53 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.53 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.2 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.59 0.05 1.25" material="wall" pos="-0.05 0.49 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.3425 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.438 0.312 0.207 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.933 0.923 0.904 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.744 0.65 0.53 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.438 0.312 0.207 1"/>
    </body>
    <body name="SideTable_0" pos="1.3705 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.54" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.202 0 0.2575" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.202 0 0.2575" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.455" rgba="0.76 0.685 0.497 1"/>
    </body>
    <body name="SideTable_1" pos="3.3105 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.228 0.225 0.025" pos="0 0 0.584" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2795" pos="-0.198 0 0.2795" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2795" pos="0.198 0 0.2795" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.178 0.01 0.06" pos="0 0.195 0.499" rgba="0.626 0.526 0.332 1"/>
    </body>
    <body name="Desk_0" pos="3.69 2.5251 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.576 0.3 0.025" pos="0 0 0.725" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.546 0 0.35" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.546 0 0.35" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.526 0.01 0.06" pos="0 0.27 0.64" rgba="0.395 0.253 0.173 1"/>
    </body>
    <body name="Chair_0" pos="3.27 2.5251 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 3.0716 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.55739 0.25 0.47489" pos="0 0 0.47489" rgba="0.557 0.411 0.213 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.1583" rgba="0.792 0.638 0.532 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.47489" rgba="0.792 0.638 0.532 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.79149" rgba="0.792 0.638 0.532 1"/>
    </body>
    <body name="FloorLamp_0" pos="3.85 3.3853 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.88 0.846 0.835 1"/>
    </body>
    <body name="Painting_0" pos="3.0725 0 1.409" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41702 0.015 0.22516" pos="0 0.015 0.22516" rgba="0.52 0.373 0.25 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36702 0.003 0.17516" pos="0 0.032 0.22516" rgba="0.545 0.317 0.179 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16516 0.003 0.07006" pos="-0.11011 0.036 0.27019" rgba="0.884 0.53 0.112 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11011 0.003 0.06131" pos="0.12846 0.036 0.18013" rgba="0.323 0.672 0.385 1"/>
    </body>
    <body name="Window_0" pos="4 1.62 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.65 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.6 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.69 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4 1.62 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.64 0.03 0.025" pos="0 0.07 0.63" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.608 0.589 0.61 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.88 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.0647 3.6607 0.5197" quat="0.04642 5e-05 -8e-05 -0.99892">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.694 0.61 0.5 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.694 0.61 0.5 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.2908 3.7139 0.5647" quat="0.87915 -1e-05 -2e-05 -0.47655">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.766 0.704 0.377 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.766 0.704 0.377 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.264 0.466 0.383 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.1951 3.7426 0.6087" quat="0.19315 -1e-05 6e-05 -0.98117">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.192 0.2 0.234 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.2371 2.6708 0.9495" quat="0.05634 0 0 -0.99841">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.855 0.162 0.178 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="CellPhone_0" pos="2.7414 3.5865 0.5197" quat="0.79997 0 0 -0.60005">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.155 0.213 0.209 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="0.1444 3.3596 0.9495" quat="0.27481 0 0 0.9615">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.165 0.544 0.87 1"/>
    </body>
    <body name="Vase_0" pos="3.7095 2.6895 0.7497" quat="0.29144 1e-05 0 -0.95659">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.887 0.162 0.181 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.93 0.539 0.153 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.888 0.227 0.23 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2458 3.0324 0.9494" quat="0.99939 0 0 -0.03488">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="KeyChain_0" pos="0.4222 3.3086 0.9495" quat="0.65053 1e-05 -4e-05 -0.75948">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Laptop_0" pos="3.7299 2.2141 0.7497" quat="0.60571 3e-05 -4e-05 -0.79569">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.652 0.713 0.73 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.652 0.713 0.73 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Mug_0" pos="3.4 3.6376 0.6087" quat="0.03751 5e-05 -3e-05 -0.9993">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.602 0.294 0.696 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.602 0.294 0.696 1"/>
    </body>
    <body name="Pencil_0" pos="2.5709 3.6391 0.5197" quat="0.82767 0 0 0.56121">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.935 0.809 0.188 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.3317 3.4831 0.9494" quat="0.21662 1e-05 0 -0.97626">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.9 0.863 0.89 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.9 0.863 0.89 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.9 0.863 0.89 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.9 0.863 0.89 1"/>
    </body>
    <body name="Bowl_0" pos="3.6173 2.9643 0.7497" quat="0.09812 -7e-05 -4e-05 -0.99517">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.929 0.473 0.148 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.3342 3.8864 0.6087" quat="0.97688 -6e-05 -1e-05 0.2138">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.298 0.721 0.361 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
