#!/usr/bin/env bash
# Instructions per call of every case of a benchmark binary that has an
# --instructions=N mode (bench_model: ours and MuJoCo per stage; bench_wbc: one
# tick per configuration), counted by callgrind: repeatable on a shared, loaded
# machine where wall/CPU times are not.
#   bench/callgrind_counts.sh [BUILD_DIR] [N] [BENCH]   (N calls per case, default 200;
#                                                       BENCH bench_model (default) or bench_wbc)
# Prints a markdown table: case, instructions per call, and (bench_model) the
# ours/MuJoCo ratio per stage.
set -euo pipefail
build="${1:-$(dirname "$0")/../build}"
n="${2:-200}"
bench="${3:-bench_model}"
out="$(mktemp -d)"
valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out/cg" \
  "$build/bench/$bench" --instructions="$n" >/dev/null 2>&1
python3 - "$out" "$n" <<'PY'
import glob, re, sys
out, n = sys.argv[1], int(sys.argv[2])
rows = []
for f in sorted(glob.glob(out + "/cg.*"), key=lambda p: int(p.rsplit(".", 1)[1])):
    text = open(f, errors="replace").read()
    m = re.search(r"^desc: Trigger: Client Request: (.*)$", text, re.M)
    s = re.search(r"^summary: (\d+)", text, re.M) or re.search(r"^totals: (\d+)", text, re.M)
    if m and s:
        rows.append((m.group(1), int(s.group(1)) / n))
ours = {}
print("| case | instructions / call | ours/MuJoCo |\n|---|---:|---:|")
for name, ir in rows:
    parts = name.split("/", 2)
    ratio = ""
    if len(parts) < 3:
        print("| %s | %.0f | |" % (name, ir))
        continue
    robot, stage, impl = parts
    if impl.startswith("ours"):
        ours[(robot, stage)] = ir
    elif (robot, stage) in ours:
        ratio = "%.2f" % (ours[(robot, stage)] / ir)
    print("| %s | %.0f | %s |" % (name, ir, ratio))
PY
rm -rf "$out"
