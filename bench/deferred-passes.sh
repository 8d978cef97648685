#!/usr/bin/env bash
# Benchmark (not a test): GPU time per deferred pass at 1920x1080 for the project's bench-30 scene (30 meshes,
# 4 lights, one glowing object), the default scene renderer. Each run is a fresh `ppfx render` of 4 frames; the
# last frame's timer queries are kept (the first frames pay for shader compilation and first-touch memory).
# Prints the median per pass over RUNS runs (wall time between glFinish calls, and the GL timer query), and the
# wall time of one whole command.
#   bench/deferred-passes.sh [BUILD_DIR] [RUNS]     (defaults: build, 5)
set -euo pipefail
build="${1:-build}"
runs="${2:-5}"
ppfx="$build/pp/ppfx"
make_scenes="$build/deferred/testscenes/ppfx-make-scenes"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$make_scenes" "$tmp" bench-30 >/dev/null
for i in $(seq "$runs"); do
  start=$(date +%s.%N)
  "$ppfx" render "$tmp/bench-30.gltf" -o "$tmp/out.png" --size 1920x1080 --frames 4 --explain -q >"$tmp/run$i.txt"
  end=$(date +%s.%N)
  echo "wall $(echo "$end - $start" | bc)" >>"$tmp/run$i.txt"
done
echo "ppfx render bench-30 at 1920x1080, median of $runs runs on the default EGL device"
cat "$tmp"/run*.txt | awk '
  # "  run   PASS  GPU ms (wall W ms)": the wall time after glFinish is the pass own time (the llvmpipe timer
  # queries miss work it defers, e.g. blended fullscreen draws).
  /^  run   / { w = $6; t[$2] = t[$2] " " w; g[$2] = g[$2] " " $3; if (!($2 in seen)) { order[n++] = $2; seen[$2] = 1 } }
  /^  skip  / { sub(/^  skip  /, ""); skipped[$0] = 1 }
  /^wall /    { wall = wall " " $2 }
  function median(list,   a, k, i, j, x) {
    k = split(list, a, " ")
    for (i = 2; i <= k; i++) { x = a[i]; j = i - 1; while (j > 0 && a[j] > x) { a[j + 1] = a[j]; j-- } a[j + 1] = x }
    return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
  }
  END {
    printf "| pass | ms (median, wall after glFinish) | timer query ms |\n|---|---|---|\n"
    total = 0
    for (i = 0; i < n; i++) { m = median(t[order[i]]); total += m; printf "| %s | %.1f | %.1f |\n", order[i], m, median(g[order[i]]) }
    printf "| all passes | %.1f | |\n", total
    printf "\nwhole command (load, compile, 4 frames, write PNG): %.2f s median\n", median(wall)
    for (s in skipped) printf "left out: %s\n", s
  }'
