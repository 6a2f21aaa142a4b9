"""The report's section "A fair comparison: defaults against tuned", from
DIR/tuned.json (`ssaobench tune`, kept by `sweep --tuned`).

Every tune variant (objective, calibration, sample count) is a set of fits:
leave one training scene out (each fold searched on the other training
scenes and scored on the one left out: the estimate a user can make without
a test set), and the fit on all training scenes scored on each test scene,
which no search saw. Every figure is the RMSE of the AO against the path
traced reference, whatever the objective minimized, so that objectives
compare. Pooled figures are the root mean of the per-scene MSE; their 95%
intervals are percentile bootstraps over scenes (2000 resamples, seed 0).
The ranking is chosen on the training folds and checked on the test set."""
import json
import math
import os
import random

import plot_sweep
from plot_sweep import plt

PRIMARY = "rmse_ao/affine"


def pooled(values):
    values = [v for v in values if v is not None]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else None


def interval(values, resamples=2000):
    """95% percentile bootstrap over scenes of the pooled RMSE."""
    values = [v for v in values if v is not None]
    if len(values) < 2:
        return None
    rng = random.Random(0)
    stats = sorted(pooled([rng.choice(values) for _ in values]) for _ in range(resamples))
    return stats[int(0.025 * resamples)], stats[int(0.975 * resamples) - 1]


def f4(x):
    return "" if x is None else f"{x:.4f}"


def with_interval(values):
    p, ci = pooled(values), interval(values)
    return f4(p) + (f" [{ci[0]:.3f}, {ci[1]:.3f}]" if ci else "")


def params_text(params):
    return " ".join(f"{k}={v}" for k, v in sorted(params.items()))


def variants(tuned):
    """{OBJECTIVE/CALIBRATION: {N: {method: tuning}}}."""
    out = {}
    for method, entry in tuned["methods"].items():
        for t in entry.get("variants", {}).values():
            out.setdefault(f"{t['objective']}/{t['calibration']}", {}).setdefault(
                t["samples"], {})[method] = t
    return out


def folds(t):
    return [f for s, f in t["folds"].items() if s != "*"]


def tests(t):
    return list(t.get("test", {}).values())


def figures(t):
    """A tuning's pooled figures: held out (folds) and test, defaults and tuned."""
    held, test = folds(t), tests(t)
    return {"folds_default": pooled([f["rmse_default"] for f in held]),
            "folds_calibrated": pooled([f["rmse_default_calibrated"] for f in held]),
            "folds_tuned": pooled([f["rmse_held_out"] for f in held]),
            "test_default": pooled([f["rmse_default"] for f in test]),
            "test_tuned": pooled([f["rmse_held_out"] for f in test]),
            "test_tuned_values": [f["rmse_held_out"] for f in test],
            "folds_tuned_values": [f["rmse_held_out"] for f in held]}


def on_bounds(t):
    """The searched parameters of the fit on all that end on a bound of their box."""
    params = t["folds"]["*"]["params"]
    out = []
    for d in t["searched"]:
        x = float(params[d["name"]])
        lo, hi = d["lowest"], d["highest"]
        if d["log_scale"] and lo > 0:
            u = math.log(x / lo) / math.log(hi / lo)
        else:
            u = (x - lo) / (hi - lo)
        if u <= 0.01 or u >= 0.99:
            out.append(f"{d['name']}={params[d['name']]} ({'lower' if u <= 0.01 else 'upper'})")
    return ", ".join(out)


def kendall_tau(a, b):
    """Kendall's tau between two orderings of the same names."""
    pos = {name: i for i, name in enumerate(b)}
    n, s = len(a), 0
    for i in range(n):
        for j in range(i + 1, n):
            s += 1 if pos[a[i]] < pos[a[j]] else -1
    return s / (n * (n - 1) / 2) if n > 1 else 1.0


