#!/bin/sh
# Builds the libFuzzer targets (fuzz preset: clang, ASan + UBSan) and runs each as two jobs
# of RUNS executions (default 5e5, so 1e6 in all) from the corpus in fuzz/corpus. Crashes
# go to build/fuzz/artifacts and fail the script; job logs to fuzz-N.log.
# Usage: fuzz/run-fuzz.sh [RUNS]
set -eu
cd "$(dirname "$0")/.."
runs=${1:-500000}
if ! command -v clang++ >/dev/null || [ ! -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ]; then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  $sudo_cmd apt-get update && $sudo_cmd apt-get install -y clang libclang-rt-14-dev libomp-14-dev
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
mkdir -p build/fuzz/artifacts
# HDF5 itself leaks on some corrupt files (suppressed by name in tests/lsan.supp); for the
# result reader the per-input leak check is off, as it would scan after nearly every input.
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
for target in scene result_file; do
  work=build/fuzz/corpus-$target
  mkdir -p "$work"
  leaks=1; [ $target = result_file ] && leaks=0
  # The kept corpus seeds the run; new inputs go to the work directory, not the repo.
  build/fuzz/fuzz/fuzz_$target "$work" fuzz/corpus/$target -runs="$runs" -jobs=2 -workers=2 \
    -detect_leaks=$leaks -max_len=100000 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build/fuzz/artifacts/$target-
done
