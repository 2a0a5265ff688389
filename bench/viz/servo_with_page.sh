#!/usr/bin/env bash
# The viewer's load on the servo path (issue 16): the humanoid demo launch in real time (servo path
# on CPU 1 under SCHED_FIFO as in config/launch/humanoid_demo.yaml) for S seconds, three ways:
# no viewer; rpc_viz running; rpc_viz with a page open in headless Chromium (two live plots,
# the robot rendered at the browser's frame rate). Prints the supervisor's run summary of each
# (controller / estimator / bridge tick p50 / p99, deadline misses). Run inside a private network
# namespace (unshare -n, lo up, 224.0.0.0/4 via lo) on a quiet machine:
#   unshare -n bash -c "ip link set lo up && ip route add 224.0.0.0/4 dev lo && bench/viz/servo_with_page.sh 20"
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${RPC_BUILD_DIR:-$root/build}"
secs="${1:-20}"
url='udpm://239.255.76.67:7699?ttl=0'
port=18990
echo "load before: $(cat /proc/loadavg)"
run() {  # $1 = label; the viewer (and page) must already be running
  echo "== $1"
  "$build/bin/rpc_supervisor" up humanoid_demo --launch-dir "$root/config/launch" --lcm "$url" --duration "$secs" 2>&1 \
    | grep -E "^supervisor:   " || true
}
run "no viewer"
"$build/bin/rpc_viz" --port "$port" --lcm "$url" > /dev/null 2>&1 &
viz=$!
sleep 1
run "rpc_viz running, no page"
( cd "$root/web" && node tools/viz_check.mjs "http://127.0.0.1:$port/" watch "$((secs + 8))" > /tmp/servo_with_page_page.json 2>&1 ) &
page=$!
sleep 4
run "rpc_viz with a page open (headless Chromium, two live plots)"
wait "$page" || true
kill "$viz" 2>/dev/null || true
wait "$viz" 2>/dev/null || true
echo "page: $(head -c 400 /tmp/servo_with_page_page.json)"
echo "load after: $(cat /proc/loadavg)"
