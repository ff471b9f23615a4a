# Agent `a` of two agents on one machine (see README: "Two agents by hand").
agent:
  name: a
dds:
  domain_id: 23
output:
  dir: out/by_hand/a
synthetic:          # until you give it real input: a few made-up rooms and planes
  rooms: 3
  planes: 12
  geometry_points: 20000
