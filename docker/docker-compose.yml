# N agents on one private bridge network (198.18.0.0/24, multicast works inside it).
#   docker compose -f docker/docker-compose.yml up --build
# Add a robot: copy a service, change its name, input.robot and address.
# Outputs land in ./out/compose/<robot>/ on the host.
x-agent: &agent
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: multi-sgraphs:latest
  volumes:
    - ../out/compose:/out
  networks: [sgraphs]

services:
  agent-a:
    <<: *agent
    command: ["--config", "/src/docker/agent.yaml", "--set", "agent.name=a",
              "--set", "input.robot=a", "--set", "output.dir=/out/a"]
    networks:
      sgraphs: {ipv4_address: 198.18.0.11}
  agent-b:
    <<: *agent
    command: ["--config", "/src/docker/agent.yaml", "--set", "agent.name=b",
              "--set", "input.robot=b", "--set", "output.dir=/out/b"]
    networks:
      sgraphs: {ipv4_address: 198.18.0.12}

networks:
  sgraphs:
    driver: bridge
    ipam:
      config:
        - subnet: 198.18.0.0/24
