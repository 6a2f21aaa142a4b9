"""The report's first screen: a verdict on each of the paper's claims that
this sweep can test (the paper's figure, ours, and a verdict in words), then
the leaderboard of the methods at each fetch budget with the Pareto front of
time against error. Used by report.py; every figure comes from the sweep's
CSVs (sweep.csv, references.csv, analysis/*.csv)."""
import math
import os

import plot_sweep

# Table 2's definitions of the RMSE of mis@16 against mittring@128, in
# analysis/table2.csv: (column, words).
TABLE2_DEFINITIONS = [
    ("rmse_vs_mittring128_raw", "raw AO"),
    ("rmse_vs_mittring128", "blurred AO"),
    ("rmse_vs_mittring128_shaded_hdr", "shaded HDR (blurred AO, the frame shown)"),
    ("rmse_vs_mittring128_shaded_hdr_unblurred", "shaded HDR (raw AO)"),
    ("rmse_vs_mittring128_shaded_reinhard", "shaded after Reinhard"),
]
# A definition matches the paper when ours lies within this factor of the
# paper's figure on every paper scene but at most one.
MATCH_FACTOR = 1.5
BUDGETS = [16, 32, 64, 128, 256]
# The printed MIS's expectation on an unoccluded plane (reading-notes.md item
# 6; ssao-variants.md's Monte Carlo, itself within 1e-3).
ERRATUM_EXPECTATION = 0.9585


def read_csv(root, *parts):
    return plot_sweep.rows_if_present(os.path.join(root, *parts))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def span(values, fmt="{:.4f}"):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    lo, hi = min(values), max(values)
    return fmt.format(lo) if lo == hi else fmt.format(lo) + " to " + fmt.format(hi)


def base_rows(rows):
    """Seed 0, radius scale 1, one frame: the rows every figure is made of."""
    return [r for r in rows if plot_sweep.is_base(r, single_frame=True)]


def table1_verdict(root, paper):
    refs = [r for r in read_csv(root, "references.csv") if r.get("kind", "reference") == "reference"]
    t1 = paper["table1"]
    matched = [(r, t1[r["paper_scene"]]) for r in refs if r.get("paper_scene") in t1 and r["radius_scale"] == "1"]
    if not matched:
        return None
    ratios = [p["seconds"] / float(r["seconds"]) for r, p in matched if number(r["seconds"])]
    rays = [float(r["rays_per_second"]) / 1e6 for r, _ in matched if number(r["rays_per_second"])]
    ours = [float(r["seconds"]) for r, _ in matched if number(r["seconds"])]
    return ["Table 1: a path-traced reference (256 spp, 512 x 512) takes tens of seconds",
            span([p["seconds"] for _, p in matched], "{:.0f}") + " s",
            f"{span(ours, '{:.1f}')} s ({span(rays, '{:.1f}')} M rays/s, 2 x {matched[0][0]['rays']} rays a pixel); "
            f"paper / ours {span(ratios, '{:.1f}')}",
            "not comparable: another machine and tracer" +
            (f" (ours {min(ratios):.0f} to {max(ratios):.0f} times faster here)" if ratios and min(ratios) > 1 else "")]


def table2_verdicts(t2, paper, scene_names):
    """One row per definition of Table 2's RMSE, and the best match."""
    p2 = paper["table2"]
    matched = [(r, p2[scene_names[r["scene"]]]) for r in t2 if scene_names.get(r["scene"]) in p2]
    if not matched:
        return [], None
    rows, scores = [], {}
    for column, words in TABLE2_DEFINITIONS:
        pairs = [(number(r.get(column)), p["rmse_vs_mittring128"]) for r, p in matched]
        pairs = [(o, q) for o, q in pairs if o is not None]
        if not pairs:
            continue
        logs = [abs(math.log(o / q)) for o, q in pairs if o > 0]
        within = sum(1 for o, q in pairs if 1 / MATCH_FACTOR <= o / q <= MATCH_FACTOR)
        scores[words] = sum(logs) / len(logs) if logs else float("inf")
        verdict = (f"within {MATCH_FACTOR}x on {within} of {len(pairs)} views"
                   + ("; reproduced" if within >= len(pairs) - 1 else "; not the paper's figure"))
        rows.append([f"Table 2: RMSE of mis@16 against mittring@128, {words}",
                     span([q for _, q in pairs]), f"{span([o for o, _ in pairs])} (ours / paper "
                     f"{span([o / q for o, q in pairs], '{:.2f}')}; one image pair, no interval)", verdict])
    best = min(scores, key=scores.get) if scores else None
    return rows, best


