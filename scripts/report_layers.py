"""The report's section "Beyond one depth layer": per scene, the RMSE of the
oracles that model what a screen-space method knows (onscreen; two-layer and
backface, which add a second layer and a back-face layer; the best thick
slab; the heightfield) and of the best single-layer and best layered method
at most a fetch budget, with the frame time the layers cost. RMSE pools a
scene's views as the root mean square of their RMSE; a layered method is
one whose header names depth layers (tag "layers"). The goals it checks
(issue 35): the best layered method closes at least half of the gap between
the best single-layer method and the onscreen oracle, pooled over views, and
is better on at least 6 of 8 scenes; its frame at most 1.5 times vbao's at
the same fetches."""


# The smallest gap between the best single-layer method and onscreen for
# which a scene's "gap closed" is given: well under it, the ratio is one
# noise figure over another (dragon's gap of 0.001 gave -3.1).
MIN_GAP = 0.005


def rms(values):
    values = [v for v in values if v is not None]
    return (sum(v * v for v in values) / len(values)) ** 0.5 if values else None


def f4(x):
    return "" if x is None else f"{x:.4f}"


def base_rows(rows):
    return [r for r in rows if r["seed"] == "0" and r["radius_scale"] == "1" and r.get("accumulate", "1") == "1"]


def oracle_rmse(rows, prefix):
    """{(scene, view): the lowest RMSE among the rows of the oracle (any T)}."""
    out = {}
    for r in rows:
        m = r["method"]
        if m == "oracle-" + prefix or m.startswith("oracle-" + prefix + "-"):
            key = (r["scene"], r["view"])
            v = float(r["rmse_ao"])
            out[key] = min(out.get(key, v), v)
    return out


def method_rmse(rows, names, budget):
    """{(scene, view): (RMSE, row)} of the best of `names` at most `budget` fetches."""
    out = {}
    for r in rows:
        if r["method"] in names and r["row_kind"] == "method" and int(r["fetches"]) <= budget:
            key = (r["scene"], r["view"])
            v = float(r["rmse_ao"])
            if key not in out or v < out[key][0]:
                out[key] = (v, r)
    return out


def by_scene(d):
    scenes = {}
    for (scene, view), v in d.items():
        scenes.setdefault(scene, []).append(v[0] if isinstance(v, tuple) else v)
    return {s: rms(vs) for s, vs in scenes.items()}


def frame_ratio(rows, layered, fetches):
    """Median over views of the frame time of the best layered row's method
    against vbao's at the same fetches, with its layers' share."""
    vbao = {(r["scene"], r["view"], r["fetches"]): r for r in rows if r["method"] == "vbao"}
    ratios, shares = [], []
    for (scene, view), (_, r) in layered.items():
        base = vbao.get((scene, view, r["fetches"]))
        if base and float(base["frame_ms"]) > 0:
            ratios.append(float(r["frame_ms"]) / float(base["frame_ms"]))
            shares.append(float(r.get("layers_ms") or 0) / float(r["frame_ms"]))
    ratios.sort()
    shares.sort()
    mid = lambda xs: xs[len(xs) // 2] if xs else None
    return mid(ratios), mid(shares)


def section(rep, rows, layered_names, budget=32):
    """layered_names: the methods tagged "layers"."""
    rows = base_rows(rows)
    layered_names = set(layered_names)
    if not layered_names or not any(r["method"] in layered_names for r in rows):
        return
    single = {r["method"] for r in rows if r["row_kind"] == "method"} - layered_names
    single = {m for m in single if not m.endswith("+tuned")}
    on_views = oracle_rmse(rows, "onscreen")
    oracles = {name: by_scene(on_views if name == "onscreen" else oracle_rmse(rows, name))
               for name in ("onscreen", "two-layer", "backface", "thick", "heightfield")}
    best_single = method_rmse(rows, single, budget)
    best_layered = method_rmse(rows, layered_names, budget)
    s_single, s_layered = by_scene(best_single), by_scene(best_layered)
    rep.heading("Beyond one depth layer: back-face and two-layer")
    rep.text(f"Per scene, the RMSE (views pooled) of the oracles and of the best method at most {budget} fetches, "
             "single-layer and layered (a layered method's layer reads count as fetches). Oracles with a slab "
             "(two-layer, backface, thick) at their best swept T. 'gap closed': (single - layered) / "
             f"(single - onscreen), blank where that gap is under {MIN_GAP} (a ratio of two small numbers "
             "says nothing).")
    table, better, closed_num, closed_den = [], 0, [], []
    for scene in sorted(s_layered):
        on, s, l = oracles["onscreen"].get(scene), s_single.get(scene), s_layered.get(scene)
        gap = (s - l) / (s - on) if None not in (on, s, l) and s - on >= MIN_GAP else None
        better += 1 if s is not None and l is not None and l < s else 0
        table.append([scene, f4(on), f4(oracles["two-layer"].get(scene)), f4(oracles["backface"].get(scene)),
                      f4(oracles["thick"].get(scene)), f4(oracles["heightfield"].get(scene)), f4(s), f4(l),
                      "" if gap is None else f"{gap:.2f}"])
    keys = [k for k in best_layered if k in best_single and k in on_views]
    pooled_s = rms([best_single[k][0] for k in keys])
    pooled_l = rms([best_layered[k][0] for k in keys])
    pooled_on = rms([on_views[k] for k in keys])
    rep.table(["scene", "onscreen", "two-layer", "backface", "best thick", "heightfield",
               f"best single-layer <= {budget}", f"best layered <= {budget}", "gap closed"], table,
              csv_name="layers_per_scene")
    ratio, share = frame_ratio(rows, best_layered, budget)
    if None not in (pooled_s, pooled_l, pooled_on) and pooled_s > pooled_on:
        closed = (pooled_s - pooled_l) / (pooled_s - pooled_on)
        goal = "met" if closed >= 0.5 and better >= min(6, len(table)) else "not met"
        rep.text(f"Pooled over {len(keys)} views: best single-layer {pooled_s:.4f}, best layered {pooled_l:.4f}, "
                 f"onscreen {pooled_on:.4f}: the layers close {closed:.0%} of the gap; the layered method is better "
                 f"on {better} of {len(table)} scenes. Goal (half the gap, better on 6 of 8 scenes): {goal}.")
    if ratio is not None:
        rep.text(f"Frame time of the best layered row against vbao's at the same fetches: median ratio {ratio:.2f} "
                 f"(goal: at most 1.5), the layers' pass {share:.0%} of the layered frame (median over views; "
                 "the renderer and timing mode are the header's).")
