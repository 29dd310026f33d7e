#!/usr/bin/env bash
# SoilFabric and LAMMPS side by side (issue 4): the same dense polydisperse oedometer-like
# scene (bench_dem: the default grading packed, densified and grown 0.5 % so its tangent
# pairs touch; six walls, the top one moving down at 1 cm/s), the same contact law without
# rolling resistance (gran/hooke/history has none), time step, skin and particles.
# Particle-steps per second for 1 and 2 threads (SoilFabric, OpenMP) and 1 and 2 MPI ranks
# (LAMMPS; Debian's lmp has no OpenMP package). Best of ROUNDS runs each, the engines
# taking turns.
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
best() { tr ' ' '\n' | sort -g | tail -1; }
sf() {  # sf N THREADS: one SoilFabric run's particle-steps/s (writes the LAMMPS deck too)
  local pin=()
  [ "$2" = 1 ] && pin=("${one_cpu[@]}")
  OMP_NUM_THREADS=$2 "${pin[@]}" "$bin" "$root/resources/scenes/default.json" "$1" "$steps" \
    no-rolling --lammps "$work" | awk -F'|' '{print $7 + 0}'
}
lammps() {  # lammps RANKS ATOMS: one LAMMPS run's particle-steps/s on the deck in $work
  (cd "$work" && if [ "$1" = 1 ]; then "${one_cpu[@]}" lmp -in in.bench -log none; else
    mpirun --allow-run-as-root --oversubscribe -np "$1" lmp -in in.bench -log none; fi) |
    awk -v n="$2" -v s="$steps" '/^Loop time of/ && $9 == s {print n * s / $4}'
}
echo "| particles | engine | threads / ranks | particle-steps/s (best of $rounds) | SoilFabric / LAMMPS | 1 -> 2 |"
echo "|---|---|---|---|---|---|"
for n in 10000 40000; do
  # The engines take turns within each round, so a slow spell of the machine (minutes
  # long on a virtual machine) falls on both rather than on one engine's runs.
  sf1=() sf2=() lmp1=() lmp2=()
  for r in $(seq "$rounds"); do
    sf1+=("$(sf "$n" 1)")
    atoms="$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$work/bench.data")"
    lmp1+=("$(lammps 1 "$atoms")")
    sf2+=("$(sf "$n" 2)")
    lmp2+=("$(lammps 2 "$atoms")")
  done
  s1="$(echo "${sf1[*]}" | best)" s2="$(echo "${sf2[*]}" | best)"
  l1="$(echo "${lmp1[*]}" | best)" l2="$(echo "${lmp2[*]}" | best)"
  ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
  printf "| %s | SoilFabric | 1 | %.3g | %s | |\n" "$atoms" "$s1" "$(ratio "$s1" "$l1")"
  printf "| %s | SoilFabric | 2 | %.3g | %s | %sx |\n" "$atoms" "$s2" "$(ratio "$s2" "$l2")" "$(ratio "$s2" "$s1")"
  printf "| %s | LAMMPS %s | 1 | %.3g | | |\n" "$atoms" "$(lmp -h | sed -n 's/.*Simulator - \(.*\)$/\1/p' | head -1)" "$l1"
  printf "| %s | LAMMPS | 2 | %.3g | | %sx |\n" "$atoms" "$l2" "$(ratio "$l2" "$l1")"
done
