#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/ and,
# for each target, replays every seed of its corpus (tests/fuzz/corpus/NAME) once, then fuzzes for SECONDS
# (default 60) on a working copy of the seeds (what the run finds stays in build-fuzz/corpus/TARGET, crashes
# in build-fuzz/crashes/TARGET). SECONDS 0: the replay only. Exit status: non-zero when a target crashed, in
# the replay or the run.
#   bash tests/fuzz/run.sh [SECONDS] [TARGET...]
#   TARGET: ChainParser MaterialParser ShaderSource SceneRendererFile ImageFile (default: all)
#   JOBS: build jobs (default: nproc)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(ChainParser MaterialParser ShaderSource SceneRendererFile ImageFile)
build="$root/build-fuzz"

corpus_of() {
  case "$1" in
    ChainParser) echo chain ;;
    MaterialParser) echo material ;;
    ShaderSource) echo shader ;;
    SceneRendererFile) echo scene ;;
    ImageFile) echo image ;;
    *) echo "run.sh: unknown target $1" >&2; exit 2 ;;
  esac
}
for t in "${targets[@]}"; do corpus_of "$t" >/dev/null; done

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DPPFX_BUILD_TESTS=OFF -DPPFX_FUZZ=ON >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target $(printf 'ppfx_fuzz_%s ' "${targets[@]}")

status=0
options=(-timeout=10 -rss_limit_mb=2048 -max_len=65536)
for t in "${targets[@]}"; do
  seeds="$root/tests/fuzz/corpus/$(corpus_of "$t")"
  exe="$build/tests/fuzz/ppfx_fuzz_$t"
  mkdir -p "$build/crashes/$t"
  # The replay: every seed once, in a fixed order, so that a regression seed fails deterministically.
  if ! "$exe" "${options[@]}" -artifact_prefix="$build/crashes/$t/" "$seeds"/* >"$build/replay-$t.log" 2>&1; then
    status=1
    echo "replay $t: CRASH on a seed, see $build/replay-$t.log"
    continue
  fi
  echo "replay $t: $(ls "$seeds" | wc -l) seeds, no crash"
  [ "$seconds" -gt 0 ] || continue
  work="$build/corpus/$t"
  mkdir -p "$work"
  cp -n "$seeds"/* "$work"/ 2>/dev/null || true
  echo "fuzz $t: ${seconds}s"
  if ! "$exe" "${options[@]}" -max_total_time="$seconds" -artifact_prefix="$build/crashes/$t/" \
      -print_final_stats=1 "$work" 2>"$build/fuzz-$t.log"; then
    status=1
    echo "fuzz $t: CRASH, see $build/crashes/$t and $build/fuzz-$t.log"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$build/fuzz-$t.log" | tail -3 || true
done
exit $status
