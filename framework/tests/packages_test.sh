#!/usr/bin/env bash
# ./texmap picks the package list from /etc/os-release: each known system
# gets its own list, a derivative the list of the release it is built on,
# and an unknown system a message naming the closest list, and exit 1.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# `expect NAME OS-RELEASE LIST`: ./texmap packages says framework/packages/LIST.txt.
expect() {
  printf '%b' "$2" >"$tmp/$1"
  local said
  said=$(TEXMAP_OS_RELEASE="$tmp/$1" "$root/texmap" packages 2>&1 | head -1)
  [ "$said" = "framework/packages/$3.txt" ] || fail "$1: expected $3, got: $said"
}
expect debian12 'ID=debian\nVERSION_ID="12"\nPRETTY_NAME="Debian GNU/Linux 12 (bookworm)"\n' debian-12
expect debian13 'ID=debian\nVERSION_ID="13"\n' debian-13
expect jammy 'ID=ubuntu\nVERSION_ID="22.04"\nUBUNTU_CODENAME=jammy\n' ubuntu-22.04
expect noble 'ID=ubuntu\nVERSION_ID="24.04"\nUBUNTU_CODENAME=noble\n' ubuntu-24.04
expect mint 'ID=linuxmint\nID_LIKE="ubuntu debian"\nVERSION_ID="21.3"\nUBUNTU_CODENAME=jammy\n' ubuntu-22.04
expect pop 'ID=pop\nID_LIKE="ubuntu debian"\nVERSION_ID="24.04"\nUBUNTU_CODENAME=noble\n' ubuntu-24.04

# `unknown NAME OS-RELEASE CLOSEST`: exit 1, the closest list named and its packages shown.
unknown() {
  printf '%b' "$2" >"$tmp/$1"
  local said status
  said=$(TEXMAP_OS_RELEASE="$tmp/$1" "$root/texmap" packages 2>&1)
  status=$?
  [ $status = 1 ] || fail "$1: exit $status, expected 1"
  grep -q "no package list for" <<<"$said" || fail "$1: no message: $said"
  grep -q "closest is framework/packages/$3.txt" <<<"$said" || fail "$1: closest is not $3: $said"
  grep -q "libopenimageio-dev" <<<"$said" || fail "$1: the packages to install are not shown: $said"
}
unknown ubuntu2604 'ID=ubuntu\nVERSION_ID="26.04"\nPRETTY_NAME="Ubuntu 26.04 LTS"\n' ubuntu-24.04
unknown sid 'ID=debian\nPRETTY_NAME="Debian GNU/Linux forky/sid"\n' debian-13
unknown fedora 'ID=fedora\nVERSION_ID=41\nPRETTY_NAME="Fedora Linux 41"\n' debian-13

# With nothing to check, an unknown system needs no list: the build goes on.
said=$(TEXMAP_OS_RELEASE="$tmp/fedora" TEXMAP_SKIP_INSTALL=1 "$root/texmap" build 2>&1)
grep -q "no package list" <<<"$said" && fail "TEXMAP_SKIP_INSTALL=1 still asks for a list: $said"

said=$(TEXMAP_PACKAGES=ubuntu-22.04 "$root/texmap" packages 2>&1 | head -1)
[ "$said" = framework/packages/ubuntu-22.04.txt ] || fail "TEXMAP_PACKAGES is not obeyed: $said"
TEXMAP_PACKAGES=nonesuch "$root/texmap" packages >/dev/null 2>&1 && fail "TEXMAP_PACKAGES=nonesuch is accepted"

# Every list: package names only, a build part, a [test] part and a [bench] part.
for list in "$root"/framework/packages/*.txt; do
  name=$(basename "$list" .txt)
  out=$(TEXMAP_PACKAGES=$name "$root/texmap" packages)
  build=$(sed -n 's/^build: //p' <<<"$out")
  tests=$(sed -n 's/^test: //p' <<<"$out")
  benches=$(sed -n 's/^bench: //p' <<<"$out")
  [ -n "$build" ] || fail "$name: no build packages"
  [ -n "$tests" ] || fail "$name: no [test] packages"
  [ -n "$benches" ] || fail "$name: no [bench] packages"
  for pkg in $build $tests $benches; do
    [[ $pkg =~ ^[a-z0-9][a-z0-9+.-]+$ ]] || fail "$name: '$pkg' is not a package name"
  done
done

if [ $failures -gt 0 ]; then echo "$failures failed"; exit 1; fi
echo "package lists: every case chose as expected"
