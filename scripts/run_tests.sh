#!/usr/bin/env bash
# Runs the ctest suite of BUILD_DIR. As root with unshare available, the run
# gets a network namespace of its own (loopback up, multicast routed to lo), so
# its LCM traffic can never meet another run's or a live robot's.
set -euo pipefail
build="$1"; shift
# One test at a time by default: the end-to-end tests run lockstep simulations as fast as the
# machine allows and read lcm-logger logs; two of them at once on 2 cores make the loggers drop
# datagrams (observer loss, not loss in the loop under test). RPC_TEST_JOBS=2 for speed.
jobs="${RPC_TEST_JOBS:-1}"
# SCHED_FIFO processes (hw_bridge, motor_emulator) would starve lcm-logger on 2 cores.
export RPC_NO_REALTIME="${RPC_NO_REALTIME:-1}"
run="ctest --test-dir $build --output-on-failure -j $jobs $*"
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null && unshare -n true 2>/dev/null; then
  exec unshare -n bash -c "ip link set lo up && ip route add 224.0.0.0/4 dev lo && $run"
fi
exec bash -c "$run"
