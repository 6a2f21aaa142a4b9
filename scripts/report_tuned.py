"""The report's section "Published defaults against tuned", from DIR/tuned.json
(`ssaobench tune`, kept by `sweep --tuned`): per method and scene the RMSE at
the sources' defaults, with only the calibration fitted on the other scenes,
tuned on the other scenes (leave one scene out: the fair number), and tuned on
the scene itself (the optimistic bound), with the parameters found and the
renders each search took; then, where the sweep holds the tuned rows, the
same comparison at the report's sample count and size."""
import json
import math
import os

import plot_sweep
from plot_sweep import plt


def rms(values):
    values = [v for v in values if v is not None]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else None


def f4(x):
    return "" if x is None else f"{x:.4f}"


def params_text(params):
    return " ".join(f"{k}={v}" for k, v in sorted(params.items()))


def settings_line(settings):
    return (f"Tuned by `ssaobench tune` on {', '.join(settings['scenes'])}: objective "
            f"{settings['objective']} at {settings['samples']} samples, {settings['width']} x "
            f"{settings['height']}, {'every view' if settings['views'] == 0 else str(settings['views']) + ' views'} "
            f"per scene, references of {settings['reference_rays']} rays, calibration "
            f"{settings['calibration']} (ao' = clamp(a ao + b), fitted in closed form on the training scenes). "
            "Held out: searched on the other scenes, scored on this one. Own: searched and scored on this scene "
            "(the optimistic bound). RMSE over each scene's views (root mean of their MSE).")


def summary_rows(methods):
    rows = []
    for name, t in methods.items():
        held = [f for s, f in t["folds"].items() if s != "*"]
        own = list(t["self"].values())
        renders = sum(f["renders"] for f in list(t["folds"].values()) + own)
        rows.append([name, f4(rms([f["rmse_default"] for f in held])),
                     f4(rms([f["rmse_default_calibrated"] for f in held])),
                     f4(rms([f["rmse_held_out"] for f in held])),
                     f4(rms([f["rmse_held_out"] for f in own])),
                     params_text(t["folds"]["*"]["params"]), str(renders), str(t["renders"]),
                     f"{t['seconds']:.0f}"])
    return rows


def per_scene_rows(methods):
    rows = []
    for name, t in methods.items():
        for scene, f in t["folds"].items():
            if scene == "*":
                continue
            own = t["self"].get(scene, {})
            rows.append([name, scene, f4(f["rmse_default"]), f4(f["rmse_default_calibrated"]),
                         f4(f["rmse_held_out"]), f4(own.get("rmse_held_out")),
                         params_text(f["params"]), str(f["evaluations"]), str(f["renders"])])
    return rows


def in_sweep_rows(rows, samples):
    """RMSE of each method and its tuned rows in this sweep, at `samples`."""
    by = {}
    for r in rows:
        if r["seed"] == "0" and r["radius_scale"] == "1" and r.get("accumulate", "1") == "1" \
                and r["samples"] == str(samples):
            by.setdefault((r["method"], r["scene"]), []).append(float(r["rmse_ao"]))
    out, pooled = [], {}
    for (method, scene), values in sorted(by.items()):
        if method.endswith("+tuned"):
            name = method[:-len("+tuned")]
            base = by.get((name, scene))
            out.append([name, scene, f4(rms(base)) if base else "", f4(rms(values))])
            if base:
                pooled.setdefault(name, ([], []))
                pooled[name][0].append(rms(base))
                pooled[name][1].append(rms(values))
    summary = sorted(([name, str(len(d)), f4(rms(d)), f4(rms(t))] for name, (d, t) in pooled.items()),
                     key=lambda r: float(r[3]))
    return out, summary


def plot_scans(methods, path):
    """One panel per searched parameter of each method: the objective of the
    fit on all scenes along that parameter, and the value the search found."""
    panels = [(m, name, scan, t["folds"]["*"]["params"].get(name))
              for m, t in methods.items() for name, scan in t.get("scans", {}).items()]
    if not panels:
        return False
    cols = 4
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 2.8 * rows), squeeze=False)
    for ax, (method, name, scan, found) in zip(axes.flat, panels):
        ax.plot(scan["values"], scan["rmse"], "-", color="0.3", lw=1)
        if found is not None:
            ax.axvline(float(found), color="C3", lw=1, ls="--", label=f"search: {found}")
            ax.legend(fontsize=7, loc="best")
        if min(scan["values"]) > 0 and max(scan["values"]) / min(scan["values"]) > 8:
            ax.set_xscale("log")
        ax.set_title(f"{method}: {name}", fontsize=9)
        ax.set_ylabel("RMSE (all scenes)", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    plot_sweep.save(fig, path)
    return True


def section(rep, root, rows, samples):
    path = os.path.join(root, "tuned.json")
    if not os.path.exists(path):
        return
    with open(path) as f:
        tuned = json.load(f)
    methods = tuned["methods"]
    if not methods:
        return
    rep.heading("Published defaults against tuned")
    rep.text(settings_line(tuned["settings"]))
    rep.table(["method", "defaults", "calibrated only", "tuned, held out", "tuned on itself",
               "parameters (fit on all scenes)", "renders of its searches", "renders made", "seconds"],
              summary_rows(methods), csv_name="tuned_summary")
    rep.text("RMSE pooled over the scenes (root mean square of the per-scene RMSE). 'renders of its searches' "
             "counts each search's evaluations times its training views; 'renders made' is fewer, as the "
             "folds share the points they all evaluate.")
    if plot_scans(methods, os.path.join(root, "plots", "tuned_scans.png")):
        rep.text("The objective of the fit on all scenes along each searched parameter (the others at the "
                 "fit's values, the calibration refitted at every point), and where the search stopped "
                 "(`ssaobench tune --scan`):")
        rep.image_row([("scans", "plots/tuned_scans.png")])
    rep.fold("Per scene: the parameters of each fold")
    rep.table(["method", "scene", "defaults", "calibrated only", "tuned, held out", "tuned on itself",
               "parameters (held out)", "evaluations", "renders"],
              per_scene_rows(methods), csv_name="tuned_per_scene")
    rep.unfold()
    sweep, summary = in_sweep_rows(rows, samples)
    if sweep:
        rep.text(f"In this sweep, at {samples} samples and its own size (rows METHOD+tuned, each scene at its "
                 "fold's parameters, the fit on all scenes for a scene outside the tune): RMSE of the raw AO, "
                 "pooled over the scenes (root mean square of each scene's RMSE over its views), best tuned "
                 "first.")
        rep.table(["method", "scenes", "defaults", "tuned"], summary, csv_name="tuned_in_sweep_pooled")
        settings = tuned["settings"]
        sizes = {(r["width"], r["height"]) for r in rows if r["method"].endswith("+tuned")}
        if samples != settings["samples"] or sizes != {(str(settings["width"]), str(settings["height"]))}:
            rep.text(f"Caution: the tune fitted at {settings['samples']} samples and {settings['width']} x "
                     f"{settings['height']}; this table is at {samples} samples and "
                     f"{', '.join(f'{w} x {h}' for w, h in sorted(sizes))}. Parameters and, above all, the "
                     "calibration need not carry over: a gain above 1 amplifies the noise of fewer samples, "
                     "and an estimator whose mean depends on N (mis-paper) moves. Tune at the budget and "
                     "size you ship (ssaobench tune --samples --width --height).")
        rep.fold("Per scene")
        rep.table(["method", "scene", "defaults", "tuned"], sweep, csv_name="tuned_in_sweep")
        rep.unfold()
