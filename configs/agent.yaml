# Defaults of sgraphs-agent. Every key the agent knows is here; a key not listed is an error.
# Order of precedence: this file (compiled in), then --config FILE, then --set key=value.
agent:
  name: ""               # unique per robot; empty = the host name
  linger_s: -1           # after the input ends, serve peers this long (s), then exit; -1 = until signalled
  status_period_s: 1.0   # AgentStatus period (s)
  stats_period_s: 2.0    # stats.json rewrite period (s)

input:
  type: none             # none (bare peer) | sim | dataset
  scenario: construction_site   # input.type sim: built-in name or a scenario file
  seed: 1
  robot: ""              # which robot of the scenario this agent is
  path: ""               # input.type dataset: DIR/<robot> written by `sgraphs-sim export`
  rate: 1.0              # replay speed (1 = real time); 0 = as fast as possible
  start_unix_s: 0        # wall-clock instant of robot time 0, shared by agents started together; 0 = now

dds:
  domain_id: 0           # 0..232; ports 7400 + 250 * domain
  shared_memory: true    # SHM transport beside UDPv4 (off across containers without shared IPC)
  multicast: true        # multicast discovery; false = initial_peers / discovery_server only
  initial_peers: []      # ["198.18.0.2", "198.18.0.3:7412"]; no port = the domain's well-known ones
  discovery_server: ""   # "IP:PORT[#ID]" of a `fastdds discovery` server; "" = no server
  profiles_file: ""      # Fast DDS XML profiles; its default participant profile replaces the above
  interfaces: [127.0.0.1]  # addresses or interface names DDS may use; nothing else is touched
  liveliness_lease_s: 2.0  # a silent peer is dropped after this long (s)
  bulk_bytes_per_s: 4000000  # flow controller rate of room geometry (bytes/s)
  max_instances: 20000   # rooms / planes per keyed topic (Fast DDS' default of 10 drops writes)
  user_multicast: ""     # "" = user data unicast per reader; "239.255.0.2" = one multicast send

security:                # DDS Security (PKI-DH, Access-Permissions, AES-GCM-GMAC); off = any participant may join
  enabled: false
  dir: ""                # what `scripts/make_pki DIR --agents ...` wrote; files found by agent.name
  identity_ca: ""        # each path "" = its place under dir: ca/identity_ca.pem
  permissions_ca: ""     # ca/permissions_ca.pem
  governance: ""         # governance.p7s
  certificate: ""        # <agent.name>/cert.pem
  private_key: ""        # <agent.name>/key.pem
  permissions: ""        # <agent.name>/permissions.p7s

limits:                  # bounds on samples received from peers
  max_descriptor_cells: 36000
  max_geometry_points: 400000
  max_alignment_rooms: 4096
  unit_tolerance: 0.001  # | |n| - 1 | allowed for normals and quaternions

publish:                 # our vertices go out again only when they changed (paper §III-D)
  angle_deg: 1.0         # a plane normal turned more than this
  distance_m: 0.02       # a plane offset / room centre moved more than this (m)
  extent_m: 0.10         # an extent changed more than this (m)
  descriptor_keyframes: 10   # rebuild a room's descriptor after this many new keyframes in it
  descriptor_growth: 0.25    # ... and this fraction more keyframes than its last revision had
  descriptor_shift_m: 0.10   # ... or when its centre moved more than this (m)
  room_keyframe_voxel_m: 0.1 # voxel of the room keyframe (union of the room's keyframe clouds)
  broker_period_s: 0.5   # one Graph Broker matching round per this many wall seconds

fusion:                  # peers' maps in ours: T_self_peer refined by associated rooms and walls
  prior_sigma_m: 0.05    # the broker's (VGICP) estimate as prior: its largest translational sigma
  prior_sigma_deg: 1.0   # ... and at least this rotational sigma
  room_distance_m: 1.0   # a peer room is ours when the centres are closer than this (XY)
  room_sigma_m: 0.05     # weight of a room-room factor (both maps' errors)
  plane_sigma_m: 0.03    # weight of a wall-wall factor: offset ...
  plane_sigma_deg: 1.0   # ... and normal
  republish_m: 0.005     # our refined alignment goes out again when it moved more than this
  republish_deg: 0.05    # ... or turned more than this

slam:                    # the local S-Graph (agent/slam/slam_config.hpp has every knob)
  keyframe_distance_m: 1.0
  keyframe_angle_deg: 15.0
  voxel_m: 0.1           # keyframe cloud downsampling (m)
  ransac_distance_m: 0.05
  min_room_width_m: 1.0
  min_corridor_width_m: 0.5
  window_keyframes: 20
  full_every_keyframes: 10
  asynchronous: false    # optimise on a worker thread (true) or in line (deterministic replays)

broker:                  # the Graph Broker (broker/broker_config.hpp)
  descriptor_threshold: 0.13   # Scan Context distance below which rooms are candidates
  candidates_per_room: 5
  max_fitness: 0.5       # VGICP fitness d_t
  min_inlier_ratio: 0.85
  geometry_voxel_m: 0.2  # voxel of the room geometry sent to a peer that asks (m)
  geometry_refresh_s: 20.0   # ask again for a peer room's geometry only when its revision is this much newer (robot s)
  max_geometry_bytes: 524288   # larger RoomGeometry samples from peers are rejected
  consistency_translation_m: 0.3
  consistency_rotation_deg: 3.0

output:
  dir: out/agent         # trajectory.tum, map.json, stats.json, ... land here

log:
  level: info            # trace | debug | info | warn | error | off
  file: ""               # also log here when set

synthetic:               # transport test input: publish made-up samples
  rooms: 0               # RoomDescriptor + RoomVertex samples
  planes: 0              # PlaneVertex samples
  geometry_points: 0     # size of the RoomGeometry answered to a request
  request_geometry: false  # ask each peer for the geometry of its first room
