#!/usr/bin/env bash
# An address in dds.interfaces that no interface of this host has stops the agent at start:
# exit 3 (failed start) and the address named, within seconds.
#   test/netns/bad_interface.sh PATH/sgraphs-agent
set -uo pipefail
agent=${1:?path of sgraphs-agent}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
timeout 30 "$agent" --set agent.name=bad --set dds.domain_id=199 \
  --set 'dds.interfaces=[198.18.250.250]' --set agent.linger_s=0 >"$log" 2>&1
code=$?
grep -q "198.18.250.250" "$log" || { echo "FAIL: the address is not named:"; cat "$log"; exit 1; }
[ "$code" -eq 3 ] || { echo "FAIL: exit $code, expected 3:"; cat "$log"; exit 1; }
echo "PASS: exit 3: $(grep -m1 198.18.250.250 "$log")"
