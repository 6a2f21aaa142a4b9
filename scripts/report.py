#!/usr/bin/env python3
"""The report of a sweep folder (ssaobench sweep/reproduce --out DIR):
DIR/report.md and DIR/report.html, one self-contained folder (images are
linked relative to DIR). Sections: the run's machine and timing mode; per
scene the paper's Fig. 5 and Fig. 7 columns (reference, mittring,
hemi-uniform, mis; mittring, alchemy, hbao, mis) at the figure's sample
count; RMSE of every method per scene (Fig. 8) and speed against error
(from scripts/plot_sweep.py); a table of RMSE with 95% intervals; and the
hard-case table (RMSE, worst pixel and where, NaN/Inf, share off by > 0.1).

Run with Debian's Python: MPLBACKEND=Agg /usr/bin/python3 scripts/report.py DIR"""
import argparse
import csv
import html
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep  # noqa: E402

FIG5 = ["mittring", "hemi-uniform", "mis"]
FIG7 = ["mittring", "alchemy", "hbao", "mis"]


def row_dir(r):
    return f"rows/{r['scene']}-{r['view']}-{r['method']}-N{r['samples']}-s{r['seed']}-r{r['radius_scale']}"


def nearest(counts, wanted):
    return min(counts, key=lambda n: (abs(n - wanted), n))


