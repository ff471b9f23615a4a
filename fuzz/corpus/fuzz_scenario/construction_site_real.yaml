# construction_site (the paper's experiment, same floor, robots and routes) with the effects that
# break real systems, each at a realistic level (values and reasons: sim/README.md, "Effects").
name: construction_site_real
description: construction_site with every effect on at realistic levels (sim/README.md, "Effects")
building:
  seed: 11              # clutter layout (fixed per scenario; --seed changes drift and noise)
  floor_z: 0.0          # m
  ceiling_height: 2.8   # m
  wall_thickness: 0.2   # m
  door_height: 2.1      # m
  door_width: 1.0       # m
rooms:
  - {name: central, min: [-3.5, -3.0], max: [3.5, 3.0], doors: [east, west], clutter: {boxes: 4, pillars: 2}}
  - {name: right_1, min: [5.9, -9.4], max: [11.4, -3.3], doors: [west], clutter: {boxes: 4, pillars: 1}}
  - {name: right_2, min: [5.9, -3.1], max: [10.9, 2.9], doors: [west], clutter: {boxes: 3, pillars: 0}}
  - {name: right_3, min: [5.9, 3.1], max: [12.3, 9.4], doors: [west], clutter: {boxes: 5, pillars: 1}}
  - {name: left_1, min: [-11.0, -9.4], max: [-5.9, -4.1], doors: [east], clutter: {boxes: 3, pillars: 1}}
  - {name: left_2, min: [-10.4, -3.9], max: [-5.9, 1.6], doors: [east], clutter: {boxes: 4, pillars: 0}}
  - {name: left_3, min: [-12.0, 1.8], max: [-5.9, 9.4], doors: [east], clutter: {boxes: 4, pillars: 2}}
corridors:
  - {name: right_corridor, min: [3.7, -9.4], max: [5.7, 9.4]}
  - {name: left_corridor, min: [-5.7, -9.4], max: [-3.7, 9.4]}
robots:
  - name: a
    start: {position: [4.7, 8.5], yaw_deg: -90}
    rooms: [central, right_2, right_1, right_3]
    speed: 1.0            # m/s
    turn_rate_deg: 60     # deg/s, turns in place
    sensor_height: 0.6    # m
    lidar: vlp16
  - name: b
    start: {position: [-4.7, -8.5], yaw_deg: 90}
    rooms: [central, left_2, left_3, left_1]
    speed: 1.0
    turn_rate_deg: 60
    sensor_height: 0.6
    lidar: vlp16
effects:
  motion_distortion: true          # a spinning LiDAR: 100 ms sweep while walking at 1 m/s
  sway:                            # Spot-like trot: the body rolls and pitches with the steps
    roll: {amplitude_deg: 1.5, frequency_hz: 1.9}
    pitch: {amplitude_deg: 1.0, frequency_hz: 2.2}
    imu_sigma_deg: 0.05            # attitude noise of the IMU-aided odometry
  wall_relief: {amplitude: 0.01, wavelength: 1.5}   # m: unfinished plaster / panels
  round_clutter: {cylinders: 2, spheres: 1}         # per room: bins, buckets, cable drums
  glass:                           # window bands: rays pass through
    - {space: central, side: south, z_min: 0.9, z_max: 2.0}    # to the outside: rays are lost
    - {space: right_2, side: west, z_min: 0.9, z_max: 2.0}     # partition to the corridor
    - {space: left_3, side: east, z_min: 0.9, z_max: 2.0}
  people: {count: 3, speed: 1.2, radius: 0.25, height: 1.8}   # both corridors and the central room
