#!/usr/bin/env python3
"""The report of a sweep folder (ssaobench reproduce --out DIR, or a sweep
followed by `ssaobench analyze DIR`): DIR/report.md and DIR/report.html,
one self-contained folder (images are linked relative to DIR). Sections: the
run's machine and timing mode; the teaser (scripts/report_teaser.py: one
view's reference, the leading methods and their error maps, and the pooled
speed against error); the verdicts and the leaderboard; Table 1 (triangles
and reference times); per scene and view the paper's Fig. 5, 6 and 7 columns at the figures'
sample count, Fig. 8 (every method's RMSE), speed against error with the
Pareto front, and the bias/variance split (scripts/plot_sweep.py); a table
of RMSE with 95% intervals, bias and noise; Table 2 and Fig. 9 (mis at 16
samples against mittring at 128); the paired significance tests; RMSE over
several views; the spread over seeds and the sensitivity to the AO radius
(where the sweep has several); and the hard-case table. The paper's own numbers
(scripts/paper_numbers.json) stand beside ours for the paper's scenes only.

Run with Debian's Python: MPLBACKEND=Agg /usr/bin/python3 scripts/report.py DIR"""
import argparse
import csv
import html
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep  # noqa: E402
import report_verdicts  # noqa: E402
import report_layers  # noqa: E402
import report_teaser  # noqa: E402
import report_tuned  # noqa: E402
import report_viewer  # noqa: E402
from plot_sweep import is_base  # noqa: E402

FIG5 = ["mittring", "hemi-uniform", "mis"]
FIG7 = ["mittring", "alchemy", "hbao", "mis"]


def row_dir(r):
    return r["row_dir"]


def view_dir(r):
    """The folder of what a row's view shares (bench/folder/layout.h's view_image_file)."""
    return "views/" + os.path.splitext(os.path.basename(r["reference"]))[0]


def png_of(exr):
    """The picture written beside a reference EXR."""
    return exr[:-len(".exr")] + ".png"


def nearest(counts, wanted):
    return min(counts, key=lambda n: (abs(n - wanted), n))


