#!/usr/bin/python3
"""Plots of aerie frame statistics (the JSON written by `aerie run --stats FILE`).

  plot_frames.py hist  STATS.json [-o hist.png]            update-duration histogram (thesis Fig. 27)
  plot_frames.py sizes A.json B.json ... [-o sizes.png]    one histogram per swarm size (Fig. 28)
  plot_frames.py prt   A.json B.json ... [-o prt.png]      P_rt versus swarm size

Histogram bins are whole milliseconds rounded up, as aerie records them (bin 3 holds updates
longer than 2 ms and at most 3 ms). Bars within the frame period are blue, beyond it red.
Needs python3-matplotlib.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BLUE = "#1f5fbf"
RED = "#d62728"


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            stats = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"plot_frames.py: cannot read {path}: {e}")
    for key in ("frames", "frame_period_ms", "p_rt_percent", "histogram_ms"):
        if key not in stats:
            sys.exit(f"plot_frames.py: {path}: no '{key}' (not an aerie stats file?)")
    return stats


def draw_histogram(ax, stats, title):
    period = stats["frame_period_ms"]
    bins = sorted((int(b), n) for b, n in stats["histogram_ms"].items())
    xs = [b for b, _ in bins]
    ns = [n for _, n in bins]
    colors = [BLUE if b <= period else RED for b in xs]
    ax.bar(xs, ns, width=0.8, color=colors, edgecolor="black", linewidth=0.4)
    ax.axvline(period + 0.5, color="gray", linestyle="--", linewidth=1)
    hi = max(xs + [int(period) + 1])
    ax.set_xlim(-0.5, hi + 1.5)
    ax.set_xlabel("update duration (ms, rounded up)")
    ax.set_ylabel("frames")
    ax.set_title(f"{title}  P_rt = {stats['p_rt_percent']:.2f}%  ({stats['frames']} frames)")


def label_of(stats, path):
    players = stats.get("players")
    return f"{players} players" if players is not None else path


def cmd_hist(args):
    stats = load(args.stats)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    draw_histogram(ax, stats, label_of(stats, args.stats))
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)


def cmd_sizes(args):
    runs = sorted(((load(p), p) for p in args.stats), key=lambda sp: sp[0].get("players", 0))
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 2.6 * len(runs)), squeeze=False)
    hi = 0
    for stats, _ in runs:
        hi = max([hi, int(stats["frame_period_ms"]) + 1] + [int(b) for b in stats["histogram_ms"]])
    for ax, (stats, path) in zip(axes[:, 0], runs):
        draw_histogram(ax, stats, label_of(stats, path))
        ax.set_xlim(-0.5, hi + 1.5)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)


def cmd_prt(args):
    runs = sorted((load(p) for p in args.stats), key=lambda s: s.get("players", 0))
    sizes = [s.get("players", 0) for s in runs]
    prt = [s["p_rt_percent"] for s in runs]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(sizes, prt, marker="o", color=BLUE)
    ax.axhline(90, color="green", linestyle=":", linewidth=1, label="90% (optimal)")
    ax.axhline(70, color="orange", linestyle=":", linewidth=1, label="70% (acceptable)")
    if len(set(sizes)) > 1 and min(sizes) > 0 and max(sizes) / min(sizes) >= 100:
        ax.set_xscale("log")
    ax.set_ylim(0, 105)
    ax.set_xlabel("swarm size (players)")
    ax.set_ylabel("P_rt (%)")
    ax.set_title("Real-time frames versus swarm size")
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("hist", help="update-duration histogram of one run")
    p.add_argument("stats")
    p.add_argument("-o", "--output", default="hist.png")
    p.set_defaults(func=cmd_hist)
    p = sub.add_parser("sizes", help="one histogram per run, ordered by swarm size")
    p.add_argument("stats", nargs="+")
    p.add_argument("-o", "--output", default="sizes.png")
    p.set_defaults(func=cmd_sizes)
    p = sub.add_parser("prt", help="P_rt versus swarm size")
    p.add_argument("stats", nargs="+")
    p.add_argument("-o", "--output", default="prt.png")
    p.set_defaults(func=cmd_prt)
    args = parser.parse_args(argv)
    args.func(args)


if __name__ == "__main__":
    main()
