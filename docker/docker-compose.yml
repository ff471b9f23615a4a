# N agents, one container per robot, on one private bridge network (multicast works inside it).
#   docker-compose -f docker/docker-compose.yml up --build      (or: docker compose -f ...)
# Add a robot: copy a service, change its name, input.robot, output.dir and address.
# Outputs land in ./out/compose/<robot>/ (or $SGRAPHS_OUT/<robot>/) on the host.
# Optional environment: SGRAPHS_RATE (replay speed, default 1), SGRAPHS_START_UNIX_S (a shared
# robot-time origin; 0 = each agent's start), SGRAPHS_DOMAIN (DDS domain, default 23).
x-agent: &agent
  build:
    context: ..
    dockerfile: docker/Dockerfile
    network: host            # apt in the build; the containers themselves stay on `sgraphs`
  image: multi-sgraphs:latest
  volumes:
    - ${SGRAPHS_OUT:-../out/compose}:/out
  networks: [sgraphs]

services:
  agent-a:
    <<: *agent
    command: ["--config", "/etc/sgraphs/agent.yaml", "--set", "agent.name=a",
              "--set", "input.robot=a", "--set", "output.dir=/out/a",
              "--set", "input.rate=${SGRAPHS_RATE:-1}",
              "--set", "input.start_unix_s=${SGRAPHS_START_UNIX_S:-0}",
              "--set", "dds.domain_id=${SGRAPHS_DOMAIN:-23}"]
    networks:
      sgraphs: {ipv4_address: 198.18.0.11}
  agent-b:
    <<: *agent
    command: ["--config", "/etc/sgraphs/agent.yaml", "--set", "agent.name=b",
              "--set", "input.robot=b", "--set", "output.dir=/out/b",
              "--set", "input.rate=${SGRAPHS_RATE:-1}",
              "--set", "input.start_unix_s=${SGRAPHS_START_UNIX_S:-0}",
              "--set", "dds.domain_id=${SGRAPHS_DOMAIN:-23}"]
    networks:
      sgraphs: {ipv4_address: 198.18.0.12}

networks:
  sgraphs:
    driver: bridge
    ipam:
      config:
        - subnet: 198.18.0.0/24
