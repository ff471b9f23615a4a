# Override: a Discovery Server container and multicast off (for networks that drop multicast).
#   docker-compose -f docker/docker-compose.yml -f docker/docker-compose.discovery.yml up --build
services:
  discovery:
    image: multi-sgraphs:latest
    entrypoint: ["fastdds", "discovery", "-i", "0", "-l", "198.18.0.2", "-p", "11811"]
    command: []
    networks:
      sgraphs: {ipv4_address: 198.18.0.2}
  agent-a:
    depends_on: [discovery]
    volumes:
      - ./agent_discovery.yaml:/etc/sgraphs/agent.yaml:ro
  agent-b:
    depends_on: [discovery]
    volumes:
      - ./agent_discovery.yaml:/etc/sgraphs/agent.yaml:ro
