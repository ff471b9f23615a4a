# A real building: one floor of Freiburg building 079 as scanned (shared/data/building_fr079,
# OctoMap, 8 cm voxels; some walls partly missing, real clutter). Nobody here designed it, so
# scans have real-world irregularities. There is no room ground truth: robots follow explicit
# waypoints (corridor, and a few steps into rooms through doorways); poses, odometry and scans
# are simulated as for the box buildings. Format: sim/README.md.
name: fr079_corridor
description: two robots walking the corridor of a real building from opposite ends
world: {octree: building_fr079/geb079.bt}
building:
  floor_z: -0.2          # m, the scanned floor
  ceiling_height: 2.9    # m
robots:
  - name: a
    start: {position: [-5.0, -0.15], yaw_deg: 0}
    waypoints: [[17.0, -0.15], [17.0, 3.0], [17.0, -0.15], [27.0, -0.15]]
    speed: 0.8
    turn_rate_deg: 45
  - name: b
    start: {position: [27.0, -0.3], yaw_deg: 180}
    waypoints: [[2.8, -0.15], [2.8, -2.3], [2.8, -0.15], [-5.0, -0.15]]
    speed: 0.8
    turn_rate_deg: 45
