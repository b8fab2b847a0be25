#!/usr/bin/env bash
# Renders every figure in docs/labs/01-filters.md from the reference solution.
# Run it from the repository root:
#   bash docs/figures/01-filters/render.sh
#   TEXMAP=/path/to/texmap bash docs/figures/01-filters/render.sh
# Each line below is the command the handout prints next to its figure.
set -euo pipefail
[ -f labs/01-filters/lab.cpp ] || { echo "render.sh: run this from the repository root" >&2; exit 1; }
TEXMAP="${TEXMAP:-./build/release/texmap}"
# Shaders and scenes come from this checkout, whichever build TEXMAP is.
export TEXMAP_ROOT="${TEXMAP_ROOT:-$(pwd)}"

# The lecture steps on the receding floor.
$TEXMAP render 01-filters plane --solution --step 1 -o docs/figures/01-filters/plane-step1.png
$TEXMAP render 01-filters plane --solution --step 2 -o docs/figures/01-filters/plane-step2.png
$TEXMAP render 01-filters plane --solution --step 3 -o docs/figures/01-filters/plane-step3.png
$TEXMAP render 01-filters plane --solution --step 4 -o docs/figures/01-filters/plane-step4.png
$TEXMAP render 01-filters plane --solution --step 6 -o docs/figures/01-filters/plane-step6.png
$TEXMAP render 01-filters plane --solution --step 7 -o docs/figures/01-filters/plane-step7.png
$TEXMAP render 01-filters plane-nearest --solution --step 5 -o docs/figures/01-filters/plane-nearest-step5.png

# Wrapping (L1.1), drawn with nearest so every texel stays visible.
$TEXMAP render 01-filters wrap-repeat --solution --step 2 -o docs/figures/01-filters/wrap-repeat-step2.png
$TEXMAP render 01-filters wrap-mirrored-repeat --solution --step 2 -o docs/figures/01-filters/wrap-mirrored-repeat-step2.png
$TEXMAP render 01-filters wrap-clamp-to-edge --solution --step 2 -o docs/figures/01-filters/wrap-clamp-to-edge-step2.png
$TEXMAP render 01-filters wrap-clamp-to-border --solution --step 2 -o docs/figures/01-filters/wrap-clamp-to-border-step2.png

# Nearest and linear (L1.2, L1.3).
$TEXMAP render 01-filters closeup --solution --step 2 -o docs/figures/01-filters/closeup-step2.png
$TEXMAP render 01-filters closeup --solution --step 3 -o docs/figures/01-filters/closeup-step3.png
$TEXMAP render 01-filters texel-edges --solution --step 2 -o docs/figures/01-filters/texel-edges-step2.png
$TEXMAP render 01-filters texel-edges --solution --step 3 -o docs/figures/01-filters/texel-edges-step3.png
$TEXMAP render 01-filters npot --solution --step 5 -o docs/figures/01-filters/npot-step5.png
$TEXMAP render 01-filters far --solution --step 5 -o docs/figures/01-filters/far-step5.png

# Level of detail and trilinear (L1.4, L1.5), and the lecture's two-texture shader.
$TEXMAP render 01-filters rotated --solution --step 5 -o docs/figures/01-filters/rotated-step5.png
$TEXMAP render 01-filters two-textures --solution --step 1 -o docs/figures/01-filters/two-textures-step1.png
