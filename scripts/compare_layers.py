#!/usr/bin/env python3
"""Compares two layers.json files (`shadowfit render` and examples/engine write them): the same
layers, each in use or not alike, crops equal within a relative tolerance (the third argument,
default 1e-5). Exit 1, naming the first difference, when they are not."""
import json
import sys


def main(a_path, b_path, tolerance=1e-5):
    a = json.load(open(a_path))["frames"][0]["layers"]
    b = json.load(open(b_path))["frames"][0]["layers"]
    if len(a) != len(b):
        sys.exit(f"compare_layers: {len(a)} layers in {a_path}, {len(b)} in {b_path}")
    for k, (x, y) in enumerate(zip(a, b)):
        for key in ("used", "fitted"):
            if x[key] != y[key]:
                sys.exit(f"compare_layers: layer {k} {key}: {x[key]} against {y[key]}")
        for key in ("scale", "bias"):
            for i, (u, v) in enumerate(zip(x[key], y[key])):
                if abs(u - v) > tolerance * max(1.0, abs(u), abs(v)):
                    sys.exit(f"compare_layers: layer {k} {key}[{i}]: {u} against {v}")
    print(f"compare_layers: {len(a)} layer(s) agree within {tolerance:g} ({a_path} and {b_path})")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 1e-5)
