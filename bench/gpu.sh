#!/usr/bin/env bash
# The standard benchmark from the bundle (make bundle), headless through EGL: the thesis' Tables
# 3-1 and 4-1 with the reduction efficiency, at 1920x1080 with 2048^2 and 4096^2 maps, then the
# shadow-map sets at equal memory (the warp among them), the cut-out screen, the three caster
# passes, the keep test's planes, a point light's K layers a face, the lamps' peers and fit-atlas over 1..64 lamps
# and the lamps' lookup filters,
# and the soft shadow filters (pcss, evsm).
# Writes the
# JSON files and gpu.log under $OUT (default out/gpu). Runs on a GPU machine and here on llvmpipe.
#   BUNDLE=path/to/bundle OUT=out/gpu bash bench/gpu.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bundle=${BUNDLE:-$root/bundle}
out=${OUT:-$root/out/gpu}
frames=${FRAMES:-24}
mkdir -p "$out"
[ -x "$bundle/shadowfit" ] || { echo "gpu.sh: no bundle at $bundle (run: make bundle)" >&2; exit 1; }
{
  echo "# shadowfit GPU bench, $(date -u +%Y-%m-%dT%H:%M:%SZ), $(uname -n)"
  "$bundle/shadowfit" info
  for res in 2048 4096; do
    for table in 3-1 4-1; do
      echo
      echo "## Table $table, 1920x1080, shadow map ${res}^2, $frames frames after 5 warm-up"
      "$bundle/shadowfit" bench --table "$table" --size 1920x1080 --shadow-res "$res" --frames "$frames" \
        --fps 1 --warmup 5 --json "$out/table${table}_${res}.json"
    done
  done
  # Shadow-map sets at equal memory (docs/design/sets.md), and the three caster passes.
  echo
  echo "## Sets at 4M texels, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --techniques basic@2048,csm@4x1024,lispsm@2048,fit-visible@2048,fit-visible@4x1024,fit-shadowed@2048,fit-shadowed@2048+warp,fit-shadowed@4x1024 \
    --json "$out/sets_4M.json"
  # Cut-out casters (docs/design/cutouts.md): the lattice screen, every draw's material bound and
  # its alpha tested in the light passes, against the same light passes drawing it opaque.
  for casters in cutouts opaque; do
    echo
    echo "## Lattice screen (--cutout), light passes: $casters, 1920x1080, $frames frames after 5 warm-up"
    extra=(); [ "$casters" = opaque ] && extra=(--opaque-casters)
    "$bundle/shadowfit" bench --cutout "${extra[@]}" --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
      --techniques basic@2048,fit-shadowed@2048,fit-shadowed@4x1024 --json "$out/cutout_$casters.json"
  done
  echo
  echo "## Caster passes, 1920x1080, ~500k triangles (--copies 10)"
  "$bundle/shadowfit" bench --size 1920x1080 --copies 10 --frames "$frames" --fps 1 --warmup 5 \
    --techniques csm@4x1024,csm@4x1024+layered,csm@4x1024+culled,fit-shadowed@4x1024,fit-shadowed@4x1024+layered,fit-shadowed@4x1024+culled \
    --json "$out/caster_passes.json"
  # The keep test against the receiver's plane (docs/design/fit.md, the receiver's plane): its reduction from camera depth reads
  # four neighbour depths per pixel more than the flat test; the point light is where it saves the most.
  for plane in receiver flat; do
    echo
    echo "## Keep test --keep-plane $plane, point light, 1920x1080, $frames frames after 5 warm-up"
    "$bundle/shadowfit" bench --light point --keep-plane "$plane" --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
      --techniques basic@1024,fit-shadowed@512,fit-shadowed@1024 --json "$out/keep_plane_$plane.json"
  done
  # Partitions inside each cube face (docs/design/point-lights.md): one layer a face against four of a
  # quarter of the texels, at 6M and 1.5M texels; the 24-layer sets draw the casters 24 times.
  echo
  echo "## Point light, K layers a face, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --light point --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --techniques basic@1024,fit-shadowed@1024,fit-shadowed@4x512,fit-shadowed@512,fit-shadowed@4x256 \
    --json "$out/point_partitions.json"
  # Many lights (docs/design/lamps.md): the lamps' peers with and without the cache, 1..64 lamps.
  echo
  echo "## Lamps' peers over 1, 4, 16, 64 lamps, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --sweep lights --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --lamp-techniques per-light@1024,per-light@1024+cache,atlas@8192,atlas@8192+cache \
    --json "$out/sweep_lights.json"
  # fit-atlas (docs/design/lamps.md, fit-atlas's cost): fit-visible and fit-shadowed, the one reduction against N single-lamp ones (+split),
  # and its GPU cache, at the scene's frame rate (the hysteresis holds slots between close frames).
  echo
  echo "## fit-atlas over 1, 4, 16, 64 lamps, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --sweep lights --size 1920x1080 --frames "$frames" --warmup 5 \
    --lamp-techniques atlas@8192+cache,fit-atlas@8192,fit-atlas@8192+shadowed,fit-atlas@8192+cache,fit-atlas@8192+split \
    --json "$out/sweep_fit_atlas.json"
  # The lamps' lookup is the sun's (ShadowFilter, ShadowBias): what its filters cost in the shading pass
  # at 16 lamps (on llvmpipe pcf3 doubled the shading pass against the old fixed 2x2).
  echo
  echo "## The lamps' lookup filters, 16 lamps, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --lights 16 --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --lamp-techniques atlas@8192/point,atlas@8192/bilinear,atlas@8192,atlas@8192/pcf5,fit-atlas@8192,fit-atlas@8192/gauss5 \
    --json "$out/lamp_filters.json"
  # Indoors (docs/design/indoors.md): what S' and the keep test cost where they keep nearly every
  # pixel, and +coarse-auto leaving S' out (on llvmpipe fit-shadowed's reduction cost 3.7x fit-visible's).
  echo
  echo "## Atrium, sun, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --scene atrium --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --techniques basic@2048,fit-visible@4x1024,fit-shadowed@4x1024,fit-shadowed@4x1024+coarse-auto,fit-shadowed@2048,fit-shadowed@2048+coarse-auto \
    --json "$out/atrium.json"
  # The frame whole: the sun's technique and the lamps' together, every pairing one configuration.
  echo
  echo "## The frame whole, sun and 16 lamps, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --lights 16 --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --techniques basic@2048,fit-shadowed@4x1024 --lamp-techniques atlas@8192+cache,fit-atlas@8192,fit-atlas@8192+shadowed \
    --json "$out/frame_whole.json"
  # Soft shadows (docs/design/soft-shadows.md): pcss's blocker search and variable PCF, and evsm's moment
  # pass (the set warped and blurred per layer), against the fixed filters, under a 0.5-degree sun.
  echo
  echo "## Soft shadow filters, sun 0.5 degrees, 1920x1080, $frames frames after 5 warm-up"
  "$bundle/shadowfit" bench --light-size 0.5 --size 1920x1080 --frames "$frames" --fps 1 --warmup 5 \
    --techniques basic@2048/pcf5,basic@2048/gauss7,basic@2048/pcss,basic@2048/evsm,fit-shadowed@2048/pcf5,fit-shadowed@2048/pcss,fit-shadowed@2048/evsm,fit-shadowed@4x1024/pcss \
    --json "$out/soft_filters.json"
} 2>&1 | tee "$out/gpu.log"
