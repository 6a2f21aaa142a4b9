"""The report's teaser, plots/teaser.png (the picture README.md shows): one
view's path-traced reference beside the methods that lead the pooled
leaderboard at a fetch budget, their raw AO above their signed error against
the reference, and the pooled speed against error of every method.

- Pooled RMSE: per scene the views pooled (analysis/scene_rmse.csv), then
  the root mean square over scenes, as the leaderboard's "all scenes" row;
  only scenes swept for every method take part (not the erratum's plane).
- Time: the SSAO pass and, for a layered method, its layers' pass (a part
  of its frame that a single-layer method does not pay), averaged over the
  same scenes' views; the sweep's timing mode labels the axis.
- The view: report.py's --teaser-view SCENE[:VIEW], else the first of
  TEASER_SCENES the sweep holds (Lost Empire is CC BY 3.0, see
  scenes/manifest.json), else its first scene; the card's first view."""
import os
import sys

import plot_sweep
from report_verdicts import base_rows, pooled_over_scenes, race

TEASER_SCENES = ("lost-empire", "sponza-dabrovic", "sibenik")
ERROR_RANGE = 0.3  # the error maps' colour scale, in AO units


def pooled_curves(root, rows):
    """({label: [(samples, fetches, ms, pooled RMSE)]}, scenes pooled), over
    the leaderboard's race (report_verdicts.race); empty before `ssaobench
    analyze`."""
    methods, fetches, scene_rmse, scenes, _ = race(root, rows)
    times = {}
    for r in methods:
        if r["scene"] in scenes:
            times.setdefault((r["label"], r["samples"]), []).append(plot_sweep.pass_ms(r))
    curves = {}
    for (label, samples), pooled in pooled_over_scenes(scene_rmse, scenes).items():
        if (label, samples) in times:
            ms = times[(label, samples)]
            curves.setdefault(label, []).append((int(samples), fetches[(label, samples)], sum(ms) / len(ms), pooled))
    return {k: sorted(v) for k, v in curves.items()}, scenes


def leaders(curves, budget, count):
    """The `count` labels with the lowest pooled RMSE at most `budget`
    fetches, each with its best point: [(label, (samples, fetches, ms, rmse))]."""
    best = {}
    for label, points in curves.items():
        within = [p for p in points if p[1] <= budget]
        if within:
            best[label] = min(within, key=lambda p: p[3])
    return sorted(best.items(), key=lambda kv: kv[1][3])[:count]


def teaser_view(rows, scenes, wanted=None):
    """(scene, view): `wanted` ("SCENE" or "SCENE:VIEW", one of the pooled
    scenes), else the card's first view of the preferred scene."""
    if wanted:
        scene, _, view = wanted.partition(":")
        for r in rows:
            if r["scene"] == scene and scene in scenes and (not view or r["view"] == view):
                return r["scene"], r["view"]
        sys.exit(f"report: --teaser-view {wanted}: no such view among the pooled scenes "
                 f"({', '.join(scenes)}); give SCENE or SCENE:VIEW")
    present = [s for s in TEASER_SCENES if s in scenes] or scenes
    for r in rows:
        if r["scene"] == present[0]:
            return r["scene"], r["view"]
    return None


def grey_and_cover(path):
    """The PNG's grey values in [0, 1] and its coverage (alpha > 0)."""
    import numpy as np
    from PIL import Image  # Debian's python3-pil, which matplotlib depends on
    with Image.open(path) as im:
        la = np.asarray(im.convert("LA"), dtype=np.float64) / 255.0
    return la[..., 0], la[..., 1] > 0


def view_panels(root, rows, scene, view, chosen):
    """[(caption, AO, error or None)] of the reference and the chosen rows."""
    import numpy as np
    mine = {(r["label"], r["samples"]): r for r in base_rows(rows)
            if r["scene"] == scene and r["view"] == view and r.get("row_kind", "method") == "method"}
    first = next(iter(mine.values()))
    ref, cover = grey_and_cover(os.path.join(root, first["reference"][:-len(".exr")] + ".png"))
    panels = [(f"path-traced reference ({first['ref_rays']} rays)", np.where(cover, ref, np.nan), None)]
    for label, (samples, fetches, _, _) in chosen:
        r = mine.get((label, str(samples)))
        path = os.path.join(root, r["row_dir"], "ao.png") if r else ""
        if not os.path.exists(path):
            continue
        ao, _ = grey_and_cover(path)
        panels.append((f"{label} @ {samples} ({fetches} fetches)\nRMSE {float(r['rmse_ao']):.3f} here",
                       np.where(cover, ao, np.nan), np.where(cover, ao - ref, np.nan)))
    return panels


