#!/usr/bin/env bash
# Every shader the test suite compiled (core and testbed, with each set of defines the code used:
# SHADOWFIT_DUMP_SHADERS wrote them, preprocessed, into DIR) through the Khronos reference front
# end, glslangValidator, as GLSL 4.50 for OpenGL. Mesa accepts things NVIDIA's and AMD's compilers
# reject; this fails on any error. Each file is named SOURCE-HASH.STAGE after the shader it came from.
#   bash scripts/check_glsl.sh DIR
set -euo pipefail
dir=${1:?usage: check_glsl.sh DIR}
shopt -s nullglob
files=("$dir"/*.vert "$dir"/*.tesc "$dir"/*.tese "$dir"/*.frag "$dir"/*.comp)
[ ${#files[@]} -gt 0 ] || { echo "check_glsl: no shaders in $dir (run the tests with SHADOWFIT_DUMP_SHADERS=$dir)" >&2; exit 1; }
failed=0
for f in "${files[@]}"; do
  if ! out=$(glslangValidator -S "${f##*.}" "$f" 2>&1); then
    failed=$((failed + 1))
    echo "check_glsl: $f:" >&2
    echo "$out" | grep -E 'ERROR|error' | head -5 >&2
  fi
done
echo "check_glsl: ${#files[@]} shader stages through glslangValidator $(glslangValidator --version | head -1 | awk '{print $NF}'), $failed rejected"
[ "$failed" -eq 0 ]
