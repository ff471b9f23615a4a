# Eight rooms of one size along a corridor, each furnished differently; two robots from the
# two ends share exactly one room (south_2). Every other room of the same size is a
# look-alike by its walls: only the shared room's content tells the match apart. Format:
# sim/README.md.
name: one_shared_room
description: eight same-size rooms, two robots sharing one of them
building:
  seed: 21
  floor_z: 0.0
  ceiling_height: 2.7
  wall_thickness: 0.2
  door_height: 2.1
  door_width: 1.0
rooms:
  - {name: north_1, min: [0.0, 1.2], max: [5.8, 6.2], doors: [south], clutter: {boxes: 3, pillars: 1}}
  - {name: north_2, min: [6.0, 1.2], max: [11.8, 6.2], doors: [south], clutter: {boxes: 4, pillars: 0}}
  - {name: north_3, min: [12.0, 1.2], max: [17.8, 6.2], doors: [south], clutter: {boxes: 2, pillars: 2}}
  - {name: north_4, min: [18.0, 1.2], max: [23.8, 6.2], doors: [south], clutter: {boxes: 5, pillars: 1}}
  - {name: south_1, min: [0.0, -6.2], max: [5.8, -1.2], doors: [north], clutter: {boxes: 2, pillars: 1}}
  - {name: south_2, min: [6.0, -6.2], max: [11.8, -1.2], doors: [north], clutter: {boxes: 4, pillars: 2}}
  - {name: south_3, min: [12.0, -6.2], max: [17.8, -1.2], doors: [north], clutter: {boxes: 3, pillars: 0}}
  - {name: south_4, min: [18.0, -6.2], max: [23.8, -1.2], doors: [north], clutter: {boxes: 1, pillars: 2}}
corridors:
  - {name: corridor, min: [0.0, -1.0], max: [23.8, 1.0]}
robots:
  - name: a
    start: {position: [1.0, 0.0], yaw_deg: 0}
    rooms: [north_1, south_1, north_2, south_2]
    speed: 1.0
    turn_rate_deg: 60
  - name: b
    start: {position: [22.8, 0.0], yaw_deg: 180}
    rooms: [north_4, south_4, north_3, south_2]
    speed: 1.0
    turn_rate_deg: 60
