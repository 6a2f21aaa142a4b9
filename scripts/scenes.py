#!/usr/bin/env python3
"""The real scenes by checksum: checks a scene root against scenes/manifest.json
and downloads the scenes whose files are unchanged files of a public source.

The scene root is the folder of scene folders (sibenik/, bunny/, ...) that a
card's "scenes:" model path is resolved against: --root DIR, else the
environment variable SSAOBENCH_SCENES, else the project's ../shared/scenes
(the same order as ssaobench's --scene-root; scenes/README.md).

  check [SCENE ...]  every kept file of each scene present, with the
                     manifest's sha256 (one line per scene)
  fetch SCENE ...    download the source (or --mirror's copy), check its
                     sha256 and each kept file's, and put the files in place;
                     converted scenes are refused (exit 2), with their source
  list               the manifest's scenes: changes, licence, whether fetch
                     can get them

Exit codes: 0 success, 1 a check or a download failed, 2 bad input (an
unknown scene, a converted scene to fetch, an unreadable or malformed
manifest, a root that is not a folder).

Run: /usr/bin/python3 scripts/scenes.py check [--root DIR] [SCENE ...]
     /usr/bin/python3 scripts/scenes.py fetch [--root DIR] [--mirror URL_OR_DIR] SCENE ...
Python 3 standard library only."""
import argparse
import hashlib
import json
import os
import re
import shutil
import sys
import tempfile
import urllib.error
import urllib.parse
import urllib.request
import zipfile

PROJECT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
DEFAULT_MANIFEST = os.path.join(PROJECT, "scenes", "manifest.json")
CHANGES = ("none", "renames", "conversion")
HEX64 = re.compile(r"[0-9a-f]{64}")
CHUNK = 1 << 20


class BadInput(Exception):
    """A bad name, option or manifest: exit 2."""


class Failure(Exception):
    """A check or a download that failed: exit 1."""


# --- the manifest -------------------------------------------------------------------------------


class Manifest:
    def __init__(self, path, scenes):
        self.path = path
        self.scenes = scenes  # in the manifest's order
        self.by_folder = {s["folder"]: s for s in scenes}

    def select(self, names):
        """The named scenes, in order and once each; BadInput naming an unknown one."""
        out = []
        for name in names:
            if name not in self.by_folder:
                raise BadInput(f"unknown scene '{name}' (the manifest {self.path} has: "
                               f"{', '.join(self.by_folder)})")
            if self.by_folder[name] not in out:
                out.append(self.by_folder[name])
        return out


def plain_name(value):
    return (isinstance(value, str) and value not in ("", ".", "..") and "/" not in value
            and "\\" not in value and "\0" not in value)


class Checker:
    """Type checks that name the manifest and the field."""

    def __init__(self, path):
        self.path = path

    def fail(self, where, what):
        raise BadInput(f"{self.path}: {where}: {what}")

    def get(self, obj, key, where, kinds, required=True):
        if key not in obj:
            if required:
                self.fail(f"{where}.{key}" if where else key, "is required")
            return None
        value = obj[key]
        if not isinstance(value, kinds):
            names = {str: "a string", list: "an array", dict: "an object", type(None): "null"}
            kinds = kinds if isinstance(kinds, tuple) else (kinds,)
            wanted = " or ".join(names[k] for k in kinds)
            self.fail(f"{where}.{key}" if where else key, f"expected {wanted}, got {value!r}")
        return value

    def name(self, obj, key, where, required=True):
        value = self.get(obj, key, where, str, required)
        if value is not None and not plain_name(value):
            self.fail(f"{where}.{key}", f"expected a plain file or folder name, got {value!r}")
        return value

    def sha256(self, obj, key, where, nullable=False):
        value = self.get(obj, key, where, (str, type(None)) if nullable else str)
        if value is not None and not HEX64.fullmatch(value):
            self.fail(f"{where}.{key}", f"expected 64 lowercase hex digits, got {value!r}")
        return value


