# The image users build from a clone (`docker compose -f docker/docker-compose.yml up --build`):
# Debian 12 with the project's own setup script, then the daemon, simulator and evaluator built.
# The build stage needs network access for apt (compose builds with `network: host`).
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive
COPY . /src
WORKDIR /src
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends ca-certificates \
    && scripts/setup --no-build \
    && cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSGRAPHS_BUILD_TESTS=OFF \
       -DSGRAPHS_BUILD_BENCHMARKS=OFF >/dev/null \
    && cmake --build build -j "$(nproc)" --target sgraphs-agent sgraphs-sim sgraphs-eval \
    && ln -s /src/build/bin/sgraphs-agent /src/build/bin/sgraphs-sim /src/build/bin/sgraphs-eval /usr/local/bin/ \
    && mkdir -p /etc/sgraphs && cp docker/agent*.yaml /etc/sgraphs/ \
    && rm -rf /var/lib/apt/lists/*
ENTRYPOINT ["sgraphs-agent"]
CMD ["--config", "/etc/sgraphs/agent.yaml"]
