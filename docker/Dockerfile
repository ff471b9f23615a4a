# One image for every agent: Debian 12 with the project built by its own setup script.
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive
COPY . /src
WORKDIR /src
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends ca-certificates \
    && scripts/setup && rm -rf /var/lib/apt/lists/*
ENTRYPOINT ["/src/build/bin/sgraphs-agent"]
CMD ["--config", "/src/docker/agent.yaml"]
