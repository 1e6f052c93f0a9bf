#!/usr/bin/env python3
"""Writes a small HDR environment map (Radiance .hdr, RGBE, run-length encoded) for the
samples and docs: a sunset sky (deep blue zenith, warm horizon, a bright low sun), dark
ground, and two softbox lights, so that image-based lighting with a file visibly differs
from glint's procedural sky. No downloads: everything is computed here.

usage: make-environment.py OUT.hdr [WIDTH]   (height = WIDTH / 2; default 512)
"""
import math
import struct
import sys


def radiance(u, v):
    """Linear RGB radiance at equirect (u, v) (glint's mapping: v = 0 zenith, u = 0.5 is -z)."""
    phi = (u - 0.5) * 2.0 * math.pi
    theta = v * math.pi
    d = (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))
    y = d[1]
    if y >= 0.0:
        t = min(1.0, y / 0.6) ** 0.5
        horizon, zenith = (1.0, 0.55, 0.3), (0.1, 0.2, 0.5)
        color = [h + (z - h) * t for h, z in zip(horizon, zenith)]
    else:
        color = [0.05, 0.045, 0.04]
    sun = (0.6, 0.12, -0.79)  # low in the sky, ahead and to the right
    norm = math.sqrt(sum(c * c for c in sun))
    cos_sun = sum(a * b / norm for a, b in zip(d, sun))
    if cos_sun > math.cos(math.radians(2.5)):
        color = [c + s for c, s in zip(color, (400.0, 300.0, 180.0))]
    elif cos_sun > 0.0:
        glow = 2.0 * cos_sun ** 64
        color = [c + glow * s for c, s in zip(color, (1.0, 0.6, 0.3))]
    for centre in ((-0.9, 0.45), (0.9, 0.45)):  # softboxes at +-x, 25 degrees up
        if abs(d[0] - centre[0]) < 0.12 and abs(d[1] - centre[1]) < 0.12 and d[2] > -0.3:
            color = [c + 6.0 for c in color]
    return color


def rgbe(color):
    v = max(color)
    if v < 1e-32:
        return (0, 0, 0, 0)
    mantissa, exponent = math.frexp(v)
    scale = mantissa * 256.0 / v
    return tuple(min(255, int(c * scale)) for c in color) + (exponent + 128,)


def run_length(channel):
    out = bytearray()
    i = 0
    while i < len(channel):
        run = 1
        while i + run < len(channel) and run < 127 and channel[i + run] == channel[i]:
            run += 1
        if run >= 4:
            out += bytes((128 + run, channel[i]))
            i += run
            continue
        start = i
        while i < len(channel) and i - start < 128:
            ahead = 1
            while i + ahead < len(channel) and ahead < 4 and channel[i + ahead] == channel[i]:
                ahead += 1
            if ahead >= 4:
                break
            i += 1
        out += bytes((i - start,)) + bytes(channel[start:i])
    return out


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    width = int(sys.argv[2]) if len(sys.argv) == 3 else 512
    height = width // 2
    data = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width))
    for y in range(height):
        pixels = [rgbe(radiance((x + 0.5) / width, (y + 0.5) / height)) for x in range(width)]
        data += struct.pack(">BBH", 2, 2, width)
        for c in range(4):
            data += run_length([p[c] for p in pixels])
    with open(sys.argv[1], "wb") as f:
        f.write(data)


if __name__ == "__main__":
    main()
