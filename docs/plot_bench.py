#!/usr/bin/env python3
"""Draws the log-log plots of docs/performance.md from `shadelab bench --csv` output.

    cargo run --release -- bench --csv --out docs/bench-llvmpipe.csv
    python3 docs/plot_bench.py docs/bench-llvmpipe.csv docs/bench-llvmpipe.svg

Standard library only: the SVG is written by hand. Left: GPU time of the scene pass against the
mesh's vertex count at one resolution. Right: GPU time against the pixel count at one mesh
detail. Solid lines are 1 light, dashed lines the most lights in the file.
"""

import csv
import math
import sys

COLOURS = {
    "unlit-baseline": "#7f7f7f",
    "phong": "#d62728",
    "blinn-phong": "#ff7f0e",
    "gouraud": "#1f77b4",
    "flat": "#2ca02c",
    "lambert": "#9467bd",
    "gouraud-blinn": "#17becf",
    "cook-torrance": "#8c564b",
    "toon": "#e377c2",
    "blinn-phong-fresnel": "#bcbd22",
}
PANEL_W, PANEL_H = 430, 330
MARGIN_L, MARGIN_T, MARGIN_B, GAP = 70, 50, 60, 80


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r.get("gpu_ms.scene")]
    if not rows:
        sys.exit(f"{path}: no GPU times (timestamps unsupported?), nothing to plot")
    return rows


def log_ticks(lo, hi):
    """Decades, with 2 and 5 between them when the range is short."""
    ticks = []
    for e in range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1):
        for m in (1, 2, 5) if math.log10(hi / lo) < 4 else (1,):
            v = m * 10**e
            if lo <= v <= hi:
                ticks.append(v)
    return ticks


def fmt(v):
    if v >= 1e6:
        return f"{v / 1e6:g}M"
    if v >= 1e3:
        return f"{v / 1e3:g}k"
    return f"{v:g}"


def panel(x0, title, xlabel, series):
    """series: {(model, lights): [(x, y), ...]} -> SVG elements."""
    xs = [x for pts in series.values() for x, _ in pts]
    ys = [y for pts in series.values() for _, y in pts]
    xlo, xhi = min(xs) / 1.3, max(xs) * 1.3
    ylo, yhi = min(ys) / 1.3, max(ys) * 1.3

    def px(x):
        return x0 + PANEL_W * (math.log10(x) - math.log10(xlo)) / (math.log10(xhi) - math.log10(xlo))

    def py(y):
        return MARGIN_T + PANEL_H * (1 - (math.log10(y) - math.log10(ylo)) / (math.log10(yhi) - math.log10(ylo)))

    out = [f'<rect x="{x0}" y="{MARGIN_T}" width="{PANEL_W}" height="{PANEL_H}" fill="none" stroke="#333"/>']
    for t in log_ticks(xlo, xhi):
        out.append(f'<line x1="{px(t):.1f}" y1="{MARGIN_T}" x2="{px(t):.1f}" y2="{MARGIN_T + PANEL_H}" stroke="#ddd"/>')
        out.append(f'<text x="{px(t):.1f}" y="{MARGIN_T + PANEL_H + 16}" text-anchor="middle">{fmt(t)}</text>')
    for t in log_ticks(ylo, yhi):
        out.append(f'<line x1="{x0}" y1="{py(t):.1f}" x2="{x0 + PANEL_W}" y2="{py(t):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 - 6}" y="{py(t) + 4:.1f}" text-anchor="end">{fmt(t)}</text>')
    out.append(f'<text x="{x0 + PANEL_W / 2}" y="{MARGIN_T - 12}" text-anchor="middle" font-weight="bold">{title}</text>')
    out.append(f'<text x="{x0 + PANEL_W / 2}" y="{MARGIN_T + PANEL_H + 36}" text-anchor="middle">{xlabel}</text>')
    out.append(
        f'<text transform="translate({x0 - 48},{MARGIN_T + PANEL_H / 2}) rotate(-90)" '
        f'text-anchor="middle">GPU ms per frame (median)</text>'
    )
    for (model, lights), pts in sorted(series.items()):
        pts = sorted(pts)
        colour = COLOURS.get(model, "#000")
        dash = "" if lights == 1 else ' stroke-dasharray="6,4"'
        path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>')
        for x, y in pts:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{colour}"/>')
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = read(sys.argv[1])
    adapter = rows[0]["adapter"]
    lights = sorted({int(r["lights"]) for r in rows})
    shown = sorted({1, lights[-1]} & set(lights))
    sizes = sorted({(int(r["width"]), int(r["height"])) for r in rows}, key=lambda s: s[0] * s[1])
    size = sizes[len(sizes) // 2]
    details = sorted({int(r["vertices"]) for r in rows})
    detail = details[len(details) // 2]

    by_vertices, by_pixels = {}, {}
    for r in rows:
        n = int(r["lights"])
        if n not in shown:
            continue
        key = (r["model"], n)
        point_gpu = float(r["gpu_ms.scene"])
        if (int(r["width"]), int(r["height"])) == size:
            by_vertices.setdefault(key, []).append((int(r["vertices"]), point_gpu))
        if int(r["vertices"]) == detail:
            by_pixels.setdefault(key, []).append((int(r["width"]) * int(r["height"]), point_gpu))

    width = MARGIN_L + 2 * PANEL_W + GAP + 170
    height = MARGIN_T + PANEL_H + MARGIN_B + 30
    svg = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'font-family="sans-serif" font-size="12">',
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{MARGIN_L}" y="20" font-size="14">shadelab bench on {adapter}</text>',
    ]
    svg += panel(MARGIN_L, f"vs vertices at {size[0]}×{size[1]}", "mesh vertices", by_vertices)
    svg += panel(
        MARGIN_L + PANEL_W + GAP, f"vs pixels, {detail} vertices", "pixels per frame", by_pixels
    )
    lx, ly = MARGIN_L + 2 * PANEL_W + GAP + 20, MARGIN_T + 10
    for i, (model, colour) in enumerate(COLOURS.items()):
        y = ly + 20 * i
        svg.append(f'<line x1="{lx}" y1="{y}" x2="{lx + 24}" y2="{y}" stroke="{colour}" stroke-width="2"/>')
        svg.append(f'<text x="{lx + 30}" y="{y + 4}">{model}</text>')
    y = ly + 20 * len(COLOURS) + 10
    svg.append(f'<line x1="{lx}" y1="{y}" x2="{lx + 24}" y2="{y}" stroke="#000" stroke-width="2"/>')
    svg.append(f'<text x="{lx + 30}" y="{y + 4}">1 light</text>')
    if len(shown) > 1:
        y += 20
        svg.append(
            f'<line x1="{lx}" y1="{y}" x2="{lx + 24}" y2="{y}" stroke="#000" stroke-width="2" stroke-dasharray="6,4"/>'
        )
        svg.append(f'<text x="{lx + 30}" y="{y + 4}">{shown[-1]} lights</text>')
    svg.append("</svg>")
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
