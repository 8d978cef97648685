#!/usr/bin/env python3
"""Draws tests/data/sample.png, the picture `make demo` and the tests use: a small landscape with sky, sun,
hills, a house, a colour chart and fine stripes (edges of every orientation and contrast, smooth gradients,
saturated and grey patches). Made by the ppfx project from these formulas alone; released under CC0 1.0.

Run: python3 tests/data/make_sample.py tests/data/sample.png
     python3 tests/data/make_sample.py --hdr tests/data/sample-hdr.hdr   (then: oiiotool sample-hdr.hdr -d half
     --compression zip -o tests/data/sample-hdr.exr)

The HDR version is the same picture in linear light with a real dynamic range: sky up to ~3, the sun at 2000, its
halo falling off over two decades, deep shadows near 0.01; all within half-float range."""
import math
import struct
import sys
import zlib

W, H = 768, 512


def clamp(v):
    return 0 if v < 0 else 255 if v > 255 else int(v + 0.5)


def pixel(x, y):
    u, v = x / W, y / H
    # sky: a vertical gradient, warmer near the horizon
    r, g, b = 90 + 120 * v, 140 + 80 * v, 230 - 30 * v
    # sun with a soft halo
    d = math.hypot(x - 600, y - 110)
    if d < 45:
        r, g, b = 255, 244, 200
    elif d < 110:
        k = (110 - d) / 65.0
        r, g, b = r + (255 - r) * k * 0.6, g + (230 - g) * k * 0.6, b + (160 - b) * k * 0.6
    # two hills
    h1 = 330 + 40 * math.sin(u * 5.0 + 0.5)
    h2 = 370 + 25 * math.sin(u * 9.0 + 2.0)
    if y > h1:
        t = (y - h1) / (H - h1)
        r, g, b = 60 + 30 * t, 120 - 30 * t, 50 + 10 * t
    if y > h2:
        r, g, b = 40 + 40 * math.sin(x * 0.05) ** 2, 95, 35
    # a house: wall, roof, door, window
    if 120 <= x < 260 and 300 <= y < 420:
        r, g, b = 200, 180, 150
        if 170 <= x < 205 and 350 <= y < 420:
            r, g, b = 90, 50, 30
        if 215 <= x < 245 and 320 <= y < 345:
            r, g, b = 170, 210, 240
    if 200 + abs(x - 190) * 1.15 <= y < 300 and 105 <= x < 275:
        r, g, b = 150, 40, 35
    # colour chart: 6x2 patches, saturated primaries and a grey ramp
    if 420 <= x < 744 and 400 <= y < 490:
        i, j = (x - 420) // 54, (y - 400) // 45
        if (x - 420) % 54 >= 3 and (y - 400) % 45 >= 3:
            chart = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (0, 255, 255), (255, 0, 255), (255, 255, 0)]
            r, g, b = chart[i] if j == 0 else (i * 51,) * 3
        else:
            r, g, b = 20, 20, 20
    # fine stripes of rising frequency (aliasing and edge tests)
    if 20 <= x < 360 and 20 <= y < 60:
        f = 0.02 + 0.6 * (x - 20) / 340.0
        s = 0.5 + 0.5 * math.cos((x - 20) * f * (x - 20) * 0.02)
        r, g, b = 255 * s, 255 * s, 255 * s
    return clamp(r), clamp(g), clamp(b)


def srgb_to_linear(e):
    e /= 255.0
    return e / 12.92 if e <= 0.04045 else ((e + 0.055) / 1.055) ** 2.4


def hdr_pixel(x, y):
    r, g, b = (srgb_to_linear(c) for c in pixel(x, y))
    d = math.hypot(x - 600, y - 110)
    if d < 45:
        k = 2000.0
    elif d < 110:
        k = 3.0 + 60.0 * ((110 - d) / 65.0) ** 3  # continuous with the sky (3) at the halo edge
    elif y < 330:
        k = 3.0  # the sky is brighter than paper white
    else:
        k = 0.6 if 120 <= x < 260 and 300 <= y < 420 else 0.35  # the ground lies in shade
    return r * k, g * k, b * k


def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32:
        return bytes((0, 0, 0, 0))
    e = math.frexp(m)[1]
    f = 256.0 / (2.0 ** e)
    return bytes((int(r * f), int(g * f), int(b * f), e + 128))


def write_hdr(path):
    with open(path, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (H, W))
        for y in range(H):
            f.write(b"".join(rgbe(*hdr_pixel(x, y)) for x in range(W)))


def main(path):
    rows = bytearray()
    for y in range(H):
        rows.append(0)
        for x in range(W):
            rows.extend(pixel(x, y))

    def chunk(tag, data):
        c = struct.pack(">I", len(data)) + tag + data
        return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--hdr":
        write_hdr(sys.argv[2])
    else:
        main(sys.argv[1] if len(sys.argv) > 1 else "sample.png")
