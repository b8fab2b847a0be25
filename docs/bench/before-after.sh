#!/usr/bin/env bash
# Two builds of texmap in turns, so the machine's drift hits each alike:
# a cold `grade --solution` RUNS times each (median), then a cold `mutants`
# each, then a warm `mutants` each (after one run that fills the cache).
# BEFORE and AFTER are texmap programs, each in its own checkout with its own
# goldens, e.g. a worktree of an older commit built with
#   git worktree add /tmp/before COMMIT && cmake --preset release -S /tmp/before \
#     && cmake --build /tmp/before/build/release --target texmap texmap_image_module
# docs/benchmarks.md, "Grading time", holds a run's numbers.
set -uo pipefail  # a run that fails still prints its time, with /usr/bin/time's note of its status
if [ $# -lt 2 ]; then
  echo "usage: bash docs/bench/before-after.sh BEFORE_TEXMAP AFTER_TEXMAP [RUNS]" >&2
  exit 2
fi
before=$1 after=$2 runs=${3:-5}
for program in "$before" "$after"; do
  [ -x "$program" ] || { echo "$program: not a program" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Nothing from the caller's environment may make the two builds alike or a cold run warm.
unset GALLIVM_PERF TEXMAP_ROOT MESA_SHADER_CACHE_DISABLE
seconds() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
declare -A grade
for ((i = 0; i < runs; i++)); do
  for side in before after; do
    program=${!side}
    grade[$side]+="$(seconds env MESA_SHADER_CACHE_DISABLE=true "$program" grade --solution -o "$out/g.txt") "
  done
done
for side in before after; do
  echo "cold grade --solution, $side: median $(echo "${grade[$side]}" | median) s of ${grade[$side]}"
done
for side in before after; do
  program=${!side}
  echo "cold mutants, $side: $(seconds env MESA_SHADER_CACHE_DISABLE=true "$program" mutants) s"
done
for side in before after; do "${!side}" mutants >/dev/null 2>&1 || true; done  # fills the cache
for side in before after; do
  program=${!side}
  echo "warm mutants, $side: $(seconds "$program" mutants) s"
done
