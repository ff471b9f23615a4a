# A fleet for scripts/launch_lan: one agent per robot, each on its own host (ssh), DDS on the
# robot's LAN interface. Each host needs the project installed (sgraphs-agent on its PATH, or
# `agent:` naming it) and its data in input.path.
#   scripts/launch_lan configs/fleets/lan_fleet.yaml [--set key=value]...
set:                                   # for every robot ({name}: the robot's name)
  - dds.domain_id=23
  - dds.shared_memory=false
  - input.type=dataset
  - input.path=/data/{name}
  - output.dir=/var/lib/sgraphs/{name}
robots:
  - name: robot1
    host: robot@192.168.1.11            # ssh destination; `local` runs it here
    interface: wlan0                    # name or address
  - name: robot2
    host: robot@192.168.1.12
    interface: wlan0
    # Where multicast does not reach (some Wi-Fi), list the other robots (multicast goes off):
    # peers: [192.168.1.11]
# Or a Discovery Server, started first on its host; then give each robot
#   discovery_server: "192.168.1.10:11811#0"
# discovery_server: {host: robot@192.168.1.10, address: 192.168.1.10, port: 11811, id: 0}
