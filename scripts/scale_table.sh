#!/bin/bash
# The scale table of docs/reference/scene-files.md, "Scale": the default scene exported and placed at scales 0.01, 1, 100
# and 1000, measured at t = 0, 5 and 10 s of its path. Prints one row per scale and time:
#   SCALE T TECHNIQUE=MISMATCH%/RECEIVERS ...
# Environment: SHADOWFIT (the binary), SIZE (default 480x270), TECHNIQUES, EXTRA (more compare
# options, e.g. "--keep-test nine"), SCALES, OUT (work folder).
set -euo pipefail
SHADOWFIT=${SHADOWFIT:-build/release/shadowfit}
SIZE=${SIZE:-480x270}
TECHNIQUES=${TECHNIQUES:-basic@1024,fit-visible@1024,fit-shadowed@1024}
SCALES=${SCALES:-0.01 1 100 1000}
OUT=${OUT:-out/scale}
mkdir -p "$OUT"
"$SHADOWFIT" export --scene default --out "$OUT/default.glb" >/dev/null
for s in $SCALES; do
  echo "{\"models\": [{\"file\": \"default.glb\", \"scale\": $s}]}" >"$OUT/s$s.json"
  for t in 0 5 10; do
    # shellcheck disable=SC2086  # EXTRA is a list of options
    "$SHADOWFIT" compare --scene "$OUT/s$s.json" --size "$SIZE" --time "$t" --techniques "$TECHNIQUES" ${EXTRA:-} \
      --out "$OUT/run_${s}_$t" >/dev/null
    python3 - "$s" "$t" "$OUT/run_${s}_$t/metrics.json" <<'P'
import json, sys
m = json.load(open(sys.argv[3]))
print(sys.argv[1], sys.argv[2], " ".join("%s=%.4f%%/%d" % (t["name"], 100 * t["mismatch"], t["receivers"]) for t in m["techniques"]))
P
  done
done