def check_scene(c, s, where):
    if not isinstance(s, dict):
        c.fail(where, f"expected an object, got {s!r}")
    c.name(s, "folder", where)
    c.get(s, "source", where, str)
    changes = c.get(s, "changes", where, str)
    if changes not in CHANGES:
        c.fail(f"{where}.changes", f"expected one of {', '.join(CHANGES)}, got {changes!r}")
    files = c.get(s, "files", where, list)
    if not files:
        c.fail(f"{where}.files", "expected at least one file")
    seen = set()
    for k, f in enumerate(files):
        fw = f"{where}.files[{k}]"
        if not isinstance(f, dict):
            c.fail(fw, f"expected an object, got {f!r}")
        name = c.name(f, "name", fw)
        if name in seen:
            c.fail(f"{fw}.name", f"'{name}' is listed twice")
        seen.add(name)
        c.sha256(f, "sha256", fw)
        c.name(f, "member", fw, required=False)
    if changes != "none":
        c.get(s, "conversion", where, str)
        return
    d = c.get(s, "download", where, dict)
    dw = f"{where}.download"
    kind = c.get(d, "kind", dw, str)
    if kind not in ("zip", "file"):
        c.fail(f"{dw}.kind", f"expected zip or file, got {kind!r}")
    c.name(d, "name", dw)
    c.get(d, "url", dw, str)
    sha = c.sha256(d, "sha256", dw, nullable=True)
    if kind == "zip":
        inside = c.get(d, "folder_inside", dw, str, required=False)
        if inside is not None and (inside.startswith("/") or ".." in inside.split("/")):
            c.fail(f"{dw}.folder_inside", f"expected a folder inside the zip, got {inside!r}")
    else:
        if len(files) != 1:
            c.fail(f"{where}.files", "a download of kind file gives exactly one file")
        if sha is not None and sha != files[0]["sha256"]:
            c.fail(f"{dw}.sha256", f"{sha} differs from {where}.files[0].sha256 "
                   f"{files[0]['sha256']} (a download of kind file is that file)")


