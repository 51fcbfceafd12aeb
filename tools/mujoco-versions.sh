#!/usr/bin/env bash
# The same measurements with `mpc` binaries built against different MuJoCo releases, side
# by side: the chapter's rows (seeds 0-2, CEM, MPPI and PS, and the crippled planners),
# then `mpc bench` on one thread, the binaries taking turns so that a noisy machine
# weighs on each alike.
#
#   tools/mujoco-versions.sh BIN... (each an `mpc`, e.g. copied out of target/release
#   after `MUJOCO_DIR=... cargo build --release -p mpc-cli`)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 MPC_BINARY..." >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

for bin in "$@"; do
  echo "== $bin: the chapter's rows"
  "$bin" sweep --seeds 0..=2 --methods cem,mppi,ps
  for b in horizon samples; do "$bin" sweep --seeds 0..=2 --methods cem,mppi --break "$b" | tail -n +2; done
done
for round in 1 2; do
  for bin in "$@"; do
    echo "== $bin: bench, round $round"
    "$bin" bench --threads 1 --repeats 3 --plan-calls 100 --csv "$work/wallclock.csv" |
      grep -E "^MuJoCo|^floor|^one rollout|^episode|^plan"
  done
done
