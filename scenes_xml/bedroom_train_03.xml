<mujoco model="bedroom_train_03">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.705 0.05 1.25" material="wall" pos="0.605 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.76 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.76 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.09 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.945 0.05 1.25" material="wall" pos="3.155 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.9387 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.545 0.342 0.223 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.823 0.889 0.926 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.564 0.419 0.576 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.545 0.342 0.223 1"/>
    </body>
    <body name="SideTable_0" pos="2.0347 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.256 0.225 0.025" pos="0 0 0.597" rgba="0.747 0.631 0.531 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.286" pos="-0.226 0 0.286" rgba="0.747 0.631 0.531 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.286" pos="0.226 0 0.286" rgba="0.747 0.631 0.531 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.206 0.01 0.06" pos="0 0.195 0.512" rgba="0.798 0.698 0.536 1"/>
    </body>
    <body name="Desk_0" pos="0.31 0.9812 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.512 0.3 0.025" pos="0 0 0.725" rgba="0.687 0.49 0.312 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.482 0 0.35" rgba="0.687 0.49 0.312 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.482 0 0.35" rgba="0.687 0.49 0.312 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.462 0.01 0.06" pos="0 0.27 0.64" rgba="0.637 0.508 0.296 1"/>
    </body>
    <body name="Chair_0" pos="0.73 0.9812 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.451 0.27 0.14 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.451 0.27 0.14 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.451 0.27 0.14 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.451 0.27 0.14 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.451 0.27 0.14 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.451 0.27 0.14 1"/>
    </body>
    <body name="Dresser_0" pos="3.302 3.49 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.53054 0.25 0.47095" pos="0 0 0.47095" rgba="0.574 0.405 0.19 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.50054 0.006 0.13698" pos="0 0.253 0.15698" rgba="0.59 0.405 0.229 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.50054 0.006 0.13698" pos="0 0.253 0.47095" rgba="0.59 0.405 0.229 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.50054 0.006 0.13698" pos="0 0.253 0.78492" rgba="0.59 0.405 0.229 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.983 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.956 0.902 0.894 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.6134 1.1983" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.433 0.277 0.172 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="4 2.475 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.585 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.535 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.625 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4 2.475 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.575 0.03 0.025" pos="0 0.07 0.63" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.555 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.608 0.616 0.627 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.41 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.7937 3.405 0.5198" quat="0.01179 -9e-05 -7e-05 0.99993">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.56 0.441 0.635 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.56 0.441 0.635 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.3874 1.2171 0.75" quat="0.46594 -1e-05 -4e-05 -0.88482">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.774 0.667 0.311 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.774 0.667 0.311 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.93 0.916 0.919 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.9551 3.4555 0.622" quat="0.29836 -3e-05 -0.00011 0.95445">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.928 0.723 0.205 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.4542 3.3763 0.9419" quat="0.06161 0 0 -0.9981">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.222 0.522 0.861 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.3607 3.3941 0.52" quat="0.54531 0.00029 0.00019 -0.83823">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Cloth_0" pos="2.1413 3.4825 0.622" quat="0.70739 0 0 -0.70683">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1616 0.1068 0.0043" pos="0 0 0.0043" rgba="0.321 0.371 0.609 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.2826 0.5326 0.8136" quat="0.33183 0.64073 -0.13193 -0.67967">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.82 0.741 0.57 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.82 0.741 0.57 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.82 0.741 0.57 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.82 0.741 0.57 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.1516 1.0475 0.75" quat="0.68338 0 0 -0.73006">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Candle_0" pos="0.0429 1.6448 1.2283" quat="0.49716 -2e-05 -8e-05 0.86766">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.899 0.788 0.467 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Laptop_0" pos="3.0084 3.5268 0.9419" quat="0.78017 7e-05 6e-05 0.62557">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.194 0.211 0.165 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.194 0.211 0.165 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Mug_0" pos="3.5139 3.5257 0.9419" quat="0.47987 -6e-05 9e-05 0.87734">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.19 0.521 0.885 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.19 0.521 0.885 1"/>
    </body>
  </worldbody>
</mujoco>