def ranking_line(by_method, label):
    """Whether the ranking chosen on the training folds holds on the test set."""
    names = [m for m, f in by_method.items() if f["folds_tuned"] is not None and f["test_tuned"] is not None]
    if len(names) < 2:
        return ""
    on_folds = sorted(names, key=lambda m: by_method[m]["folds_tuned"])
    on_test = sorted(names, key=lambda m: by_method[m]["test_tuned"])
    top = 3 if len(names) >= 3 else 1
    held = "holds" if on_folds[0] == on_test[0] else "does not hold"
    return (f"{label}: ranked on the training folds, {on_folds[0]} leads, then "
            f"{', '.join(on_folds[1:top])}; on the test set {on_test[0]} leads, then "
            f"{', '.join(on_test[1:top])}. The recommendation {held} on the test set; Kendall's tau "
            f"between the two rankings is {kendall_tau(on_folds, on_test):.2f} over {len(names)} methods.")


def primary_rows(tunings):
    rows = []
    for m, t in tunings.items():
        f = figures(t)
        test = tests(t)
        star = t["folds"]["*"]["params"]
        rows.append([m, f4(f["folds_default"]), f4(f["folds_calibrated"]),
                     with_interval(f["folds_tuned_values"]), f4(f["test_default"]),
                     with_interval(f["test_tuned_values"]), star.get("ao_scale", ""),
                     f4(pooled([x["std_ratio_held_out"] for x in test])),
                     f4(pooled([x["std_ratio_default"] for x in test])), on_bounds(t),
                     params_text(star)])
    rows.sort(key=lambda r: float(r[3].split()[0]) if r[3] else 9)
    return rows


def objective_rows(by_variant, samples):
    """At one N: each method's held-out and test RMSE under every variant."""
    names = sorted(by_variant)
    methods = sorted({m for v in names for m in by_variant[v].get(samples, {})})
    figs = {v: {m: figures(t) for m, t in by_variant[v].get(samples, {}).items()} for v in names}
    ranks = {}
    for v in names:
        for kind in ("folds_tuned", "test_tuned"):
            order = sorted(figs[v], key=lambda m: figs[v][m][kind] or 9)
            for i, m in enumerate(order):
                ranks[(v, kind, m)] = i + 1
    rows = []
    for m in methods:
        row = [m]
        for v in names:
            f = figs[v].get(m)
            if f is None:
                row.append("")
                continue
            row.append(f"{f4(f['folds_tuned'])} ({ranks[(v, 'folds_tuned', m)]}) / "
                       f"{f4(f['test_tuned'])} ({ranks[(v, 'test_tuned', m)]})")
        rows.append(row)
    return names, rows


def per_samples_rows(by_samples):
    counts = sorted(by_samples)
    methods = sorted({m for n in counts for m in by_samples[n]})
    rows = []
    for m in methods:
        row = [m]
        for n in counts:
            t = by_samples[n].get(m)
            f = figures(t) if t else None
            row.append(f"{f4(f['folds_tuned'])} / {f4(f['test_tuned'])}" if f else "")
        rows.append(row)
    return counts, rows


def per_scene_rows(tunings):
    rows = []
    for name, t in tunings.items():
        for kind, fits in (("held out", t["folds"]), ("test", t.get("test", {}))):
            for scene, f in fits.items():
                if scene == "*":
                    continue
                rows.append([name, scene, kind, f4(f["rmse_default"]), f4(f["rmse_default_calibrated"]),
                             f4(f["rmse_held_out"]), f4(f.get("std_ratio_held_out")),
                             params_text(f["params"])])
    return rows


