<mujoco model="bedroom_test_03">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.55 0.42 0.3 1"/>
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 2.4 0.05" material="floor" pos="1.75 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 2.4 0.05" material="wall" pos="1.75 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.735 0.05 1.25" material="wall" pos="0.635 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.82 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.82 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.15 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.665 0.05 1.25" material="wall" pos="2.935 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="3.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.675 0.05 1.25" material="wall" pos="2.925 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="2.3 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.225 0.05 1.25" material="wall" pos="1.125 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.0202 3.46 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.669 0.483 0.342 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.844 0.856 0.976 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.33 0.317 0.354 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.669 0.483 0.342 1"/>
    </body>
    <body name="Desk_0" pos="2.8766 2.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.62 0.3 0.025" pos="0 0 0.725" rgba="0.585 0.408 0.188 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.59 0 0.35" rgba="0.585 0.408 0.188 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.59 0 0.35" rgba="0.585 0.408 0.188 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.57 0.01 0.06" pos="0 0.27 0.64" rgba="0.42 0.316 0.149 1"/>
    </body>
    <body name="Chair_0" pos="2.8766 2.02 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.679 0.473 0.351 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.679 0.473 0.351 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.679 0.473 0.351 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.679 0.473 0.351 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.679 0.473 0.351 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.679 0.473 0.351 1"/>
    </body>
    <body name="Shelf_0" pos="2.25 3.1855 1.4723" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.428 0.319 0.169 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.5 1.33 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.55 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.5 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.59 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="3.5 1.33 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.54 0.03 0.025" pos="0 0.07 0.63" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.598 0.582 0.633 1"/>
    </body>
    <body name="Window_1" pos="0 2.97 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 2.97 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.6 0.03 0.025" pos="0 0.07 0.63" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.615 0.593 0.629 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.47 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.3265 4.1823 0.5198" quat="0.0069 6e-05 0.0002 0.99998">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.344 0.411 0.543 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.344 0.411 0.543 1"/>
    </body>
    <body name="Pillow_1" pos="0.682 4.125 0.5198" quat="0.03271 3e-05 -7e-05 -0.99946">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.314 0.367 0.533 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.314 0.367 0.533 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.55 2.4825 0.75" quat="0.98013 0 -3e-05 -0.19835">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.155 0.214 0.231 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.155 0.214 0.231 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.325 0.473 0.434 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.3533 2.6193 0.75" quat="0.3888 -4e-05 -0.0001 0.92132">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.173 0.588 0.882 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.3725 2.4242 0.75" quat="0.00037 0 0 1">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.617 0.27 0.704 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TissueBox_0" pos="3.151 2.3797 0.75" quat="0.01321 0 0 0.99991">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0587" pos="0 0 0.0587" rgba="0.601 0.761 0.855 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1174" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pencil_0" pos="2.9287 2.5413 0.75" quat="0.46804 0 0 -0.88371">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.957 0.799 0.184 1"/>
    </body>
    <body name="CreditCard_0" pos="2.2017 3.4003 1.5023" quat="0.07935 0 0 -0.99685">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.871 0.198 0.227 1"/>
    </body>
    <body name="CellPhone_0" pos="2.7611 2.4604 0.75" quat="0.24514 0 0 0.96949">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.181 0.17 0.213 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="2.3341 2.2628 0.75" quat="0.08954 0 0 0.99598">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.472 0.338 0.235 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
