<mujoco model="bedroom_train_15">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 2.15 0.05" material="floor" pos="1.75 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 2.15 0.05" material="wall" pos="1.75 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.49 0.05 1.25" material="wall" pos="3.55 0.39 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.55 1.33 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.53 1.33 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.485 1.66 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.16 0.05 1.25" material="wall" pos="3.55 2.94 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.8431 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.382 0.299 0.139 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.925 0.893 0.877 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.643 0.338 0.264 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.382 0.299 0.139 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.7711 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.545" rgba="0.437 0.289 0.149 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.26" pos="-0.202 0 0.26" rgba="0.437 0.289 0.149 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.26" pos="0.202 0 0.26" rgba="0.437 0.289 0.149 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.46" rgba="0.46 0.282 0.156 1"/>
    </body>
    <body name="Desk_0" pos="2.758 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.552 0.3 0.025" pos="0 0 0.725" rgba="0.515 0.387 0.199 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.522 0 0.35" rgba="0.515 0.387 0.199 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.522 0 0.35" rgba="0.515 0.387 0.199 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.502 0.01 0.06" pos="0 0.27 0.64" rgba="0.381 0.315 0.158 1"/>
    </body>
    <body name="Dresser_0" pos="1.3893 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.64798 0.25 0.4527" pos="0 0 0.4527" rgba="0.584 0.371 0.23 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.61798 0.006 0.1309" pos="0 0.253 0.1509" rgba="0.665 0.471 0.368 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.61798 0.006 0.1309" pos="0 0.253 0.4527" rgba="0.665 0.471 0.368 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.61798 0.006 0.1309" pos="0 0.253 0.75449" rgba="0.665 0.471 0.368 1"/>
    </body>
    <body name="Painting_0" pos="3.5 3.3762 1.3931" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.44886 0.015 0.2274" pos="0 0.015 0.2274" rgba="0.53 0.381 0.224 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.39886 0.003 0.1774" pos="0 0.032 0.2274" rgba="0.363 0.52 0.384 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17949 0.003 0.07096" pos="-0.11966 0.036 0.27288" rgba="0.206 0.553 0.87 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11966 0.003 0.06209" pos="0.1396 0.036 0.18192" rgba="0.27 0.663 0.368 1"/>
    </body>
    <body name="Window_0" pos="2.61 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.4 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.35 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.44 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.61 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.39 0.03 0.025" pos="0 0.07 0.63" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.917 0.927 0.926 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.5 1.98 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3709 2.7932 0.5197" quat="0.64382 0.00011 -1e-05 -0.76518">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.445 0.474 0.407 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.445 0.474 0.407 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.0188 0.2819 0.7497" quat="0.89357 0 0 0.44892">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.832 0.695 0.364 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.832 0.695 0.364 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.926 0.939 0.921 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.6394 0.5001 0.7497" quat="0.96144 -6e-05 2e-05 -0.275">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.197 0.204 0.205 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.5298 0.1993 0.9051" quat="0.53366 0 0 -0.8457">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.575 0.291 0.691 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Box_0" pos="0.2427 1.7714 0.5697" quat="0.94908 0 0 -0.31503">
      <geom name="Box_0_g0" type="box" group="1" size="0.1517 0.0906 0.1194" pos="0 0 0.1194" rgba="0.682 0.566 0.345 1"/>
    </body>
    <body name="Candle_0" pos="0.1973 3.2934 0.5197" quat="0.8571 -6e-05 0 -0.51515">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.93 0.829 0.516 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Laptop_0" pos="1.0002 0.2278 0.9051" quat="0.11307 1e-05 6e-05 0.99359">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.65 0.662 0.721 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.65 0.662 0.721 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Pencil_0" pos="2.3677 0.2257 0.7497" quat="0.19209 0 0 -0.98138">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.949 0.776 0.182 1"/>
    </body>
    <body name="Pen_0" pos="0.4236 2.3206 0.5197" quat="0.77622 0 0 -0.63046">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.834 0.07 0.13 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3528 3.2491 0.5197" quat="0.83397 0 0 -0.5518">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.57 0.331 0.677 1"/>
    </body>
    <body name="Bowl_0" pos="1.796 0.2465 0.9051" quat="0.31119 -6e-05 -5e-05 -0.95035">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.879 0.527 0.169 1"/>
    </body>
    <body name="DeskLamp_1" pos="2.7398 0.2441 0.7497" quat="0.55588 0 0 0.83126">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.197 0.182 0.188 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.197 0.182 0.188 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.3 0.417 0.377 1"/>
    </body>
  </worldbody>
</mujoco>
