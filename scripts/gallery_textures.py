#!/usr/bin/env python3
"""Writes the small textures the README's gallery commands use, into materials/textures/.

Standard library only and deterministic, so the files in the repository are what this
script writes: `--check` exits 1 when a file's pixels differ from what it would write
(cli/tests/gallery.rs runs it; pixels, not bytes, since zlib versions may compress
differently). Every texture tiles (repeats seamlessly); all are linear data.

  noise.png    128 px  white noise in R, G, B (gauze's noise map, broken highlights)
  offsets.png  256 px  laser offset map: R six bands around the sphere, G eight rings about
                       the uv centre, both smooth and periodic across u = 0 / 1
  weave.png     64 px  gauze weave as a tangent-space normal map (the detail normal slot)
  height.png    64 px  fur height map: R in [0.35, 1], rows of bumps
  swirl.png     64 px  fur force map: rgb = (xyz + 1) / 2 of a force turning along u + v
"""
import math
import struct
import sys
import zlib
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "materials" / "textures"


def scanlines(size, pixel):
    """The PNG scanlines (filter byte 0, 8-bit RGBA) of pixel(u, v, x, y) in [0, 1]."""
    rows = bytearray()
    for y in range(size):
        rows.append(0)  # filter: none
        for x in range(size):
            u, v = (x + 0.5) / size, (y + 0.5) / size
            rows.extend(int(min(max(c, 0.0), 1.0) * 255.0 + 0.5) for c in pixel(u, v, x, y))
    return bytes(rows)


def png(size, rows):
    """An 8-bit RGBA PNG of size x size from its scanlines."""

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")


def hash01(x, y, seed):
    """A 32-bit integer hash of a texel, in [0, 1]."""
    m = 0xFFFFFFFF
    h = ((x * 0x8DA6B343) ^ (y * 0xD8163841) ^ (seed * 0xCB1AB31F)) & m
    h ^= h >> 13
    h = (h * 0x5BD1E995) & m
    h ^= h >> 15
    return (h & 0xFFFF) / 65535.0


def scanlines_of(path):
    """The decompressed scanlines of a PNG this script wrote (None when unreadable)."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    at, idat = 8, b""
    while at + 8 <= len(data):
        (length,) = struct.unpack(">I", data[at : at + 4])
        if data[at + 4 : at + 8] == b"IDAT":
            idat += data[at + 8 : at + 8 + length]
        at += 12 + length
    try:
        return zlib.decompress(idat)
    except zlib.error:
        return None


TAU = 2.0 * math.pi


def noise(u, v, x, y):
    return (hash01(x, y, 1), hash01(x, y, 2), hash01(x, y, 3), 1.0)


def offsets(u, v, x, y):
    ring = math.hypot(u - 0.5, v - 0.5)
    return (0.5 + 0.5 * math.sin(u * 6.0 * TAU), 0.5 + 0.5 * math.cos(ring * 8.0 * TAU), 0.0, 1.0)


def weave(u, v, x, y):
    nx, ny = math.sin(u * TAU) * 0.35, math.sin(v * TAU) * 0.35
    return (nx * 0.5 + 0.5, ny * 0.5 + 0.5, 1.0, 1.0)


def height(u, v, x, y):
    h = 0.35 + 0.65 * (math.sin(u * TAU * 2.0) * math.sin(v * TAU) * 0.5 + 0.5)
    return (h, h, h, 1.0)


def swirl(u, v, x, y):
    a = (u + v) * TAU * 2.0
    return (math.cos(a) * 0.5 + 0.5, 0.5, math.sin(a) * 0.5 + 0.5, 1.0)


TEXTURES = {"noise": (128, noise), "offsets": (256, offsets), "weave": (64, weave), "height": (64, height), "swirl": (64, swirl)}


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for name, (size, pixel) in TEXTURES.items():
        path = OUT / f"{name}.png"
        rows = scanlines(size, pixel)
        if check:
            if scanlines_of(path) != rows:
                stale.append(str(path))
        else:
            OUT.mkdir(parents=True, exist_ok=True)
            path.write_bytes(png(size, rows))
            print(path)
    if stale:
        print("not what scripts/gallery_textures.py writes (run it, look, commit): " + ", ".join(stale), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
