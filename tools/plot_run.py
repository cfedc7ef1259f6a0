#!/usr/bin/python3
"""Pictures of one aerie run, from its `--trajectories` CSV and `--summary` JSON.

  plot_run.py TRACKS.csv [SUMMARY.json] [-o PREFIX]

writes
  PREFIX-tracks.png     ground tracks (north up, east right): navigators and swarm in different
                        colours, start and end of each track, the navigators' route waypoints
  PREFIX-altitude.png   altitude over time, one line per UAV
  PREFIX-cohesion.png   swarm radius and number of groups over time (needs SUMMARY.json)

and prints one line per picture. PREFIX defaults to TRACKS without its .csv. Needs
python3-matplotlib (scripts/install-deps.sh installs it).
"""
import argparse
import csv
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# One colour a role; agents other than Reynolds get the cycle's colours.
ROLE_COLOURS = {"navigator": "#d62728", "swarm": "#1f5fbf", "uav": "#7f7f7f"}
NEEDED = ("time_s", "id", "role", "north_m", "east_m", "alt_m")


def fail(message):
    sys.exit(f"plot_run.py: {message}")


def read_tracks(path):
    """Returns {id: {"role": str, "t": [...], "n": [...], "e": [...], "alt": [...]}}."""
    tracks = defaultdict(lambda: {"role": "", "t": [], "n": [], "e": [], "alt": []})
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = csv.DictReader(f)
            missing = [c for c in NEEDED if c not in (rows.fieldnames or [])]
            if missing:
                fail(f"{path}: not an aerie trajectory CSV (no column {', '.join(missing)})")
            for line, row in enumerate(rows, start=2):
                try:
                    tr = tracks[int(row["id"])]
                    tr["role"] = row["role"]
                    tr["t"].append(float(row["time_s"]))
                    tr["n"].append(float(row["north_m"]))
                    tr["e"].append(float(row["east_m"]))
                    tr["alt"].append(float(row["alt_m"]))
                except (TypeError, ValueError) as e:
                    fail(f"{path}:{line}: {e}")
    except OSError as e:
        fail(f"cannot read {path}: {e}")
    if not tracks:
        fail(f"{path}: no rows")
    return tracks


def read_summary(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(f"cannot read {path}: {e}")


def colour_of(role, others):
    if role in ROLE_COLOURS:
        return ROLE_COLOURS[role]
    if role not in others:
        others[role] = f"C{2 + len(others)}"
    return others[role]


def plot_tracks(tracks, summary, out):
    fig, ax = plt.subplots(figsize=(8, 8))
    others = {}
    labelled = set()
    # Swarm under navigators, so the few navigator tracks stay visible.
    order = sorted(tracks.items(), key=lambda kv: (kv[1]["role"] == "navigator", kv[0]))
    for _, tr in order:
        c = colour_of(tr["role"], others)
        label = None if tr["role"] in labelled else tr["role"]
        labelled.add(tr["role"])
        width = 1.4 if tr["role"] == "navigator" else 0.6
        ax.plot(tr["e"], tr["n"], color=c, lw=width, alpha=0.8, label=label)
        ax.plot(tr["e"][0], tr["n"][0], "o", color=c, ms=2.5)
        ax.plot(tr["e"][-1], tr["n"][-1], ">", color=c, ms=3.5)
    waypoints = 0
    for route in (summary or {}).get("routes", []):
        pts = route.get("north_east_alt_m", [])
        waypoints += len(pts)
        ax.plot([p[1] for p in pts], [p[0] for p in pts], "kx", ms=7, mew=1.5,
                label=None if "waypoint" in labelled else "route waypoint")
        labelled.add("waypoint")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title("Ground tracks (o start, > end)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return waypoints


def plot_altitude(tracks, out):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    others = {}
    for _, tr in sorted(tracks.items()):
        ax.plot(tr["t"], tr["alt"], color=colour_of(tr["role"], others), lw=0.6, alpha=0.7)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("altitude MSL (m)")
    ax.set_title("Altitude (red navigators, blue swarm)")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_cohesion(summary, out):
    samples = summary.get("samples", [])
    if not samples:
        fail("the summary has no samples (a run without swarming UAVs?)")
    t = [s["time_s"] for s in samples]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(t, [s["swarm_radius_m"] for s in samples], color=ROLE_COLOURS["swarm"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("swarm radius (m)", color=ROLE_COLOURS["swarm"])
    ax.grid(True, alpha=0.3)
    groups = ax.twinx()
    groups.step(t, [s["groups"] for s in samples], where="post", color="#2ca02c")
    groups.set_ylabel("groups", color="#2ca02c")
    groups.set_ylim(bottom=0)
    ax.set_title("Swarm radius and groups")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return len(samples)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tracks", help="CSV from aerie run --trajectories")
    ap.add_argument("summary", nargs="?", help="JSON from aerie run --summary")
    ap.add_argument("-o", "--out", help="prefix of the pictures (default: TRACKS without .csv)")
    args = ap.parse_args()
    prefix = args.out or (args.tracks[:-4] if args.tracks.endswith(".csv") else args.tracks)

    tracks = read_tracks(args.tracks)
    summary = read_summary(args.summary) if args.summary else None
    roles = defaultdict(int)
    for tr in tracks.values():
        roles[tr["role"]] += 1
    who = ", ".join(f"{n} {role}" for role, n in sorted(roles.items()))

    waypoints = plot_tracks(tracks, summary, f"{prefix}-tracks.png")
    print(f"plot_run.py: wrote {prefix}-tracks.png ({who}; {waypoints} route waypoints)")
    plot_altitude(tracks, f"{prefix}-altitude.png")
    print(f"plot_run.py: wrote {prefix}-altitude.png")
    if summary is not None:
        n = plot_cohesion(summary, f"{prefix}-cohesion.png")
        print(f"plot_run.py: wrote {prefix}-cohesion.png ({n} samples)")


if __name__ == "__main__":
    main()