class Report:
    """Markdown and HTML side by side. Level-2 headings make the table of
    contents; `fold` opens a <details> block (HTML only) that the next
    `unfold` closes; a table given a csv_name is also written to
    tables/NAME.csv and linked under it, for sorting."""

    def __init__(self, root):
        self.root = root
        self.md = []
        self.html = []
        self.images = []
        self.toc = []
        self.tables = {}

    def heading(self, text, level=2):
        anchor = "s" + str(len(self.toc) + len(self.html))
        if level == 2:
            self.toc.append((anchor, text))
        self.md.append("#" * level + " " + text + "\n")
        self.html.append(f"<h{level} id='{anchor}'>{html.escape(text)}</h{level}>")

    def text(self, text):
        self.md.append(text + "\n")
        self.html.append(f"<p>{html.escape(text)}</p>")

    def link(self, before, text, href, after=""):
        self.md.append(f"{before}[{text}]({href}){after}\n")
        self.html.append(f"<p>{html.escape(before)}<a href='{html.escape(href)}'>{html.escape(text)}</a>"
                         f"{html.escape(after)}</p>")

    def fold(self, summary):
        self.html.append(f"<details><summary>{html.escape(summary)}</summary>")

    def unfold(self):
        self.html.append("</details>")

    def figure(self, caption, path):
        """One picture across the page (the teaser); a click opens the file."""
        self.md.append(f"![{caption}]({path})\n")
        self.html.append(f"<figure><a href='{html.escape(path)}'><img src='{html.escape(path)}' "
                         f"style='max-width:100%'></a><figcaption>{html.escape(caption)}</figcaption></figure>")
        self.images.append(path)

    def image_row(self, cells):
        """cells: (caption, relative path); missing files are listed, not linked.
        Plots are shown large, renders at 192 pixels; a click opens the file."""
        present = [(c, p) for c, p in cells if os.path.exists(os.path.join(self.root, p))]
        missing = [c for c, p in cells if not os.path.exists(os.path.join(self.root, p))]
        self.md.append(" ".join(f"![{c}]({p})" for c, p in present) + "\n")
        self.md.append("| " + " | ".join(c for c, _ in present) + " |\n|" + "---|" * len(present) + "\n")
        self.html.append("<table><tr>" + "".join(
            f"<td><a href='{html.escape(p)}'><img src='{html.escape(p)}' "
            f"width='{480 if p.startswith('plots/') else 192}'></a><br>{html.escape(c)}</td>"
            for c, p in present) + "</tr></table>")
        self.images += [p for _, p in present]
        if missing:
            self.text("not rendered in this sweep: " + ", ".join(missing))

    def table(self, header, rows, csv_name=None):
        self.md.append("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n" +
                       "".join("| " + " | ".join(r) + " |\n" for r in rows))
        self.html.append("<table border='1' cellspacing='0' cellpadding='3'><tr>" +
                         "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>" +
                         "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                                 for r in rows) + "</table>")
        if csv_name:
            name = csv_name + (f"-{len(self.tables)}" if csv_name in self.tables else "")
            self.tables[name] = [header] + rows
            self.md.append(f"[{name}.csv](tables/{name}.csv)\n")
            self.html.append(f"<p><a href='tables/{name}.csv'>{name}.csv</a></p>")

    def write(self):
        os.makedirs(os.path.join(self.root, "tables"), exist_ok=True)
        for name, rows in self.tables.items():
            path = os.path.join(self.root, "tables", name + ".csv")
            with open(path + ".tmp", "w", newline="") as f:
                csv.writer(f).writerows(rows)
            os.replace(path + ".tmp", path)
        toc_md = "Contents: " + " · ".join(f"[{t}](#{a})" for a, t in self.toc) + "\n"
        toc_html = "<nav><b>Contents</b><ol>" + "".join(
            f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t in self.toc) + "</ol></nav>"
        md = self.md[:2] + [toc_md] + self.md[2:]
        body = self.html[:2] + [toc_html] + self.html[2:]
        for name, text in (("report.md", "\n".join(md)),
                           ("report.html", "<!doctype html><meta charset='utf-8'><title>ssaobench report</title>"
                                           f"<style>{STYLE}</style><body>" + "\n".join(body) + "</body>")):
            path = os.path.join(self.root, name)
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
            print(f"wrote {path}")


STYLE = ("body{font-family:sans-serif;max-width:1400px;margin:1em auto;padding:0 1em}"
         "table{border-collapse:collapse;margin:.5em 0}td,th{vertical-align:top;font-size:90%}"
         "details{margin:.3em 0}summary{cursor:pointer;font-weight:bold}nav ol{columns:2}")


def f4(text):
    return f"{float(text):.4f}" if text not in ("", None) else "-"


def f1(text):
    return f"{float(text):.1f}" if text not in ("", None) else "-"


def paper_name(paper, scene_names, scene):
    """The paper's name for our scene, marked when it is an inference."""
    name = scene_names.get(scene, "")
    return name + (" (inferred)" if name in paper.get("inferred", {}) else "") if name else ""


def header(rep, first):
    rep.heading("ssaobench report", 1)
    rep.text(f"code {first['code_version']}; {first['gl_renderer']}, {first['gl_version']}; "
             f"timing: {first['timing_mode']}; CPU {first['cpu']} ({first['isa']}), Embree {first['embree_version']}; "
             f"references with {first['ref_rays']} rays per pixel. RMSE is of the raw AO against the "
             "cosine-weighted path-traced reference, over covered pixels, with 95% block-bootstrap intervals. "
             "The paper's numbers were measured on an NVIDIA GTX 1070: its FPS compare with ours only as ratios, "
             "and only when ours come from a GPU.")


def table1(rep, root, paper):
    lines = plot_sweep.rows_if_present(os.path.join(root, "references.csv"))
    refs = {(r["scene"], r["view"], r["radius_scale"]): r for r in lines if r.get("kind", "reference") == "reference"}
    oracle_seconds = {}
    for r in lines:
        if r.get("kind", "reference") != "reference":
            oracle_seconds.setdefault((r["scene"], r["view"], r["radius_scale"]), {})[
                plot_sweep.oracle_of(r["kind"][7:])] = r["seconds"]
    names = plot_sweep.oracle_names(r["kind"][7:] for r in lines if r.get("kind", "reference") != "reference")
    rep.heading("Table 1: scenes and reference times")
    t1 = paper["table1"]
    rows = []
    for key, r in sorted(refs.items()):
        p = t1.get(r["paper_scene"], {})
        o = oracle_seconds.get(key, {})
        rows.append([r["scene"], r["view"], r["triangles"], f"{r['width']}x{r['height']}", r["rays"],
                     f"{float(r['seconds'] or 0):.2f}", f"{float(r['rays_per_second'] or 0) / 1e6:.1f}",
                     *[f"{float(o[k]):.2f}" if k in o else "-" for k in names],
                     paper_name(paper, {r["scene"]: r["paper_scene"]}, r["scene"]) if p else "",
                     str(p.get("triangles", "")), str(p.get("seconds", ""))])
    rep.table(["scene", "view", "triangles", "size", "rays per pixel (each definition)", "seconds", "M rays/s",
               *[f"{k} oracles s (all T, one pass)" if plot_sweep.takes_thickness(k) else f"{k} oracle s"
                 for k in names],
               "paper's scene", "paper: triangles", "paper: seconds (256 spp)"], rows, csv_name="table1")
    rep.text("Each reference traces its rays twice (cosine-weighted and uniform AO); the time is that of the run "
             "that filled the cache. The paper's times are for 256 spp at 512 x 512 on its machine.")
    return {r["scene"]: r["paper_scene"] for r in refs.values()}


def draw(job):
    name, args = job
    return getattr(plot_sweep, name)(*args)


def draw_all(jobs):
    """Draws the plots of `jobs` (a plot_sweep function's name and its
    arguments) on every core. Returns each job's result, in order."""
    return plot_sweep.map_on_cores(draw, jobs)


def scene_sections(rep, rows, oracles, plots, wanted, paper):
    summary = []
    views = []
    for scene, view in sorted({(r["scene"], r["view"]) for r in rows if is_base(r)}):
        every_radius = [r for r in rows if r["scene"] == scene and r["view"] == view]
        mine = [r for r in every_radius if is_base(r)]
        n = nearest(sorted({int(r["samples"]) for r in mine}), wanted)
        here = [o for o in oracles if o["scene"] == scene and o["view"] == view and o["radius_scale"] == "1"]
        views.append((scene, view, every_radius, mine, n, here))
    drawn = draw_all([job for scene, view, every_radius, mine, n, here in views for job in (
        ("speed_error", (mine, scene, view, plots, here)), ("bars", (mine, scene, view, n, plots, here)),
        ("bias_variance", (mine, scene, view, n, plots)),
        ("radius_sensitivity", (every_radius, scene, view, n, plots)))])
    for k, (scene, view, every_radius, mine, n, here) in enumerate(views):
        speed, rmse, bv, radius = drawn[4 * k:4 * k + 4]
        at_n = {r["label"]: r for r in mine if int(r["samples"]) == n}
        rep.fold(f"{scene}, view {view}: Fig. 5, 6, 7 and 8 columns, speed against error")
        rep.heading(f"{scene}, view {view}", 3)
        ref_png = png_of(mine[0]["reference"])
        for title, methods in ((f"Fig. 5 columns at {n} samples (blurred AO)", FIG5),
                               (f"Fig. 7 columns at {n} samples (blurred AO)", FIG7)):
            rep.heading(title, 4)
            cells = [("reference", ref_png)] if methods is FIG5 else []
            cells += [(f"{m} (RMSE {float(at_n[m]['rmse_ao_blurred']):.4f})" if m in at_n else m,
                       row_dir(at_n[m]) + "/ao_blurred.png" if m in at_n else f"rows/missing-{m}")
                      for m in methods]
            rep.image_row(cells)
        fig6(rep, at_n, n, paper)
        rep.heading(f"Fig. 8: every method's RMSE at {n} samples; speed against error; bias and variance", 4)
        cells = [("RMSE", f"plots/{rmse}"), ("speed against error (Pareto front dashed)", f"plots/{speed}")]
        rep.image_row(cells + ([("bias and variance", f"plots/{bv}")] if bv else []) +
                      ([("sensitivity to the AO radius", f"plots/{radius}")] if radius else []))
        rep.unfold()
        for m in sorted(at_n):
            r = at_n[m]
            summary.append([scene, view, m, r["samples"], f4(r["rmse_ao"]),
                            f"[{f4(r['rmse_ao_ci_low'])}, {f4(r['rmse_ao_ci_high'])}]", f4(r["rmse_ao_blurred"]),
                            f4(r["bias_ao"]), f4(r["stddev_ao"]), f4(r["noise_floor"]),
                            f"{float(r['ssao_ms']):.2f}", f1(r["fps"])])
    rep.heading(f"RMSE, bias and speed at the figures' sample count")
    rep.table(["scene", "view", "method", "N", "RMSE", "95% interval", "RMSE blurred", "bias", "noise (sd)",
               "reference noise floor", "SSAO ms", "FPS"], summary, csv_name="rmse_bias_speed")
    rep.text("bias and noise split the noise-corrected RMSE (bias^2 + sd^2 = RMSE^2 - floor^2) against each "
             "variant's own limit at many samples (bias_variance.h): bias is what more samples cannot remove. "
             "From one image the noise figure scatters by about a third between seeds.")


def seed_spread(rep, rows, wanted):
    """Mean and spread of RMSE over seeds, where a sweep has several."""
    groups = {}
    for r in rows:
        if r["radius_scale"] == "1":
            groups.setdefault((r["scene"], r["view"], r["label"], int(r["samples"])), []).append(float(r["rmse_ao"]))
    several = {k: v for k, v in groups.items() if len(v) > 1}
    if not several:
        return
    n = nearest(sorted({k[3] for k in several}), wanted)
    rep.heading(f"Spread over seeds at {n} samples")
    table = []
    for (scene, view, method, samples), v in sorted(several.items()):
        if samples == n:
            mean = sum(v) / len(v)
            sd = (sum((x - mean) ** 2 for x in v) / (len(v) - 1)) ** 0.5
            table.append([scene, view, method, str(samples), str(len(v)), f"{mean:.4f}", f"{sd:.4f}",
                          f"{min(v):.4f}", f"{max(v):.4f}"])
    rep.table(["scene", "view", "method", "N", "seeds", "mean RMSE", "sd over seeds", "min", "max"], table, csv_name="seed_spread")


def fig6(rep, at_n, n, paper):
    if "mis" not in at_n:
        return
    mis = at_n["mis"]
    uniform_png = view_dir(mis) + "/shaded_uniform.png"
    if not os.path.exists(os.path.join(rep.root, uniform_png)):  # a folder swept before views/
        uniform_png = row_dir(mis) + "/shaded_uniform.png"
    # Uniform ambient needs no SSAO pass: its frame is the G-buffer and shading passes.
    uniform_ms = float(mis["gbuffer_ms"]) + float(mis["shading_ms"])
    cells = [(f"uniform ambient ({1000 / uniform_ms:.1f} FPS)" if uniform_ms > 0 else "uniform ambient",
              uniform_png)]
    for m in ("mittring", "mis"):
        if m in at_n:
            cells.append((f"{m} ({float(at_n[m]['fps']):.1f} FPS)", row_dir(at_n[m]) + "/shaded_blurred.png"))
    rep.heading(f"Fig. 6: Phong shading at {n} samples with FPS", 4)
    rep.image_row(cells)
    p = paper["fig6"]
    rep.text(f"The paper's Fig. 6 (one unnamed scene, GTX 1070): uniform {p['uniform']}, mittring {p['mittring']}, "
             f"mis {p['mis']} FPS. Ours: {mis['timing_mode'].split(' (')[0]} on {mis['gl_renderer']}.")


def table2(rep, root, paper, scene_names, best_definition):
    t2 = plot_sweep.rows_if_present(os.path.join(root, "analysis", "table2.csv"))
    rep.heading("Table 2: mis at 16 samples against mittring at 128")
    if not t2:
        rep.text("not in this sweep: it needs mis at 16 and mittring at 128 samples, and `ssaobench analyze`.")
        return
    rows = []
    for r in t2:
        name = scene_names.get(r["scene"], "")
        p = paper["table2"].get(name, {})
        rows.append([r["scene"], r["view"], f1(r["fps_mittring128"]), f1(r["fps_mis16"]), f"{float(r['speedup']):.2f}",
                     *[f4(r.get(column)) for column, _ in report_verdicts.TABLE2_DEFINITIONS],
                     f4(r["rmse_vs_reference"]), f4(r["mittring128_rmse_vs_reference"]),
                     paper_name(paper, scene_names, r["scene"]) if p else "",
                     str(p.get("fps_mittring128", "")), str(p.get("fps_mis16", "")),
                     str(p.get("rmse_vs_mittring128", ""))])
    rep.table(["scene", "view", "FPS mittring@128", "FPS mis@16", "speed-up",
               *[f"RMSE vs mittring@128: {words}" for _, words in report_verdicts.TABLE2_DEFINITIONS],
               "RMSE vs reference (blurred AO)", "mittring@128 vs reference", "paper's scene",
               "paper: FPS mittring@128", "paper: FPS mis@16", "paper: RMSE vs mittring@128"], rows, csv_name="table2")
    rep.text("The paper scores mis@16 against mittring@128 without saying of which image; every definition is here, "
             "over covered pixels (the shaded ones over R, G and B of the HDR frame: Phong with the AO as ambient)."
             + (f" The paper's figures match the {best_definition} image best." if best_definition else "") +
             " Against the path-traced reference the two methods can rank differently.")
    rep.heading("Fig. 9: VDP-style maps of mis at 16 samples", 2)
    for r in t2:
        rep.heading(f"{r['scene']}, view {r['view']}", 3)
        rep.image_row([("reference", png_of(r["reference"])),
                       ("mittring@128", r["mittring128_row_dir"] + "/ao_blurred.png"),
                       ("mis@16", r["mis16_row_dir"] + "/ao_blurred.png"),
                       (f"vs mittring@128 (P>=0.75: {float(r['vdp_share_075_vs_mittring128']):.3f})",
                        r["fig9_vs_mittring128"] + "/vdp_style.png"),
                       (f"vs reference (P>=0.75: {float(r['vdp_share_075_vs_reference']):.3f})",
                        r["fig9_vs_reference"] + "/vdp_style.png")])


def significance(rep, root, wanted):
    sig = plot_sweep.rows_if_present(os.path.join(root, "analysis", "significance.csv"))
    rep.heading("Is the difference significant? (paired bootstrap of the same blocks)")
    if not sig:
        rep.text("not in this sweep (run `ssaobench analyze DIR`).")
        return
    counts = {}
    for r in sig:
        c = counts.setdefault((r["method_a"], r["method_b"]), {"a": 0, "b": 0, "neither": 0})
        c["a" if r["better"] == r["method_a"] else "b" if r["better"] == r["method_b"] else "neither"] += 1
    rep.table(["A", "B", "A significantly better", "B significantly better", "not significant"],
              [[a, b, str(c["a"]), str(c["b"]), str(c["neither"])] for (a, b), c in sorted(counts.items())],
              csv_name="significance_counts")
    n = nearest(sorted({int(r["samples"]) for r in sig}), wanted)
    rep.text(f"Counted over every scene, sample count, seed and radius scale. At {n} samples, seed 0:")
    rep.table(["scene", "N", "A", "B", "RMSE A", "RMSE B", "A - B", "95% interval", "significant", "better"],
              [[r["scene"], r["samples"], r["method_a"], r["method_b"], f4(r["rmse_a"]), f4(r["rmse_b"]),
                f"{float(r['difference']):+.4f}", f"[{float(r['ci_low']):+.4f}, {float(r['ci_high']):+.4f}]",
                r["significant"], r["better"]]
               for r in sig if int(r["samples"]) == n and is_base(r)],
              csv_name="significance")


def over_views(rep, root):
    multi = plot_sweep.label_rows([r for r in plot_sweep.rows_if_present(os.path.join(root, "analysis",
                                                                                      "scene_rmse.csv"))
                                   if ";" in r["views"]])
    if not multi:
        return
    rep.heading("RMSE over several views (bootstrap over views and blocks)")
    rep.table(["scene", "method", "N", "views", "RMSE", "95% interval"],
              [[r["scene"], r["label"], r["samples"], r["views"], f4(r["rmse_ao"]),
                f"[{f4(r['ci_low'])}, {f4(r['ci_high'])}]"]
               for r in sorted(multi, key=lambda r: (r["scene"], r["label"], int(r["samples"])))
               if is_base(r)], csv_name="rmse_over_views")


def hard_cases(rep, rows, wanted):
    hard = [r for r in rows if r["scene"].startswith("hard-") and is_base(r)]
    if not hard:
        return
    n = nearest(sorted({int(r["samples"]) for r in hard}), wanted)
    rep.heading(f"Hard cases at {n} samples")
    rep.fold("every hard case and method")
    rep.table(["hard case", "method", "RMSE", "worst error", "at (x, y)", "NaN/Inf", "share > 0.1"],
              [[r["scene"], r["label"], f"{float(r['rmse_ao']):.4f}", f"{float(r['worst_error']):.3f}",
                f"({r['worst_x']}, {r['worst_y']})", r["nonfinite"], f"{float(r['share_over_0_1']):.3f}"]
               for r in sorted(hard, key=lambda r: (r["scene"], r["label"])) if int(r["samples"]) == n],
              csv_name="hard_cases")
    rep.unfold()


def own_path(stages):
    """The stages on the method's own path: of the two depth-buffer models,
    only the one its limit steps from (the nearer to it)."""
    limit = next((b for b in stages if b["stage"] == "limit"), None)
    models = {b["stage"] for b in stages if plot_sweep.oracle_of(b["stage"]) in plot_sweep.depth_models()}
    dropped = models - {limit["step_from"]} if limit and limit["step_from"] in models else set()
    return [b for b in stages if b["stage"] not in dropped]


def largest_step(stages):
    """The step along the method's own path with the largest RMSE."""
    return max(own_path(stages), key=lambda b: float(b["step_rmse"]))


def error_budget(rep, root, plots, wanted):
    """Where the error comes from: per scene and view, the chain's stages
    for every method (chart), and for the method with the lowest raw RMSE a
    table of each stage against the reference and the stage before."""
    budget = plot_sweep.rows_if_present(os.path.join(root, "analysis", "error_budget.csv"))
    rep.heading("Where the error comes from")
    if not budget:
        rep.text("not in this sweep: it needs oracle rows (`sweep --oracles`, on by default) and `ssaobench analyze`.")
        return
    rep.text("Each stage is an image scored against the path-traced reference: the oracles (the exact AO when only "
             "the triangles some pixel sees exist; with the depth buffer taken as solid behind its surface; with "
             "each depth texel a slab of thickness T R, best T of the sweep's), the method's limit (the same method "
             "at many samples: its visibility model without noise), the method at N (raw) and blurred. The step is "
             "the RMSE between a stage and the one before it (for the limit, the nearer of the two depth-buffer "
             "models). They are reference points, not parts that add up: a biased method can land below an oracle.")
    views = []
    for scene, view in sorted({(b["scene"], b["view"]) for b in budget}):
        mine = [b for b in budget if b["scene"] == scene and b["view"] == view and is_base(b)]
        n = nearest(sorted({int(b["samples"]) for b in mine}), wanted)
        at_n = [b for b in mine if int(b["samples"]) == n]
        if at_n:
            views.append((scene, view, mine, n, at_n))
    charts = draw_all([("error_budget", (mine, scene, view, n, plots)) for scene, view, mine, n, _ in views])
    for (scene, view, mine, n, at_n), chart in zip(views, charts):
        rep.fold(f"{scene}, view {view}: the error budget at {n} samples")
        rep.heading(f"{scene}, view {view} at {n} samples", 3)
        if chart:
            rep.image_row([("stages per method", f"plots/{chart}")])
        plot_sweep.label_rows(at_n)
        raw = {b["label"]: float(b["stage_rmse"]) for b in at_n if b["stage"] == "raw"}
        best = min(raw, key=raw.get)
        stages = [b for b in at_n if b["label"] == best]
        step = largest_step(stages)
        rep.table(["stage", "RMSE vs reference", "95% interval", "step from", "RMSE vs that stage", "95% interval"],
                  [[b["stage"], f4(b["stage_rmse"]), f"[{f4(b['stage_ci_low'])}, {f4(b['stage_ci_high'])}]",
                    b["step_from"], f4(b["step_rmse"]), f"[{f4(b['step_ci_low'])}, {f4(b['step_ci_high'])}]"]
                   for b in stages], csv_name=f"error_budget_{scene}_{view}")
        rep.text(f"Best method here: {best} (raw RMSE {raw[best]:.4f}). The largest step on its "
                 f"own path (through the depth-buffer model its limit is nearer to) is {step['step_from']} -> "
                 f"{step['stage']} (RMSE {float(step['step_rmse']):.4f} between them).")
        rep.unfold()


# Each swept method's header (DIR/methods.json, which the sweep writes from
# the methods' files): what the sections below take from a method, by tag
# and by the oracle of its limit, instead of by name.
METHODS = {}


def use_methods(root):
    """DIR/methods.json, and for the methods it lacks (a folder swept before
    the sweep kept it) analysis/methods.json, which analyze writes."""
    METHODS.clear()
    for path in (os.path.join(root, "analysis", "methods.json"), os.path.join(root, "methods.json")):
        if os.path.exists(path):
            with open(path) as f:
                METHODS.update(json.load(f))


def tagged(tag):
    return [name for name, m in METHODS.items() if tag in m.get("tags", [])]


def with_oracle(oracle):
    return [name for name, m in METHODS.items() if m.get("oracle") == oracle]



def rms(values):
    """Views pooled as the root mean square of their RMSE (equal weights)."""
    values = list(values)
    return (sum(v * v for v in values) / len(values)) ** 0.5 if values else None


def pooled_by_scene(items, key, value):
    """{scene: {key(item): pooled value}} over the views that hold it."""
    per_view = {}
    for it in items:
        per_view.setdefault(it["scene"], {}).setdefault(key(it), {})[it["view"]] = value(it)
    views = {sc: {it["view"] for it in items if it["scene"] == sc} for sc in per_view}
    return {sc: {k: rms(v.values()) for k, v in by_key.items() if set(v) == views[sc]}
            for sc, by_key in per_view.items()}


def own_oracle(method, params):
    """The oracle under a method's own model of the depth buffer, as its
    header names it: the thick oracle at its thickness, or the heightfield;
    None for the others."""
    oracle = METHODS.get(method, {}).get("oracle")
    if oracle == "thick":
        t = dict(kv.split("=", 1) for kv in params.split(";") if "=" in kv).get("thickness")
        return f"oracle-thick-{float(t):g}" if t else None
    return "oracle-heightfield" if oracle == "heightfield" else None


def oracle_comparison(rep, limits, label_params, oracles_by_scene):
    """Each thickness-aware method's limit against the thick oracle at its
    own thickness, gtao's against the heightfield oracle."""
    table = []
    for scene in sorted(limits):
        mine = oracles_by_scene.get(scene, {})
        thick = {k: v for k, v in mine.items() if k.startswith("oracle-thick-")}
        best_t = min(thick, key=thick.get) if thick else None
        for label, limit in sorted(limits[scene].items()):
            oracle = own_oracle(label.split(" ")[0], label_params[label])
            o = mine.get(oracle) if oracle else None
            if o:
                table.append([scene, label, oracle[7:], f"{o:.4f}", f"{limit:.4f}", f"{limit - o:+.4f}",
                              f"{thick[best_t]:.4f} ({best_t[7:]})" if best_t else "-"])
    rep.table(["scene", "method", "its oracle", "oracle RMSE", "method's limit RMSE",
               "limit - oracle (the estimator's part)", "best thick oracle"], table, csv_name="oracle_comparison")
    rep.text("A method's oracle is the exact answer under its own model of the depth buffer (each texel a slab of "
             "its thickness T R for the marched and bitmask methods; solid behind the surface for gtao): the "
             "oracle's RMSE is what one depth layer's information costs under that model, the step from it to "
             "the method's limit is the estimator's own error (negative where a biased estimator lands nearer to "
             "the reference than its model). RMSE pooled over views as the root mean square of theirs.")


def thickness_goals(rep, rows, oracles, budget):
    """The thickness-aware methods against the oracles and the paper's
    methods, per scene pooled over views; the goals of the issue that added
    them, each with its count of scenes."""
    base = [r for r in rows if is_base(r, single_frame=True)]
    thick_aware, paper_methods, heightfield = tagged("thickness"), tagged("paper"), with_oracle("heightfield")
    if not any(r["method"] in thick_aware for r in base):
        return
    rep.heading("The thickness-aware methods: against their oracles and the paper's methods")
    limit_stages = plot_sweep.label_rows([b for b in budget if b["stage"] == "limit" and is_base(b)])
    limits = pooled_by_scene([b for b in limit_stages if b["method"] in thick_aware + heightfield],
                             lambda b: b["label"], lambda b: float(b["stage_rmse"]))
    oracle_rmse = pooled_by_scene([o for o in oracles if o["radius_scale"] == "1"],
                                  lambda o: o["method"], lambda o: float(o["rmse_ao"]))
    rmse = pooled_by_scene(base, lambda r: (r["label"], int(r["samples"]), int(r["fetches"])),
                           lambda r: float(r["rmse_ao"]))
    label_params = {b["label"]: b["params"] for b in limit_stages}
    oracle_comparison(rep, limits, label_params, oracle_rmse)
    table, met1, met2 = [], [], []
    for scene in sorted(rmse):
        mine = rmse[scene]
        new_limits = {k: v for k, v in limits.get(scene, {}).items() if k.split(" ")[0] in thick_aware}
        thick = {k: v for k, v in oracle_rmse.get(scene, {}).items() if k.startswith("oracle-thick-")}
        gtao = min((limits.get(scene, {})[m] for m in heightfield if m in limits.get(scene, {})), default=None)
        cheap = {k: v for k, v in mine.items() if k[0].split(" ")[0] in thick_aware and k[2] <= 32}
        top = max((k[1] for k in mine), default=0)
        paper = {k: v for k, v in mine.items() if k[0] in paper_methods and k[1] == top}
        if not (new_limits and thick and cheap and paper):
            continue
        best_limit = min(new_limits, key=new_limits.get)
        best_t = min(thick, key=thick.get)
        best_cheap = min(cheap, key=cheap.get)
        best_paper = min(paper, key=paper.get)
        ok1 = new_limits[best_limit] <= 1.15 * thick[best_t] and (gtao is None or new_limits[best_limit] < gtao)
        ok2 = cheap[best_cheap] < paper[best_paper]
        met1 += [scene] if ok1 else []
        met2 += [scene] if ok2 else []
        table.append([scene, best_limit, f"{new_limits[best_limit]:.4f}", f"{thick[best_t]:.4f} ({best_t[7:]})",
                      # an exact oracle (RMSE 0, as on the open plane) has no ratio
                      f"{new_limits[best_limit] / thick[best_t]:.2f}" if thick[best_t] > 0 else "-",
                      f4(gtao), "yes" if ok1 else "no",
                      f"{best_cheap[0]} N={best_cheap[1]} ({best_cheap[2]} fetches)", f"{cheap[best_cheap]:.4f}",
                      f"{best_paper[0]} N={top}", f"{paper[best_paper]:.4f}", "yes" if ok2 else "no"])
    if not table:
        return
    rep.table(["scene", "best limit", "its RMSE", "best thick oracle", "ratio", "gtao's limit",
               "within 15% and below gtao", "best at <= 32 fetches", "its RMSE", f"best paper method",
               "its RMSE", "beats it"], table, csv_name="thickness_goals")
    scenes = [t[0] for t in table]
    missed1 = [sc for sc in scenes if sc not in met1]
    missed2 = [sc for sc in scenes if sc not in met2]
    rep.text(f"Goal 1 (the best limit within 15% of the best thick oracle and below gtao's): {len(met1)} of "
             f"{len(scenes)} scenes" + (f"; not on {', '.join(missed1)}" if missed1 else "") + ". "
             f"Goal 2 (at 32 fetches or fewer, below every paper method at {top}): {len(met2)} of {len(scenes)}" +
             (f"; not on {', '.join(missed2)}" if missed2 else "") + ". "
             "Where a goal is missed, the error budget above shows which step holds the error.")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="sweep folder holding sweep.csv (and analysis/ from ssaobench analyze)")
    parser.add_argument("--samples", type=int, default=24, help="the figures' sample count (the paper's 24)")
    parser.add_argument("--teaser-view", help="the teaser's SCENE or SCENE:VIEW (default: Lost Empire's first "
                        "view when swept, else the first scene's)")
    args = parser.parse_args()
    all_rows = plot_sweep.label_rows(plot_sweep.rows_of(os.path.join(args.dir, "sweep.csv")))
    plot_sweep.use_catalogue(args.dir)
    use_methods(args.dir)
    rows, oracles = plot_sweep.split_rows(all_rows)
    if not rows:
        sys.exit(f"report: {args.dir}/sweep.csv has no method rows")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "paper_numbers.json")) as f:
        paper = json.load(f)
    plots = os.path.join(args.dir, "plots")
    os.makedirs(plots, exist_ok=True)
    rep = Report(args.dir)
    header(rep, rows[0])
    teaser = report_teaser.teaser(args.dir, rows, plots, view=args.teaser_view)
    if teaser:
        rep.figure(teaser[1], "plots/" + teaser[0])
    refs = plot_sweep.rows_if_present(os.path.join(args.dir, "references.csv"))
    scene_names = {r["scene"]: r["paper_scene"] for r in refs}
    best_definition = report_verdicts.verdicts(rep, args.dir, rows, paper, scene_names, args.samples)
    report_verdicts.leaderboard(rep, args.dir, rows)
    views = report_viewer.build_viewer(args.dir, rows, oracles)
    rep.link("Look at the images: ", "the image viewer", "viewer.html",
             f" ({views} views: the reference, the oracles and every method at every sample count, with a slider, "
             "the error map and the values under the cursor).")
    table1(rep, args.dir, paper)
    rep.heading("Per view: the paper's figures and speed against error")
    scene_sections(rep, rows, oracles, plots, args.samples, paper)
    error_budget(rep, args.dir, plots, args.samples)
    thickness_goals(rep, rows, oracles,
                    plot_sweep.rows_if_present(os.path.join(args.dir, "analysis", "error_budget.csv")))
    report_layers.section(rep, all_rows, tagged("layers"))
    table2(rep, args.dir, paper, scene_names, best_definition)
    significance(rep, args.dir, args.samples)
    report_tuned.section(rep, args.dir, rows, args.samples)
    over_views(rep, args.dir)
    seed_spread(rep, rows, args.samples)
    hard_cases(rep, rows, args.samples)
    rep.write()


if __name__ == "__main__":
    main()
