#!/usr/bin/env bash
# Whole-process start, median of RUNS (default 7), taken in turns so the
# machine's drift hits each alike: texmap info, a warm texmap render of lab
# 1's plane, OpenImageIO's own start (python3 opening our image module, less
# python3 alone), and headless Chromium drawing docs/bench/webgl-plane.html (one
# 512x512 trilinear frame with WebGL2 on its software renderer) to a PNG.
# docs/benchmarks.md, "Program start", holds a run's numbers.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-7}
texmap=build/release/texmap
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
seconds() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
"$texmap" render 01-filters plane --solution -o "$out/warm.png" >/dev/null  # fills the shader cache
declare -A times
for ((i = 0; i < runs; i++)); do
  times[info]+="$(seconds "$texmap" info) "
  times[render]+="$(seconds "$texmap" render 01-filters plane --solution -o "$out/plane.png") "
  # OpenImageIO's own start: our image module opened (and nothing else done), and the interpreter alone.
  times[module]+="$(seconds python3 -c 'import ctypes; ctypes.CDLL("build/release/libtexmap_image_module.so")') "
  times[python]+="$(seconds python3 -c pass) "
  if [ -n "$browser" ]; then
    times[browser]+="$(seconds "$browser" --headless --no-sandbox --enable-unsafe-swiftshader --window-size=512,512 \
      --screenshot="$out/webgl.png" "file://$PWD/docs/bench/webgl-plane.html") "
  fi
done
for k in info render module python browser; do
  [ -n "${times[$k]:-}" ] || { echo "$k: no chromium here"; continue; }
  printf '%-8s median %s s of %s\n' "$k" "$(tr ' ' '\n' <<<"${times[$k]}" | grep . | median)" "${times[$k]}"
done
