# The repository's own CI: what the course's CI runs (.ci/run: the whole
# suite, the quick subset without OSMesa, the format check, the debug build's
# quick subset) on every push, on Debian 12 as the course machines have it.
name: ci
on: [push, pull_request]
jobs:
  suite:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - run: bash .ci/run
