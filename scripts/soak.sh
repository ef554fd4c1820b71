#!/bin/bash
# `make soak`: long runs that must hold their memory flat. Renders and compares SOAK_FRAMES
# frames (default 10,000) at a small size along the default path, sampling each run's resident
# memory (VmRSS) every second, and prints it at the start (the first sample after the first
# frames), the peak (VmHWM) and the end. Not part of .ci/run: it takes minutes.
set -euo pipefail
build=${1:-build/release}
frames=${SOAK_FRAMES:-10000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Runs "$@" in the background and reports its memory: start, peak, end (MiB).
soak() {
  local name=$1
  shift
  "$@" >"$out/$name.out" 2>"$out/$name.err" &
  local pid=$! start="" last="" peak=""
  while kill -0 "$pid" 2>/dev/null; do
    if [ -r "/proc/$pid/status" ]; then
      local rss hwm
      rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
      hwm=$(awk '/^VmHWM:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
      if [ -n "$rss" ]; then
        last=$rss
        peak=$hwm
        # The start: once the first frames are through (the context and the scene are made).
        [ -z "$start" ] && [ "$(( $(date +%s) - launched ))" -ge 5 ] && start=$rss
      fi
    fi
    sleep 1
  done
  wait "$pid" || { echo "soak: $name failed:"; cat "$out/$name.err"; exit 1; }
  awk -v name="$name" -v frames="$frames" -v start="${start:-$last}" -v peak="$peak" -v end="$last" 'BEGIN {
    printf "soak: %-8s %6d frames  resident MiB: start %6.1f  peak %6.1f  end %6.1f\n", name, frames, start / 1024, peak / 1024, end / 1024
  }'
}

launched=$(date +%s)
soak render "$build/shadowfit" render --size 96x54 --technique fit-shadowed@512 --frames "$frames" \
  --fps 30 --out "$out/render"
launched=$(date +%s)
soak compare "$build/shadowfit" compare --size 96x54 --frames "$frames" --fps 30 \
  --techniques basic@512,fit-shadowed@512 --out "$out/compare"
