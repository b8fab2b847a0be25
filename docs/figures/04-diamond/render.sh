#!/usr/bin/env bash
# Renders every figure in docs/labs/04-diamond.md from the reference solution.
# Run it from the repository root:
#   bash docs/figures/04-diamond/render.sh
#   TEXMAP=/path/to/texmap bash docs/figures/04-diamond/render.sh
# Each line below is the command the handout prints next to its figure.
set -euo pipefail
[ -f labs/04-diamond/lab.cpp ] || { echo "render.sh: run this from the repository root" >&2; exit 1; }
TEXMAP="${TEXMAP:-./build/release/texmap}"
# Shaders and scenes come from this checkout, whichever build TEXMAP is.
export TEXMAP_ROOT="${TEXMAP_ROOT:-$(pwd)}"

# Into the stone (L4.1): the refracted eye ray as a colour, on the sphere, the coarse sphere and
# the diamond; then the lecture's diamond, the ray never leaving.
$TEXMAP render 04-diamond refract --solution --step 1 -o docs/figures/04-diamond/refract-step1.png
$TEXMAP render 04-diamond refract-coarse --solution --step 1 -o docs/figures/04-diamond/refract-coarse-step1.png
$TEXMAP render 04-diamond refract-diamond --solution --step 1 -o docs/figures/04-diamond/refract-diamond-step1.png
$TEXMAP render 04-diamond lecture --solution --step 2 -o docs/figures/04-diamond/lecture-step2.png

# Leaving the sphere (L4.2): in and out again, no ray trapped; then the lecture's scene when the
# ray leaves the sphere again (step 3).
$TEXMAP render 04-diamond leave --solution --step 3 -o docs/figures/04-diamond/leave-step3.png
$TEXMAP render 04-diamond lecture --solution --step 3 -o docs/figures/04-diamond/lecture-step3.png

# Leaving the faceted stone (L4.3): trapped rays in dark red.
$TEXMAP render 04-diamond leave-diamond --solution --step 3 -o docs/figures/04-diamond/leave-diamond-step3.png

# Bouncing inside (L4.4): one bounce, then four.
$TEXMAP render 04-diamond bounces-one --solution --step 4 -o docs/figures/04-diamond/bounces-one-step4.png
$TEXMAP render 04-diamond bounces --solution --step 4 -o docs/figures/04-diamond/bounces-step4.png

# How much is mirror, mirror and window (L4.5, L4.6): Schlick's mix on the diamond and the sphere.
$TEXMAP render 04-diamond fresnel-diamond --solution --step 5 -o docs/figures/04-diamond/fresnel-diamond-step5.png
$TEXMAP render 04-diamond fresnel --solution --step 5 -o docs/figures/04-diamond/fresnel-step5.png

# The exact equations (L4.7): |Schlick - exact| times diffGain.
$TEXMAP render 04-diamond schlick-exact --solution --step 6 -o docs/figures/04-diamond/schlick-exact-step6.png
# The same view for the bubble (index 0.75): past 48.6 degrees fresnelExact's total internal
# reflection, which Schlick knows nothing of.
$TEXMAP render 04-diamond schlick-exact-bubble --solution --step 6 -o docs/figures/04-diamond/schlick-exact-bubble-step6.png

# Fire (L4.8): the fire alone, without the mirror; the full stone; the sphere's fringes.
$TEXMAP render 04-diamond fire-no-mirror --solution --step 7 -o docs/figures/04-diamond/fire-no-mirror-step7.png
$TEXMAP render 04-diamond diamond --solution --step 7 -o docs/figures/04-diamond/diamond-step7.png
$TEXMAP render 04-diamond sphere-fire --solution --step 7 -o docs/figures/04-diamond/sphere-fire-step7.png

# The stiff scenes, each at its own step.
$TEXMAP render 04-diamond index-one --solution --step 2 -o docs/figures/04-diamond/index-one-step2.png
$TEXMAP render 04-diamond index-huge --solution --step 4 -o docs/figures/04-diamond/index-huge-step4.png
$TEXMAP render 04-diamond bubble --solution --step 5 -o docs/figures/04-diamond/bubble-step5.png
$TEXMAP render 04-diamond edge-on --solution --step 7 -o docs/figures/04-diamond/edge-on-step7.png