class Report:
    def __init__(self, root):
        self.root = root
        self.md = []
        self.html = []
        self.images = []

    def heading(self, text, level=2):
        self.md.append("#" * level + " " + text + "\n")
        self.html.append(f"<h{level}>{html.escape(text)}</h{level}>")

    def text(self, text):
        self.md.append(text + "\n")
        self.html.append(f"<p>{html.escape(text)}</p>")

    def image_row(self, cells):
        """cells: (caption, relative path); missing files are listed, not linked."""
        present = [(c, p) for c, p in cells if os.path.exists(os.path.join(self.root, p))]
        missing = [c for c, p in cells if not os.path.exists(os.path.join(self.root, p))]
        self.md.append(" ".join(f"![{c}]({p})" for c, p in present) + "\n")
        self.md.append("| " + " | ".join(c for c, _ in present) + " |\n|" + "---|" * len(present) + "\n")
        self.html.append("<table><tr>" + "".join(
            f"<td><img src='{html.escape(p)}' width='192'><br>{html.escape(c)}</td>" for c, p in present) +
            "</tr></table>")
        self.images += [p for _, p in present]
        if missing:
            self.text("not rendered in this sweep: " + ", ".join(missing))

    def table(self, header, rows):
        self.md.append("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n" +
                       "".join("| " + " | ".join(r) + " |\n" for r in rows))
        self.html.append("<table border='1' cellspacing='0' cellpadding='3'><tr>" +
                         "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>" +
                         "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                                 for r in rows) + "</table>")

    def write(self):
        for name, body in (("report.md", "\n".join(self.md)),
                           ("report.html", "<!doctype html><meta charset='utf-8'><title>ssaobench report</title>"
                                           "<body style='font-family:sans-serif'>" + "\n".join(self.html) +
                                           "</body>")):
            path = os.path.join(self.root, name)
            with open(path + ".tmp", "w") as f:
                f.write(body)
            os.replace(path + ".tmp", path)
            print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="sweep folder holding sweep.csv")
    parser.add_argument("--samples", type=int, default=24, help="the figures' sample count (the paper's 24)")
    args = parser.parse_args()
    rows = plot_sweep.rows_of(os.path.join(args.dir, "sweep.csv"))
    if not rows:
        sys.exit(f"report: {args.dir}/sweep.csv has no rows")
    plots = os.path.join(args.dir, "plots")
    os.makedirs(plots, exist_ok=True)
    rep = Report(args.dir)
    first = rows[0]
    rep.heading("ssaobench report", 1)
    rep.text(f"code {first['code_version']}; {first['gl_renderer']}, {first['gl_version']}; "
             f"timing: {first['timing_mode']}; CPU {first['cpu']} ({first['isa']}), Embree {first['embree_version']}; "
             f"references with {first['ref_rays']} rays per pixel. RMSE is of the raw AO against the "
             "cosine-weighted path-traced reference, over covered pixels, with 95% block-bootstrap intervals.")
    refs_csv = os.path.join(args.dir, "references.csv")
    if os.path.exists(refs_csv):
        with open(refs_csv, newline="") as f:
            refs = {(r["scene"], r["view"], r["width"]): r for r in csv.DictReader(f)}
        rep.heading("Table 1: scenes and reference times")
        rep.table(["scene", "view", "triangles", "size", "rays per pixel (each definition)", "seconds",
                   "M rays/s"],
                  [[r["scene"], r["view"], r["triangles"], f"{r['width']}x{r['height']}", r["rays"],
                    f"{float(r['seconds'] or 0):.2f}", f"{float(r['rays_per_second'] or 0) / 1e6:.1f}"]
                   for _, r in sorted(refs.items())])
        rep.text("Each reference traces its rays twice (cosine-weighted and uniform AO); the time is that "
                 f"of the run that filled the cache ({first['cpu']}).")
    scenes = sorted({(r["scene"], r["view"]) for r in rows if r["seed"] == "0" and r["radius_scale"] == "1"})
    summary = []
    for scene, view in scenes:
        mine = [r for r in rows if r["scene"] == scene and r["view"] == view and r["seed"] == "0"
                and r["radius_scale"] == "1"]
        n = nearest(sorted({int(r["samples"]) for r in mine}), args.samples)
        at_n = {r["method"]: r for r in mine if int(r["samples"]) == n}
        rep.heading(f"{scene}, view {view}")
        ref_png = f"references/{scene}-{view}-r1.png"
        for title, methods in ((f"Fig. 5 columns at {n} samples (blurred AO)", FIG5),
                               (f"Fig. 7 columns at {n} samples (blurred AO)", FIG7)):
            rep.heading(title, 3)
            cells = [("reference", ref_png)] if methods is FIG5 else []
            cells += [(f"{m} (RMSE {float(at_n[m]['rmse_ao_blurred']):.4f})" if m in at_n else m,
                       row_dir(at_n[m]) + "/ao_blurred.png" if m in at_n else f"rows/missing-{m}")
                      for m in methods]
            rep.image_row(cells)
        plot_sweep.speed_error(mine, scene, view, plots)
        plot_sweep.bars(mine, scene, view, n, plots)
        rep.heading(f"Fig. 8: every method's RMSE at {n} samples; speed against error", 3)
        rep.image_row([("RMSE", f"plots/rmse_{scene}_{view}_N{n}.png"),
                       ("speed against error (Pareto front dashed)", f"plots/speed_error_{scene}_{view}.png")])
        for m in sorted(at_n):
            r = at_n[m]
            summary.append([scene, m, r["samples"], f"{float(r['rmse_ao']):.4f}",
                            f"[{float(r['rmse_ao_ci_low']):.4f}, {float(r['rmse_ao_ci_high']):.4f}]",
                            f"{float(r['rmse_ao_blurred']):.4f}", f"{float(r['ssao_ms']):.2f}", f"{float(r['fps']):.1f}"])
    rep.heading("RMSE and speed at the figures' sample count")
    rep.table(["scene", "method", "N", "RMSE", "95% interval", "RMSE blurred", "SSAO ms", "FPS"], summary)
    hard = [r for r in rows if r["scene"].startswith("hard-") and r["seed"] == "0" and r["radius_scale"] == "1"]
    if hard:
        n = nearest(sorted({int(r["samples"]) for r in hard}), args.samples)
        rep.heading(f"Hard cases at {n} samples")
        rep.table(["hard case", "method", "RMSE", "worst error", "at (x, y)", "NaN/Inf", "share > 0.1"],
                  [[r["scene"], r["method"], f"{float(r['rmse_ao']):.4f}", f"{float(r['worst_error']):.3f}",
                    f"({r['worst_x']}, {r['worst_y']})", r["nonfinite"], f"{float(r['share_over_0_1']):.3f}"]
                   for r in sorted(hard, key=lambda r: (r["scene"], r["method"])) if int(r["samples"]) == n])
    rep.heading("Not yet in this report")
    rep.text("Table 2 (mis at 16 against mittring at 128), Fig. 6 (shading with "
             "FPS), Fig. 9 (VDP-style maps), the paper's own numbers beside ours, the paired significance "
             "tests and the bias/variance split are not produced yet.")
    rep.write()


if __name__ == "__main__":
    main()
