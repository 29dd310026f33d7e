#!/bin/sh
# Builds the libFuzzer targets (fuzz preset: clang, ASan + UBSan) and runs each for RUNS
# executions (default 1e6) from the corpus in fuzz/corpus, 2 jobs. Crashes are written to
# build/fuzz/artifacts and fail the script. Usage: fuzz/run-fuzz.sh [RUNS]
set -eu
cd "$(dirname "$0")/.."
runs=${1:-1000000}
if ! command -v clang++ >/dev/null || [ ! -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ]; then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  $sudo_cmd apt-get update && $sudo_cmd apt-get install -y clang libclang-rt-14-dev libomp-14-dev
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
mkdir -p build/fuzz/artifacts
for target in scene result_file; do
  work=build/fuzz/corpus-$target
  mkdir -p "$work"
  # The kept corpus seeds the run; new inputs go to the work directory, not the repo.
  ASAN_OPTIONS=detect_leaks=0 build/fuzz/fuzz/fuzz_$target "$work" fuzz/corpus/$target \
    -runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build/fuzz/artifacts/$target-
done
