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
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.4 0.05" material="floor" pos="2.25 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.4 0.05" material="wall" pos="2.25 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.55 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.37 0.05 1.25" material="wall" pos="-0.05 3.23 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.41 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.41 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.08 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.53 0.05 1.25" material="wall" pos="-0.05 0.43 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.6643 3.46 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.748 0.698 0.515 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.949 0.92 0.909 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.438 0.52 0.394 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.748 0.698 0.515 1"/>
    </body>
    <body name="SideTable_0" pos="2.7583 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.254 0.225 0.025" pos="0 0 0.616" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2955" pos="-0.224 0 0.2955" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2955" pos="0.224 0 0.2955" rgba="0.779 0.632 0.505 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.204 0.01 0.06" pos="0 0.195 0.531" rgba="0.589 0.39 0.209 1"/>
    </body>
    <body name="SideTable_1" pos="0.5933 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.621" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.298" pos="-0.201 0 0.298" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.298" pos="0.201 0 0.298" rgba="0.419 0.281 0.181 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.536" rgba="0.384 0.281 0.143 1"/>
    </body>
    <body name="Desk_0" pos="0.31 2.6233 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.631 0.3 0.025" pos="0 0 0.725" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.601 0 0.35" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.601 0 0.35" rgba="0.514 0.399 0.218 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.581 0.01 0.06" pos="0 0.27 0.64" rgba="0.421 0.261 0.164 1"/>
    </body>
    <body name="Dresser_0" pos="3.5889 4.24 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.55722 0.25 0.40942" pos="0 0 0.40942" rgba="0.56 0.414 0.194 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.52722 0.006 0.11647" pos="0 0.253 0.13647" rgba="0.556 0.391 0.209 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.52722 0.006 0.11647" pos="0 0.253 0.40942" rgba="0.556 0.391 0.209 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.52722 0.006 0.11647" pos="0 0.253 0.68236" rgba="0.556 0.391 0.209 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.26 1.4006 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.906 0.927 0.903 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="1.6163 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.207 0.173 0.225 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="3.8234 4.5 1.2612" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.517 0.355 0.207 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0 0.4289 1.0698" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.38635" pos="0 0.012 0.38635" rgba="0.526 0.364 0.212 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.35635" pos="0 0.026 0.38635" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="1.455 0 1.3009" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42299 0.015 0.28629" pos="0 0.015 0.28629" rgba="0.775 0.652 0.496 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37299 0.003 0.23629" pos="0 0.032 0.28629" rgba="0.757 0.638 0.634 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16784 0.003 0.09452" pos="-0.1119 0.036 0.34355" rgba="0.869 0.227 0.234 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1119 0.003 0.0827" pos="0.13055 0.036 0.22904" rgba="0.237 0.533 0.858 1"/>
    </body>
    <body name="Window_0" pos="4.5 1.745 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.695 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.645 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.735 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.5 1.745 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.685 0.03 0.025" pos="0 0.07 0.63" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.665 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.852 0.813 0.709 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.06 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.3672 4.143 0.5197" quat="0.05979 -0.00027 0.00027 0.99821">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.467 0.537 0.393 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.467 0.537 0.393 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2981 2.7509 0.7497" quat="0.80926 1e-05 -2e-05 -0.58745">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.781 0.703 0.341 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.781 0.703 0.341 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.278 0.488 0.39 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.6259 4.1799 0.6457" quat="0.36379 -2e-05 -6e-05 0.93148">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.272 0.716 0.328 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.7736 4.3281 0.6407" quat="0.21962 0 0 -0.97559">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.82 0.228 0.167 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BasketBall_0" pos="3.6246 4.2526 0.8185" quat="0.82731 0 0 0.56175">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Pencil_0" pos="2.1504 3.9921 0.5197" quat="0.67019 0 0 -0.74219">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.959 0.77 0.173 1"/>
    </body>
    <body name="Watch_0" pos="0.21 2.4686 0.7497" quat="0.97536 0 0 -0.22061">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.699 0.727 0.753 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="1.8022 3.9333 0.5197" quat="0.4497 3e-05 2e-05 0.89318">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CreditCard_0" pos="3.8477 4.4099 0.8186" quat="0.13468 0 0 0.99089">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.302 0.701 0.348 1"/>
    </body>
    <body name="Vase_0" pos="0.1505 2.1567 0.7497" quat="0.90722 0 1e-05 0.42065">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.935 0.714 0.21 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.894 0.533 0.133 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.86 0.199 0.218 1"/>
    </body>
  </worldbody>
</mujoco>