def table2_speed_verdict(t2, paper, scene_names):
    p2 = paper["table2"]
    matched = [(r, p2[scene_names[r["scene"]]]) for r in t2 if scene_names.get(r["scene"]) in p2]
    if not matched:
        return None
    theirs = [p["fps_mis16"] / p["fps_mittring128"] for _, p in matched]
    ours = [float(r["speedup"]) for r, _ in matched]
    faster = sum(1 for s in ours if s > 1)
    timing = matched[0][0]["timing_mode"].split(" (")[0]
    return ["Table 2: mis@16 runs faster than mittring@128 (FPS ratio)", span(theirs, "{:.2f}") + "x",
            f"{span(ours, '{:.2f}')}x on {matched[0][0]['gl_renderer']} ({timing})",
            f"faster on {faster} of {len(ours)} views: " +
            ("reproduced in direction; the size is a CPU rasterizer's, not comparable" if faster == len(ours)
             else "not reproduced on every view")]


def fig8_verdict(root, n):
    sig = [r for r in read_csv(root, "analysis", "significance.csv")
           if r["method_a"] == "mis" and r["method_b"] == "mittring" and plot_sweep.is_base(r, single_frame=True)]
    if not sig:
        return None
    counts = sorted({int(r["samples"]) for r in sig}, key=lambda s: (abs(s - n), s))
    at = [r for r in sig if int(r["samples"]) == counts[0]]
    mis = sum(1 for r in at if r["better"] == "mis")
    mittring = sum(1 for r in at if r["better"] == "mittring")
    return [f"Fig. 8: mis has a lower RMSE than mittring at {counts[0]} samples on most scenes",
            "most scenes (no numbers printed)",
            f"mis better on {mis}, mittring on {mittring}, neither on {len(at) - mis - mittring} of {len(at)} "
            "scenes (paired bootstrap over views and blocks, 95%)",
            "reproduced" if mis > len(at) / 2 else "not reproduced"]


def fig6_verdict(rows, n, paper):
    base = base_rows(rows)
    views = {}
    for r in base:
        views.setdefault((r["scene"], r["view"]), {}).setdefault(int(r["samples"]), {})[r["label"]] = r
    costs = {"mittring": [], "mis": []}
    timing = renderer = ""
    counts = {s for by_n in views.values() for s in by_n}
    if not counts:
        return None
    n = min(counts, key=lambda s: (abs(s - n), s))  # one count for every view (not the plane's 1024)
    for by_n in views.values():
        at = by_n.get(n, {})
        if "mis" not in at:
            continue
        uniform_ms = float(at["mis"]["gbuffer_ms"]) + float(at["mis"]["shading_ms"])
        for m in costs:
            if m in at and uniform_ms > 0 and number(at[m]["frame_ms"]):
                costs[m].append(float(at[m]["frame_ms"]) / uniform_ms)
        timing, renderer = at["mis"]["timing_mode"].split(" (")[0], at["mis"]["gl_renderer"]
    if not costs["mis"]:
        return None
    p = paper["fig6"]
    return [f"Fig. 6: AO costs little over uniform ambient (frame time with AO / without, {n} samples)",
            f"mittring {p['uniform'] / p['mittring']:.2f}x, mis {p['uniform'] / p['mis']:.2f}x",
            f"mittring {span(costs['mittring'], '{:.2f}')}x, mis {span(costs['mis'], '{:.2f}')}x over views "
            f"on {renderer} ({timing})",
            "not comparable on a CPU rasterizer, where the SSAO pass is most of the frame; a GPU run decides"]


