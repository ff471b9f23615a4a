# One robot on a LAN. Copy per robot and change agent.name; name the robot's LAN interface
# (or its address) so that DDS uses it and nothing else.
agent:
  name: robot1
dds:
  domain_id: 23
  interfaces: [eth0]          # or [198.18.0.11]
  shared_memory: false        # one agent per host: SHM buys nothing
  # Where multicast is unreliable (Wi-Fi), list the other robots and turn multicast off:
  # multicast: false
  # initial_peers: [198.18.0.12, 198.18.0.13]
  # Or use a Discovery Server (`fastdds discovery -i 0 -l 198.18.0.1 -p 11811`):
  # discovery_server: "198.18.0.1:11811#0"
input:
  type: dataset
  path: /data/robot1          # scans/ + odometry.tum, as `sgraphs-sim export` writes them
  rate: 1.0
output:
  dir: /var/lib/sgraphs/robot1
