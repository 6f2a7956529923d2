<mujoco model="bedroom_test_04">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.275 0.05" material="floor" pos="1.875 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.275 0.05" material="wall" pos="1.875 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.375 0.05 1.25" material="wall" pos="3.8 1.275 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.8 3.1 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.78 3.1 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.735 3.43 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.4 0.05 1.25" material="wall" pos="3.8 3.95 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.9116 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.548 0.382 0.246 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.901 0.925 0.871 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.348 0.4 0.545 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.548 0.382 0.246 1"/>
    </body>
    <body name="SideTable_0" pos="2.0166 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.265 0.225 0.025" pos="0 0 0.618" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2965" pos="-0.235 0 0.2965" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2965" pos="0.235 0 0.2965" rgba="0.775 0.688 0.464 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.215 0.01 0.06" pos="0 0.195 0.533" rgba="0.445 0.279 0.198 1"/>
    </body>
    <body name="Desk_0" pos="0.31 2.8238 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.604 0.3 0.025" pos="0 0 0.725" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.574 0 0.35" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.574 0 0.35" rgba="0.789 0.64 0.47 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.554 0.01 0.06" pos="0 0.27 0.64" rgba="0.666 0.511 0.309 1"/>
    </body>
    <body name="Chair_0" pos="0.73 2.8238 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.698 0.477 0.328 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.698 0.477 0.328 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.698 0.477 0.328 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.698 0.477 0.328 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.698 0.477 0.328 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.698 0.477 0.328 1"/>
    </body>
    <body name="Dresser_0" pos="1.2819 3.99 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.59875 0.25 0.46111" pos="0 0 0.46111" rgba="0.676 0.51 0.32 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.56875 0.006 0.1337" pos="0 0.253 0.1537" rgba="0.429 0.305 0.142 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.56875 0.006 0.1337" pos="0 0.253 0.46111" rgba="0.429 0.305 0.142 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.56875 0.006 0.1337" pos="0 0.253 0.76852" rgba="0.429 0.305 0.142 1"/>
    </body>
    <body name="Painting_0" pos="1.3512 0 1.4173" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42208 0.015 0.31943" pos="0 0.015 0.31943" rgba="0.682 0.535 0.294 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37208 0.003 0.26943" pos="0 0.032 0.31943" rgba="0.414 0.285 0.38 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16744 0.003 0.10777" pos="-0.11163 0.036 0.38331" rgba="0.181 0.537 0.885 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11163 0.003 0.0943" pos="0.13023 0.036 0.25554" rgba="0.813 0.206 0.236 1"/>
    </body>
    <body name="Window_0" pos="2.58 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.47 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.42 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.51 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.58 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.46 0.03 0.025" pos="0 0.07 0.63" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.843 0.805 0.716 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.75 3.75 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.5425 0.4182 0.5197" quat="1 8e-05 -9e-05 -0.00188">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.298 0.44 0.622 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.298 0.44 0.622 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.0432 0.3175 0.6427" quat="0.81318 1e-05 -2e-05 -0.58201">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.654 0.721 0.704 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.654 0.721 0.704 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.893 0.924 0.905 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.2365 3.9513 0.9219" quat="0.96473 -6e-05 -2e-05 0.26323">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.98 0.736 0.19 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.4076 2.4675 0.7497" quat="0.72175 0 0 0.69216">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.235 0.577 0.846 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pencil_0" pos="0.2763 2.8991 0.7497" quat="0.61912 0 0 0.78529">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.957 0.805 0.204 1"/>
    </body>
    <body name="CellPhone_0" pos="1.0399 0.3379 0.5197" quat="0.38036 0 0 0.92484">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.147 0.148 0.205 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="BasketBall_0" pos="1.4852 3.9986 0.9219" quat="0.97081 0 0 0.23985">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Bowl_0" pos="1.0258 4.0023 0.9219" quat="0.08255 7e-05 3e-05 0.99659">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.97 0.923 0.923 1"/>
    </body>
    <body name="Cloth_0" pos="1.3547 0.3572 0.5197" quat="0.99179 0 0 0.12788">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1606 0.1278 0.0074" pos="0 0 0.0074" rgba="0.533 0.487 0.588 1"/>
    </body>
    <body name="Book_0" pos="0.2457 3.2481 0.7497" quat="0.46057 0 0 -0.88762">
      <geom name="Book_0_g0" type="box" group="1" size="0.0864 0.1078 0.0197" pos="0 0 0.0197" rgba="0.541 0.47 0.606 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1028 0.0167" pos="0.0869 0 0.0197" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Candle_0" pos="0.183 2.9322 0.7497" quat="0.39419 -2e-05 -4e-05 0.91903">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.798 0.169 0.225 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="0.8261 4.051 0.9219" quat="0.71412 0 0 0.70003">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0509" pos="0 0 0.0509" rgba="0.616 0.78 0.829 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1018" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="0.4558 3.0609 0.7497" quat="0.81303 2e-05 -3e-05 -0.58222">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.2062 2.4985 0.7497" quat="0.71488 0 0 0.69925">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
  </worldbody>
</mujoco>
