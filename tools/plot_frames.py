#!/usr/bin/python3
"""Plots of aerie frame statistics (the JSON written by `aerie run --stats FILE`).

  plot_frames.py hist  STATS.json [-o hist.png]            update-duration histogram (thesis Fig. 27)
  plot_frames.py sizes A.json B.json ... [-o sizes.png]    one histogram per swarm size (Fig. 28)
  plot_frames.py prt   A.json B.json ... [-o prt.png]      P_rt versus swarm size
  plot_frames.py growth A.json B.json ... [-o growth.png]  frame time versus size, log-log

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


def cmd_growth(args):
    """Frame time against swarm size on log-log axes: the update's p50 and mean, and the whole
    frame (wall time per frame: update, background pass, handoff), with the frame period; a
    line of slope 1 through the middle run shows what linear growth would be."""
    runs = sorted((load(p) for p in args.stats), key=lambda s: s.get("players", 0))
    runs = [s for s in runs if s.get("players", 0) > 0 and s["frames"] > 0]
    if not runs:
        sys.exit("plot_frames.py growth: no run with players and frames")
    sizes = [s["players"] for s in runs]
    p50 = [max(s["update_ms"]["p50"], 1e-4) for s in runs]
    mean = [max(s["update_ms"]["mean"], 1e-4) for s in runs]
    frame = [max(1e3 * s["wall_s"] / s["frames"], 1e-4) for s in runs]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(sizes, frame, marker="s", color=RED, label="whole frame (wall / frames)")
    ax.plot(sizes, mean, marker="o", color=BLUE, label="update, mean")
    ax.plot(sizes, p50, marker=".", color=BLUE, linestyle="--", label="update, p50")
    mid = len(runs) // 2
    linear = [mean[mid] * n / sizes[mid] for n in sizes]
    ax.plot(sizes, linear, color="gray", linestyle=":", linewidth=1, label="linear growth")
    ax.axhline(runs[0]["frame_period_ms"], color="green", linestyle="-.", linewidth=1,
               label=f"frame period ({runs[0]['frame_period_ms']:g} ms)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("players")
    ax.set_ylabel("ms per frame")
    ax.set_title(f"Frame time versus swarm size ({runs[0].get('mode', '?')})")
    ax.legend(loc="upper left", fontsize="small")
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
    p = sub.add_parser("growth", help="frame time versus swarm size, log-log")
    p.add_argument("stats", nargs="+")
    p.add_argument("-o", "--output", default="growth.png")
    p.set_defaults(func=cmd_growth)
    args = parser.parse_args(argv)
    args.func(args)


if __name__ == "__main__":
    main()
