<mujoco model="bedroom_train_18">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.7 0.05 1.25" material="wall" pos="-0.05 3.15 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.67 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.825 0.05 1.25" material="wall" pos="-0.05 0.725 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.372 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.551 0.383 0.228 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.93 0.933 0.926 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.727 0.646 0.575 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.551 0.383 0.228 1"/>
    </body>
    <body name="SideTable_0" pos="3.457 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.245 0.225 0.025" pos="0 0 0.541" rgba="0.44 0.306 0.196 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.258" pos="-0.215 0 0.258" rgba="0.44 0.306 0.196 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.258" pos="0.215 0 0.258" rgba="0.44 0.306 0.196 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.195 0.01 0.06" pos="0 0.195 0.456" rgba="0.51 0.355 0.188 1"/>
    </body>
    <body name="SideTable_1" pos="1.305 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.227 0.225 0.025" pos="0 0 0.548" rgba="0.436 0.316 0.169 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2615" pos="-0.197 0 0.2615" rgba="0.436 0.316 0.169 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2615" pos="0.197 0 0.2615" rgba="0.436 0.316 0.169 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.177 0.01 0.06" pos="0 0.195 0.463" rgba="0.398 0.293 0.157 1"/>
    </body>
    <body name="Desk_0" pos="0.31 0.7273 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.634 0.3 0.025" pos="0 0 0.725" rgba="0.401 0.253 0.164 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.604 0 0.35" rgba="0.401 0.253 0.164 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.604 0 0.35" rgba="0.401 0.253 0.164 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.584 0.01 0.06" pos="0 0.27 0.64" rgba="0.683 0.501 0.361 1"/>
    </body>
    <body name="Chair_0" pos="0.73 0.7273 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.67 0.52 0.339 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.67 0.52 0.339 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.67 0.52 0.339 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.67 0.52 0.339 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.67 0.52 0.339 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.67 0.52 0.339 1"/>
    </body>
    <body name="Dresser_0" pos="3.0148 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.6228 0.25 0.41448" pos="0 0 0.41448" rgba="0.698 0.525 0.297 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.5928 0.006 0.11816" pos="0 0.253 0.13816" rgba="0.681 0.476 0.351 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.5928 0.006 0.11816" pos="0 0.253 0.41448" rgba="0.681 0.476 0.351 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.5928 0.006 0.11816" pos="0 0.253 0.6908" rgba="0.681 0.476 0.351 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.01 3.3275 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.773 0.661 0.437 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1 0.1606 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.974 0.862 0.786 1"/>
    </body>
    <body name="Window_0" pos="4.25 0.97 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.54 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.49 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.58 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.25 0.97 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.53 0.03 0.025" pos="0 0.07 0.63" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.51 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.915 0.943 0.914 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.35 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.5289 3.3437 0.5197" quat="0.02054 -0.00021 -0.00024 -0.99979">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.438 0.474 0.414 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.438 0.474 0.414 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.3951 3.5358 0.5657" quat="0.99101 -1e-05 0 -0.1338">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.154 0.193 0.173 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.154 0.193 0.173 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.296 0.422 0.386 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.1735 1.2644 0.7497" quat="0.58935 -4e-05 5e-05 -0.80788">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.945 0.715 0.169 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.9419 3.4554 0.5197" quat="0.07789 0 0 -0.99696">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.27 0.693 0.322 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Vase_0" pos="2.0456 3.4378 0.5197" quat="0.33107 -1e-05 1e-05 0.94361">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.624 0.325 0.729 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.908 0.537 0.145 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.926 0.492 0.152 1"/>
    </body>
    <body name="TeddyBear_0" pos="2.7275 0.303 0.8286" quat="0.91815 0 0 -0.39624">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.637 0.422 0.284 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.637 0.422 0.284 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.637 0.422 0.284 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.637 0.422 0.284 1"/>
    </body>
    <body name="Bowl_0" pos="0.3649 0.3661 0.7497" quat="0.9566 5e-05 -6e-05 0.2914">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.935 0.933 0.886 1"/>
    </body>
    <body name="Pencil_0" pos="0.4079 1.1908 0.7497" quat="0.75477 0 0 -0.65599">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.942 0.804 0.22 1"/>
    </body>
    <body name="KeyChain_0" pos="3.3305 0.1811 0.8287" quat="0.94186 3e-05 -3e-05 -0.336">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Cloth_0" pos="0.2569 0.7827 0.7497" quat="0.206 0 0 -0.97855">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1797 0.1299 0.0058" pos="0 0 0.0058" rgba="0.566 0.453 0.613 1"/>
    </body>
    <body name="Dumbbell_0" pos="3.152 0.2565 0.8287" quat="0.4813 0 0 -0.87655">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="TissueBox_0" pos="1.3575 3.5262 0.5727" quat="0.0835 0 0 -0.99651">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0552" pos="0 0 0.0552" rgba="0.872 0.803 0.852 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1104" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Mug_0" pos="0.1581 0.4808 0.7497" quat="0.20954 0.0001 0 -0.9778">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.635 0.338 0.716 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.635 0.338 0.716 1"/>
    </body>
    <body name="Watch_0" pos="3.3483 0.3512 0.8287" quat="0.33533 0 0 -0.9421">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.69 0.693 0.761 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CD_1" pos="1.8178 3.3933 0.5197" quat="0.98694 0 0 -0.16108">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.583 0.327 0.739 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