def plot_folds_against_test(tunings, path, label):
    """Each method's held-out estimate against its test-set RMSE."""
    points = [(m, figures(t)) for m, t in tunings.items()]
    points = [(m, f) for m, f in points if f["folds_tuned"] and f["test_tuned"]]
    if not points:
        return False
    fig, ax = plt.subplots(figsize=(6, 5))
    for m, f in points:
        ax.plot(f["folds_tuned"], f["test_tuned"], "o", color="C0", ms=4)
        ax.plot(f["folds_default"], f["test_default"], "x", color="0.5", ms=4)
        ax.annotate(m, (f["folds_tuned"], f["test_tuned"]), fontsize=7, xytext=(3, 2),
                    textcoords="offset points")
    lo = min(min(f["folds_tuned"], f["test_tuned"]) for _, f in points) * 0.9
    hi = max(max(f["folds_default"] or 0, f["test_default"] or 0, f["test_tuned"]) for _, f in points) * 1.05
    ax.plot([lo, hi], [lo, hi], "--", color="0.6", lw=1)
    ax.set_xlabel("RMSE, leave one training scene out")
    ax.set_ylabel("RMSE on the test scenes")
    ax.set_title(f"{label}: tuned (dots) and defaults (crosses)", fontsize=9)
    fig.tight_layout()
    plot_sweep.save(fig, path)
    return True


