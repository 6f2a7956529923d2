<mujoco model="bedroom_test_07">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.775 0.05" material="floor" pos="2.25 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.775 0.05" material="wall" pos="2.25 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="4.55 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.41 0.05 1.25" material="wall" pos="3.19 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.33 3.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.33 3.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1 3.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.49 0.05 1.25" material="wall" pos="0.39 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.5551 2.21 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.769 0.632 0.461 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.933 0.893 0.886 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.292 0.415 0.615 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.769 0.632 0.461 1"/>
    </body>
    <body name="SideTable_0" pos="2.3431 3.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.272 0.225 0.025" pos="0 0 0.623" rgba="0.813 0.684 0.502 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.299" pos="-0.242 0 0.299" rgba="0.813 0.684 0.502 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.299" pos="0.242 0 0.299" rgba="0.813 0.684 0.502 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.222 0.01 0.06" pos="0 0.195 0.538" rgba="0.751 0.658 0.46 1"/>
    </body>
    <body name="Desk_0" pos="0.7394 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.538 0.3 0.025" pos="0 0 0.725" rgba="0.752 0.658 0.498 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.508 0 0.35" rgba="0.752 0.658 0.498 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.508 0 0.35" rgba="0.752 0.658 0.498 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.488 0.01 0.06" pos="0 0.27 0.64" rgba="0.438 0.247 0.137 1"/>
    </body>
    <body name="Chair_0" pos="0.7394 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.401 0.287 0.144 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.401 0.287 0.144 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.401 0.287 0.144 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.401 0.287 0.144 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.401 0.287 0.144 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.401 0.287 0.144 1"/>
    </body>
    <body name="Dresser_0" pos="3.2677 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.57333 0.25 0.42729" pos="0 0 0.42729" rgba="0.679 0.523 0.322 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.54333 0.006 0.12243" pos="0 0.253 0.14243" rgba="0.781 0.668 0.539 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.54333 0.006 0.12243" pos="0 0.253 0.42729" rgba="0.781 0.668 0.539 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.54333 0.006 0.12243" pos="0 0.253 0.71214" rgba="0.781 0.668 0.539 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.5348 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.538 0.59 0.623 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1505 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.864 0.877 0.789 1"/>
    </body>
    <body name="Shelf_0" pos="0.9778 0 1.3351" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.76 0.656 0.536 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.2875 0 1.3271" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36453 0.015 0.31367" pos="0 0.015 0.31367" rgba="0.686 0.532 0.36 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31453 0.003 0.26367" pos="0 0.032 0.31367" rgba="0.497 0.506 0.53 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.14154 0.003 0.10547" pos="-0.09436 0.036 0.3764" rgba="0.563 0.319 0.72 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09436 0.003 0.09228" pos="0.11008 0.036 0.25093" rgba="0.914 0.74 0.187 1"/>
    </body>
    <body name="Window_0" pos="0 1.055 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.515 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.465 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.555 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.055 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.505 0.03 0.025" pos="0 0.07 0.63" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.941 0.928 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.5 1.295 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.415 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.365 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.455 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="4.5 1.295 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.405 0.03 0.025" pos="0 0.07 0.63" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.616 0.591 0.605 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.68 3.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.9006 2.8372 0.5198" quat="0.01968 -8e-05 -2e-05 -0.99981">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.338 0.366 0.362 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.338 0.366 0.362 1"/>
    </body>
    <body name="Pillow_1" pos="3.1382 2.8983 0.5198" quat="0.04154 8e-05 -2e-05 -0.99914">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.511 0.49 0.615 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.511 0.49 0.615 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.841 0.3111 0.75" quat="0.29316 -2e-05 3e-05 -0.95606">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.836 0.701 0.336 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.836 0.701 0.336 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.271 0.489 0.373 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.3911 0.1066 0.8545" quat="0.89002 -0.0001 5e-05 -0.45593">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.826 0.187 0.201 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.3891 2.8901 0.648" quat="0.99985 0 0 -0.01725">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.564 0.281 0.678 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Laptop_0" pos="3.0882 0.2724 0.8545" quat="0.98107 9e-05 2e-05 0.19363">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.661 0.733 0.72 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.661 0.733 0.72 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Candle_0" pos="0.419 0.1309 0.75" quat="0.06895 -6e-05 0.0001 -0.99762">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.879 0.778 0.521 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="2.5092 3.1107 0.648" quat="0.1816 -7e-05 7e-05 0.98337">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.166 0.511 0.888 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.166 0.511 0.888 1"/>
    </body>
    <body name="CreditCard_0" pos="3.7223 0.3961 0.8545" quat="0.4363 0 0 0.8998">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.896 0.502 0.151 1"/>
    </body>
  </worldbody>
</mujoco>
