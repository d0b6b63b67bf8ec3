#!/usr/bin/env python3
"""Cost curves from a Google Benchmark JSON file (make bench writes build/bench.json).

Every family BM_<name>/<n> with at least two sizes becomes docs/performance/<name>.svg: wall
time per iteration against n on log-log axes, with a dashed line of slope 1 through the
smallest size for comparison. A family with a second argument (BM_Evaluate/<runs>/<jobs>,
BM_Sweep/<seeds>/<jobs>) gets one line per value of it.

usage: tools/plot_bench.py BENCH_JSON OUT_DIR
"""
import collections
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

TO_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
SECOND_ARG = {"BM_Evaluate": "jobs", "BM_Sweep": "jobs"}
X_LABEL = {
    "BM_LwlPredict": "points (random 6-D)",
    "BM_PredictTrajectories": "points (trajectories)",
    "BM_Select": "points in the 6 datasets",
    "BM_SupportFit": "points",
    "BM_CrossValidateAsTuned": "points (at most 1000 held out)",
    "BM_TuneBandwidth": "points",
    "BM_Evaluate": "full-track runs",
    "BM_Sweep": "seeds",
    "BM_LoadSession": "points (random, read only)",
    "BM_OpenSession": "points (read and derive)",
    "BM_RenderPath": "path steps",
    "BM_LoadTrack": "segments",
}


def families(doc):
    fam = collections.defaultdict(list)
    for b in doc["benchmarks"]:
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        parts = b["name"].split("/")
        args = []
        for p in parts[1:]:
            if p.isdigit():
                args.append(int(p))
        if not args:
            continue
        seconds = b["real_time"] * TO_SECONDS[b.get("time_unit", "ns")]
        fam[parts[0]].append((args, seconds, b))
    return fam


def plot_memory(name, rows, out_dir):
    """Peak memory against file size, for a family that reports both (BM_OpenSession)."""
    pts = sorted((b["MB"], b[key]) for _, _, b in rows for key in b if key.endswith("peak_MB") and "MB" in b)
    if len(pts) < 2:
        return None
    fig, ax = plt.subplots(figsize=(5.0, 3.4), dpi=100)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label="peak resident memory")
    ax.set_xlabel("session file size (MB)")
    ax.set_ylabel("MB")
    ax.set_title(name + ": peak memory of `scaffold inspect`")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, os.path.join(out_dir, name + "_memory.svg"))


def save(fig, path):
    fig.savefig(path + ".part", format="svg")
    plt.close(fig)
    os.replace(path + ".part", path)  # complete or absent
    return path


def plot(name, rows, out_dir):
    series = collections.defaultdict(list)
    for args, t, _ in rows:
        key = args[1] if len(args) > 1 else None
        series[key].append((args[0], t))
    if max(len(v) for v in series.values()) < 2:
        return None
    fig, ax = plt.subplots(figsize=(5.0, 3.4), dpi=100)
    for key in sorted(series, key=lambda k: (k is None, k)):
        pts = sorted(series[key])
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        label = f"{SECOND_ARG.get(name, 'arg')} = {key}" if key is not None else "measured"
        ax.plot(xs, ys, marker="o", label=label)
    pts = sorted(series[sorted(series, key=lambda k: (k is None, k))[0]])
    x0, y0 = pts[0]
    x1 = pts[-1][0]
    ax.plot([x0, x1], [y0, y0 * x1 / x0], linestyle="--", color="grey", label="slope 1 (linear)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    # Plain numbers at the ticks (1,000 rather than 10^3), none at the minor ticks.
    plain = matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:,.0f}" if v >= 1 else f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    xs_all = sorted({a[0] for a, _, _ in rows})
    if len(xs_all) <= 6:
        ax.set_xticks(xs_all)
    ax.set_xlabel(X_LABEL.get(name, "n"))
    ax.set_ylabel("wall time per call (s)")
    ax.set_title(name)
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, os.path.join(out_dir, name + ".svg"))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, out_dir = sys.argv[1], sys.argv[2]
    try:
        with open(src) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_bench: {src}: {e}", file=sys.stderr)
        sys.exit(2)
    os.makedirs(out_dir, exist_ok=True)
    for name, rows in sorted(families(doc).items()):
        for path in (plot(name, rows, out_dir), plot_memory(name, rows, out_dir)):
            if path:
                print("wrote", path)


if __name__ == "__main__":
    main()
