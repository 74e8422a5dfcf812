#!/usr/bin/env python3
"""Regenerates the robot palette of render/color.cpp (kPalette): prints the C++ table.

Robots 1..7 keep Tableau 10's first seven colours; robot 8 is Tableau's cyan (Tableau's grey,
robot 8 before, made its covered cells look like the cells outside the field). Robots 9..255 are
picked greedily from a grid of OKLCH colours (lightness 0.45..0.85, chroma 0.07..0.25, hue every
3 degrees, rounded to 8-bit sRGB): each next colour is the candidate farthest from all colours
chosen so far, the distance being the smaller of the OKLab distance of the robot colours and 1.5
times that of their covered colours (lighten(c, 0.45), as render::coverage_color). Candidates
must stay clear of the field's fixed colours (render::colors): chroma >= 0.07, at least 0.25
from the obstacle colour and 0.12 from the outside-cell grey; the covered colour at least 0.15
from a free (white) cell, 0.08 from the outside grey and 0.06 from the grid line. Farthest-point
order makes every prefix well spread, so a team of 12 gets 12 very different colours. Ties go
to the first candidate. tests/render/palette_test.cpp checks the properties of the table.
Pure Python (no packages): python3 tests/render/generate_palette.py
"""
import math

TABLEAU = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (23, 190, 207)]
OBSTACLE, FREE, OUTSIDE, GRID = (40, 40, 46), (255, 255, 255), (196, 196, 200), (176, 176, 184)
COUNT = 255  # colours for robots 1..255; they repeat after that
COVERED_WEIGHT = 1.5


def linear(v):
    v /= 255.0
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def encode(x):
    return 12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055


def oklab(c):
    r, g, b = (linear(x) for x in c)
    l = 0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b
    m = 0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b
    s = 0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b
    l, m, s = (math.copysign(abs(x) ** (1 / 3), x) for x in (l, m, s))
    return (0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
            1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
            0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s)


def linear_rgb(lab):
    L, a, b = lab
    l = (L + 0.3963377774 * a + 0.2158037573 * b) ** 3
    m = (L - 0.1055613458 * a - 0.0638541728 * b) ** 3
    s = (L - 0.0894841775 * a - 1.2914855480 * b) ** 3
    return (4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
            -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
            -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s)


def lighten(c, t=0.45):  # as render::lighten: lround(v + (255 - v) t)
    return tuple(int(math.floor(v + (255 - v) * t + 0.5)) for v in c)


def clear_of_the_field(c):
    o, cov = oklab(c), oklab(lighten(c))
    return (math.hypot(o[1], o[2]) >= 0.07 and math.dist(o, oklab(OBSTACLE)) >= 0.25 and
            math.dist(o, oklab(OUTSIDE)) >= 0.12 and math.dist(cov, oklab(FREE)) >= 0.15 and
            math.dist(cov, oklab(OUTSIDE)) >= 0.08 and math.dist(cov, oklab(GRID)) >= 0.06)


def candidates():
    out, seen = [], set()
    for li in range(17):
        for ci in range(10):
            for hi in range(120):
                h = math.radians(3 * hi)
                C = 0.07 + 0.02 * ci
                rgb = linear_rgb((0.45 + 0.025 * li, C * math.cos(h), C * math.sin(h)))
                if min(rgb) < 0 or max(rgb) > 1:
                    continue
                c = tuple(int(math.floor(encode(x) * 255 + 0.5)) for x in rgb)
                if c not in seen:
                    seen.add(c)
                    if clear_of_the_field(c):
                        out.append(c)
    return out


def palette():
    cands = candidates()
    lab = [oklab(c) for c in cands]
    cov = [oklab(lighten(c)) for c in cands]
    far = [math.inf] * len(cands)
    chosen = []

    def add(c):
        chosen.append(c)
        o, v = oklab(c), oklab(lighten(c))
        for i in range(len(cands)):
            far[i] = min(far[i], math.dist(lab[i], o), COVERED_WEIGHT * math.dist(cov[i], v))

    for c in TABLEAU:
        add(c)
    while len(chosen) < COUNT:
        add(cands[max(range(len(cands)), key=lambda i: (round(far[i], 9), -i))])
    return chosen


if __name__ == "__main__":
    colors = palette()
    print("constexpr Rgba kPalette[%d] = {" % len(colors))
    for i in range(0, len(colors), 4):
        print("    " + " ".join("{%d, %d, %d, 255}," % c for c in colors[i:i + 4]))
    print("};")
