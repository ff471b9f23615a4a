# Agent `b` of two agents on one machine (see README: "Two agents by hand").
agent:
  name: b
dds:
  domain_id: 23
output:
  dir: out/by_hand/b
synthetic:
  rooms: 2
  planes: 8
  request_geometry: true
