<mujoco model="living_room_test_08">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.275 0.05" material="floor" pos="2.25 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.275 0.05" material="wall" pos="2.25 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="4.55 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.6 0.05 1.25" material="wall" pos="-0.05 3.75 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.7 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.7 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.37 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.175 0.05 1.25" material="wall" pos="-0.05 1.075 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.7315 3.81 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.05346 0.43 0.2" pos="0 0 0.2" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.95346 0.33 0.06" pos="0 0.08 0.46" rgba="0.642 0.292 0.265 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.05346 0.09 0.2" pos="0 -0.34 0.6" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.00346 0 0.52" rgba="0.526 0.239 0.217 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.00346 0 0.52" rgba="0.526 0.239 0.217 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.7315 2.636 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.474 0.294 0.025" pos="0 0 0.395" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.414 -0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.414 0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.414 -0.234 0.185" rgba="0.791 0.667 0.53 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.414 0.234 0.185" rgba="0.791 0.667 0.53 1"/>
    </body>
    <body name="TVStand_0" pos="2.9847 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.76435 0.22 0.25" pos="0 0 0.25" rgba="0.447 0.27 0.142 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.73435 0.006 0.105" pos="0 0.223 0.125" rgba="0.416 0.314 0.188 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.73435 0.006 0.105" pos="0 0.223 0.375" rgba="0.416 0.314 0.188 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 1.02 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41413 0.43 0.2" pos="0 0 0.2" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31413 0.33 0.06" pos="0 0.08 0.46" rgba="0.403 0.487 0.387 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41413 0.09 0.2" pos="0 -0.34 0.6" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36413 0 0.52" rgba="0.331 0.4 0.317 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36413 0 0.52" rgba="0.331 0.4 0.317 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.8153 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.882 0.861 0.787 1"/>
    </body>
    <body name="HousePlant_0" pos="4.27 3.6471 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.719 0.394 0.252 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.184 0.397 0.227 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.184 0.397 0.227 1"/>
    </body>
    <body name="Ottoman_0" pos="2.7352 1.5348 0" quat="0 0 0 1">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.584 0.571 0.496 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.687 0.672 0.584 1"/>
    </body>
    <body name="Painting_0" pos="2.938 0 1.2102" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.35766 0.015 0.32596" pos="0 0.015 0.32596" rgba="0.652 0.532 0.342 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.30766 0.003 0.27596" pos="0 0.032 0.32596" rgba="0.288 0.285 0.357 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13845 0.003 0.11038" pos="-0.0923 0.036 0.39115" rgba="0.816 0.233 0.206 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.0923 0.003 0.09659" pos="0.10768 0.036 0.26077" rgba="0.297 0.665 0.324 1"/>
    </body>
    <body name="Painting_1" pos="3.2997 4.25 1.4507" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.34065 0.015 0.25117" pos="0 0.015 0.25117" rgba="0.788 0.632 0.537 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.29065 0.003 0.20117" pos="0 0.032 0.25117" rgba="0.595 0.201 0.228 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13079 0.003 0.08047" pos="-0.08719 0.036 0.3014" rgba="0.836 0.234 0.179 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08719 0.003 0.07041" pos="0.10173 0.036 0.20093" rgba="0.581 0.31 0.721 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.0017 1.5417" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.669 0.515 0.312 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="4.5 2.29 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.05 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.0305 0.2256 0.4997" quat="0.99572 2e-05 0 -0.09245">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.40721 0.025 0.23618" pos="0 -0.02 0.37618" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.38721 0.004 0.21618" pos="0 0.007 0.37618" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.7107 1.4292 0.4397" quat="0.00854 0 6e-05 0.99996">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.867 0.886 0.9 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.867 0.886 0.9 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.3552 2.7509 0.4197" quat="1 0 0 0.00214">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.5965 0.2852 0.4997" quat="0.89568 0 1e-05 0.44471">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.28 0.477 0.635 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.811 0.218 0.22 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.9 0.528 0.147 1"/>
    </body>
    <body name="KeyChain_0" pos="2.0185 2.6303 0.4197" quat="0.61512 -3e-05 2e-05 -0.78843">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Candle_0" pos="2.296 3.6152 0.5197" quat="0.97549 -6e-05 -3e-05 0.22005">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.824 0.209 0.191 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="1.8706 3.6359 0.5197" quat="0.65933 0 0 -0.75185">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.709 0.691 0.72 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Newspaper_0" pos="1.7526 2.6584 0.4197" quat="0.99863 0 0 -0.05238">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.155 0.2065 0.0045" pos="0 0 0.0045" rgba="0.858 0.833 0.801 1"/>
    </body>
    <body name="Statue_0" pos="2.0175 3.8594 0.5197" quat="0.45238 0 0 -0.89182">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.276 0.308 0.336 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.276 0.308 0.336 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.276 0.308 0.336 1"/>
    </body>
    <body name="WateringCan_0" pos="0.3733 1.1743 0.5197" quat="0.99285 -1e-05 -1e-05 -0.11938">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.832 0.289 0.191 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.832 0.289 0.191 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.832 0.289 0.191 1"/>
    </body>
    <body name="Book_0" pos="1.02 3.7964 0.5197" quat="0.87339 0 0 0.48703">
      <geom name="Book_0_g0" type="box" group="1" size="0.0986 0.1237 0.0105" pos="0 0 0.0105" rgba="0.321 0.711 0.336 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1187 0.0075" pos="0.0991 0 0.0105" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TissueBox_0" pos="1.4556 3.7261 0.5197" quat="0.62128 0 0 0.78359">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0584" pos="0 0 0.0584" rgba="0.892 0.799 0.835 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1168" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="2.4374 3.8268 0.5197" quat="0.8295 -1e-05 -1e-05 -0.5585">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.692 0.818 0.891 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.692 0.818 0.891 1"/>
    </body>
    <body name="Bowl_0" pos="2.4057 0.3057 0.4997" quat="0.99573 3e-05 -7e-05 -0.09233">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.909 0.891 0.905 1"/>
    </body>
  </worldbody>
</mujoco>
