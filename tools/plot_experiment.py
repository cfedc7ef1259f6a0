#!/usr/bin/python3
"""Plots of an aerie experiment: each metric against each varied macro, with error bars.

  plot_experiment.py DIR

reads DIR/experiment.json and DIR/summary.csv (written by `aerie experiment`) and writes
DIR/plots/<metric>-vs-<macro>.png: the mean over the seeds of each grid point, the bars its 95 %
confidence interval, one line per combination of the other varied macros. Needs
python3-matplotlib.
"""
import csv
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    sys.exit(f"plot_experiment.py: {message}")


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main():
    if len(sys.argv) != 2:
        fail("usage: plot_experiment.py DIR")
    folder = sys.argv[1]
    try:
        with open(os.path.join(folder, "experiment.json"), encoding="utf-8") as f:
            factors = [v["name"] for v in json.load(f)["vary"]]
        with open(os.path.join(folder, "summary.csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except (OSError, KeyError, json.JSONDecodeError) as e:
        fail(f"{folder}: {e}")
    if not factors:
        fail("nothing was varied: no plot to draw")
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    metrics = sorted({r["metric"] for r in rows})
    written = 0
    for factor in factors:
        others = [f for f in factors if f != factor]
        values = []
        for r in rows:
            if r[factor] not in values:
                values.append(r[factor])
        numeric = all(number(v) is not None for v in values)
        for metric in metrics:
            lines = defaultdict(list)
            for r in rows:
                if r["metric"] != metric or r["mean"] == "":
                    continue
                key = ", ".join(f"{o}={r[o]}" for o in others)
                x = number(r[factor]) if numeric else values.index(r[factor])
                mean = float(r["mean"])
                low = float(r["ci95_low"])
                high = float(r["ci95_high"])
                lines[key].append((x, mean, mean - low, high - mean))
            if not lines:
                continue
            fig, ax = plt.subplots(figsize=(7, 4.5))
            for key, points in sorted(lines.items()):
                points.sort()
                ax.errorbar([p[0] for p in points], [p[1] for p in points],
                            yerr=[[p[2] for p in points], [p[3] for p in points]],
                            marker="o", capsize=4, label=key or None)
            if not numeric:
                ax.set_xticks(range(len(values)), values)
            ax.set_xlabel(factor)
            ax.set_ylabel(metric)
            ax.set_title(f"{metric} (mean, 95 % CI over seeds)")
            ax.grid(True, alpha=0.3)
            if others:
                ax.legend(fontsize=8)
            fig.tight_layout()
            fig.savefig(os.path.join(out, f"{metric}-vs-{factor}.png"), dpi=100)
            plt.close(fig)
            written += 1
    print(f"plot_experiment.py: wrote {written} plots to {out}")


if __name__ == "__main__":
    main()
