#!/usr/bin/env bash
# SoilFabric and LAMMPS side by side (issue 4): the same dense polydisperse oedometer-like
# scene (bench_dem: the default grading packed, densified and grown 0.5 % so its tangent
# pairs touch; six walls, the top one moving down at 1 cm/s), the same contact law without
# rolling resistance (gran/hooke/history has none), time step, skin and particles.
# Particle-steps per second for 1 and 2 threads (SoilFabric, OpenMP) and 1 and 2 MPI ranks
# (LAMMPS; Debian's lmp has no OpenMP package). Best of ROUNDS runs each.
# Usage: bench/run_lammps_compare.sh [BUILD_DIR] [STEPS] [ROUNDS]
# Set SOILFABRIC_BENCH_CACHE=DIR to keep the packed specimens between runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build/release}/bench/bench_dem"
steps="${2:-2000}"
rounds="${3:-3}"
command -v lmp > /dev/null || { echo "run_lammps_compare: no lmp (apt-get install lammps)" >&2; exit 2; }
# A virtual machine's CPUs can differ in speed (by 25-30 % at times on the machine of
# docs/benchmarks.md): the one-thread and one-rank runs of both engines share one CPU
# (SOILFABRIC_BENCH_CPU, default 0), so their ratio compares the engines, not the CPUs.
one_cpu=()
command -v taskset > /dev/null && one_cpu=(taskset -c "${SOILFABRIC_BENCH_CPU:-0}")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
best() { sort -g | tail -1; }
echo "| particles | engine | threads / ranks | particle-steps/s (best of $rounds) | SoilFabric / LAMMPS, 1 thread |"
echo "|---|---|---|---|---|"
for n in 10000 40000; do
  declare -A rate=()
  for t in 1 2; do
    rate[sf$t]="$(for r in $(seq "$rounds"); do
      pin=()
      [ "$t" = 1 ] && pin=("${one_cpu[@]}")
      OMP_NUM_THREADS=$t "${pin[@]}" "$bin" "$root/resources/scenes/default.json" "$n" "$steps" \
        no-rolling --lammps "$work" | awk -F'|' '{print $7 + 0}'
    done | best)"
  done
  atoms="$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$work/bench.data")"
  for p in 1 2; do
    rate[lmp$p]="$(cd "$work" && for r in $(seq "$rounds"); do
      if [ "$p" = 1 ]; then "${one_cpu[@]}" lmp -in in.bench -log none; else
        mpirun --allow-run-as-root --oversubscribe -np "$p" lmp -in in.bench -log none; fi |
        awk -v n="$atoms" -v s="$steps" '/^Loop time of/ && $9 == s {print n * s / $4}'
    done | best)"
  done
  ratio="$(awk -v a="${rate[sf1]}" -v b="${rate[lmp1]}" 'BEGIN {printf "%.2f", a / b}')"
  printf "| %s | SoilFabric | 1 | %.3g | %s |\n" "$atoms" "${rate[sf1]}" "$ratio"
  printf "| %s | SoilFabric | 2 | %.3g | |\n" "$atoms" "${rate[sf2]}"
  printf "| %s | LAMMPS %s | 1 | %.3g | |\n" "$atoms" "$(lmp -h | sed -n 's/.*Simulator - \(.*\)$/\1/p' | head -1)" "${rate[lmp1]}"
  printf "| %s | LAMMPS | 2 | %.3g | |\n" "$atoms" "${rate[lmp2]}"
  unset rate
done
