#!/usr/bin/env python3
"""Pictures of a sweep (ssaobench sweep --out DIR): for each scene and view,
speed against error (SSAO pass time on x, RMSE of the raw AO against the
cosine-weighted reference on y, one curve per method over its sample counts,
95% bootstrap intervals as error bars, the Pareto front marked, the oracles
as horizontal reference lines), a bar chart of every method's RMSE at one
sample count, its bias/variance split at that count, and (with analyze's
error_budget.csv) the error budget's stages for every method.

Run with Debian's matplotlib: MPLBACKEND=Agg /usr/bin/python3 scripts/plot_sweep.py DIR
Writes DIR/plots/*.png through temporary names."""
import argparse
import csv
import io
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker as ticker  # noqa: E402


def map_on_cores(function, items):
    """[function(item) for item in items] on every core, in forked processes
    (matplotlib and PIL work on one thread; the items are independent), in
    order. `function` must be a module-level function."""
    items = list(items)
    workers = min(len(items), os.cpu_count() or 1)
    if workers < 2:
        return [function(i) for i in items]
    import multiprocessing
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        return pool.map(function, items, chunksize=1)


def rows_of(csv_path):
    """The rows of a driver CSV; a last line cut off mid-write (a sweep
    interrupted or still running) is left out, as the driver does."""
    try:
        with open(csv_path, newline="") as f:
            text = f.read()
    except OSError as e:
        sys.exit(f"plot_sweep: cannot read {csv_path}: {e.strerror}")
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    return list(csv.DictReader(io.StringIO(text, newline="")))


def rows_if_present(csv_path):
    """rows_of for a table a sweep may not have (analysis/, references.csv): [] when absent."""
    return rows_of(csv_path) if os.path.exists(csv_path) else []


def is_oracle(row):
    """Oracle rows (row_kind oracle) are reference points, not methods."""
    return row.get("row_kind") == "oracle" or row["method"].startswith("oracle-")


def label_rows(rows):
    """Gives every row a "label": its method, plus the parameters that set it
    apart where a sweep holds several parameter sets of one method (vbao
    weight=cos), plus "xK" for K accumulated frames. A tuned row (row_kind
    tuned, "METHOD+tuned") is its method's name alone: its parameters differ
    by scene by design (each scene's fold). Returns the rows."""
    sets = {}
    for r in rows:
        sets.setdefault(r["method"], set()).add(r.get("params", ""))
    for r in rows:
        label = r["method"]
        if len(sets[r["method"]]) > 1 and r.get("row_kind") != "tuned":
            mine = dict(kv.split("=", 1) for kv in r.get("params", "").split(";") if "=" in kv)
            others = [dict(kv.split("=", 1) for kv in p.split(";") if "=" in kv) for p in sets[r["method"]]]
            differing = [k for k in sorted(mine) if any(o.get(k) != mine[k] for o in others)]
            label += " " + ",".join(f"{k}={mine[k]}" for k in differing)
        if r.get("accumulate", "1") not in ("", "1"):
            label += f" x{r['accumulate']}"
        r["label"] = label
    return rows


def is_base(r, single_frame=False):
    """Seed 0 at radius scale 1 (and, with single_frame, one frame, not an
    accumulated mean): the rows most figures and tables are made of. Works
    on sweep.csv rows and on analyze's tables alike."""
    return (r["seed"] == "0" and r["radius_scale"] == "1" and
            (not single_frame or r.get("accumulate", "1") == "1"))


def split_rows(rows):
    """(method rows, oracle rows)."""
    return [r for r in rows if not is_oracle(r)], [r for r in rows if is_oracle(r)]


# The oracle catalogue the analysis followed (analysis/oracles.csv, written by
# `ssaobench analyze` from reference/oracle_catalogue.h): its order and which
# oracles take a thickness. Set by use_catalogue(); without the file, the
# oracles in the order their rows come, each label its own oracle.
CATALOGUE = []


def use_catalogue(root):
    """Reads DIR/analysis/oracles.csv (if there) for the functions below."""
    CATALOGUE[:] = rows_if_present(os.path.join(root, "analysis", "oracles.csv"))
    return CATALOGUE


def oracle_of(label):
    """The oracle an oracle label names (thick-0.25: thick)."""
    for o in CATALOGUE:
        if label == o["oracle"] or (o["takes_thickness"] == "1" and label.startswith(o["oracle"] + "-")):
            return o["oracle"]
    return label


