#!/usr/bin/env python3
"""The smooth-surface strip (issue 16): the serpent's magnified shadow on the wall, drawn as the flat
cage, with fixed factors and with pixel factors, under the sun (top row) and the close spot (bottom).

  python3 scripts/smooth_strip.py [SHADOWFIT] [OUT.png]

Renders `shadowfit render --scene smooth --time 8 --technique fit-shadowed@2048` (the camera's close-up
of the head's shadow) once per light and --tess mode, and lays the frames side by side. Standard
library only: PNGs are read and written with zlib.
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

MODES = ["flat", "4", "pixel"]
LIGHTS = ["sun", "spot"]
SIZE = (480, 270)


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), "8-bit RGB or RGBA only"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line[x * channels + k] for x in range(width) for k in range(3)))
        previous = line
    return width, height, rows


def write_png(path, width, height, rows):
    raw = b"".join(b"\x00" + row for row in rows)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    shadowfit = sys.argv[1] if len(sys.argv) > 1 else "build/release/shadowfit"
    out = sys.argv[2] if len(sys.argv) > 2 else "out/smooth_strip.png"
    tiles = []
    with tempfile.TemporaryDirectory() as folder:
        for light in LIGHTS:
            row = []
            for mode in MODES:
                target = os.path.join(folder, f"{light}_{mode}")
                subprocess.run([shadowfit, "render", "--scene", "smooth", "--time", "8", "--technique", "fit-shadowed@2048",
                                "--light", light, "--tess", mode, "--size", f"{SIZE[0]}x{SIZE[1]}", "--out", target],
                               check=True, stdout=subprocess.DEVNULL)
                row.append(read_png(os.path.join(target, "frame_0000.png"))[2])
            tiles.append(row)
    gap = b"\xff\xff\xff" * 4
    rows = []
    for r, row in enumerate(tiles):
        if r:
            rows += [b"\xff\xff\xff" * (len(MODES) * SIZE[0] + 4 * (len(MODES) - 1))] * 4
        for y in range(SIZE[1]):
            rows.append(gap.join(tile[y] for tile in row))
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    write_png(out, len(rows[0]) // 3, len(rows), rows)
    print(f"wrote {out}: columns --tess {', '.join(MODES)}; rows {', '.join(LIGHTS)}")


if __name__ == "__main__":
    main()
