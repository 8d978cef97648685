#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/ and runs
# each for SECONDS (default 60) on a working copy of its seed corpus (tests/fuzz/corpus/NAME; what the run finds
# stays in build-fuzz/corpus/NAME, crashes in build-fuzz/crashes/). Exit status: non-zero when a target crashed.
#   bash tests/fuzz/run.sh [SECONDS] [TARGET...]      TARGET: ChainParser MaterialParser ShaderSource
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(ChainParser MaterialParser ShaderSource)
build="$root/build-fuzz"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DPPFX_BUILD_TESTS=OFF -DPPFX_FUZZ=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target $(printf 'ppfx_fuzz_%s ' "${targets[@]}")
status=0
for t in "${targets[@]}"; do
  seeds="$root/tests/fuzz/corpus/$(echo "$t" | sed 's/Parser$//; s/Source$//' | tr 'A-Z' 'a-z')"
  work="$build/corpus/$t"
  mkdir -p "$work" "$build/crashes/$t"
  cp -n "$seeds"/* "$work"/ 2>/dev/null || true
  echo "fuzz $t: ${seconds}s"
  if ! "$build/tests/fuzz/ppfx_fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$build/crashes/$t/" -print_final_stats=1 "$work" 2>"$build/fuzz-$t.log"; then
    status=1
    echo "fuzz $t: CRASH, see $build/crashes/$t and $build/fuzz-$t.log"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$build/fuzz-$t.log" | tail -3 || true
done
exit $status
