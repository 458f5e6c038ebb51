#!/usr/bin/env python3
"""Writes the Markdown tables of docs/performance.md's full sweep from `shadelab bench --csv`.

    cargo run --release -- bench --csv --out docs/bench-llvmpipe.csv
    python3 docs/bench_tables.py docs/bench-llvmpipe.csv > /tmp/tables.md

One table per resolution and light count: a row per mesh, a column per mode, each cell the GPU
median in ms and its ratio to the unlit baseline; then the invocation counts.

    cargo run --release -- bench --case shadows --csv --out /tmp/shadows.csv
    python3 docs/bench_tables.py --shadows /tmp/shadows.csv > /tmp/shadow-tables.md

The shadow and AO tables: the shadow passes' GPU time against map resolution (hard kernel) and
against PCF kernel (at 2048), and the SSAO passes' time, from the rows of one lit model (Phong
unless a model's name follows the file). It reads the GPU spans' columns by name
(`gpu_ms.scene`, `gpu_ms.shadow`, `passes.shadow`, `gpu_ms.ssao`). Standard library only.
"""

import csv
import sys


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def main(path):
    rows = read(path)
    modes = []
    for r in rows:
        if r["model"] not in modes:
            modes.append(r["model"])
    meshes = []
    for r in rows:
        if (r["scene"], int(r["vertices"])) not in meshes:
            meshes.append((r["scene"], int(r["vertices"])))
    sizes = sorted({(int(r["width"]), int(r["height"])) for r in rows})
    lights = sorted({int(r["lights"]) for r in rows})
    cell = {(r["scene"], int(r["width"]), int(r["height"]), int(r["lights"]), r["model"]): r for r in rows}
    for w, h in sizes:
        for n in lights:
            print(f"**{w}×{h}, {n} light{'s' if n != 1 else ''}** — GPU ms, median (× unlit)\n")
            print("| mesh | vertices | " + " | ".join(modes) + " |")
            print("|---|---:|" + "---:|" * len(modes))
            for scene, vertices in meshes:
                cells = []
                for m in modes:
                    r = cell.get((scene, w, h, n, m))
                    if not r or not r.get("gpu_ms.scene"):
                        cells.append("n/a")
                        continue
                    ms = float(r["gpu_ms.scene"])
                    ratio = r["ratio_to_unlit"]
                    cells.append(f"{ms:.3g}" if m == "unlit-baseline" or not ratio
                                 else f"{ms:.3g} ({float(ratio):.2f})")
                print(f"| {scene} | {vertices} | " + " | ".join(cells) + " |")
            print()
    print("**Invocation counts**, 1 light (the same at every light count; fragment invocations are"
          " the same for every mode)\n")
    print("| mesh | vertices | triangles | VS inv., indexed | VS inv., Flat | "
          + " | ".join(f"FS inv. {w}×{h}" for w, h in sizes) + " |")
    print("|---|---:|---:|---:|---:|" + "---:|" * len(sizes))
    for scene, vertices in meshes:
        w0, h0 = sizes[0]
        base = cell.get((scene, w0, h0, lights[0], "unlit-baseline"), {})
        flat = cell.get((scene, w0, h0, lights[0], "flat"), {})
        fs = [cell.get((scene, w, h, lights[0], "unlit-baseline"), {}).get("fragment_invocations", "")
              for w, h in sizes]
        print(f"| {scene} | {vertices} | {base.get('triangles', '')} | "
              f"{base.get('vertex_invocations', '')} | {flat.get('vertex_invocations', '')} | "
              + " | ".join(fs) + " |")


def num(text):
    return float(text) if text else None


def fmt(v, digits=3):
    """A value, or n/a where the device could not measure it (– is a pass that did not run)."""
    return "n/a" if v is None else f"{v:.{digits}g}"


def shadows(path, model="phong"):
    rows = read(path)
    adapter = rows[0]["adapter"] if rows else ""
    lit = [r for r in rows if r["model"] == model]
    off = next((r for r in lit if r["shadow_technique"] == "off" and r["ao_technique"] == "off"), None)
    off_ms = num(off["gpu_ms.scene"]) if off else None
    print(f"Adapter: {adapter}. {model.capitalize()} rows; the shadow time is all of a frame's"
          " depth passes together, the scene pass is timed on its own.\n")

    print("**Shadow maps against resolution** (hard kernel, no AO)\n")
    print("| map side | texels per frame | depth passes | shadow GPU ms | per pass ms"
          " | ns per texel | scene pass ms |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    hard = sorted((r for r in lit if r["shadow_technique"] == "map" and r["shadow_kernel"] == "hard"
                   and r["ao_technique"] == "off"), key=lambda r: int(r["shadow_resolution"]))
    for r in hard:
        side = int(r["shadow_resolution"])
        passes = int(r.get("passes.shadow") or 0)
        texels = passes * side * side
        ms = num(r.get("gpu_ms.shadow"))
        per_pass = ms / passes if ms is not None and passes else None
        per_texel = ms * 1e6 / texels if ms is not None and texels else None
        print(f"| {side} | {texels / 1e6:.1f} M | {passes} | {fmt(ms)} | {fmt(per_pass)}"
              f" | {fmt(per_texel, 2)} | {fmt(num(r['gpu_ms.scene']))} |")
    print()

    print("**PCF kernel at 2048** (no AO): the kernel is sampled in the scene pass\n")
    print("| kernel | taps | shadow GPU ms | scene pass ms | scene pass − no shadows ms |")
    print("|---|---:|---:|---:|---:|")
    taps = {"hard": 1, "3x3": 9, "5x5": 25, "poisson": 16}
    if off:
        print(f"| (no shadows) | – | – | {fmt(off_ms)} | – |")
    kernels = [r for r in lit if r["shadow_technique"] == "map" and r["shadow_resolution"] == "2048"
               and r["ao_technique"] == "off"]
    kernels.sort(key=lambda r: list(taps).index(r["shadow_kernel"]) if r["shadow_kernel"] in taps else 99)
    for r in kernels:
        ms = num(r["gpu_ms.scene"])
        extra = ms - off_ms if ms is not None and off_ms is not None else None
        print(f"| {r['shadow_kernel']} | {taps.get(r['shadow_kernel'], '?')}"
              f" | {fmt(num(r.get('gpu_ms.shadow')))} | {fmt(ms)} | {fmt(extra)} |")
    print()

    print("**SSAO** (pre-pass to blur, timed on its own)\n")
    print("| case | AO GPU ms | shadow GPU ms | scene pass ms |")
    print("|---|---:|---:|---:|")
    for r in lit:
        if r["ao_technique"] != "off":
            shadow = "–" if r["shadow_technique"] == "off" else fmt(num(r.get("gpu_ms.shadow")))
            print(f"| {r['scene']} | {fmt(num(r.get('gpu_ms.ssao')))}"
                  f" | {shadow} | {fmt(num(r['gpu_ms.scene']))} |")


if __name__ == "__main__":
    if sys.argv[1] == "--shadows":
        shadows(sys.argv[2], *sys.argv[3:4])
    else:
        main(sys.argv[1])
