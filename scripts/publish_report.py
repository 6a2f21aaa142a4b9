#!/usr/bin/env python3
"""Copies a report out of its sweep folder into a small folder that can be
committed (results/...): report.md, report.html, the CSVs (sweep.csv,
references.csv, analysis/*.csv, the tables' tables/*.csv), the image viewer
(viewer.html, viewer/*.js) and exactly the images the report links, at
the same relative paths, so that the copy opens in a browser like the
original. Render EXRs, limits and unlinked pictures stay behind. With
--max-size N the rendered images (not the plots, whose text must stay
readable) are scaled down to at most N pixels a side, to keep a committed
copy small; the report's HTML shows them 192 pixels wide anyway.

Run: /usr/bin/python3 scripts/publish_report.py DIR DEST [--max-size 256]"""
import argparse
import os
import re
import shutil
import sys


def linked_images(md_text):
    return sorted(set(re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md_text)))


def copy(src_root, dest_root, rel, max_size):
    src = os.path.join(src_root, rel)
    dest = os.path.join(dest_root, rel)
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    tmp = dest + ".tmp.png"
    if max_size and rel.endswith(".png") and not rel.startswith("plots/"):
        from PIL import Image  # Debian's python3-pil, which matplotlib depends on
        with Image.open(src) as im:
            im.thumbnail((max_size, max_size), Image.LANCZOS)
            im.save(tmp, optimize=True)
    else:
        shutil.copyfile(src, tmp)
    os.replace(tmp, dest)
    return os.path.getsize(dest)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="sweep folder holding report.md (ssaobench reproduce --out DIR)")
    parser.add_argument("dest", help="folder to write (created; files in it are replaced)")
    parser.add_argument("--max-size", type=int, default=0, help="scale rendered images down to this many pixels a side")
    args = parser.parse_args()
    md_path = os.path.join(args.dir, "report.md")
    if not os.path.exists(md_path):
        sys.exit(f"publish_report: {md_path} is missing; run ssaobench reproduce (or scripts/report.py) first")
    with open(md_path) as f:
        images = linked_images(f.read())
    files = ["report.md", "report.html", "sweep.csv", "references.csv"]
    for folder, ending in (("analysis", ".csv"), ("tables", ".csv"), ("viewer", ".js")):
        if os.path.isdir(os.path.join(args.dir, folder)):
            files += [os.path.join(folder, n) for n in sorted(os.listdir(os.path.join(args.dir, folder)))
                      if n.endswith(ending)]
    if os.path.exists(os.path.join(args.dir, "viewer.html")):
        files.append("viewer.html")
    missing = [p for p in files + images if not os.path.exists(os.path.join(args.dir, p))]
    if missing:
        sys.exit(f"publish_report: linked or listed files are missing under {args.dir}: {', '.join(missing[:5])}")
    total = sum(copy(args.dir, args.dest, p, args.max_size) for p in files + images)
    print(f"publish_report: {len(files)} files and {len(images)} images, {total / 1e6:.1f} MB, into {args.dest}")


if __name__ == "__main__":
    main()
