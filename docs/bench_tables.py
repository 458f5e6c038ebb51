#!/usr/bin/env python3
"""Writes the Markdown tables of docs/performance.md's full sweep from `shadelab bench --csv`.

    cargo run --release -- bench --csv --out docs/bench-llvmpipe.csv
    python3 docs/bench_tables.py docs/bench-llvmpipe.csv > /tmp/tables.md

One table per resolution and light count: a row per mesh, a column per mode, each cell the GPU
median in ms and its ratio to the unlit baseline; then the invocation counts. Standard library
only.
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
                    if not r or not r["gpu_ms_median"]:
                        cells.append("n/a")
                        continue
                    ms = float(r["gpu_ms_median"])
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


if __name__ == "__main__":
    main(sys.argv[1])
