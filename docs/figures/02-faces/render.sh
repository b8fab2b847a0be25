#!/usr/bin/env bash
# Renders every figure in docs/labs/02-faces.md from the reference solution.
# Run it from the repository root:
#   bash docs/figures/02-faces/render.sh
#   TEXMAP=/path/to/texmap bash docs/figures/02-faces/render.sh
# Each line below is the command the handout prints next to its figure.
set -euo pipefail
[ -f labs/02-faces/lab.cpp ] || { echo "render.sh: run this from the repository root" >&2; exit 1; }
TEXMAP="${TEXMAP:-./build/release/texmap}"
# Shaders and scenes come from this checkout, whichever build TEXMAP is.
export TEXMAP_ROOT="${TEXMAP_ROOT:-$(pwd)}"

# The square: the lecture's table (L2.1), then the texture matrix (L2.2).
$TEXMAP render 02-faces square --solution --step 1 -o docs/figures/02-faces/square-step1.png
$TEXMAP render 02-faces square-matrix --solution --step 2 -o docs/figures/02-faces/square-matrix-step2.png
$TEXMAP render 02-faces orientation-square --solution --step 2 -o docs/figures/02-faces/orientation-square-step2.png

# The sphere: x and y (L2.3), latitude and longitude (L2.4).
$TEXMAP render 02-faces sphere-xy --solution --step 3 -o docs/figures/02-faces/sphere-xy-step3.png
$TEXMAP render 02-faces orientation-sphere --solution --step 5 -o docs/figures/02-faces/orientation-sphere-step5.png

# The seam (L2.5): the line, its fix, and where they differ.
$TEXMAP render 02-faces seam --solution --step 4 -o docs/figures/02-faces/seam-step4.png
$TEXMAP render 02-faces seam-fixed --solution --step 5 -o docs/figures/02-faces/seam-fixed-step5.png
$TEXMAP render 02-faces seam-diff --solution --step 6 -o docs/figures/02-faces/seam-diff-step6.png
$TEXMAP render 02-faces seam-closeup --solution --step 4 -o docs/figures/02-faces/seam-closeup-step4.png
$TEXMAP render 02-faces seam-closeup --solution --step 1 -o docs/figures/02-faces/seam-closeup-step1.png
$TEXMAP render 02-faces pole --solution --step 4 -o docs/figures/02-faces/pole-step4.png
$TEXMAP render 02-faces pole --solution --step 5 -o docs/figures/02-faces/pole-step5.png
