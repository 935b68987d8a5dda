#!/usr/bin/env bash
# Installs cubsim to a fresh prefix, builds tests/abi/out_of_tree against the installed SDK
# with the given C++ compiler, runs it with the installed cubsim and checks the report.
set -euo pipefail
build_dir=$1 source_dir=$2 compiler=$3 expect_compiler=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_CXX_COMPILER="$compiler" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/prefix/bin/cubsim" -q run "$source_dir/counter.world.xml" --duration 1 \
  --plugin-path "$work/build" --report "$work/report.json" --output "$work/out"
python3 - "$work/report.json" "$expect_compiler" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
m = report["metrics"]["step_counter"]
assert report["status"] == "ok", report
assert m["steps_seen"] == 100, m            # 1 s at 100 Hz
assert m["compiler"] == sys.argv[2], m
assert 0.04 < m["lowest_z"] < 0.06, m        # the 10 cm box came to rest on the ground
names = {p["name"] for p in report["plugins"]}
assert names == {"physics_ode", "step_counter"}, names
print("out-of-tree plugin built with", m["compiler"], "ran:", m)
PY
