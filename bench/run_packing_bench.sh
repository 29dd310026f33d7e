#!/usr/bin/env bash
# The packing benchmark table of docs/benchmarks.md: both study extremes (NG Cu 2.0 and
# WG Cu 3.5), both arrangements, both fills, 10k to 1M particles, one thread.
# Usage: bench/run_packing_bench.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build/release}/bench/bench_packing"
export OMP_NUM_THREADS=1
echo "| particles | arrangement | fill | time (s) | peak RSS (MiB) | placed % (number) | placed % (mass) | porosity | core / shell / wall layer | height / container |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for preset in ng-cu2.0 wg-cu3.5; do
  echo "| **$preset** | | | | | | | | | |"
  for n in 10000 77000 300000 1000000; do
    for arrangement in layer-wise discrete; do
      for fill in complete original; do
        runs=1; [ "$n" -le 77000 ] && runs=3
        "$bin" "$root/resources/scenes/$preset.json" "$n" "$arrangement" "$fill" "$runs"
      done
    done
  done
done