def plane_means(rows, method):
    """The mean AO of `method` on the built-in plane at its largest sample
    count, per seed (the independent replicates: pixels share a seed's
    kernel)."""
    mine = [r for r in rows if r["scene"] == "plane" and r["method"] == method and r["radius_scale"] == "1"
            and r.get("accumulate", "1") == "1" and number(r.get("mean_ao")) is not None]
    if not mine:
        return None, []
    top = max(int(r["samples"]) for r in mine)
    return top, [float(r["mean_ao"]) for r in mine if int(r["samples"]) == top]


def mean_and_se(values):
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, None
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1) / len(values))


def erratum_verdict(rows):
    claim = "Reading notes: the printed MIS converges to about 0.958 on an unoccluded plane"
    top, means = plane_means(rows, "mis-paper")
    if not means:
        return [claim, f"{ERRATUM_EXPECTATION}", "needs mis-paper on the built-in plane, which was not swept here",
                "not tested here; the unit test Renderer.UnoccludedPlane checks it within 4 standard errors"]
    mean, se = mean_and_se(means)
    ours = f"mis-paper {mean:.4f}" + (f" +- {se:.4f}" if se else "") + f" at {top} samples over {len(means)} seeds"
    mis_top, mis = plane_means(rows, "mis")
    if mis:
        ours += f"; our mis {mean_and_se(mis)[0]:.4f}"
    if se is None:
        return [claim, f"{ERRATUM_EXPECTATION} (the literal reading's expectation)", ours,
                "one seed gives no standard error (sweep the plane with --seeds 8)"]
    # as the unit test: 4 standard errors over seeds, plus the 1e-3 of the expectation itself
    tolerance = 4 * se + 1e-3
    ok = abs(mean - ERRATUM_EXPECTATION) <= tolerance
    return [claim, f"{ERRATUM_EXPECTATION} (the literal reading's expectation)", ours,
            ("reproduced" if ok else "not reproduced") + f" (|difference| {abs(mean - ERRATUM_EXPECTATION):.4f}, "
            f"tolerance 4 standard errors + 0.001 = {tolerance:.4f})"]


def verdicts(rep, root, rows, paper, scene_names, n):
    """The verdict table; returns Table 2's best-matching definition."""
    t2 = read_csv(root, "analysis", "table2.csv")
    t2_rows, best = table2_verdicts(t2, paper, scene_names)
    table = [r for r in [table1_verdict(root, paper)] + t2_rows +
             [table2_speed_verdict(t2, paper, scene_names), fig8_verdict(root, n), fig6_verdict(rows, n, paper),
              erratum_verdict(rows)] if r]
    rep.heading("Verdicts on the paper's claims")
    rep.table(["claim", "the paper", "ours", "verdict"], table, csv_name="verdicts")
    if best:
        rep.text(f"Table 2's RMSE matches best as the {best} image (the least mean |log(ours / paper)| over the "
                 "paper's scenes): the paper most likely scored its shaded frames, not the AO.")
    return best


def pareto_words(points):
    """points: (ms, rmse, label); the front from fastest to most accurate."""
    front, best = [], float("inf")
    for ms, err, label in sorted(points):
        if err < best:
            front.append(f"{label} ({ms:.2f} ms, {err:.4f})")
            best = err
    return " -> ".join(front)


def race(root, rows):
    """What the leaderboard ranks: (the method rows, their fetches by (label,
    samples), analysis/scene_rmse.csv's rows of those methods on the scenes
    that hold every one of them, those scenes sorted, the scenes left out).
    A scene swept for a few methods only (the erratum's plane) would be no
    race. The scene rows are empty before `ssaobench analyze`."""
    methods = [r for r in base_rows(rows) if r.get("row_kind", "method") == "method"]
    fetches = {(r["label"], r["samples"]): int(r["fetches"]) for r in methods}
    scene_rmse = plot_sweep.label_rows([r for r in read_csv(root, "analysis", "scene_rmse.csv")
                                        if plot_sweep.is_base(r, single_frame=True)])
    scene_rmse = [r for r in scene_rmse if (r["label"], r["samples"]) in fetches]
    labels = {r["label"] for r in scene_rmse}
    every = {sc for sc in {r["scene"] for r in scene_rmse}
             if {r["label"] for r in scene_rmse if r["scene"] == sc} == labels}
    left_out = sorted({r["scene"] for r in scene_rmse} - every)
    return methods, fetches, [r for r in scene_rmse if r["scene"] in every], sorted(every), left_out


