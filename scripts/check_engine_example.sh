#!/usr/bin/env bash
# The core as an engine gets it: installs BUILD's shadowfit::core to a temporary prefix, builds
# examples/engine out of tree against it with find_package, runs it, and checks its fitted layers
# against the testbed's `shadowfit render` of the same scene (the built-in "box"), camera and sun,
# and its 16 lamps' shadows (ShadowAtlas, under each rule) against its own ray cast;
# runs its shaders through glslangValidator; then makes the Debian package and lists what it
# installs.
#   bash scripts/check_engine_example.sh [BUILD]   # default build/release
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
echo "check_engine_example: installed prefix:"
(cd "$work/prefix" && find . -type f | sort | sed 's|^\./|  |')
# The API reference and the cut-out GLSL come with the library, whether or not `make docs` ran.
for file in share/doc/shadowfit/api/index.html share/shadowfit/glsl/shadowfit/alpha_cutout.glsl; do
  [ -f "$work/prefix/$file" ] || { echo "check_engine_example: $file is not installed" >&2; exit 1; }
done
cmake -S examples/engine -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null
mkdir -p "$work/glsl"
# fit-shadowed's keep test takes the receiver's plane from neighbouring pixels' depths, which the
# example's own box meshes round a little differently from the testbed's: a few pixels at a crop's
# edge go the other way (a crop's bias by 0.26% in the one case seen), so its crops agree within 1%.
for spec in "fit-visible@512/pcf3 1e-5" "fit-shadowed@2x512/pcf3 1e-2"; do
  read -r technique tolerance <<<"$spec"
  SHADOWFIT_DUMP_SHADERS="$work/glsl" "$work/example/engine_example" --technique "$technique" --out "$work"
  mkdir -p "$work/testbed"
  "$build/shadowfit" render --scene box --light sun --light-dir 0.35,-1,0.25 --technique "$technique" \
    --size 320x180 --out "$work/testbed" >/dev/null
  python3 scripts/compare_layers.py "$work/layers.json" "$work/testbed/layers.json" "$tolerance"
done

# The lamps through the installed ShadowAtlas: every rule's shadow test against the example's ray
# cast on the CPU. 4.2% of the (pixel, lamp) receivers are shadowed: a map that missed its casters
# would be off by that much (95.8% with the lamps' shadow pass left out); edge pixels leave
# 0.015-0.065% (measured, pcf3), so 1% is the bound.
for rule in fit-atlas@4096 atlas@4096+cache per-light@512+cache; do
  line=$("$work/example/engine_example" --lamp-technique "$rule" --out "$work" | grep 'engine_example: lamps:')
  echo "check_engine_example: $rule: ${line#engine_example: lamps: }"
  mismatch=$(sed -E 's/.*rays ([0-9.]+)% mismatch.*/\1/' <<<"$line")
  python3 -c "import sys; sys.exit(0 if float('$mismatch') < 1.0 else 1)" ||
    { echo "check_engine_example: $rule's lamp shadows disagree with rays on $mismatch% of receivers (bound 1%)" >&2; exit 1; }
done

# The example's shaders as it expanded them, and the library's dispatches it built, through the
# reference compiler too.
bash scripts/check_glsl.sh "$work/glsl"

# The Debian package of the same files.
(cd "$build" && cpack -G DEB -B "$work/package" >/dev/null)
deb=$(ls "$work"/package/libshadowfit-dev_*.deb)
echo "check_engine_example: $(basename "$deb") installs:"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print "  " $6}'