def plot_scans(tunings, path):
    """One panel per searched parameter of each method: the objective of the
    fit on all training scenes along that parameter, and the value found."""
    panels = [(m, name, scan, t["folds"]["*"]["params"].get(name))
              for m, t in tunings.items() for name, scan in t.get("scans", {}).items()]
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
        ax.set_ylabel("objective (all training scenes)", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    plot_sweep.save(fig, path)
    return True


def in_sweep_rows(rows, samples):
    """RMSE of each method and its tuned rows in this sweep, at `samples`."""
    by = {}
    for r in rows:
        if r["seed"] == "0" and r["radius_scale"] == "1" and r.get("accumulate", "1") == "1" \
                and r["samples"] == str(samples):
            by.setdefault((r["method"], r["scene"]), []).append(float(r["rmse_ao"]))
    out, pooled_by = [], {}
    for (method, scene), values in sorted(by.items()):
        if method.endswith("+tuned"):
            name = method[:-len("+tuned")]
            base = by.get((name, scene))
            out.append([name, scene, f4(pooled(base)) if base else "", f4(pooled(values))])
            if base:
                pooled_by.setdefault(name, ([], []))
                pooled_by[name][0].append(pooled(base))
                pooled_by[name][1].append(pooled(values))
    summary = sorted(([name, str(len(d)), f4(pooled(d)), f4(pooled(t))] for name, (d, t) in pooled_by.items()),
                     key=lambda r: float(r[3]))
    return out, summary


def settings_line(settings, by_variant):
    listed = "; ".join(f"{v} at {', '.join(str(n) for n in sorted(by_n))} samples"
                       for v, by_n in sorted(by_variant.items()))
    test = settings.get("test_scenes") or []
    return (f"Tuned by `ssaobench tune` on the training scenes {', '.join(settings['scenes'])}"
            + (f"; test scenes, which no search saw: {', '.join(test)}" if test else "; no test scenes")
            + f". {settings['width']} x {settings['height']}, "
            f"{'every view' if settings['views'] == 0 else str(settings['views']) + ' views'} per scene, "
            f"references of {settings['reference_rays']} rays. Variants (objective/calibration): {listed}. "
            "Calibration affine fits ao' = clamp(a ao + b) on the training scenes; offset fixes a = 1, so it "
            "cannot lower the RMSE by flattening the image's contrast. Every figure is the RMSE of the AO; "
            "'held out' is leave one training scene out, 'test' the fit on all training scenes scored on the "
            "test scenes; pooled as the root mean of per-scene MSE, with 95% bootstrap intervals over scenes.")


def primary_section(rep, root, by_variant, samples):
    by_n = by_variant.get(PRIMARY) or next(iter(by_variant.values()))
    label = PRIMARY if PRIMARY in by_variant else next(iter(by_variant))
    n = min(by_n, key=lambda k: abs(math.log(k / samples)))
    tunings = by_n[n]
    rep.text(f"**{label} at {n} samples**, best held-out first (the ranking chosen on the training folds). "
             "a: the calibration's slope (below 1 flattens the image). std ratio: the output's standard deviation "
             "over covered pixels against the reference's, on the test scenes (1 keeps the contrast).")
    rep.table(["method", "defaults, held out", "calibrated only, held out", "tuned, held out [95%]",
               "defaults, test", "tuned, test [95%]", "a", "std ratio tuned", "std ratio defaults",
               "ends on a bound", "parameters (fit on all)"],
              primary_rows(tunings), csv_name="tuned_summary")
    rep.text(ranking_line({m: figures(t) for m, t in tunings.items()}, label))
    if plot_folds_against_test(tunings, os.path.join(root, "plots", "tuned_folds_vs_test.png"), label):
        rep.image_row([("held out against test", "plots/tuned_folds_vs_test.png")])
    return tunings, n


def section(rep, root, rows, samples):
    path = os.path.join(root, "tuned.json")
    if not os.path.exists(path):
        return
    with open(path) as f:
        tuned = json.load(f)
    by_variant = variants(tuned)
    if not by_variant:
        return
    rep.heading("A fair comparison: defaults against tuned")
    rep.text(settings_line(tuned["settings"], by_variant))
    tunings, n = primary_section(rep, root, by_variant, samples)
    names, table = objective_rows(by_variant, n)
    if len(names) > 1:
        rep.text(f"Under each objective and calibration at {n} samples: RMSE held out (its rank) / on the "
                 "test set (its rank). An objective that flattens the image can still win the RMSE; the "
                 "offset calibration and ssim_shaded cannot be won that way.")
        rep.table(["method"] + names, table, csv_name="tuned_objectives")
        for v in names:
            if n in by_variant[v]:
                rep.text(ranking_line({m: figures(t) for m, t in by_variant[v][n].items()}, v))
    if PRIMARY in by_variant and len(by_variant[PRIMARY]) > 1:
        counts, table = per_samples_rows(by_variant[PRIMARY])
        rep.text(f"{PRIMARY}, fitted at each sample count: RMSE held out / on the test set.")
        rep.table(["method"] + [f"{c} samples" for c in counts], table, csv_name="tuned_per_samples")
    if plot_scans(tunings, os.path.join(root, "plots", "tuned_scans.png")):
        rep.text("The objective of the fit on all training scenes along each searched parameter (the others at "
                 "the fit's values, the calibration refitted at every point), and where the search stopped:")
        rep.image_row([("scans", "plots/tuned_scans.png")])
    rep.fold("Per scene: the parameters of each fold and the test scenes")
    rep.table(["method", "scene", "kind", "defaults", "calibrated only", "tuned", "std ratio", "parameters"],
              per_scene_rows(tunings), csv_name="tuned_per_scene")
    rep.unfold()
    sweep, summary = in_sweep_rows(rows, samples)
    if sweep:
        rep.text(f"In this sweep, at {samples} samples and its own size (rows METHOD+tuned: each training scene "
                 "at its fold's parameters, every other scene at the fit on all training scenes, fitted at the "
                 "row's sample count or the nearest the tune has): RMSE of the raw AO, pooled over scenes, best "
                 "tuned first.")
        rep.table(["method", "scenes", "defaults", "tuned"], summary, csv_name="tuned_in_sweep_pooled")
        settings = tuned["settings"]
        sizes = {(r["width"], r["height"]) for r in rows if r["method"].endswith("+tuned")}
        if sizes != {(str(settings["width"]), str(settings["height"]))}:
            rep.text(f"The tune fitted at {settings['width']} x {settings['height']}; this table is at "
                     f"{', '.join(f'{w} x {h}' for w, h in sorted(sizes))}: parameters in units of the AO "
                     "radius carry over, a per-pixel noise level does not.")
        rep.fold("Per scene")
        rep.table(["method", "scene", "defaults", "tuned"], sweep, csv_name="tuned_in_sweep")
        rep.unfold()
