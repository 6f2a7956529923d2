<mujoco model="bedroom_train_06">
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
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.025 0.05 1.25" material="wall" pos="4.3 0.925 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 2.4 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 2.4 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.235 2.73 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.5 0.05 1.25" material="wall" pos="4.3 3.35 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.6075 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.446 0.311 0.193 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.823 0.889 0.971 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.607 0.291 0.226 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.446 0.311 0.193 1"/>
    </body>
    <body name="SideTable_0" pos="0.4105 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.257 0.225 0.025" pos="0 0 0.548" rgba="0.7 0.473 0.322 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2615" pos="-0.227 0 0.2615" rgba="0.7 0.473 0.322 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2615" pos="0.227 0 0.2615" rgba="0.7 0.473 0.322 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.207 0.01 0.06" pos="0 0.195 0.463" rgba="0.685 0.462 0.326 1"/>
    </body>
    <body name="SideTable_1" pos="2.7825 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.235 0.225 0.025" pos="0 0 0.624" rgba="0.398 0.317 0.176 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2995" pos="-0.205 0 0.2995" rgba="0.398 0.317 0.176 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2995" pos="0.205 0 0.2995" rgba="0.398 0.317 0.176 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.185 0.01 0.06" pos="0 0.195 0.539" rgba="0.802 0.685 0.485 1"/>
    </body>
    <body name="Desk_0" pos="0.782 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.641 0.3 0.025" pos="0 0 0.725" rgba="0.679 0.512 0.338 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.611 0 0.35" rgba="0.679 0.512 0.338 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.611 0 0.35" rgba="0.679 0.512 0.338 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.591 0.01 0.06" pos="0 0.27 0.64" rgba="0.675 0.505 0.295 1"/>
    </body>
    <body name="Chair_0" pos="0.782 3.02 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.391 0.31 0.165 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.391 0.31 0.165 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.391 0.31 0.165 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.391 0.31 0.165 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.391 0.31 0.165 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.391 0.31 0.165 1"/>
    </body>
    <body name="Window_0" pos="1.745 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.505 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.455 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.545 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.745 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.495 0.03 0.025" pos="0 0.07 0.63" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.475 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.585 0.584 0.634 1"/>
    </body>
    <body name="Window_1" pos="0 1.69 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.48 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.43 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.52 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 1.69 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.47 0.03 0.025" pos="0 0.07 0.63" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.45 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.925 0.919 0.899 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 3.05 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.868 0.3763 0.5197" quat="0.99944 0.00021 0.00012 0.03357">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.342 0.449 0.556 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.342 0.449 0.556 1"/>
    </body>
    <body name="Pillow_1" pos="1.1722 0.3895 0.5197" quat="0.99961 8e-05 -9e-05 0.02796">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.948 0.937 0.876 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.948 0.937 0.876 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.3026 3.5419 0.7497" quat="0.32427 0 0 0.94596">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.208 0.187 0.18 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.208 0.187 0.18 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.948 0.935 0.877 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.4573 0.1136 0.5727" quat="0.8621 -5e-05 3e-05 -0.50674">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.612 0.286 0.692 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.7102 3.4586 0.7497" quat="0.50997 0 0 0.86019">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.956 0.759 0.176 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.4025 0.3133 0.5727" quat="0.39049 0 0 0.92061">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.884 0.72 0.607 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.884 0.72 0.607 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.884 0.72 0.607 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.884 0.72 0.607 1"/>
    </body>
    <body name="CellPhone_0" pos="1.0734 3.4271 0.7497" quat="0.86072 0 0 0.50909">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.945 0.915 0.893 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="TissueBox_0" pos="2.7512 0.1635 0.6487" quat="0.99695 0 0 -0.07805">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0506" pos="0 0 0.0506" rgba="0.947 0.903 0.906 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1012" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3221 0.0874 0.5727" quat="0.21825 0 0 -0.97589">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.227 0.553 0.845 1"/>
    </body>
    <body name="KeyChain_0" pos="2.3695 0.2767 0.5197" quat="0.45334 0 -4e-05 0.89134">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
