# An office floor: one corridor, twelve rooms of different sizes, four robots. Each robot shares
# one room with two others (a-b south_3, a-c north_3, b-d south_4, c-d north_6), so alignments
# can be found pairwise and chained. Format: sim/README.md.
name: office_4
description: twelve rooms along one corridor, four robots with pairwise overlaps
building:
  seed: 4
  floor_z: 0.0
  ceiling_height: 2.6
  wall_thickness: 0.2
  door_height: 2.1
  door_width: 0.9
rooms:
  - {name: north_1, min: [0.0, 1.2], max: [5.8, 6.2], doors: [south]}
  - {name: north_2, min: [6.0, 1.2], max: [10.8, 5.7], doors: [{side: south, offset: -1.0}], clutter: {boxes: 2, pillars: 1}}
  - {name: north_3, min: [11.0, 1.2], max: [17.8, 7.2], doors: [{side: south, offset: 1.5}], clutter: {boxes: 5, pillars: 2}}
  - {name: north_4, min: [18.0, 1.2], max: [23.8, 5.2], doors: [south], clutter: {boxes: 3, pillars: 0}}
  - {name: north_5, min: [24.0, 1.2], max: [29.8, 6.7], doors: [{side: south, offset: -1.5}], clutter: {boxes: 4, pillars: 1}}
  - {name: north_6, min: [30.0, 1.2], max: [35.8, 5.9], doors: [south], clutter: {boxes: 3, pillars: 2}}
  - {name: south_1, min: [0.0, -5.7], max: [4.8, -1.2], doors: [north], clutter: {boxes: 2, pillars: 1}}
  - {name: south_2, min: [5.0, -6.7], max: [11.8, -1.2], doors: [{side: north, offset: 2.0}], clutter: {boxes: 5, pillars: 1}}
  - {name: south_3, min: [12.0, -5.2], max: [17.8, -1.2], doors: [north], clutter: {boxes: 3, pillars: 1}}
  - {name: south_4, min: [18.0, -6.2], max: [24.8, -1.2], doors: [{side: north, offset: -1.8}], clutter: {boxes: 4, pillars: 0}}
  - {name: south_5, min: [25.0, -5.9], max: [30.8, -1.2], doors: [north], clutter: {boxes: 3, pillars: 2}}
  - {name: south_6, min: [31.0, -5.4], max: [35.8, -1.2], doors: [north], clutter: {boxes: 2, pillars: 1}}
corridors:
  - {name: corridor, min: [0.0, -1.0], max: [35.8, 1.0]}
robots:
  - {name: a, start: {position: [1.0, 0.0], yaw_deg: 0}, rooms: [north_1, north_2, north_3, south_3], speed: 1.0, turn_rate_deg: 60}
  - {name: b, start: {position: [2.5, -0.4], yaw_deg: 90}, rooms: [south_1, south_2, south_3, south_4], speed: 1.0, turn_rate_deg: 60}
  - {name: c, start: {position: [34.8, 0.0], yaw_deg: 180}, rooms: [north_6, north_5, north_4, north_3], speed: 1.0, turn_rate_deg: 60}
  - {name: d, start: {position: [33.0, 0.4], yaw_deg: -90}, rooms: [south_6, south_5, south_4, north_6], speed: 1.0, turn_rate_deg: 60}