def pooled_over_scenes(scene_rmse, scenes):
    """{(label, samples): the root mean square of the scenes' RMSE}, for each
    (label, samples) that every one of `scenes` holds."""
    per = {}
    for r in scene_rmse:
        per.setdefault((r["label"], r["samples"]), {})[r["scene"]] = float(r["rmse_ao"])
    return {key: math.sqrt(sum(x * x for x in by_scene.values()) / len(by_scene))
            for key, by_scene in per.items() if len(by_scene) == len(scenes)}


def leaderboard(rep, root, rows):
    """Per scene (views pooled) and over all scenes: the method with the
    lowest RMSE within each fetch budget, its interval and margin."""
    methods, fetches, scene_rmse, scenes, left_out = race(root, rows)
    ms = {}
    for r in methods:
        ms.setdefault((r["scene"], r["label"], r["samples"]), []).append(plot_sweep.pass_ms(r))
    rep.heading("Leaderboard: the best method within each fetch budget")
    if not scene_rmse:
        rep.text("not in this sweep (run `ssaobench analyze DIR`).")
        return
    pooled = pooled_over_scenes(scene_rmse, scenes)
    table, fronts = [], []
    for scene in scenes + ["all scenes"]:
        here = scene_rmse if scene == "all scenes" else [r for r in scene_rmse if r["scene"] == scene]
        cells = [scene]
        for budget in BUDGETS:
            cells.append(budget_winner(here, fetches, budget, pooled if scene == "all scenes" else None))
        table.append(cells)
        if scene != "all scenes":
            points = [(sum(ms[(scene, r["label"], r["samples"])]) / len(ms[(scene, r["label"], r["samples"])]),
                       float(r["rmse_ao"]), f"{r['label']}@{r['samples']}") for r in here
                      if (scene, r["label"], r["samples"]) in ms]
            fronts.append([scene, pareto_words(points)])
    rep.table(["scene"] + [f"<= {b} fetches" for b in BUDGETS], table, csv_name="leaderboard")
    rep.text("Each cell: the method with the lowest raw-AO RMSE among its rows of at most that many depth fetches "
             "(per pixel), its RMSE with the 95% interval over views and blocks, and its margin over the next "
             "method. 'all scenes' is the root mean square of the scenes' RMSE, for methods swept on every scene "
             "(no interval). Methods only; the oracles are not candidates." +
             (f" Left out, swept for some methods only: {', '.join(left_out)}." if left_out else ""))
    rep.heading("Pareto front of SSAO time against error, per scene", 3)
    rep.table(["scene", "front, fastest first: method@samples (SSAO + layers ms, RMSE)"], fronts,
              csv_name="pareto")


def budget_winner(here, fetches, budget, pooled):
    """The cell of one budget: from `pooled` (pooled_over_scenes) for the
    'all scenes' row, else from the scene's rows `here`, with intervals."""
    best = {}
    if pooled is not None:
        for (label, samples), v in pooled.items():
            if fetches[(label, samples)] <= budget and (label not in best or v < best[label][0]):
                best[label] = (v, None, None, samples)
    else:
        for r in here:
            if fetches[(r["label"], r["samples"])] <= budget:
                v = float(r["rmse_ao"])
                if r["label"] not in best or v < best[r["label"]][0]:
                    best[r["label"]] = (v, number(r["ci_low"]), number(r["ci_high"]), r["samples"])
    if not best:
        return "-"
    ranked = sorted(best.items(), key=lambda kv: kv[1][0])
    label, (v, lo, hi, samples) = ranked[0]
    text = f"{label}@{samples} {v:.4f}"
    if lo is not None and hi is not None:
        text += f" [{lo:.4f}, {hi:.4f}]"
    if len(ranked) > 1:
        margin = ranked[1][1][0] - v
        text += f", {margin:.4f} ahead of {ranked[1][0]}" if margin >= 5e-5 else f", tied with {ranked[1][0]}"
    return text
