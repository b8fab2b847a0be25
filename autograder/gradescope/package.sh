#!/usr/bin/env bash
# Builds the zip to upload to Gradescope: setup.sh and run_autograder at the
# zip's root (zipping the folder instead of its contents is the classic
# mistake), then the committed source tree, solutions/ included: each
# function test runs with the course's own versions of the other functions
# it calls (autograder/isolate.h). A submission is GLSL, which reads no
# files.   usage: autograder/gradescope/package.sh OUT.zip
set -euo pipefail
out=$(realpath -m "${1:?usage: package.sh OUT.zip}")
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
git -C "$root" ls-files -z | (cd "$root" && xargs -0 cp --parents -t "$stage")
cp "$root/autograder/gradescope/setup.sh" "$root/autograder/gradescope/run_autograder" "$stage/"
rm -f "$out"
(cd "$stage" && python3 -m zipfile -c "$out" $(ls -A))
echo "$out: $(python3 -m zipfile -l "$out" | wc -l) entries"
