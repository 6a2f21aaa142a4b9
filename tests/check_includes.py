#!/usr/bin/env python3
"""Checks the include lines of the sources against the project's layering.

Every project header is included by its path from the repository root
("scenes/camera.h"), so that each include line shows the layer it reaches
into. The layers, each allowed the folders listed (bench/, tests/ and fuzz/
may include any):

  common/        common/ only
  scenes/        common/, scenes/
  reference/     common/, scenes/, reference/
  renderers/     common/, scenes/, renderers/ (not reference/, not Embree or TBB:
                 the renderer-only build has neither)
  bench/metrics/ common/, scenes/, bench/metrics/ (not renderers/ or reference/)
  bench/tune/    common/, scenes/, renderers/, bench/metrics/, bench/tune/
  bench/folder/  common/, scenes/, reference/oracle_catalogue.h, bench/metrics/,
                 bench/folder/ (the sweep folder's layout: what sweep and
                 analysis both read, so it is neither's)
  bench/analysis/ common/, scenes/, reference/, renderers/code_hash.h (to tell a
                 stale row), bench/metrics/, bench/folder/, bench/progress.h,
                 bench/analysis/ (never the sweep's code)
  bench/sweep/   anything but bench/analysis/ and bench/cli/

bench/cli/ (the commands) is included by nothing outside it. Tests live
under tests/ and may include any.

Prints each violation as FILE:LINE: what; exits 1 if there is any.
`--selftest` plants violations in a temporary tree and checks they are found.
"""
import os
import re
import sys
import tempfile

FOLDERS = ("common", "scenes", "reference", "renderers", "bench", "tests", "fuzz")
ALLOWED = {
    "common": ("common/",),
    "scenes": ("common/", "scenes/"),
    "reference": ("common/", "scenes/", "reference/"),
    "renderers": ("common/", "scenes/", "renderers/"),
    "bench/metrics": ("common/", "scenes/", "bench/metrics/"),
    "bench/tune": ("common/", "scenes/", "renderers/", "bench/metrics/", "bench/tune/"),
    "bench/folder": ("common/", "scenes/", "reference/oracle_catalogue.h", "bench/metrics/",
                     "bench/folder/"),
    "bench/analysis": ("common/", "scenes/", "reference/", "renderers/code_hash.h",
                       "renderers/ssao/registry.h", "renderers/ssao/method_file.h", "bench/metrics/", "bench/folder/",
                       "bench/progress.h", "bench/analysis/"),
    "bench/sweep": ("common/", "scenes/", "reference/", "renderers/", "bench/metrics/",
                    "bench/folder/", "bench/tune/", "bench/progress.h", "bench/sweep/"),
}
# Included by nothing outside the folder itself.
PRIVATE = ("bench/cli/",)
FORBIDDEN_SYSTEM = {"renderers": ("embree3/", "tbb/")}
GENERATED = ("version.h",)  # written into the build folder, as code_hash_*.h are
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(path):
    for layer in sorted(ALLOWED, key=len, reverse=True):
        if path == layer or path.startswith(layer + "/"):
            return layer
    return None


def violations(root):
    found = []
    for folder in FOLDERS:
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(dirpath, name), root)
                layer = None if path.startswith("tests" + os.sep) else layer_of(path)
                with open(os.path.join(root, path), encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        kind, target = m.groups()
                        where = f"{path}:{number}"
                        if kind == "<":
                            for bad in FORBIDDEN_SYSTEM.get(layer, ()):
                                if target.startswith(bad):
                                    found.append(f"{where}: {layer}/ may not include <{target}>")
                            continue
                        if target in GENERATED or target.startswith("code_hash_"):
                            continue
                        private = [p for p in PRIVATE if target.startswith(p) and not path.startswith(p)]
                        if private:
                            found.append(f'{where}: "{target}" is {private[0]}, which nothing outside it includes')
                        elif not os.path.isfile(os.path.join(root, target)):
                            found.append(f'{where}: "{target}" is not a path from the repository root')
                        elif layer and not target.startswith(ALLOWED[layer]):
                            found.append(f'{where}: {layer}/ may not include "{target}"')
    return found


def selftest():
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        write("common/error.h", "#pragma once\n")
        write("scenes/camera.h", '#include "common/error.h"\n')
        write("reference/ray.h", '#include "scenes/camera.h"\n')
        write("renderers/bad.cpp", '#include "reference/ray.h"\n#include <tbb/parallel_for.h>\n')
        write("bench/metrics/bad.cpp", '#include "renderers/bad.cpp"\n')
        write("scenes/unrooted.cpp", '#include "camera.h"\n')
        write("bench/ok.cpp", '#include "renderers/bad.cpp"\n#include "version.h"\n')
        write("tests/test_ok.cpp", '#include "renderers/bad.cpp"\n')
        write("bench/cli/commands.h", "#pragma once\n")
        write("bench/cli/ok.cpp", '#include "bench/cli/commands.h"\n')
        write("bench/sweep/render.h", '#include "bench/cli/commands.h"\n')
        write("bench/analysis/bad.cpp", '#include "bench/sweep/render.h"\n')
        write("bench/folder/layout.h", '#include "reference/oracle_catalogue.h"\n')
        write("reference/oracle_catalogue.h", "#pragma once\n")
        got = violations(root)
        expected = ["renderers/bad.cpp:1", "renderers/bad.cpp:2", "bench/metrics/bad.cpp:1",
                    "scenes/unrooted.cpp:1", "bench/sweep/render.h:1", "bench/analysis/bad.cpp:1"]
        missing = [e for e in expected if not any(g.startswith(e + ":") for g in got)]
        if missing or len(got) != len(expected):
            print("selftest failed: expected", expected, "got", got)
            return 1
    print("selftest: the planted violations are found, and only they")
    return 0


def main():
    if "--selftest" in sys.argv:
        return selftest()
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    found = violations(root)
    for v in found:
        print(v)
    print(f"check_includes: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
