#!/usr/bin/env bash
# Renders every figure in docs/labs/03-mirror.md from the reference solution.
# Run it from the repository root:
#   bash docs/figures/03-mirror/render.sh
#   TEXMAP=/path/to/texmap bash docs/figures/03-mirror/render.sh
# Each line below is the command the handout prints next to its figure.
set -euo pipefail
[ -f labs/03-mirror/lab.cpp ] || { echo "render.sh: run this from the repository root" >&2; exit 1; }
TEXMAP="${TEXMAP:-./build/release/texmap}"
# Shaders and scenes come from this checkout, whichever build TEXMAP is.
export TEXMAP_ROOT="${TEXMAP_ROOT:-$(pwd)}"

# The surface (L3.4): the normal as a colour.
$TEXMAP render 03-mirror normals --solution --step 1 -o docs/figures/03-mirror/normals-step1.png

# The highlight (L3.5, L3.6), on the fine and the coarse sphere.
$TEXMAP render 03-mirror highlight --solution --step 2 -o docs/figures/03-mirror/highlight-step2.png
$TEXMAP render 03-mirror highlight-coarse --solution --step 2 -o docs/figures/03-mirror/highlight-coarse-step2.png
# Stiff: the light behind the sphere, no highlight at all (the dot(n, l) <= 0 guard).
$TEXMAP render 03-mirror highlight-backlit --solution --step 2 -o docs/figures/03-mirror/highlight-backlit-step2.png

# Reflecting the eye (L3.7): r as a colour.
$TEXMAP render 03-mirror reflect --solution --step 3 -o docs/figures/03-mirror/reflect-step3.png
$TEXMAP render 03-mirror reflect-coarse --solution --step 3 -o docs/figures/03-mirror/reflect-coarse-step3.png

# Hitting the picture (L3.2, L3.3, L3.8): where r meets it, (x, y) as a colour.
$TEXMAP render 03-mirror picture-coords --solution --step 4 -o docs/figures/03-mirror/picture-coords-step4.png

# Looking the picture up (L3.9): the mirror, then the mirror with the highlight.
$TEXMAP render 03-mirror mirror-plain --solution --step 5 -o docs/figures/03-mirror/mirror-plain-step5.png
$TEXMAP render 03-mirror mirror-cube --solution --step 5 -o docs/figures/03-mirror/mirror-cube-step5.png
$TEXMAP render 03-mirror mirror --solution --step 6 -o docs/figures/03-mirror/mirror-step6.png
$TEXMAP render 03-mirror mirror-coarse --solution --step 6 -o docs/figures/03-mirror/mirror-coarse-step6.png

# Several pictures (L3.10): the nearest hit wins.
$TEXMAP render 03-mirror two-pictures --solution --step 7 -o docs/figures/03-mirror/two-pictures-step7.png

# A cube map (no task): six hung pictures beside a GL cube map of the same images, then their
# difference, amplified, for a cube of side 8 and one 100 times larger.
$TEXMAP render 03-mirror cube-map --solution --step 8 -o docs/figures/03-mirror/cube-map-step8.png
$TEXMAP render 03-mirror cube-map-diff --solution --step 9 -o docs/figures/03-mirror/cube-map-diff-step9.png
$TEXMAP render 03-mirror cube-map-far --solution --step 9 -o docs/figures/03-mirror/cube-map-far-step9.png

# The stiff scenes, each at its own step.
$TEXMAP render 03-mirror edge-on --solution --step 5 -o docs/figures/03-mirror/edge-on-step5.png
$TEXMAP render 03-mirror behind --solution --step 5 -o docs/figures/03-mirror/behind-step5.png
$TEXMAP render 03-mirror uneven --solution --step 5 -o docs/figures/03-mirror/uneven-step5.png
$TEXMAP render 03-mirror tiny --solution --step 5 -o docs/figures/03-mirror/tiny-step5.png
$TEXMAP render 03-mirror huge --solution --step 4 -o docs/figures/03-mirror/huge-step4.png
$TEXMAP render 03-mirror camera-far --solution --step 5 -o docs/figures/03-mirror/camera-far-step5.png
$TEXMAP render 03-mirror camera-close --solution --step 5 -o docs/figures/03-mirror/camera-close-step5.png
$TEXMAP render 03-mirror rotated-picture --solution --step 5 -o docs/figures/03-mirror/rotated-picture-step5.png
