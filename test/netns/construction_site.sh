#!/usr/bin/env bash
# construction_site across network namespaces (root): robots a and b each in their own host
# namespace on one bridge (scripts/netns), DDS on each namespace's eth0, started by
# scripts/launch_lan, judged by check_run.py (alignment within 5 cm / 0.5 deg both ways, every
# ground-truth room in both maps). Discovery:
#   multicast  Fast DDS multicast discovery
#   peers      multicast off, each robot lists the other as its initial peer
#   discovery  multicast off, a Discovery Server (`fastdds discovery`) in a third namespace
#   test/netns/construction_site.sh MODE [--domain D] [--out DIR] [--loss PCT] [--set key=value]...
# --loss drops PCT % of the UDP packets that reach each host (scripts/netns loss).
# The namespaces and everything started in them are removed on exit, pass or fail.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="${SGRAPHS_BIN_DIR:-$root/build/bin}"
mode=${1:?MODE: multicast, peers or discovery}; shift
domain=181 out="" rate=4 loss=0
extra=()
while (($#)); do
  case "$1" in
    --domain) domain=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    *) echo "netns test: unknown option $1" >&2; exit 2 ;;
  esac
done
fail() { echo "netns test ($mode): FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (network namespaces)"
case "$mode" in multicast|peers|discovery) ;; *) fail "unknown mode $mode" ;; esac
for b in sgraphs-agent sgraphs-sim sgraphs-eval; do [ -x "$bin/$b" ] || fail "no $bin/$b: build first"; done
[ -n "$out" ] || out="/tmp/sgt-netns-$mode-$$"
rm -rf "$out" && mkdir -p "$out"

export NETNS_PREFIX="sgt-$$"
netns="$root/scripts/netns"
"$netns" gc
trap '"$netns" down' EXIT
hosts=2
[ "$mode" = discovery ] && hosts=3
"$netns" up "$hosts" >"$out/hosts.txt"
((loss == 0)) || "$netns" loss "$loss"
a=$("$netns" addr 1) b=$("$netns" addr 2)

"$bin/sgraphs-sim" export --scenario construction_site --seed 1 --no-scans --out "$out/world" >/dev/null
start=$(/usr/bin/python3 -c 'import time; print(f"{time.time() + 3.0:.3f}")')
# The fleet file: one robot per namespace, the discovery mode's server in the third.
/usr/bin/python3 - "$out/fleet.yaml" "$mode" "$NETNS_PREFIX" "$a" "$b" "$("$netns" addr 3)" <<PY
import sys, yaml
path, mode, prefix, a, b, server = sys.argv[1:]
fleet = {"set": ["input.type=sim", "input.scenario=construction_site", "input.seed=1",
                 "input.robot={name}", "input.rate=$rate", "input.start_unix_s=$start",
                 "agent.linger_s=5", "dds.domain_id=$domain", "dds.shared_memory=false",
                 "output.dir=$out/{name}", "log.file=$out/{name}/agent.log"],
         "robots": [{"name": "a", "host": f"netns:{prefix}-1", "interface": "eth0"},
                    {"name": "b", "host": f"netns:{prefix}-2", "interface": "eth0"}]}
if mode == "peers":
    fleet["robots"][0]["peers"], fleet["robots"][1]["peers"] = [b], [a]
if mode == "discovery":
    fleet["discovery_server"] = {"host": f"netns:{prefix}-3", "address": server, "port": 11811, "id": 0}
    for robot in fleet["robots"]:
        robot["discovery_server"] = f"{server}:11811#0"
yaml.safe_dump(fleet, open(path, "w"), sort_keys=False)
PY

echo "netns test ($mode): robots a ($a), b ($b) in namespaces $NETNS_PREFIX-*, domain $domain"
t0=$(date +%s)
timeout 600 "$root/scripts/launch_lan" "$out/fleet.yaml" --log-dir "$out/logs" "${extra[@]}" ||
  fail "an agent failed or the run timed out (logs: $out/logs, $out/<robot>/agent.log)"
echo "netns test ($mode): agents done in $(($(date +%s) - t0)) s"
/usr/bin/python3 "$root/test/netns/check_run.py" "$bin/sgraphs-eval" "$out/world/world.yaml" "$out" a b ||
  fail "pass criteria not met"
echo "netns test ($mode): PASS"
