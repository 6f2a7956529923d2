<mujoco model="bedroom_train_13">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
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
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.52 0.05 1.25" material="wall" pos="-0.05 3.33 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.36 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.36 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.03 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.005 0.05 1.25" material="wall" pos="-0.05 0.905 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 1.2649 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.78 0.656 0.508 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.866 0.893 0.934 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.42 0.508 0.438 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.78 0.656 0.508 1"/>
    </body>
    <body name="SideTable_0" pos="4.015 2.4699 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.265 0.225 0.025" pos="0 0 0.545" rgba="0.577 0.348 0.243 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.26" pos="-0.235 0 0.26" rgba="0.577 0.348 0.243 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.26" pos="0.235 0 0.26" rgba="0.577 0.348 0.243 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.215 0.01 0.06" pos="0 0.195 0.46" rgba="0.424 0.308 0.134 1"/>
    </body>
    <body name="Desk_0" pos="1.6305 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.54 0.3 0.025" pos="0 0 0.725" rgba="0.518 0.371 0.234 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.51 0 0.35" rgba="0.518 0.371 0.234 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.51 0 0.35" rgba="0.518 0.371 0.234 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.49 0.01 0.06" pos="0 0.27 0.64" rgba="0.393 0.273 0.177 1"/>
    </body>
    <body name="Chair_0" pos="1.6305 3.02 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.439 0.314 0.15 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.439 0.314 0.15 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.439 0.314 0.15 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.439 0.314 0.15 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.439 0.314 0.15 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.439 0.314 0.15 1"/>
    </body>
    <body name="Dresser_0" pos="1.1911 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62402 0.25 0.40146" pos="0 0 0.40146" rgba="0.763 0.643 0.5 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59402 0.006 0.11382" pos="0 0.253 0.13382" rgba="0.401 0.267 0.162 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59402 0.006 0.11382" pos="0 0.253 0.40146" rgba="0.401 0.267 0.162 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59402 0.006 0.11382" pos="0 0.253 0.6691" rgba="0.401 0.267 0.162 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.7524 3.51 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.877 0.914 0.845 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4.25 2.2577 1.2504" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.4481 0.015 0.26917" pos="0 0.015 0.26917" rgba="0.642 0.463 0.369 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.3981 0.003 0.21917" pos="0 0.032 0.26917" rgba="0.728 0.756 0.628 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17914 0.003 0.08767" pos="-0.11943 0.036 0.323" rgba="0.923 0.712 0.204 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11943 0.003 0.07671" pos="0.13933 0.036 0.21533" rgba="0.857 0.21 0.17 1"/>
    </body>
    <body name="Window_0" pos="1.215 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.655 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.605 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.695 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.215 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.645 0.03 0.025" pos="0 0.07 0.63" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.625 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.91 0.925 0.913 1"/>
    </body>
    <body name="Window_1" pos="2.44 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.67 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.62 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.71 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.44 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.66 0.03 0.025" pos="0 0.07 0.63" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.937 0.918 0.911 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.71 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8499 1.0216 0.5197" quat="0.72717 0.00023 7e-05 0.68646">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.593 0.259 0.264 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.593 0.259 0.264 1"/>
    </body>
    <body name="Pillow_1" pos="3.8713 1.6739 0.5197" quat="0.72616 0 0.00012 0.68752">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.323 0.359 0.309 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.323 0.359 0.309 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.6297 3.461 0.7497" quat="0.21812 1e-05 2e-05 0.97592">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.791 0.725 0.355 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.791 0.725 0.355 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.948 0.926 0.873 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.8106 0.3523 0.8026" quat="0.46183 -3e-05 6e-05 -0.88697">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.157 0.176 0.216 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.2783 0.2315 0.8026" quat="0.81082 0 0 0.5853">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.223 0.586 0.871 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="3.981 2.5018 0.5697" quat="0.40916 0 0 0.91246">
      <geom name="Book_0_g0" type="box" group="1" size="0.0979 0.1184 0.02" pos="0 0 0.02" rgba="0.936 0.495 0.17 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1134 0.017" pos="0.0984 0 0.02" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="1.5254 0.2136 0.8026" quat="0.83179 7e-05 -4e-05 0.55509">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.815 0.237 0.214 1"/>
    </body>
    <body name="Candle_0" pos="1.1321 0.2892 0.8026" quat="0.76976 -2e-05 -4e-05 0.63834">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.824 0.198 0.237 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Vase_0" pos="1.2716 3.2779 0.7497" quat="0.57017 -1e-05 1e-05 0.82153">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.327 0.485 0.62 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.223 0.536 0.872 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.956 0.773 0.239 1"/>
    </body>
    <body name="Dumbbell_0" pos="1.2734 3.5055 0.7497" quat="0.03182 0 0 0.99949">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CellPhone_0" pos="1.9937 3.5949 0.7497" quat="0.99895 0 0 -0.04581">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.912 0.957 0.913 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="KeyChain_0" pos="3.6975 0.5478 0.5197" quat="0.3221 -2e-05 1e-05 -0.94671">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.9682 0.5818 0.5197" quat="0.80826 -5e-05 4e-05 -0.58883">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.337 0.693 0.378 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