def takes_thickness(name):
    return any(o["oracle"] == name and o["takes_thickness"] == "1" for o in CATALOGUE)


def depth_models():
    """The oracles that model the depth buffer a method reads."""
    return {o["oracle"] for o in CATALOGUE if o["depth_model"] == "1"}


def oracle_order(labels):
    """The oracles of these labels, in the catalogue's order (then any it lacks, as they come)."""
    present = []
    for label in labels:
        if oracle_of(label) not in present:
            present.append(oracle_of(label))
    ordered = [o["oracle"] for o in CATALOGUE if o["oracle"] in present]
    return ordered + [name for name in present if name not in ordered]


def oracle_names(labels):
    """Every oracle of the catalogue, in its order; without one, those of these labels."""
    return [o["oracle"] for o in CATALOGUE] or oracle_order(labels)


ORACLE_STYLES = [("0.2", "-"), ("tab:brown", "--"), ("tab:olive", "-."), ("tab:pink", ":"), ("tab:gray", "-.")]


def oracle_lines(ax, oracles, horizontal=True):
    """The oracles as reference lines: each oracle once, one that takes a
    thickness at its best (the others would crowd the plot)."""
    names = oracle_order(r["method"][7:] for r in oracles)
    for k, name in enumerate(names):
        mine = [r for r in oracles if oracle_of(r["method"][7:]) == name]
        r = min(mine, key=lambda r: float(r["rmse_ao"])) if takes_thickness(name) else mine[0]
        colour, style = ORACLE_STYLES[k % len(ORACLE_STYLES)]
        label = f"{r['method'][7:]} oracle ({float(r['rmse_ao']):.3f})"
        ax.axhline(float(r["rmse_ao"]), color=colour, ls=style, lw=1.2, label=label, zorder=1)


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)
    print(f"wrote {path}")


def pass_ms(r):
    """A row's SSAO pass time and, for a layered method, its layers' pass:
    what the method costs beyond the G-buffer, so that a layered method's
    extra geometry pass is not left out of a race against single-layer ones."""
    return float(r["ssao_ms"]) + float(r.get("layers_ms") or 0)


def pareto(points):
    """Points (time, rmse, label) not dominated by a faster and better one."""
    front, best = [], float("inf")
    for t, e, label in sorted(points):
        if e < best:
            front.append((t, e, label))
            best = e
    return front


# A method's family (its name's first word: hemi-march-backface is hemi),
# which sets its colour in the speed-against-error plots; members of one
# family differ by marker, and tuned rows are dashed in their method's colour.
def family(label):
    return label.split("+")[0].split("-")[0]


def series_styles(labels):
    """{label: (colour, marker, line style)}: colours by family (tab10),
    markers by member, dashed for tuned rows."""
    families = sorted({family(label) for label in labels})
    colours = plt.get_cmap("tab10").colors
    members = {}
    styles = {}
    markers = "osD^v<>pPX*h"
    for label in sorted(labels):
        base = label.split("+")[0]
        fam = family(label)
        members.setdefault(fam, [])
        if base not in members[fam]:
            members[fam].append(base)
        colour = colours[families.index(fam) % len(colours)]
        marker = markers[members[fam].index(base) % len(markers)]
        styles[label] = (colour, marker, "--" if label.endswith("+tuned") else "-")
    return styles


