# The compose agents' config with a Discovery Server instead of multicast
# (docker-compose.discovery.yml mounts it over /etc/sgraphs/agent.yaml).
dds:
  domain_id: 23
  shared_memory: false
  interfaces: [eth0]
  multicast: false
  discovery_server: "198.18.0.2:11811#0"   # the `discovery` service
input:
  type: sim
  scenario: construction_site
  rate: 1.0
agent:
  linger_s: 30
