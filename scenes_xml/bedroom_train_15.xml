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
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.57 0.05 1.25" material="wall" pos="0.47 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.49 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.49 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.82 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.33 0.05 1.25" material="wall" pos="3.27 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.55 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.2767 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.576 0.343 0.215 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.874 0.868 0.945 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.645 0.294 0.254 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.576 0.343 0.215 1"/>
    </body>
    <body name="SideTable_0" pos="2.2837 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.267 0.225 0.025" pos="0 0 0.53" rgba="0.651 0.484 0.344 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2525" pos="-0.237 0 0.2525" rgba="0.651 0.484 0.344 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2525" pos="0.237 0 0.2525" rgba="0.651 0.484 0.344 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.217 0.01 0.06" pos="0 0.195 0.445" rgba="0.653 0.478 0.322 1"/>
    </body>
    <body name="SideTable_1" pos="0.2947 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.242 0.225 0.025" pos="0 0 0.546" rgba="0.769 0.693 0.484 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2605" pos="-0.212 0 0.2605" rgba="0.769 0.693 0.484 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2605" pos="0.212 0 0.2605" rgba="0.769 0.693 0.484 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.192 0.01 0.06" pos="0 0.195 0.461" rgba="0.762 0.659 0.488 1"/>
    </body>
    <body name="Desk_0" pos="0.31 0.9613 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.634 0.3 0.025" pos="0 0 0.725" rgba="0.46 0.246 0.145 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.604 0 0.35" rgba="0.46 0.246 0.145 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.604 0 0.35" rgba="0.46 0.246 0.145 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.584 0.01 0.06" pos="0 0.27 0.64" rgba="0.426 0.25 0.156 1"/>
    </body>
    <body name="Dresser_0" pos="3.4329 3.49 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62656 0.25 0.43279" pos="0 0 0.43279" rgba="0.755 0.673 0.505 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59656 0.006 0.12426" pos="0 0.253 0.14426" rgba="0.577 0.382 0.247 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59656 0.006 0.12426" pos="0 0.253 0.43279" rgba="0.577 0.382 0.247 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59656 0.006 0.12426" pos="0 0.253 0.72132" rgba="0.577 0.382 0.247 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.26 0.9694 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.93 0.884 0.885 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="3.6423 0 1.1788" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.387 0.282 0.155 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.79 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.52 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.47 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.56 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.79 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.51 0.03 0.025" pos="0 0.07 0.63" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.49 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.583 0.588 0.628 1"/>
    </body>
    <body name="Window_1" pos="2.95 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.4 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.35 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.44 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.95 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.39 0.03 0.025" pos="0 0.07 0.63" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.37 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.616 0.62 0.605 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.14 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.3545 3.3735 0.5197" quat="0.09033 0.00017 0.0001 0.99591">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.898 0.928 0.912 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.898 0.928 0.912 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.4438 1.1639 0.7497" quat="0.79669 1e-05 -2e-05 -0.60438">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.666 0.713 0.737 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.666 0.713 0.737 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.298 0.49 0.42 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.9595 3.3614 0.8653" quat="0.61709 -4e-05 -5e-05 0.7869">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.33 0.727 0.345 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.0761 3.5973 0.8653" quat="0.98506 0 0 0.1722">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.214 0.545 0.842 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TissueBox_0" pos="2.3026 3.5103 0.5547" quat="0.81614 0 0 -0.57785">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0545" pos="0 0 0.0545" rgba="0.868 0.805 0.862 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.109" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Laptop_0" pos="3.8103 3.5274 0.8653" quat="0.97734 5e-05 -1e-05 -0.21167">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.682 0.726 0.69 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.682 0.726 0.69 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="TennisRacket_0" pos="0.283 0.6506 0.7497" quat="0.97189 -4e-05 0.0002 0.23543">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pen_0" pos="3.2961 3.4063 0.8653" quat="0.99999 0 0 0.00447">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.056 0.036 0.076 1"/>
    </body>
    <body name="Book_0" pos="0.1372 1.1965 0.7497" quat="1 0 0 -0.00173">
      <geom name="Book_0_g0" type="box" group="1" size="0.0907 0.1183 0.0146" pos="0 0 0.0146" rgba="0.309 0.332 0.32 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1133 0.0116" pos="0.0912 0 0.0146" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="0.8569 3.4166 0.5197" quat="0.90592 0 -8e-05 -0.42346">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.812 0.218 0.162 1"/>
    </body>
    <body name="Candle_0" pos="3.5393 3.6027 0.8653" quat="0.99993 0 0 0.01175">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.84 0.192 0.228 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Mug_0" pos="3.3411 3.5465 0.8653" quat="0.99497 -4e-05 5e-05 0.10021">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.168 0.206 0.189 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.168 0.206 0.189 1"/>
    </body>
    <body name="CD_1" pos="0.2544 3.5625 0.5707" quat="0.16807 0 0 -0.98578">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.291 0.686 0.372 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