def draw_curves(ax, curves, chosen, first_row, scenes):
    styles = plot_sweep.series_styles(list(curves))
    lead = {label for label, _ in chosen}
    # The axis ends at three times the best figure: a method far above it
    # (crytek's sphere of taps) would flatten the race; it is named off scale.
    low = min(p[3] for points in curves.values() for p in points)
    top = 3 * low
    for label in sorted(curves, key=lambda lab: (lab not in lead, lab)):
        colour, marker, line = styles[label]
        points = curves[label]
        off = min(p[3] for p in points) > top
        ax.plot([p[2] for p in points], [p[3] for p in points], marker=marker, ms=4 if label in lead else 3,
                color=colour, ls=line, lw=2.2 if label in lead else 0.8, alpha=1 if label in lead else 0.55,
                label=label + (" (off scale)" if off else ""), zorder=4 if label in lead else 2)
    ax.set_ylim(0.85 * low, top)
    ax.scatter([p[2] for _, p in chosen], [p[3] for _, p in chosen], s=90, facecolors="none",
               edgecolors="k", zorder=6, label="shown at left")
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(plot_sweep.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(plot_sweep.ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(plot_sweep.ticker.NullFormatter())
    ax.set_xlabel(f"SSAO (+ layers) pass, ms, mean over views\n{first_row['timing_mode'].split(' (')[0]}, "
                  f"{first_row['gl_renderer']}", fontsize=8)
    ax.set_ylabel(f"RMSE of raw AO, pooled over {len(scenes)} scenes")
    ax.set_title("every method at 16 to 256 samples", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)


def teaser(root, rows, out_dir, budget=32, count=3, view=None):
    """Writes out_dir/teaser.png; returns (file name, caption), or None when
    the sweep has no analysis or no method within the budget. `view`: as
    teaser_view's `wanted`."""
    curves, scenes = pooled_curves(root, rows)
    chosen = leaders(curves, budget, count)
    where = teaser_view(rows, scenes, view) if chosen else None
    if not where:
        return None
    panels = view_panels(root, rows, where[0], where[1], chosen)
    plt = plot_sweep.plt
    cols = len(panels)
    fig = plt.figure(figsize=(2.6 * cols + 8.5, 5.8))
    # A spacer column keeps the plot's axis label off the error maps.
    grid = fig.add_gridspec(2, cols + 2, width_ratios=[1] * cols + [0.3, 2.6], wspace=0.08, hspace=0.22)
    cmap_ao = plt.get_cmap("gray").copy()
    cmap_err = plt.get_cmap("RdBu_r").copy()
    for c in (cmap_ao, cmap_err):
        c.set_bad("#f0f0f0")
    error_image = None
    for i, (caption, ao, error) in enumerate(panels):
        ax = fig.add_subplot(grid[0, i])
        ax.imshow(ao, cmap=cmap_ao, vmin=0, vmax=1, interpolation="lanczos")
        ax.set_title(caption, fontsize=8)
        ax.axis("off")
        ax = fig.add_subplot(grid[1, i])
        ax.axis("off")
        if error is not None:
            error_image = ax.imshow(error, cmap=cmap_err, vmin=-ERROR_RANGE, vmax=ERROR_RANGE,
                                    interpolation="lanczos")
            ax.set_title("error (method - reference)", fontsize=8)
    if error_image is not None:  # under the reference, which has no error map
        bar = grid[1, 0].subgridspec(5, 1)[2]
        fig.colorbar(error_image, cax=fig.add_subplot(bar), orientation="horizontal",
                     label="AO error\nblue: too dark, red: too light")
    draw_curves(fig.add_subplot(grid[:, cols + 1]), curves, chosen, rows[0], scenes)
    fig.suptitle(f"{where[0]}, view {where[1]}: the {len(chosen)} methods with the lowest pooled RMSE at "
                 f"{budget} fetches or fewer", fontsize=11)
    name = "teaser.png"
    os.makedirs(out_dir, exist_ok=True)
    plot_sweep.save(fig, os.path.join(out_dir, name))
    caption = (f"{where[0]} ({where[1]}): the reference and the {len(chosen)} best methods at <= {budget} fetches, "
               f"with their error maps; right, every method's pooled RMSE over {len(scenes)} scenes against its time")
    return name, caption
