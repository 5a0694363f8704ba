#!/usr/bin/env python3
"""Writes the plugin's 24x24 RGBA PNG icons (Grasshopper's component icon size) next to this
script, using only the standard library (zlib + struct for PNG). The csproj embeds them;
gh-component/tests/run.sh reruns this into a temporary folder and checks the committed files
are identical, so edit the drawings here, never the PNGs.

Usage: python3 make_icons.py [output_dir]
"""
import math
import os
import struct
import sys
import zlib

SIZE = 24
INK = (33, 66, 110, 255)       # dark blue lines
NODE = (20, 40, 70, 255)
ACCENT = (215, 25, 28, 255)    # the false-colour ramp's red
WARM = (253, 174, 97, 255)
PALE = (255, 255, 191, 255)
COOL = (171, 217, 233, 255)
GOOD = (44, 123, 182, 255)     # the ramp's blue


class Canvas:
    def __init__(self):
        self.px = [[(0, 0, 0, 0)] * SIZE for _ in range(SIZE)]

    def dot(self, x, y, c):
        x, y = int(round(x)), int(round(y))
        if 0 <= x < SIZE and 0 <= y < SIZE:
            self.px[y][x] = c

    def line(self, x0, y0, x1, y1, c):
        n = int(max(abs(x1 - x0), abs(y1 - y0)) * 2) + 1
        for i in range(n + 1):
            t = i / n
            self.dot(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, c)

    def poly(self, pts, c, closed=False):
        for a, b in zip(pts, pts[1:] + (pts[:1] if closed else [])):
            self.line(a[0], a[1], b[0], b[1], c)

    def fill_quad(self, q, c):
        """Fills a convex quad (4 points, any orientation) by testing pixel centres."""
        for y in range(SIZE):
            for x in range(SIZE):
                px, py = x + 0.5, y + 0.5
                signs = []
                for (ax, ay), (bx, by) in zip(q, q[1:] + q[:1]):
                    signs.append((bx - ax) * (py - ay) - (by - ay) * (px - ax))
                if all(s >= 0 for s in signs) or all(s <= 0 for s in signs):
                    self.px[y][x] = c

    def png(self):
        raw = b"".join(b"\x00" + bytes(v for p in row for v in p) for row in self.px)

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

        header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0)  # 8-bit RGBA
        return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def surface_point(u, v):
    """A gently curved four-sided patch in icon pixels, u, v in [0, 1]."""
    x = 3 + 18 * u + 1.5 * math.sin(math.pi * v)
    y = 4 + 16 * v - 3 * math.sin(math.pi * u)
    return x, y


def curved_grid(c, n=4, colour=INK):
    for i in range(n + 1):
        t = i / n
        c.poly([surface_point(t, s / 12) for s in range(13)], colour)
        c.poly([surface_point(s / 12, t) for s in range(13)], colour)


def spring_grid():
    c = Canvas()
    for i in range(3):  # M4 diagonals alternating by row, under the grid lines
        for j in range(3):
            a = surface_point(i / 3, j / 3) if j % 2 == 0 else surface_point((i + 1) / 3, j / 3)
            b = surface_point((i + 1) / 3, (j + 1) / 3) if j % 2 == 0 else surface_point(i / 3, (j + 1) / 3)
            c.line(a[0], a[1], b[0], b[1], GOOD)
    curved_grid(c, 3)
    return c


def relax_grid():
    c = Canvas()
    curved_grid(c, 3)
    # a spring: a zigzag across the lower right
    pts = [(12 + 2 * k, 19 + (2 if k % 2 else -2)) for k in range(6)]
    c.poly([(10, 19)] + pts + [(23, 19)], ACCENT)
    return c


def flatten():
    c = Canvas()
    curved_grid(c, 2)
    for i in range(3):  # the flat grid below, in blue
        c.line(4 + 8 * i, 18, 4 + 8 * i, 22, GOOD)
    c.line(4, 18, 20, 18, GOOD)
    c.line(4, 22, 20, 22, GOOD)
    c.line(21, 12, 21, 16, ACCENT)  # arrow down
    c.line(19, 14, 21, 16, ACCENT)
    c.line(23, 14, 21, 16, ACCENT)
    return c


def trim_grid():
    c = Canvas()
    for k in range(5):
        c.line(2 + 5 * k, 2, 2 + 5 * k, 22, INK)
        c.line(2, 2 + 5 * k, 22, 2 + 5 * k, INK)
    cx, cy, r = 14, 13, 5.5  # the hole: cleared, outlined in red
    for y in range(SIZE):
        for x in range(SIZE):
            if (x + 0.5 - cx) ** 2 + (y + 0.5 - cy) ** 2 < (r - 0.5) ** 2:
                c.px[y][x] = (0, 0, 0, 0)
    c.poly([(cx + r * math.cos(a / 24 * 2 * math.pi), cy + r * math.sin(a / 24 * 2 * math.pi)) for a in range(24)], ACCENT, closed=True)
    return c


def grid_quality():
    c = Canvas()
    ramp = [ACCENT, WARM, PALE, COOL, GOOD, COOL, GOOD, GOOD, WARM]
    for i in range(3):
        for j in range(3):
            q = [surface_point(i / 3, j / 3), surface_point((i + 1) / 3, j / 3),
                 surface_point((i + 1) / 3, (j + 1) / 3), surface_point(i / 3, (j + 1) / 3)]
            c.fill_quad(q, ramp[3 * j + i])
    curved_grid(c, 3)
    return c


def springgrid():
    """The tab and assembly icon: a diagrid on the curved patch."""
    c = Canvas()
    for i in range(-2, 3):
        c.poly([surface_point(s / 12 + i / 2, s / 12) for s in range(13) if 0 <= s / 12 + i / 2 <= 1], INK)
        c.poly([surface_point(1 - s / 12 + i / 2, s / 12) for s in range(13) if 0 <= 1 - s / 12 + i / 2 <= 1], GOOD)
    c.poly([surface_point(0, s / 12) for s in range(13)], NODE)
    c.poly([surface_point(1, s / 12) for s in range(13)], NODE)
    return c


ICONS = {
    "spring_grid": spring_grid,
    "relax_grid": relax_grid,
    "flatten": flatten,
    "trim_grid": trim_grid,
    "grid_quality": grid_quality,
    "springgrid": springgrid,
}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    for name, draw in sorted(ICONS.items()):
        with open(os.path.join(out, name + ".png"), "wb") as f:
            f.write(draw().png())


if __name__ == "__main__":
    main()
