#!/usr/bin/env python3
"""scripts/report_teaser.py's choices (CTest runs this), on a sweep folder
written here with known figures:

- pooled_curves pools a (method, samples) over the scenes swept for every
  method (not the erratum's plane), as the root mean square of the scenes'
  RMSE, and adds a layered method's layers pass to its time;
- leaders takes the lowest pooled RMSE at most the budget's fetches, each
  method at its best sample count within it, lowest first;
- teaser writes plots/teaser.png, or nothing without an analysis;
- --teaser-view picks a pooled scene's view, and names a bad value.

Run: MPLBACKEND=Agg /usr/bin/python3 tests/scripts/test_report_teaser.py"""
import csv
import math
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_sweep  # noqa: E402
import report_teaser  # noqa: E402

# (method, samples, fetches, {scene: RMSE}, ssao_ms, layers_ms)
FIGURES = [
    ("a", 16, 16, {"s1": 0.10, "s2": 0.20}, 10.0, 0.0),
    ("a", 64, 64, {"s1": 0.01, "s2": 0.01}, 40.0, 0.0),  # best, but over a 32-fetch budget
    ("b", 16, 16, {"s1": 0.12, "s2": 0.12}, 12.0, 0.0),
    ("b", 32, 32, {"s1": 0.11, "s2": 0.11}, 20.0, 0.0),
    ("c", 32, 32, {"s1": 0.30, "s2": 0.30}, 5.0, 3.0),
]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_folder(root, with_analysis):
    base = {"seed": "0", "accumulate": "1", "radius_scale": "1", "row_kind": "method", "params": ""}
    header = ["scene", "view", "method", "samples", "fetches", "ssao_ms", "layers_ms", "rmse_ao",
              "timing_mode", "gl_renderer", "ref_rays", "reference", "row_dir"] + list(base)
    sweep, scene_rmse = [], []
    for method, n, fetches, by_scene, ms, layers in FIGURES:
        for scene, rmse in by_scene.items():
            sweep.append([scene, "v0", method, n, fetches, ms, layers, rmse, "wall clock", "test", 8,
                          f"references/{scene}-v0-r1.exr", f"rows/{scene}-{method}-{n}"] + list(base.values()))
            scene_rmse.append([scene, method, "", n, 0, 1, 1, "v0", rmse, 0, 0])
    # The plane holds one method only: it takes no part in the pooling.
    sweep.append(["plane", "v0", "a", 16, 16, 1.0, 0.0, 0.5, "wall clock", "test", 8, "references/p.exr",
                  "rows/p"] + list(base.values()))
    scene_rmse.append(["plane", "a", "", 16, 0, 1, 1, "v0", 0.5, 0, 0])
    write_csv(os.path.join(root, "sweep.csv"), header, sweep)
    if with_analysis:
        write_csv(os.path.join(root, "analysis", "scene_rmse.csv"),
                  ["scene", "method", "params", "samples", "seed", "accumulate", "radius_scale", "views",
                   "rmse_ao", "ci_low", "ci_high"], scene_rmse)
    write_images(root)


def write_images(root):
    from PIL import Image
    for scene in ("s1", "s2"):
        os.makedirs(os.path.join(root, "references"), exist_ok=True)
        Image.new("LA", (8, 8), (200, 255)).save(os.path.join(root, "references", f"{scene}-v0-r1.png"))
        for method, n, *_ in FIGURES:
            folder = os.path.join(root, "rows", f"{scene}-{method}-{n}")
            os.makedirs(folder, exist_ok=True)
            Image.new("LA", (8, 8), (180, 255)).save(os.path.join(folder, "ao.png"))


def main():
    with tempfile.TemporaryDirectory() as root:
        write_folder(root, with_analysis=True)
        rows = plot_sweep.label_rows(plot_sweep.rows_of(os.path.join(root, "sweep.csv")))
        curves, scenes = report_teaser.pooled_curves(root, rows)
        if scenes != ["s1", "s2"]:
            fail(f"pooled over {scenes}, expected s1 and s2 (not the plane)")
        a16 = [p for p in curves["a"] if p[0] == 16][0]
        if abs(a16[3] - math.sqrt((0.1 ** 2 + 0.2 ** 2) / 2)) > 1e-12:
            fail(f"a@16 pooled {a16[3]}, expected the root mean square of 0.1 and 0.2")
        if [p for p in curves["c"]][0][2] != 8.0:
            fail(f"c's time {curves['c'][0][2]} ms, expected its SSAO and layers passes, 8 ms")
        chosen = report_teaser.leaders(curves, 32, 2)
        got = [(label, p[0]) for label, p in chosen]
        if got != [("b", 32), ("a", 16)]:
            fail(f"leaders at 32 fetches {got}, expected b@32 then a@16")
        out = report_teaser.teaser(root, rows, os.path.join(root, "plots"))
        if not out or not os.path.exists(os.path.join(root, "plots", out[0])):
            fail(f"teaser wrote nothing: {out}")
        if report_teaser.teaser_view(rows, scenes, "s2") != ("s2", "v0"):
            fail("--teaser-view s2 did not pick s2's view")
        try:
            taken = report_teaser.teaser_view(rows, scenes, "plane")  # not pooled: an error naming the value
        except SystemExit as e:
            taken = None
            if "--teaser-view plane" not in str(e):
                fail(f"--teaser-view plane: unclear error {e}")
        if taken is not None:
            fail(f"--teaser-view plane was taken: {taken}")
    with tempfile.TemporaryDirectory() as root:
        write_folder(root, with_analysis=False)
        rows = plot_sweep.label_rows(plot_sweep.rows_of(os.path.join(root, "sweep.csv")))
        if report_teaser.teaser(root, rows, os.path.join(root, "plots")) is not None:
            fail("a teaser without an analysis")
    print("report_teaser: pooling, leaders and picture as expected")


if __name__ == "__main__":
    main()
