"""Interleaved before/after `shadelab bench --quick` runs of issue 21 (render seams): per run,
the sums over the 69 rows of the scene pass's GPU median, the renderer's CPU median, the wall
median and the shadow and SSAO spans' medians; and per row, median of 5 after / median of 5
before. Reads both CSV formats (the old `gpu_ms_median` columns and the new `gpu_ms.NAME`).

    python3 docs/bench-issue21/compare.py   (from the repository root or this folder)
"""
import os
os.chdir(os.path.dirname(os.path.abspath(__file__)))
import csv, statistics, sys, math
def load(path):
    rows = list(csv.DictReader(open(path)))
    out = {}
    for r in rows:
        key = (r['case'], r['scene'], r['width'], r['lights'], r['model'])
        scene = r.get('gpu_ms.scene') or r.get('gpu_ms_median')
        shadow = r.get('gpu_ms.shadow', r.get('shadow_gpu_ms_median')) or ''
        ao = r.get('gpu_ms.ssao', r.get('ao_gpu_ms_median')) or ''
        out[key] = dict(scene=float(scene), cpu=float(r['cpu_ms_median']), wall=float(r['wall_ms_median']),
                        shadow=float(shadow) if shadow else None, ao=float(ao) if ao else None)
    return out
runs = {'before': [load(f'before{i}.csv') for i in range(1,6)], 'after': [load(f'after{i}.csv') for i in range(1,6)]}
keys = list(runs['before'][0].keys())
def med(vals): return statistics.median(vals)
# per-run totals (sum over rows) for scene GPU, cpu, wall
print("run-level sums over the 69 rows (ms): before | after")
for metric in ['scene','cpu','wall','shadow','ao']:
    b = [sum(v[metric] for v in run.values() if v[metric] is not None) for run in runs['before']]
    a = [sum(v[metric] for v in run.values() if v[metric] is not None) for run in runs['after']]
    print(f"{metric:7s} before {med(b):9.3f} [{min(b):.3f}..{max(b):.3f}]  after {med(a):9.3f} [{min(a):.3f}..{max(a):.3f}]  after/before {med(a)/med(b):.3f}")
# per-row ratio of medians across 5 runs, geometric mean
for metric in ['scene','cpu']:
    ratios=[]
    for k in keys:
        b = med([run[k][metric] for run in runs['before']])
        a = med([run[k][metric] for run in runs['after']])
        ratios.append(a/b)
    gm = math.exp(sum(math.log(r) for r in ratios)/len(ratios))
    print(f"{metric}: geometric mean of per-row (median after / median before) = {gm:.3f}; range {min(ratios):.2f}..{max(ratios):.2f}")
