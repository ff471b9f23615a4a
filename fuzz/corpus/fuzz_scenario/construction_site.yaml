# The paper's experiment (Multi S-Graphs, Fernandez-Cortizas et al.): one floor with a wing of
# rooms on the right, a wing on the left and one central room. Robot a walks the right wing and
# the central room, robot b the left wing and the central room; the central room is the only
# place both see. Format: sim/README.md.
name: construction_site
description: two robots, right and left wings, one shared central room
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