def load_manifest(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise BadInput(f"{path}: cannot read the manifest ({e.strerror or e})") from None
    except UnicodeDecodeError as e:
        raise BadInput(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") \
            from None
    c = Checker(path)
    if not isinstance(data, dict):
        c.fail("(top level)", "expected an object with 'scenes'")
    scenes = c.get(data, "scenes", "", list)
    folders = set()
    for i, s in enumerate(scenes):
        check_scene(c, s, f"scenes[{i}]")
        if s["folder"] in folders:
            c.fail(f"scenes[{i}].folder", f"'{s['folder']}' is listed twice")
        folders.add(s["folder"])
    return Manifest(path, scenes)


# --- the scene root -----------------------------------------------------------------------------


def scene_root(given):
    """(root, what named it, whether it was given explicitly)."""
    if given is not None:
        return given, "--root", True
    env = os.environ.get("SSAOBENCH_SCENES")
    if env:
        return env, "$SSAOBENCH_SCENES", True
    # PROJECT has no symbolic links left (realpath), so its ".." is its parent.
    return (os.path.normpath(os.path.join(PROJECT, "..", "shared", "scenes")),
            "the default, the project's ../shared/scenes", False)


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(CHUNK), b""):
            h.update(block)
    return h.hexdigest()


def count_files(n):
    return f"{n} file" if n == 1 else f"{n} files"


def folder_state(root, scene):
    """(folder exists, missing names, [(name, expected, actual)] of the files that differ)."""
    folder = os.path.join(root, scene["folder"])
    if not os.path.isdir(folder):
        return False, [], []
    missing, differ = [], []
    for f in scene["files"]:
        path = os.path.join(folder, f["name"])
        if not os.path.isfile(path):
            missing.append(f["name"])
            continue
        try:
            actual = sha256_file(path)
        except OSError as e:
            raise Failure(f"{path}: cannot read ({e.strerror or e})") from None
        if actual != f["sha256"]:
            differ.append((f["name"], f["sha256"], actual))
    return True, missing, differ


# --- check ---------------------------------------------------------------------------------------


def cmd_check(args):
    manifest = load_manifest(args.manifest)
    named = manifest.select(args.scenes)
    root, origin, explicit = scene_root(args.root)
    if explicit and not os.path.isdir(root):
        raise BadInput(f"{origin} {root}: no such folder")
    print(f"scene root {root} ({origin}), manifest {manifest.path}")
    status = 0
    for s in named or manifest.scenes:
        present, missing, differ = folder_state(root, s)
        if not present:
            print(f"{s['folder']}: absent (no folder {os.path.join(root, s['folder'])})")
            if named:
                status = 1
            continue
        problems = []
        if missing:
            problems.append("missing files: " + ", ".join(missing))
        problems += [f"MISMATCH {name}: expected {e}, actual {a}" for name, e, a in differ]
        if problems:
            status = 1
            print(f"{s['folder']}: " + "; ".join(problems))
        else:
            print(f"{s['folder']}: ok ({count_files(len(s['files']))})")
    return status


# --- fetch ---------------------------------------------------------------------------------------


def refusal(scene, manifest):
    return (f"{scene['folder']}: refused: its files are not a download ({scene['changes']}).\n"
            f"  source: {scene['source']}\n"
            f"          ({scene.get('source_ref', 'see ' + manifest.path)})\n"
            f"  what was done: {scene['conversion']}\n"
            f"  its files and their sha256: {manifest.path}")


def download_source(download, mirror):
    """The URL or local file fetch reads: the manifest's URL, or the mirror's copy."""
    name = download["name"]
    if not mirror:
        return download["url"]
    if urllib.parse.urlsplit(mirror).scheme in ("http", "https", "ftp", "file"):
        return mirror.rstrip("/") + "/" + urllib.parse.quote(name)
    if not os.path.isdir(mirror):
        raise BadInput(f"--mirror {mirror}: neither a folder nor an http(s)/ftp/file URL")
    return os.path.join(mirror, name)


def copy_hashing(source, dest):
    """Copies a URL or a local file to dest; returns its sha256."""
    h = hashlib.sha256()
    try:
        if os.path.isabs(source) or not urllib.parse.urlsplit(source).scheme:
            stream = open(source, "rb")
        else:
            stream = urllib.request.urlopen(source, timeout=120)
        with stream, open(dest, "wb") as out:
            for block in iter(lambda: stream.read(CHUNK), b""):
                h.update(block)
                out.write(block)
    except urllib.error.HTTPError as e:
        raise Failure(f"{source}: download failed (HTTP {e.code} {e.reason})") from None
    except urllib.error.URLError as e:
        raise Failure(f"{source}: download failed ({e.reason})") from None
    except OSError as e:
        raise Failure(f"{source}: cannot read ({e.strerror or e})") from None
    return h.hexdigest()


def extract_member(archive, scene, f, inside, dest):
    """Writes the zip member that is kept file f to dest, checking its sha256."""
    member = f.get("member", f["name"])
    if inside == "unknown":
        candidates = [i for i in archive.infolist() if not i.is_dir()
                      and i.filename.rsplit("/", 1)[-1] == member
                      and not i.filename.startswith("__MACOSX/")]
    else:
        wanted = f"{inside.strip('/')}/{member}" if inside.strip("/") else member
        candidates = [i for i in archive.infolist() if i.filename == wanted]
    if not candidates:
        where = "anywhere in it" if inside == "unknown" else f"at {inside or 'its top level'}"
        raise Failure(f"{scene['folder']}: {f['name']}: the archive has no member {member!r} "
                      f"{where}; refused, nothing written")
    seen = []
    for info in candidates:
        h = hashlib.sha256()
        with archive.open(info) as stream, open(dest, "wb") as out:
            for block in iter(lambda: stream.read(CHUNK), b""):
                h.update(block)
                out.write(block)
        if h.hexdigest() == f["sha256"]:
            return
        seen.append(f"{info.filename} {h.hexdigest()}")
    raise Failure(f"{scene['folder']}: MISMATCH {f['name']}: expected {f['sha256']}, actual "
                  f"{'; '.join(seen)}; refused, nothing written")


def fetch_scene(root, scene, manifest, mirror, replace):
    folder = os.path.join(root, scene["folder"])
    _, missing, differ = folder_state(root, scene)
    if not missing and not differ and os.path.isdir(folder):
        print(f"{scene['folder']}: ok, already present "
              f"({count_files(len(scene['files']))}); nothing fetched")
        return 0
    if differ and not replace:
        for name, e, a in differ:
            print(f"{scene['folder']}: {name} differs from the manifest (sha256 {a}, expected "
                  f"{e}): fetch leaves it as it is; move it away, or pass --replace")
        print(f"{scene['folder']}: nothing fetched")
        return 1
    download = scene["download"]
    source = download_source(download, mirror)
    created_root = not os.path.isdir(root)
    try:
        os.makedirs(root, exist_ok=True)
        work = tempfile.mkdtemp(prefix=f".{scene['folder']}.fetch-", dir=root)
    except OSError as e:
        raise Failure(f"{root}: cannot write into the scene root ({e.strerror or e})") from None
    placed = False
    try:
        print(f"{scene['folder']}: reading {source}", flush=True)
        got = os.path.join(work, "download")
        actual = copy_hashing(source, got)
        expected = download["sha256"]
        if download["kind"] == "file":
            expected = scene["files"][0]["sha256"]
        if expected is not None and actual != expected:
            raise Failure(f"{scene['folder']}: {download['name']} from {source} has sha256 "
                          f"{actual}, expected {expected} ({manifest.path}, download.sha256 of "
                          f"{scene['folder']}): refused, nothing written")
        if expected is None:
            print(f"{scene['folder']}: no sha256 of {download['name']} is recorded; checking "
                  "each kept file's instead")
        staged = os.path.join(work, "files")
        os.mkdir(staged)
        if download["kind"] == "file":
            os.replace(got, os.path.join(staged, scene["files"][0]["name"]))
        else:
            try:
                with zipfile.ZipFile(got) as archive:
                    inside = download.get("folder_inside", "unknown")
                    for f in scene["files"]:
                        extract_member(archive, scene, f, inside, os.path.join(staged, f["name"]))
            except zipfile.BadZipFile as e:
                raise Failure(f"{scene['folder']}: {download['name']} from {source} is not a "
                              f"readable zip ({e}); refused, nothing written") from None
        os.makedirs(folder, exist_ok=True)
        placed = True
        status, count = 0, 0
        for f in scene["files"]:
            dest = os.path.join(folder, f["name"])
            if os.path.isfile(dest):
                actual = sha256_file(dest)
                if actual == f["sha256"]:
                    continue
                if not replace:
                    print(f"{scene['folder']}: {f['name']} differs from the manifest (sha256 "
                          f"{actual}, expected {f['sha256']}): left as it is")
                    status = 1
                    continue
                print(f"{scene['folder']}: replacing {f['name']} (sha256 {actual}, expected "
                      f"{f['sha256']})")
            os.replace(os.path.join(staged, f["name"]), dest)
            count += 1
        print(f"{scene['folder']}: {count_files(count)} put into {folder}, each with the "
              "manifest's sha256")
        return status
    except OSError as e:
        raise Failure(f"{scene['folder']}: {e.filename or ''}: {e.strerror or e}") from None
    finally:
        shutil.rmtree(work, ignore_errors=True)
        if created_root and not placed:
            try:
                os.rmdir(root)
            except OSError:
                pass


def cmd_fetch(args):
    manifest = load_manifest(args.manifest)
    scenes = manifest.select(args.scenes)
    refused = [s for s in scenes if s["changes"] != "none"]
    if refused:  # before any download
        for s in refused:
            print(refusal(s, manifest), file=sys.stderr)
        raise BadInput("no download reproduces the files of " +
                       ", ".join(s["folder"] for s in refused) +
                       ": copy those folders from a scene root that has them and verify them "
                       "with `scripts/scenes.py check`")
    root, origin, _ = scene_root(args.root)
    if os.path.exists(root) and not os.path.isdir(root):
        raise BadInput(f"{origin} {root}: not a folder")
    if args.mirror:
        download_source(scenes[0]["download"], args.mirror)  # a bad --mirror before any work
    print(f"scene root {root} ({origin})")
    status = 0
    for s in scenes:
        try:
            status = max(status, fetch_scene(root, s, manifest, args.mirror, args.replace))
        except Failure as e:
            print(e, file=sys.stderr)
            status = 1
    return status


# --- list ----------------------------------------------------------------------------------------


def cmd_list(args):
    manifest = load_manifest(args.manifest)
    for s in manifest.scenes:
        how = "fetch" if s["changes"] == "none" else "no fetch (" + s["changes"] + ")"
        print(f"{s['folder']:<18} {how:<24} {s.get('licence', '?')}")
    return 0


# --- main ----------------------------------------------------------------------------------------


def parser():
    p = argparse.ArgumentParser(prog="scenes.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", metavar="{check,fetch,list}")
    sub.required = True

    def common(q, root=True):
        q.add_argument("--manifest", default=DEFAULT_MANIFEST,
                       help="the manifest (default: the project's scenes/manifest.json)")
        if root:
            q.add_argument("--root", help="the scene root (default: $SSAOBENCH_SCENES, else the "
                           "project's ../shared/scenes)")

    q = sub.add_parser("check", help="check scene folders against the manifest's sha256",
                       description="Checks each scene folder under the root: every kept file "
                       "present with the manifest's sha256. One line per scene: ok, absent, "
                       "missing files, or MISMATCH naming the file and the expected and actual "
                       "sha256. Exit 0 when every named scene (or every present one) is ok, 1 on "
                       "a mismatch, a missing file or an absent named scene, 2 on bad input.")
    common(q)
    q.add_argument("scenes", nargs="*", metavar="SCENE",
                   help="scene folders to check (default: every scene of the manifest that is "
                   "present; an absent one is reported, not an error)")
    q.set_defaults(run=cmd_check)

    q = sub.add_parser("fetch", help="download scenes whose files are unchanged source files",
                       description="Downloads each scene's source (its URL in the manifest, or "
                       "--mirror's copy of the same file name), checks its sha256 where the "
                       "manifest records one, extracts only the kept files into a temporary "
                       "folder under the root, checks each file's sha256 and then moves them "
                       "into ROOT/FOLDER. A mismatch leaves nothing behind (exit 1). A file "
                       "already there that differs is left as it is, and said so, unless "
                       "--replace. Converted or renamed scenes are refused (exit 2) with their "
                       "source and what was done: no download reproduces their bytes.")
    common(q)
    q.add_argument("--mirror", metavar="URL_OR_DIR",
                   help="a folder, or a base URL, holding the sources under their file names "
                   "(download.name), instead of their URLs")
    q.add_argument("--replace", action="store_true",
                   help="replace kept files whose sha256 differs (each is named)")
    q.add_argument("scenes", nargs="+", metavar="SCENE", help="scene folders to fetch")
    q.set_defaults(run=cmd_fetch)

    q = sub.add_parser("list", help="list the manifest's scenes",
                       description="Lists the manifest's scenes: whether fetch can get them "
                       "and their licence.")
    common(q, root=False)
    q.set_defaults(run=cmd_list)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        return args.run(args)
    except BadInput as e:
        print(f"scenes.py: {e}", file=sys.stderr)
        return 2
    except Failure as e:
        print(f"scenes.py: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("scenes.py: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
