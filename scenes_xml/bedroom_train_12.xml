<mujoco model="bedroom_train_12">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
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
    <geom name="shell_wall2_0" type="box" size="0.65 0.05 1.25" material="wall" pos="3.45 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.35 4.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.35 4.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.02 3.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1 0.05 1.25" material="wall" pos="0.9 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.96 1.7269 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.789 0.654 0.503 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.949 0.89 0.882 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.684 0.698 0.569 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.789 0.654 0.503 1"/>
    </body>
    <body name="SideTable_0" pos="3.765 0.6519 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.235 0.225 0.025" pos="0 0 0.55" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2625" pos="-0.205 0 0.2625" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2625" pos="0.205 0 0.2625" rgba="0.58 0.341 0.19 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.185 0.01 0.06" pos="0 0.195 0.465" rgba="0.742 0.66 0.523 1"/>
    </body>
    <body name="SideTable_1" pos="3.765 2.8399 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.273 0.225 0.025" pos="0 0 0.54" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.243 0 0.2575" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.243 0 0.2575" rgba="0.528 0.389 0.233 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.223 0.01 0.06" pos="0 0.195 0.455" rgba="0.557 0.391 0.234 1"/>
    </body>
    <body name="Desk_0" pos="2.262 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.632 0.3 0.025" pos="0 0 0.725" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.602 0 0.35" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.602 0 0.35" rgba="0.658 0.461 0.308 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.582 0.01 0.06" pos="0 0.27 0.64" rgba="0.79 0.639 0.477 1"/>
    </body>
    <body name="Dresser_0" pos="0.9963 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.57745 0.25 0.40317" pos="0 0 0.40317" rgba="0.814 0.647 0.474 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.13439" rgba="0.403 0.307 0.132 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.40317" rgba="0.403 0.307 0.132 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.54745 0.006 0.11439" pos="0 0.253 0.67195" rgba="0.403 0.307 0.132 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.0469 3.76 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.904 0.864 0.861 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 0.2721 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.154 0.208 0.196 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.295 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.495 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.445 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.535 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.295 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.485 0.03 0.025" pos="0 0.07 0.63" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.465 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.849 0.795 0.69 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.7 4 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.6471 1.4943 0.5197" quat="0.6796 0.00035 1e-05 0.73358">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.353 0.388 0.583 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.353 0.388 0.583 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.9713 0.3418 0.7497" quat="0.02188 1e-05 -2e-05 0.99976">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.648 0.665 0.699 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.648 0.665 0.699 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.943 0.935 0.926 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.6729 0.1783 0.7497" quat="0.93306 -6e-05 -2e-05 0.35972">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.236 0.586 0.835 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.7256 2.816 0.5647" quat="0.42931 0 0 0.90316">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.313 0.724 0.385 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pencil_0" pos="2.3952 0.5699 0.7497" quat="0.99963 0 0 0.02713">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.977 0.761 0.195 1"/>
    </body>
    <body name="KeyChain_0" pos="0.7224 0.1499 0.8061" quat="0.23463 1e-05 -2e-05 0.97208">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Pen_0" pos="1.0022 0.3409 0.8061" quat="0.97543 0 0 0.22033">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.814 0.131 0.12 1"/>
    </body>
    <body name="Cloth_0" pos="2.3845 0.3478 0.7497" quat="0.70624 0 0 0.70797">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1449 0.1128 0.0075" pos="0 0 0.0075" rgba="0.534 0.472 0.618 1"/>
    </body>
    <body name="Book_0" pos="1.4477 0.3084 0.8061" quat="0.05469 0 0 -0.9985">
      <geom name="Book_0_g0" type="box" group="1" size="0.0803 0.1252 0.0191" pos="0 0 0.0191" rgba="0.657 0.273 0.273 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1202 0.0161" pos="0.0808 0 0.0191" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Vase_0" pos="3.6637 0.7659 0.5747" quat="0.02794 1e-05 0 -0.99961">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.189 0.547 0.844 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.987 0.711 0.186 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.625 0.312 0.732 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.6352 2.2453 0.5197" quat="0.30347 0 0 -0.95284">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.606 0.392 0.265 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.606 0.392 0.265 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.606 0.392 0.265 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.606 0.392 0.265 1"/>
    </body>
    <body name="CreditCard_0" pos="2.8113 0.1558 0.7497" quat="0.39028 0 0 -0.9207">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.842 0.216 0.215 1"/>
    </body>
    <body name="CellPhone_0" pos="3.6999 0.6216 0.5747" quat="0.75125 0 0 0.66002">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.039 0.083 0.094 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.5431 0.272 0.8061" quat="0.98384 -6e-05 -1e-05 0.17905">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.177 0.557 0.856 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="1.2373 0.3896 0.8061" quat="0.16438 0 0 -0.9864">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.884 0.234 0.176 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
