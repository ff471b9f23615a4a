# A corridor with identical rooms on both sides: the same size, door and clutter (same clutter
# seed) in every room, so rooms are indistinguishable up to a rotation. The case that room
# descriptors with fine-grained content are meant to solve: matching must not rely on content
# alone. Format: sim/README.md.
name: symmetric_corridor
description: six identical rooms along a corridor, two robots from opposite ends
building:
  seed: 5
  floor_z: 0.0
  ceiling_height: 2.7
  wall_thickness: 0.2
  door_height: 2.1
  door_width: 1.0
rooms:
  - {name: north_1, min: [0.0, 1.2], max: [5.8, 6.2], doors: [south], clutter: {boxes: 4, pillars: 1, seed: 42}}
  - {name: north_2, min: [6.0, 1.2], max: [11.8, 6.2], doors: [south], clutter: {boxes: 4, pillars: 1, seed: 42}}
  - {name: north_3, min: [12.0, 1.2], max: [17.8, 6.2], doors: [south], clutter: {boxes: 4, pillars: 1, seed: 42}}
  - {name: south_1, min: [0.0, -6.2], max: [5.8, -1.2], doors: [north], clutter: {boxes: 4, pillars: 1, seed: 42}}
  - {name: south_2, min: [6.0, -6.2], max: [11.8, -1.2], doors: [north], clutter: {boxes: 4, pillars: 1, seed: 42}}
  - {name: south_3, min: [12.0, -6.2], max: [17.8, -1.2], doors: [north], clutter: {boxes: 4, pillars: 1, seed: 42}}
corridors:
  - {name: corridor, min: [0.0, -1.0], max: [17.8, 1.0]}
robots:
  - name: a
    start: {position: [1.0, 0.0], yaw_deg: 0}
    rooms: [north_1, north_2, north_3, south_3]
    speed: 1.0
    turn_rate_deg: 60
  - name: b
    start: {position: [16.8, 0.0], yaw_deg: 180}
    rooms: [south_3, south_2, south_1, north_1]
    speed: 1.0
    turn_rate_deg: 60
