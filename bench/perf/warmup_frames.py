#!/usr/bin/python3
"""How many warm-up frames a row needs: a paired check from one sweep.

Every row's render.json keeps each frame's times in order, the warm-up
frames first (each_frame_ms). A row swept with W warm-up frames and K timed
ones therefore also holds what a sweep with w < W warm-up frames would have
timed: frames w .. w + K - 1, drawn in the same state and order. For each
w, this prints the ratio of that median to the row's timed median (frames
W .. W + K - 1), as a geometric mean over the rows with its standard error
and percentiles, for the whole frame and for the SSAO pass; and each frame
position's time over the timed median. A ratio whose geometric mean is
within about two standard errors of 1 is a warm-up count that does not
change the timings. Then the same apart for a method's first row on a view
and for the rows drawn right after a row of the same method (renders.csv's
order), which tells a change of program from the work between rows.

Usage: /usr/bin/python3 bench/perf/warmup_frames.py DIR
(DIR from, for example, ssaobench sweep ... --render-only --warmup-frames 2)
"""
import argparse
import collections
import csv
import json
import pathlib
import sys

import numpy as np


# A timed row: its warm-up and timed frame counts, {pass: [ms per frame]},
# and whether the row drawn before it was of the same method on the same
# view (so that no other method's program ran between them).
Row = collections.namedtuple("Row", "warmup timed each follows")


def rows_of(folder):
    """Every timed row, in the order renders.csv lists them (the order they
    were drawn)."""
    with open(pathlib.Path(folder) / "renders.csv", newline="") as f:
        renders = list(csv.DictReader(f))
    out = []
    before = None
    for row in renders:
        path = pathlib.Path(folder) / row["row_dir"] / "render.json"
        info = json.loads(path.read_text())
        each = info.get("each_frame_ms")
        if each is None or "warmup_frames" not in info:
            continue  # a folder older than each_frame_ms
        method = (row["scene"], row["view"], row["method"], row["radius_scale"])
        out.append(Row(int(info["warmup_frames"]), int(info["timed_frames"]), each,
                       method == before))
        before = method
    return out


def summary(log_ratios):
    n = len(log_ratios)
    se = log_ratios.std(ddof=1) / np.sqrt(n) if n > 1 else float("nan")
    p5, p50, p95 = np.exp(np.percentile(log_ratios, [5, 50, 95]))
    return (f"{n:6d} {np.exp(log_ratios.mean()):10.4f} {se:8.4f} {p5:7.3f} {p50:7.3f} "
            f"{p95:7.3f} {np.exp(log_ratios.max()):7.3f}")


def report(rows, warmup, timed, name):
    times = np.array([row.each[name] for row in rows])
    reference = np.median(times[:, warmup:warmup + timed], axis=1)
    for w in range(warmup):
        median = np.median(times[:, w:w + timed], axis=1)
        print(f"{name:7s} {w:7d} " + summary(np.log(median / reference)))
    positions = np.exp(np.log(times / reference[:, None]).mean(axis=0))
    print(f"# {name}: frame k's time over the timed median, geometric mean over the rows, "
          f"k = 0..{times.shape[1] - 1}: " + " ".join(f"{p:.3f}" for p in positions))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="a sweep folder whose rows had at least one warm-up frame")
    args = parser.parse_args()
    if not (pathlib.Path(args.dir) / "renders.csv").is_file():
        sys.exit(f"warmup_frames: {args.dir}/renders.csv is not a file: expected a sweep folder")
    rows = rows_of(args.dir)
    if not rows:
        sys.exit(f"warmup_frames: no rows with each_frame_ms under {args.dir}/rows")
    counts = {(row.warmup, row.timed) for row in rows}
    if len(counts) != 1:
        sys.exit(f"warmup_frames: rows of several (warm-up, timed) counts {sorted(counts)}: "
                 "expected one sweep's")
    warmup, timed = counts.pop()
    if warmup < 1:
        sys.exit("warmup_frames: the rows had no warm-up frame, so there is nothing to compare")
    print(f"# warmup_frames: {len(rows)} rows of {args.dir}, each with {warmup} warm-up and "
          f"{timed} timed frames; ratio = median of the frames a sweep with w warm-up frames "
          f"would time / the row's timed median")
    print(f"{'pass':7s} {'w':>7s} {'rows':>6s} {'geo_mean':>10s} {'se_log':>8s} {'p5':>7s} "
          f"{'p50':>7s} {'p95':>7s} {'max':>7s}")
    for name in ("frame", "ssao"):
        report(rows, warmup, timed, name)
    # The same, apart: a method's first row on a view (after its limit, when
    # the sweep renders limits) and the rows that follow a row of its own.
    for follows, what in ((False, "first rows of a method on a view"),
                          (True, "rows after a row of the same method")):
        group = [row for row in rows if row.follows == follows]
        if group:
            print(f"# {what}:")
            for name in ("frame", "ssao", "gbuffer"):
                report(group, warmup, timed, name)


if __name__ == "__main__":
    main()
