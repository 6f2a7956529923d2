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
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 2.025 0.05" material="floor" pos="1.75 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 2.025 0.05" material="wall" pos="1.75 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="3.55 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.305 0.05 1.25" material="wall" pos="3.295 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.54 3.8 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.54 3.78 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.21 3.735 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.095 0.05 1.25" material="wall" pos="0.995 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.786 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.54 0.39 0.197 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.877 0.908 0.976 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.327 0.409 0.611 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.54 0.39 0.197 1"/>
    </body>
    <body name="SideTable_0" pos="1.758 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.619" rgba="0.8 0.662 0.504 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.297" pos="-0.202 0 0.297" rgba="0.8 0.662 0.504 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.297" pos="0.202 0 0.297" rgba="0.8 0.662 0.504 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.534" rgba="0.577 0.4 0.246 1"/>
    </body>
    <body name="Desk_0" pos="3.19 2.1554 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.593 0.3 0.025" pos="0 0 0.725" rgba="0.544 0.387 0.204 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.563 0 0.35" rgba="0.544 0.387 0.204 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.563 0 0.35" rgba="0.544 0.387 0.204 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.543 0.01 0.06" pos="0 0.27 0.64" rgba="0.563 0.361 0.237 1"/>
    </body>
    <body name="Chair_0" pos="2.77 2.1554 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.788 0.692 0.52 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.788 0.692 0.52 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.788 0.692 0.52 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.788 0.692 0.52 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.788 0.692 0.52 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.788 0.692 0.52 1"/>
    </body>
    <body name="Dresser_0" pos="3.24 0.5414 0" quat="0.70711 0 0 0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.50306 0.25 0.45592" pos="0 0 0.45592" rgba="0.682 0.516 0.337 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.47306 0.006 0.13197" pos="0 0.253 0.15197" rgba="0.555 0.365 0.236 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.47306 0.006 0.13197" pos="0 0.253 0.45592" rgba="0.555 0.365 0.236 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.47306 0.006 0.13197" pos="0 0.253 0.75987" rgba="0.555 0.365 0.236 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.3793 3.58 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.928 0.919 0.95 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.5 2.15 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.37 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.32 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.41 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.5 2.15 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.36 0.03 0.025" pos="0 0.07 0.63" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.601 0.6 0.619 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.89 3.75 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.5434 0.3792 0.5197" quat="0.99999 0.00031 -0.00035 0.00361">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.768 0.695 0.564 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.768 0.695 0.564 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.1583 2.2581 0.7497" quat="0.97265 0 0 -0.23228">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.791 0.707 0.355 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.791 0.707 0.355 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.948 0.919 0.872 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.6402 0.2599 0.6437" quat="0.80923 -5e-05 4e-05 -0.5875">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.838 0.238 0.215 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.3188 0.1852 0.9116" quat="0.05892 0 0 -0.99826">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.915 0.726 0.216 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Mug_0" pos="3.3496 0.3578 0.9116" quat="0.62895 -3e-05 5e-05 0.77745">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.267 0.684 0.331 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.267 0.684 0.331 1"/>
    </body>
    <body name="Box_0" pos="3.1067 1.757 0.7497" quat="0.94741 0 0 -0.32001">
      <geom name="Box_0_g0" type="box" group="1" size="0.1178 0.1017 0.1187" pos="0 0 0.1187" rgba="0.833 0.625 0.439 1"/>
    </body>
    <body name="BasketBall_0" pos="3.2558 0.6504 0.9115" quat="0.95939 0 0 0.28207">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Dumbbell_0" pos="1.2196 0.3301 0.5197" quat="0.18514 0 0 -0.98271">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Pencil_0" pos="3.432 0.3735 0.9116" quat="0.69593 0 0 -0.71811">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.941 0.781 0.232 1"/>
    </body>
    <body name="KeyChain_0" pos="3.3723 2.5578 0.7497" quat="0.85389 4e-05 0 0.52045">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TeddyBear_0" pos="1.0001 0.2208 0.5197" quat="0.72557 0 0 -0.68815">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.848 0.757 0.605 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.848 0.757 0.605 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.848 0.757 0.605 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.848 0.757 0.605 1"/>
    </body>
    <body name="Watch_0" pos="1.2229 0.5779 0.5197" quat="0.62696 0 0 0.77905">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.464 0.281 0.196 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
