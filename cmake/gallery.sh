#!/usr/bin/env bash
# Renders every effect of effects/ on the project's photo (tests/data/sample.png) and HDR image
# (tests/data/sample-hdr.exr) into docs/gallery/: one picture per effect and input, and a contact sheet of each.
# Usage: cmake/gallery.sh [BUILD_DIR]   (or `make gallery`). Needs oiiotool and the DejaVu fonts.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
ppfx="$build/pp/ppfx"
out=docs/gallery
font=/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

tile() { # image label -> oiiotool arguments of one labelled tile
  printf '%s\0' "$1" --resize:filter=triangle 192x128 "--text:x=6:y=121:size=13:color=1,1,1:shadow=2:font=$font" "$2"
}

for input in photo hdr; do
  if [ "$input" = photo ]; then src=tests/data/sample.png; suffix=""; else src=tests/data/sample-hdr.exr; suffix="-hdr"; fi
  # The original goes through ppfx too (a chain without passes copies its input), so the HDR image is encoded
  # for the PNG exactly like the effects' outputs.
  printf '<PostProcess Version="1"/>\n' > "$tmp/copy.pp"
  "$ppfx" apply "$tmp/copy.pp" -i "$src" -o "$tmp/original$suffix.png" -q 2>/dev/null
  args=()
  while IFS= read -r -d '' a; do args+=("$a"); done < <(tile "$tmp/original$suffix.png" "original")
  for pp in effects/*.pp; do
    name=$(basename "$pp" .pp)
    "$ppfx" apply "$pp" -i "$src" -o "$tmp/$name$suffix.png" --time 0.5 -q
    oiiotool "$tmp/$name$suffix.png" --resize:filter=triangle 384x256 -o "$out/$name$suffix.png"
    [ "$name" = SeedExample ] && continue # the seed's example chain (a sketch on old film) is not one of the 39
    while IFS= read -r -d '' a; do args+=("$a"); done < <(tile "$tmp/$name$suffix.png" "$name")
  done
  oiiotool "${args[@]}" --mosaic:pad=4 7x6 -o "$out/contact-sheet$suffix.png"
  echo "$out/contact-sheet$suffix.png"
done