def speed_error(rows, scene, view, out_dir, oracles=()):
    """SSAO time against RMSE, every method's sample counts, with the Pareto
    front; returns the file name (in out_dir)."""
    fig, ax = plt.subplots(figsize=(9.5, 5))
    points = []
    labels = sorted({r["label"] for r in rows})
    styles = series_styles(labels)
    for method in labels:
        mine = sorted((r for r in rows if r["label"] == method), key=lambda r: int(r["samples"]))
        t = [pass_ms(r) for r in mine]
        e = [float(r["rmse_ao"]) for r in mine]
        lo = [max(0.0, v - float(r["rmse_ao_ci_low"])) for v, r in zip(e, mine)]
        hi = [max(0.0, float(r["rmse_ao_ci_high"]) - v) for v, r in zip(e, mine)]
        colour, marker, line = styles[method]
        ax.errorbar(t, e, yerr=[lo, hi], marker=marker, ms=4, capsize=2, color=colour, ls=line,
                    label=method)
        points += [(a, b, f"{method} N={r['samples']}") for a, b, r in zip(t, e, mine)]
    front = pareto(points)
    ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1.5, zorder=5,
            label="Pareto front")
    ax.scatter([p[0] for p in front], [p[1] for p in front], s=60, facecolors="none",
               edgecolors="k", zorder=6)
    oracle_lines(ax, oracles)
    first = rows[0]
    ax.set_xscale("log")
    # Plain numbers at 1, 2, 5 per decade: a pass time should be readable off the axis.
    ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel(f"SSAO (+ layers) pass time, ms (median; {first['timing_mode'].split(' (')[0]})")
    ax.set_ylabel("RMSE of raw AO vs cosine-weighted reference")
    ax.set_title(f"{scene} view {view}, {first['width']}x{first['height']}\n{first['gl_renderer']}",
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=1 if len(labels) <= 18 else 2, loc="upper left",
              bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    name = f"speed_error_{scene}_{view}.png"
    save(fig, os.path.join(out_dir, name))
    return name


def bars(rows, scene, view, samples, out_dir, oracles=()):
    """Every method's RMSE at one count; returns the file name, None without rows."""
    mine = sorted((r for r in rows if r["samples"] == str(samples)), key=lambda r: r["label"])
    if not mine:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 3.5))
    names = [r["label"] for r in mine]
    e = [float(r["rmse_ao"]) for r in mine]
    lo = [max(0.0, v - float(r["rmse_ao_ci_low"])) for v, r in zip(e, mine)]
    hi = [max(0.0, float(r["rmse_ao_ci_high"]) - v) for v, r in zip(e, mine)]
    ax.bar(names, e, yerr=[lo, hi], capsize=2, color="tab:blue")
    oracle_lines(ax, oracles)
    if oracles:
        ax.legend(fontsize=7)
    ax.set_ylabel("RMSE (raw AO)")
    ax.set_title(f"{scene} view {view}: every method at {samples} samples (95% intervals)", fontsize=9)
    ax.tick_params(axis="x", rotation=45, labelsize=8)
    name = f"rmse_{scene}_{view}_N{samples}.png"
    save(fig, os.path.join(out_dir, name))
    return name


def bias_variance(rows, scene, view, samples, out_dir):
    """Stacked bars: squared bias and variance of each method at one count
    (their sum is the noise-corrected MSE against the reference)."""
    mine = sorted((r for r in rows if r["samples"] == str(samples) and r.get("bias_ao")),
                  key=lambda r: r["label"])
    if not mine:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 3.5))
    names = [r["label"] for r in mine]
    bias2 = [float(r["bias_ao"]) ** 2 for r in mine]
    var = [float(r["stddev_ao"]) ** 2 for r in mine]
    ax.bar(names, bias2, color="tab:red", label="bias$^2$ (more samples keep it)")
    ax.bar(names, var, bottom=bias2, color="tab:cyan", label="variance (more samples remove it)")
    ax.set_ylabel("MSE of raw AO (noise-corrected)")
    ax.set_title(f"{scene} view {view}: bias and variance at {samples} samples "
                 f"(limit: {mine[0]['limit_samples']} samples)", fontsize=9)
    ax.tick_params(axis="x", rotation=45, labelsize=8)
    ax.legend(fontsize=7)
    name = f"bias_variance_{scene}_{view}_N{samples}.png"
    save(fig, os.path.join(out_dir, name))
    return name


