# Override: a Discovery Server container and multicast off (for networks that drop multicast).
#   docker-compose -f docker/docker-compose.yml -f docker/docker-compose.discovery.yml up --build
# The agents start once the server listens (its UDP port 11811 = 0x2E23 is bound): agents that
# came up before their server were seen to stall for seconds at a time once it appeared.
services:
  discovery:
    image: multi-sgraphs:latest
    entrypoint: ["fastdds", "discovery", "-i", "0", "-l", "198.18.0.2", "-p", "11811"]
    command: []
    healthcheck:
      test: ["CMD-SHELL", "grep -qi ':2E23 ' /proc/net/udp"]
      interval: 1s
      timeout: 1s
      retries: 30
    networks:
      sgraphs: {ipv4_address: 198.18.0.2}
  agent-a:
    depends_on: {discovery: {condition: service_healthy}}
    volumes:
      - ./agent_discovery.yaml:/etc/sgraphs/agent.yaml:ro
  agent-b:
    depends_on: {discovery: {condition: service_healthy}}
    volumes:
      - ./agent_discovery.yaml:/etc/sgraphs/agent.yaml:ro
