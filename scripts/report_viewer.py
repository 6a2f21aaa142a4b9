"""The report's image viewer: DIR/viewer.html (a copy of scripts/viewer.html)
and, per view, DIR/viewer/SCENE-VIEW.js holding the reference, the oracles and
each method at each sample count (raw AO, seed 0, radius scale 1) as PNG data
scaled to at most --size pixels a side, with DIR/viewer/index.js listing the
views. The data travel as scripts because a page opened from a file may not
read the pixels of separate image files. Used by report.py."""
import base64
import io
import json
import os
import shutil

import plot_sweep


def png_data(path, size, band="L"):
    """The image's grey values ("L") or its coverage ("A", the PNG's alpha),
    scaled down to `size`, as a PNG data URI. A view's images share one
    coverage, so each image travels as grey only."""
    from PIL import Image  # Debian's python3-pil, which matplotlib depends on
    with Image.open(path) as im:
        im = im.convert("LA").getchannel(band)
        im.thumbnail((size, size), Image.LANCZOS)
        out = io.BytesIO()
        im.save(out, format="PNG", optimize=True)
        return "data:image/png;base64," + base64.b64encode(out.getvalue()).decode(), im.size


def view_images(root, rows, oracles, refs, scene, view):
    """(group, label, PNG path) for the view, the reference first."""
    mine = [r for r in rows if r["scene"] == scene and r["view"] == view and plot_sweep.is_base(r, True)]
    if not mine:
        return []
    out = [("reference", "path traced", mine[0]["reference"][:-len(".exr")] + ".png")]
    files = {r["kind"]: r["file"] for r in refs if r["scene"] == scene and r["view"] == view
             and r["radius_scale"] == "1"}
    for o in sorted((o for o in oracles if o["scene"] == scene and o["view"] == view and o["radius_scale"] == "1"),
                    key=lambda o: o["method"]):
        if o["method"] in files:
            out.append(("oracles", o["method"][len("oracle-"):], files[o["method"]][:-len(".exr")] + ".png"))
    for r in sorted(mine, key=lambda r: (r["label"], int(r["samples"]))):
        out.append((r["label"], r["samples"], r["row_dir"] + "/ao.png"))
    return [(g, lab, p) for g, lab, p in out if os.path.exists(os.path.join(root, p))]


def write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def write_view(job):
    """Writes one view's DIR/viewer/SCENE-VIEW.js; returns its index entry."""
    root, folder, size, scene, view, images = job
    data = {"id": f"{scene}-{view}", "images": [],
            "mask": png_data(os.path.join(root, images[0][2]), size, "A")[0]}
    for group, label, path in images:
        uri, (w, h) = png_data(os.path.join(root, path), size)
        data["images"].append({"group": group, "label": label, "png": uri})
        data["width"], data["height"] = w, h
    name = f"{scene}-{view}.js"
    write_atomic(os.path.join(folder, name), "ssaoViewerData(" + json.dumps(data) + ");\n")
    return {"id": data["id"], "title": f"{scene}, view {view}", "file": "viewer/" + name}


def build_viewer(root, rows, oracles, size=128):
    """Writes the viewer, the views on every core; returns the number of
    views it holds."""
    folder = os.path.join(root, "viewer")
    os.makedirs(folder, exist_ok=True)
    refs = plot_sweep.rows_if_present(os.path.join(root, "references.csv"))
    jobs = []
    for scene, view in sorted({(r["scene"], r["view"]) for r in rows}):
        images = view_images(root, rows, oracles, refs, scene, view)
        if len(images) >= 2:
            jobs.append((root, folder, size, scene, view, images))
    views = plot_sweep.map_on_cores(write_view, jobs)
    write_atomic(os.path.join(folder, "index.js"), "window.SSAO_VIEWS = " + json.dumps(views, indent=1) + ";\n")
    shutil.copyfile(os.path.join(os.path.dirname(os.path.abspath(__file__)), "viewer.html"),
                    os.path.join(root, "viewer.html"))
    return len(views)
