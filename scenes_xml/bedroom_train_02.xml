<mujoco model="bedroom_train_02">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.15 0.05" material="floor" pos="2.125 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.15 0.05" material="wall" pos="2.125 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.3 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.175 0.05 1.25" material="wall" pos="-0.05 2.925 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.3 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.3 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.97 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.475 0.05 1.25" material="wall" pos="-0.05 0.375 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.5898 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.748 0.698 0.515 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.949 0.92 0.909 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.438 0.52 0.394 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.748 0.698 0.515 1"/>
    </body>
    <body name="SideTable_0" pos="2.6838 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.254 0.225 0.025" pos="0 0 0.616" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2955" pos="-0.224 0 0.2955" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2955" pos="0.224 0 0.2955" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.204 0.01 0.06" pos="0 0.195 0.531" rgba="0.589 0.39 0.209 1"/>
    </body>
    <body name="SideTable_1" pos="0.5188 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.621" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.298" pos="-0.201 0 0.298" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.298" pos="0.201 0 0.298" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.536" rgba="0.384 0.281 0.143 1"/>
    </body>
    <body name="Desk_0" pos="3.94 1.7845 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.631 0.3 0.025" pos="0 0 0.725" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.601 0 0.35" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.601 0 0.35" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.581 0.01 0.06" pos="0 0.27 0.64" rgba="0.421 0.261 0.164 1"/>
    </body>
    <body name="Chair_0" pos="3.52 1.7845 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.411 0.25 0.138 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.411 0.25 0.138 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.411 0.25 0.138 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.411 0.25 0.138 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.411 0.25 0.138 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.411 0.25 0.138 1"/>
    </body>
    <body name="Dresser_0" pos="2.8739 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.63835 0.25 0.41346" pos="0 0 0.41346" rgba="0.561 0.369 0.259 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.60835 0.006 0.11782" pos="0 0.253 0.13782" rgba="0.393 0.289 0.138 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.60835 0.006 0.11782" pos="0 0.253 0.41346" rgba="0.393 0.289 0.138 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.60835 0.006 0.11782" pos="0 0.253 0.68909" rgba="0.393 0.289 0.138 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.9109 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.921 0.91 0.889 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="2.4617 4 1.1786" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.34029" pos="0 0.012 0.34029" rgba="0.91 0.959 0.886 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.31029" pos="0 0.026 0.34029" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="4.25 1.605 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.695 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.645 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.735 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.25 1.605 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.685 0.03 0.025" pos="0 0.07 0.63" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.919 0.919 0.915 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.65 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.5084 3.6404 0.5197" quat="0.08441 -9e-05 9e-05 0.99643">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.313 0.31 0.344 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.313 0.31 0.344 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.9795 1.7411 0.7497" quat="0.89909 2e-05 1e-05 0.43776">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.789 0.67 0.382 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.789 0.67 0.382 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.952 0.967 0.94 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.4065 0.4106 0.8266" quat="0.61598 -4e-05 5e-05 -0.78776">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.265 0.732 0.36 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.5527 3.6953 0.6457" quat="0.65506 0 0 0.75558">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.853 0.193 0.174 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Bowl_0" pos="2.1539 3.6252 0.5197" quat="0.86434 6e-05 -4e-05 0.50291">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.166 0.561 0.835 1"/>
    </body>
    <body name="Watch_0" pos="3.2286 0.1312 0.8266" quat="0.66063 0 0 -0.75072">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.107 0.069 0.057 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="2.6321 3.7646 0.6407" quat="0.8889 0 1e-05 0.45811">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.947 0.963 0.937 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.222 0.569 0.885 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.817 0.222 0.213 1"/>
    </body>
    <body name="CreditCard_0" pos="4.1236 1.2771 0.7497" quat="0.71671 0 0 -0.69737">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.899 0.477 0.147 1"/>
    </body>
    <body name="Laptop_0" pos="2.8093 0.2854 0.8266" quat="0.8492 5e-05 -3e-05 -0.52807">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.888 0.834 0.872 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.888 0.834 0.872 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="KeyChain_0" pos="0.4317 3.8806 0.6457" quat="0.95901 -2e-05 -2e-05 -0.28337">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TennisRacket_0" pos="3.9528 2.182 0.7497" quat="0.08638 -0.00021 2e-05 0.99626">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="3.9298 1.9634 0.7497" quat="0.12119 -7e-05 -3e-05 0.99263">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.93 0.901 0.895 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.93 0.901 0.895 1"/>
    </body>
    <body name="Dumbbell_0" pos="3.8937 1.361 0.7497" quat="0.39045 0 0 -0.92062">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="DeskLamp_1" pos="3.1368 0.3601 0.8266" quat="0.78086 0 0 -0.62471">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.712 0.708 0.695 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.712 0.708 0.695 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.965 0.887 0.747 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.4836 0.1996 0.8266" quat="0.87897 -6e-05 3e-05 -0.47687">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.6 0.283 0.699 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
