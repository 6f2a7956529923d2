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
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.455 0.05 1.25" material="wall" pos="4.55 0.355 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.55 1.26 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.53 1.26 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.485 1.59 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.32 0.05 1.25" material="wall" pos="4.55 2.03 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="3.675 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="2.8 3.05 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.2897 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.802 0.679 0.483 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.876 0.877 0.925 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.652 0.268 0.231 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.802 0.679 0.483 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.2797 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.27 0.225 0.025" pos="0 0 0.586" rgba="0.648 0.507 0.356 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2805" pos="-0.24 0 0.2805" rgba="0.648 0.507 0.356 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2805" pos="0.24 0 0.2805" rgba="0.648 0.507 0.356 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.22 0.01 0.06" pos="0 0.195 0.501" rgba="0.642 0.475 0.331 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 3.2997 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.27 0.225 0.025" pos="0 0 0.578" rgba="0.414 0.259 0.176 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2765" pos="-0.24 0 0.2765" rgba="0.414 0.259 0.176 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2765" pos="0.24 0 0.2765" rgba="0.414 0.259 0.176 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.22 0.01 0.06" pos="0 0.195 0.493" rgba="0.653 0.472 0.352 1"/>
    </body>
    <body name="Desk_0" pos="1.1883 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.593 0.3 0.025" pos="0 0 0.725" rgba="0.416 0.281 0.154 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.563 0 0.35" rgba="0.416 0.281 0.154 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.563 0 0.35" rgba="0.416 0.281 0.154 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.543 0.01 0.06" pos="0 0.27 0.64" rgba="0.562 0.415 0.198 1"/>
    </body>
    <body name="Dresser_0" pos="3.4871 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62 0.25 0.43061" pos="0 0 0.43061" rgba="0.453 0.279 0.131 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59 0.006 0.12354" pos="0 0.253 0.14354" rgba="0.398 0.317 0.17 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59 0.006 0.12354" pos="0 0.253 0.43061" rgba="0.398 0.317 0.17 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59 0.006 0.12354" pos="0 0.253 0.71768" rgba="0.398 0.317 0.17 1"/>
    </body>
    <body name="GarbageCan_0" pos="2.0686 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.669 0.715 0.743 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="3.4616 2.25 1.4924" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.78 0.629 0.464 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.125 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.575 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.525 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.615 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.125 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.565 0.03 0.025" pos="0 0.07 0.63" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.587 0.62 0.609 1"/>
    </body>
    <body name="Window_1" pos="1.075 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.575 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.525 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.615 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.075 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.565 0.03 0.025" pos="0 0.07 0.63" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.545 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.861 0.792 0.702 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.5 1.91 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.362 2.2772 0.5198" quat="0.73189 0.00011 -1e-05 -0.68142">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.313 0.358 0.339 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.313 0.358 0.339 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.1931 3.2267 0.603" quat="0.90836 2e-05 -2e-05 -0.41819">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.198 0.185 0.166 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.198 0.185 0.166 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.911 0.933 0.785 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.0455 0.2566 0.8612" quat="0.77576 -9e-05 7e-05 -0.63103">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.942 0.73 0.171 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.5503 0.1726 0.8612" quat="0.06214 0 0 -0.99807">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.87 0.229 0.216 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pencil_0" pos="1.0446 3.4136 0.75" quat="0.26462 0 0 -0.96435">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.939 0.814 0.221 1"/>
    </body>
    <body name="KeyChain_0" pos="0.3538 1.333 0.611" quat="0.99836 -6e-05 -2e-05 -0.05719">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Box_0" pos="0.7724 3.4142 0.75" quat="0.99604 0 0 0.0889">
      <geom name="Box_0_g0" type="box" group="1" size="0.1301 0.1024 0.0918" pos="0 0 0.0918" rgba="0.695 0.523 0.37 1"/>
    </body>
    <body name="Bowl_0" pos="1.5148 3.348 0.75" quat="0.70545 -4e-05 -0.00013 -0.70876">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.572 0.326 0.726 1"/>
    </body>
    <body name="Candle_0" pos="0.1886 1.7949 0.52" quat="0.91141 -5e-05 -6e-05 0.41149">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.796 0.173 0.205 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="3.8467 0.4374 0.8612" quat="0.72626 0.0001 3e-05 -0.68742">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.836 0.175 0.211 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.836 0.175 0.211 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.1521 1.2254 0.611" quat="0.95165 0 0 0.30718">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="BaseballBat_0" pos="1.3638 3.6111 0.7499" quat="0.00777 -5e-05 0 -0.99997">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.623 0.507 0.32 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.623 0.507 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