def radius_sensitivity(rows, scene, view, samples, out_dir):
    """RMSE against the AO radius scale, one line per method, at one count
    (seed 0); None unless the sweep has several radius scales."""
    mine = [r for r in rows if r["samples"] == str(samples) and r["seed"] == "0"]
    scales = sorted({float(r["radius_scale"]) for r in mine})
    if len(scales) < 2:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 4))
    for method in sorted({r["label"] for r in mine}):
        pts = sorted((float(r["radius_scale"]), float(r["rmse_ao"])) for r in mine if r["label"] == method)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3, label=method)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("AO radius scale (reference and render scaled together)")
    ax.set_ylabel("RMSE (raw AO)")
    ax.set_title(f"{scene} view {view}: sensitivity to the AO radius at {samples} samples", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    name = f"radius_{scene}_{view}_N{samples}.png"
    save(fig, os.path.join(out_dir, name))
    return name


# The budget's own stages after the oracles', and their colours.
OWN_STAGES = ["limit", "raw", "blurred"]
ORACLE_STAGE_COLOURS = ["0.35", "tab:brown", "tab:olive", "tab:pink", "tab:gray"]
OWN_STAGE_COLOURS = ["tab:purple", "tab:blue", "tab:cyan"]


def budget_stages(mine):
    """The chain's stages in order: each oracle of the catalogue (each one in
    the sweep without it), then the method's own; with their colours."""
    labels = [b["stage"] for b in mine if b["stage"] not in OWN_STAGES]
    oracles = oracle_names(labels)
    colours = [ORACLE_STAGE_COLOURS[k % len(ORACLE_STAGE_COLOURS)] for k in range(len(oracles))]
    return oracles + OWN_STAGES, colours + OWN_STAGE_COLOURS


def stage_of(name):
    return name if name in OWN_STAGES else oracle_of(name)


def error_budget(budget, scene, view, samples, out_dir):
    """Per method (at one count, seed 0, radius scale 1) the RMSE against the
    reference at its own stages (its limit, raw and blurred), beside the
    oracles' stages, drawn once: they are the same for every method of a
    view. None without a budget for the view."""
    mine = [b for b in budget if b["scene"] == scene and b["view"] == view and b["samples"] == str(samples)
            and is_base(b)]
    if not mine:
        return None
    label_rows(mine)
    methods = sorted({b["label"] for b in mine})
    fig, ax = plt.subplots(figsize=(9, 4))
    stages, colours = budget_stages(mine)
    oracles = [st for st in stages if st not in OWN_STAGES]
    for k, stage in enumerate(oracles):
        row = next((b for b in mine if stage_of(b["stage"]) == stage), None)
        if row:
            label = f"{row['stage']} (best T)" if takes_thickness(stage) else stage
            ax.bar(k * 0.8 / max(1, len(oracles)) - 0.4 + 0.4 / max(1, len(oracles)),
                   float(row["stage_rmse"]), 0.8 / max(1, len(oracles)), color=colours[k], label=label)
    own = [st for st in OWN_STAGES if any(b["stage"] == st for b in mine)]  # no limit: none drawn
    width = 0.8 / max(1, len(own))
    for k, stage in enumerate(own):
        xs, ys = [], []
        for i, m in enumerate(methods):
            row = next((b for b in mine if b["label"] == m and b["stage"] == stage), None)
            if row:
                xs.append(i + 1 + (k - len(own) / 2 + 0.5) * width)
                ys.append(float(row["stage_rmse"]))
        ax.bar(xs, ys, width, color=OWN_STAGE_COLOURS[OWN_STAGES.index(stage)], label=stage)
    ax.set_xticks(range(len(methods) + 1))
    ax.set_xticklabels(["oracles"] + methods, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("RMSE against the reference")
    ax.set_title(f"{scene} view {view}: where the error comes from, at {samples} samples "
                 "(the oracles once, then each method's limit, raw and blurred)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    ax.grid(True, axis="y", alpha=0.3)
    name = f"error_budget_{scene}_{view}_N{samples}.png"
    save(fig, os.path.join(out_dir, name))
    return name


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="sweep folder holding sweep.csv")
    parser.add_argument("--samples", type=int, default=24, help="sample count of the bar charts")
    args = parser.parse_args()
    rows = label_rows(rows_of(os.path.join(args.dir, "sweep.csv")))
    if not rows:
        sys.exit(f"plot_sweep: {args.dir}/sweep.csv has no rows")
    use_catalogue(args.dir)
    out_dir = os.path.join(args.dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    budget_csv = os.path.join(args.dir, "analysis", "error_budget.csv")
    budget = rows_of(budget_csv) if os.path.exists(budget_csv) else []
    for scene, view in sorted({(r["scene"], r["view"]) for r in rows}):
        here = [r for r in rows if r["scene"] == scene and r["view"] == view and is_base(r)]
        mine, oracles = split_rows(here)
        if not mine:
            continue
        speed_error(mine, scene, view, out_dir, oracles)
        counts = sorted({int(r["samples"]) for r in mine})
        n = args.samples if args.samples in counts else counts[0]
        bars(mine, scene, view, n, out_dir, oracles)
        bias_variance(mine, scene, view, n, out_dir)
        error_budget(budget, scene, view, n, out_dir)


if __name__ == "__main__":
    main()
