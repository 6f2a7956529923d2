<mujoco model="bedroom_val_03">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.9 0.05" material="floor" pos="2.25 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.9 0.05" material="wall" pos="2.25 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.975 0.05 1.25" material="wall" pos="0.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.3 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.3 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.63 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.925 0.05 1.25" material="wall" pos="3.675 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="4.55 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.46 2.4899 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.781 0.691 0.53 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.938 0.948 0.902 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.329 0.308 0.353 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.781 0.691 0.53 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 1.2879 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.576" rgba="0.746 0.67 0.51 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2755" pos="-0.232 0 0.2755" rgba="0.746 0.67 0.51 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2755" pos="0.232 0 0.2755" rgba="0.746 0.67 0.51 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.491" rgba="0.519 0.358 0.204 1"/>
    </body>
    <body name="Desk_0" pos="1.2715 3.19 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.61 0.3 0.025" pos="0 0 0.725" rgba="0.756 0.651 0.54 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.58 0 0.35" rgba="0.756 0.651 0.54 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.58 0 0.35" rgba="0.756 0.651 0.54 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.56 0.01 0.06" pos="0 0.27 0.64" rgba="0.789 0.636 0.508 1"/>
    </body>
    <body name="Chair_0" pos="1.2715 2.77 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.456 0.259 0.195 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.456 0.259 0.195 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.456 0.259 0.195 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.456 0.259 0.195 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.456 0.259 0.195 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.456 0.259 0.195 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.24 1.7286 0" quat="0.70711 0 0 -0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.754 0.647 0.415 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.4246 3.33 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.966 0.966 0.904 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.1456 1.1239" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.555 0.416 0.255 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0.6536 3.5 1.3459" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.48001 0.015 0.29884" pos="0 0.015 0.29884" rgba="0.831 0.735 0.412 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.43001 0.003 0.24884" pos="0 0.032 0.29884" rgba="0.635 0.397 0.544 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.19351 0.003 0.09954" pos="-0.129 0.036 0.35861" rgba="0.848 0.23 0.229 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.129 0.003 0.08709" pos="0.1505 0.036 0.23907" rgba="0.635 0.307 0.704 1"/>
    </body>
    <body name="Window_0" pos="2.765 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.645 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.595 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.685 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.765 3.5 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.635 0.03 0.025" pos="0 0.07 0.63" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.615 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.926 0.914 0.918 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.95 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="4.1322 2.2392 0.5198" quat="0.74426 0.00017 0.0001 0.66789">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.456 0.554 0.388 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.456 0.554 0.388 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.1887 3.3384 0.75" quat="0.97804 -2e-05 -2e-05 -0.2084">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.777 0.718 0.321 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.777 0.718 0.321 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.334 0.476 0.391 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.6373 3.3861 0.75" quat="0.9575 -0.00011 3e-05 -0.28843">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.898 0.526 0.114 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.095 1.4138 1.1538" quat="0.73682 0.0003 -0.00031 0.67609">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.883 0.228 0.232 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TennisRacket_0" pos="4.1097 3.0126 0.52" quat="0.99379 4e-05 0.00035 -0.11126">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="BaseballBat_0" pos="1.307 3.0974 0.7499" quat="0.0012 5e-05 0 1">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.628 0.528 0.31 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.628 0.528 0.31 1"/>
    </body>
    <body name="Laptop_0" pos="4.2571 1.2257 0.601" quat="0.10585 1e-05 9e-05 0.99438">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.812 0.856 0.897 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.812 0.856 0.897 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="KeyChain_0" pos="4.2889 1.8594 0.52" quat="0.40289 -4e-05 1e-05 -0.91525">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="0.8747 3.3134 0.75" quat="0.66557 1e-05 1e-05 -0.74633">
      <geom name="Book_0_g0" type="box" group="1" size="0.0751 0.1197 0.0143" pos="0 0 0.0143" rgba="0.569 0.282 0.698 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1147 0.0113" pos="0.0756 0 0.0143" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="1.7781 3.0017 0.75" quat="0.38204 0 0 0.92415">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.339 0.734 0.326 1"/>
    </body>
    <body name="CellPhone_0" pos="4.0824 1.8391 0.52" quat="0.73252 0 0 -0.68074">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.08 0.04 0.057 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Box_0" pos="1.4343 3.2979 0.75" quat="0.73442 0 0 -0.6787">
      <geom name="Box_0_g0" type="box" group="1" size="0.1087 0.0947 0.0797" pos="0 0 0.0797" rgba="0.783 0.686 0.48 1"/>
    </body>
    <body name="AlarmClock_1" pos="4.0425 2.7686 0.52" quat="0.89785 -0.0001 5e-05 -0.4403">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.881 0.175 0.173 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
