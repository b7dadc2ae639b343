#!/usr/bin/env bash
# Every measurement of docs/performance.md, in order, from the workspace root:
#
#   statics-bench/run_all.sh            # n <= 16 on the generated side of the scaling curve
#   LARGE=1 statics-bench/run_all.sh    # also the 32- and 48-joint chains (~2.5 GB, minutes)
#
# Writes statics-bench/results/*.csv, copies them to docs/bench/ and draws docs/scaling.svg.
# On a shared machine, run it when the load is low; the ratios are taken within one run.
set -euo pipefail
cd "$(dirname "$0")/.."

cargo test -p statics-bench --test zero_alloc
python3 statics-bench/check_no_panic.py
cargo bench -p statics-bench --bench seed_2r
cargo bench -p statics-bench --bench panda
cargo bench -p statics-bench --bench capacity
cargo bench -p statics-bench --bench floating
if [ "${LARGE:-0}" = 1 ]; then
  STATICS_BENCH_ROUNDS=3 cargo bench -p statics-bench --bench scaling --features large-chains
else
  STATICS_BENCH_ROUNDS=3 cargo bench -p statics-bench --bench scaling
fi
python3 statics-bench/expansion_time.py --repeat 3
python3 statics-bench/callgrind.py
mkdir -p docs/bench
cp statics-bench/results/{seed_2r,panda,capacity,capacity_sides,floating,scaling,expansion,callgrind}.csv docs/bench/
python3 statics-bench/plot_scaling.py --scaling docs/bench/scaling.csv \
  --expansion docs/bench/expansion.csv --out docs/scaling.svg
