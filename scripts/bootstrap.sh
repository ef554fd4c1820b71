#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine: installs the Debian packages in
# scripts/debian-packages.txt (and, for `test`, scripts/debian-packages-test.txt) that are missing
# (only those), then runs a Makefile target.
#   bash scripts/bootstrap.sh demo   # build and render the default scene
#   bash scripts/bootstrap.sh test   # build and run the whole test suite
#   bash scripts/bootstrap.sh fuzz   # build and run the glTF loader's fuzzer (FUZZ_SECONDS, 600)
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-demo}

lists=(scripts/debian-packages.txt)
[ "$target" = "test" ] && lists+=(scripts/debian-packages-test.txt)
[ "$target" = "fuzz" ] && lists+=(scripts/debian-packages-fuzz.txt)
wanted=$(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "${lists[@]}")
missing=()
for pkg in $wanted; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing missing Debian packages: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
exec make "$target"
