<mujoco model="bedroom_val_04">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="4.3 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.675 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.05 3.05 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.415 0.05 1.25" material="wall" pos="-0.05 3.435 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.57 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.57 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.24 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="1.11 0.05 1.25" material="wall" pos="-0.05 1.01 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 1.0123 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.647 0.462 0.333 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.837 0.905 0.944 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.341 0.425 0.566 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.647 0.462 0.333 1"/>
    </body>
    <body name="Desk_0" pos="0.7391 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.599 0.3 0.025" pos="0 0 0.725" rgba="0.748 0.621 0.503 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.569 0 0.35" rgba="0.748 0.621 0.503 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.569 0 0.35" rgba="0.748 0.621 0.503 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.549 0.01 0.06" pos="0 0.27 0.64" rgba="0.648 0.477 0.333 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.3971 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.51526 0.25 0.44365" pos="0 0 0.44365" rgba="0.744 0.643 0.477 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.48526 0.006 0.12788" pos="0 0.253 0.14788" rgba="0.529 0.395 0.254 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.48526 0.006 0.12788" pos="0 0.253 0.44365" rgba="0.529 0.395 0.254 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.48526 0.006 0.12788" pos="0 0.253 0.73942" rgba="0.529 0.395 0.254 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.9905 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.764 0.671 0.428 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="2.2659 0 1.0763" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.35439" pos="0 0.012 0.35439" rgba="0.963 0.905 0.925 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.32439" pos="0 0.026 0.35439" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="4.25 1.5737 1.2154" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36728 0.015 0.2927" pos="0 0.015 0.2927" rgba="0.78 0.717 0.394 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31728 0.003 0.2427" pos="0 0.032 0.2927" rgba="0.732 0.699 0.564 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.14277 0.003 0.09708" pos="-0.09518 0.036 0.35125" rgba="0.304 0.699 0.341 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09518 0.003 0.08495" pos="0.11105 0.036 0.23416" rgba="0.222 0.539 0.854 1"/>
    </body>
    <body name="Window_0" pos="1.305 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.445 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.395 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.485 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.305 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.435 0.03 0.025" pos="0 0.07 0.63" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.586 0.584 0.638 1"/>
    </body>
    <body name="Window_1" pos="1.24 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.24 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.5 0.03 0.025" pos="0 0.07 0.63" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.48 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.583 0.59 0.626 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.92 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8669 1.2859 0.5197" quat="0.69291 6e-05 0.00024 0.72102">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.481 0.508 0.422 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.481 0.508 0.422 1"/>
    </body>
    <body name="Pillow_1" pos="3.8672 0.628 0.5197" quat="0.75599 0.00011 1e-05 0.65458">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.653 0.302 0.297 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.653 0.302 0.297 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.9265 3.3154 0.7497" quat="0.67589 -2e-05 1e-05 -0.73701">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.677 0.701 0.703 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.677 0.701 0.703 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.929 0.935 0.8 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.5745 3.5941 0.7497" quat="0.93199 -6e-05 2e-05 -0.36249">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.14 0.146 0.206 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.1655 1.4726 0.887" quat="0.923 0 0 0.3848">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.282 0.713 0.347 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Candle_0" pos="0.3575 1.127 0.887" quat="0.94589 1e-05 -4e-05 0.3245">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.947 0.968 0.812 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Bowl_0" pos="0.1676 1.0274 0.887" quat="0.86733 -1e-05 -8e-05 -0.49773">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.3 0.726 0.378 1"/>
    </body>
    <body name="Vase_0" pos="1.1478 3.5131 0.7497" quat="0.82439 1e-05 1e-05 -0.56602">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.967 0.727 0.208 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.915 0.463 0.154 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.946 0.74 0.163 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.5596 3.3534 0.7497" quat="0.87227 0 0 -0.48903">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.867 0.761 0.587 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.867 0.761 0.587 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.867 0.761 0.587 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.867 0.761 0.587 1"/>
    </body>
    <body name="CellPhone_0" pos="0.3403 1.3741 0.887" quat="0.1982 0 0 0.98016">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.171 0.213 0.229 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Pen_0" pos="0.3764 3.3435 0.7497" quat="0.84659 0 0 -0.53225">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.063 0.054 0.078 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.2802 1.7139 0.887" quat="0.7599 0 0 -0.65004">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CD_1" pos="0.9607 3.5232 0.7497" quat="0.76756 0 0 0.64098">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.142 0.192 0.163 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
