#!/usr/bin/env python3
"""scripts/scenes.py's tests (CTest runs them).

Without arguments: a tiny manifest and a local mirror folder holding a small
zip, made in a temporary folder: check passes on a good folder and names the
file on a mismatch (exit 1); fetch from the mirror extracts and verifies the
kept files; fetch refuses an archive whose sha256 differs and leaves nothing
behind; fetch refuses a converted scene (exit 2) with its source; an unknown
scene, a missing or malformed manifest are bad input (exit 2), never a
traceback.

With --shared DIR: the project's scenes/manifest.json against DIR/scenes
(the shared scenes; the C++ tests' SSAOBENCH_SHARED_DIR): every folder
listed, every file listed and every sha256 right, and every project card's
"scenes:" model a kept file. Skipped (exit 77) when DIR/scenes is absent.

Run: /usr/bin/python3 tests/scripts/test_scenes_script.py [--shared DIR]"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "scenes.py")
SKIP = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def scenes_py(*args, env=None):
    result = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                            env=env)
    out = result.stdout + result.stderr
    if "Traceback" in out:
        fail(f"scenes.py {' '.join(args)} printed a traceback:\n{out}")
    return result.returncode, out


def expect(args, code, *fragments, env=None):
    got, out = scenes_py(*args, env=env)
    if got != code:
        fail(f"scenes.py {' '.join(args)} exited {got}, expected {code}:\n{out}")
    for f in fragments:
        if f not in out:
            fail(f"scenes.py {' '.join(args)}: no {f!r} in its output:\n{out}")
    return out


def sha(data):
    return hashlib.sha256(data).hexdigest()


def listing(folder):
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else []


def fake_manifest(tmp):
    """A manifest of three scenes, and a mirror folder holding toy.zip."""
    obj = b"v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n"
    mtl = b"newmtl grey\nKd 0.5 0.5 0.5\n"
    mirror = os.path.join(tmp, "mirror")
    os.mkdir(mirror)
    with zipfile.ZipFile(os.path.join(mirror, "toy.zip"), "w") as z:
        z.writestr("Toy Scene/toy.obj", obj)
        z.writestr("Toy Scene/toy.mtl", mtl)
        z.writestr("Toy Scene/unused.txt", b"left out\n")
        z.writestr("__MACOSX/Toy Scene/._toy.obj", b"resource fork\n")
    with open(os.path.join(mirror, "toy.zip"), "rb") as f:
        zip_sha = sha(f.read())
    with open(os.path.join(mirror, "wrong.zip"), "wb") as f:
        f.write(b"not the archive the manifest means")
    toy_files = [{"name": "toy.obj", "sha256": sha(obj), "member": "toy.obj"},
                 {"name": "toy.mtl", "sha256": sha(mtl), "member": "toy.mtl"}]
    manifest = {"format": 1, "scenes": [
        {"folder": "toy", "source": "https://example.invalid/toy.zip", "changes": "none",
         "licence": "CC0", "attribution": "test",
         "download": {"kind": "zip", "name": "toy.zip", "url": "https://example.invalid/toy.zip",
                      "sha256": zip_sha, "folder_inside": "unknown"},
         "files": toy_files},
        {"folder": "toy-inside", "source": "https://example.invalid/toy.zip", "changes": "none",
         "download": {"kind": "zip", "name": "toy.zip", "url": "https://example.invalid/toy.zip",
                      "sha256": None, "folder_inside": "Toy Scene"},
         "files": toy_files},
        {"folder": "wrong", "source": "https://example.invalid/wrong.zip", "changes": "none",
         "download": {"kind": "zip", "name": "wrong.zip",
                      "url": "https://example.invalid/wrong.zip", "sha256": zip_sha},
         "files": toy_files},
        {"folder": "converted", "source": "https://example.invalid/original.ply",
         "source_ref": "someone/repo@0123:original.ply", "changes": "conversion",
         "conversion": "PLY to glb by hand. No download reproduces these bytes.",
         "files": [{"name": "model.glb", "sha256": "0" * 64}]},
    ]}
    path = os.path.join(tmp, "manifest.json")
    with open(path, "w") as f:
        json.dump(manifest, f)
    return path, mirror, obj, mtl


def test_fake(tmp):
    manifest, mirror, obj, mtl = fake_manifest(tmp)
    root = os.path.join(tmp, "root")
    os.mkdir(root)
    m = ["--manifest", manifest, "--root", root]

    # Nothing present: every scene absent, not an error unless named.
    expect(["check", *m], 0, "toy: absent")
    expect(["check", *m, "toy"], 1, "toy: absent")

    # fetch from the mirror: only the kept files, each verified, nothing else left.
    out = expect(["fetch", *m, "--mirror", mirror, "toy"], 0, "2 files put into")
    if listing(os.path.join(root, "toy")) != ["toy.mtl", "toy.obj"]:
        fail(f"fetch left {listing(os.path.join(root, 'toy'))} in toy/:\n{out}")
    with open(os.path.join(root, "toy", "toy.obj"), "rb") as f:
        if f.read() != obj:
            fail("fetch wrote other bytes than the archive's toy.obj")
    if listing(root) != ["toy"]:
        fail(f"fetch left {listing(root)} in the root (a temporary folder?)")
    expect(["check", *m, "toy"], 0, "toy: ok (2 files)")
    expect(["check", *m], 0, "toy: ok", "toy-inside: absent")
    expect(["fetch", *m, "--mirror", mirror, "toy"], 0, "already present")
    # A known folder inside the zip, no archive sha256 (each file's checked),
    # and the mirror as a file:// URL.
    expect(["fetch", *m, "--mirror", "file://" + mirror, "toy-inside"], 0, "2 files put into",
           "checking each kept file's")
    expect(["check", *m, "toy-inside"], 0, "toy-inside: ok")

    # A changed file: check names it with both hashes; fetch leaves it, and says so.
    path = os.path.join(root, "toy", "toy.mtl")
    with open(path, "wb") as f:
        f.write(b"changed\n")
    expect(["check", *m, "toy"], 1, "MISMATCH toy.mtl", "expected " + sha(mtl),
           "actual " + sha(b"changed\n"))
    expect(["check", *m], 1, "MISMATCH toy.mtl")
    expect(["fetch", *m, "--mirror", mirror, "toy"], 1, "toy.mtl differs", "as it is")
    with open(path, "rb") as f:
        if f.read() != b"changed\n":
            fail("fetch overwrote a file that differs without --replace")
    expect(["fetch", *m, "--mirror", mirror, "--replace", "toy"], 0, "replacing toy.mtl")
    expect(["check", *m, "toy"], 0, "toy: ok")
    os.remove(path)
    expect(["check", *m, "toy"], 1, "toy: missing files: toy.mtl")
    expect(["fetch", *m, "--mirror", mirror, "toy"], 0, "1 file put into")

    # An archive whose sha256 differs: refused, nothing left behind.
    before = listing(root)
    expect(["fetch", *m, "--mirror", mirror, "wrong"], 1, "wrong.zip", "has sha256",
           "expected", "refused")
    if listing(root) != before:
        fail(f"a refused archive left {sorted(set(listing(root)) - set(before))} behind")
    fresh = os.path.join(tmp, "fresh-root")
    expect(["fetch", "--manifest", manifest, "--root", fresh, "--mirror", mirror, "wrong"], 1,
           "refused")
    if os.path.exists(fresh):
        fail("a refused archive left the new root behind")
    # A mirror without the file: a download failure, nothing left behind.
    expect(["fetch", "--manifest", manifest, "--root", fresh, "--mirror", root, "toy"], 1,
           "toy.zip")
    if os.path.exists(fresh):
        fail("a failed download left the new root behind")

    # A converted scene: refused with its source, before any download.
    expect(["fetch", *m, "--mirror", mirror, "converted"], 2, "converted: refused",
           "https://example.invalid/original.ply", "PLY to glb by hand")
    expect(["fetch", *m, "--mirror", mirror, "toy-inside", "converted"], 2, "refused")
    if os.path.exists(os.path.join(root, "converted")):
        fail("a refused scene got a folder")

    # Bad input: exit 2, a message naming the value, file or field.
    expect(["check", *m, "nothing"], 2, "unknown scene 'nothing'", "toy, toy-inside")
    expect(["fetch", *m, "nothing"], 2, "unknown scene 'nothing'")
    expect(["check", "--manifest", os.path.join(tmp, "absent.json"), "--root", root], 2,
           "absent.json", "cannot read")
    bad = os.path.join(tmp, "bad.json")
    with open(bad, "w") as f:
        f.write('{"scenes": [')
    expect(["check", "--manifest", bad, "--root", root], 2, "bad.json", "not valid JSON", "line 1")
    with open(bad, "w") as f:
        json.dump({"scenes": [{"folder": "x", "source": "s", "changes": "none",
                               "download": {"kind": "zip", "name": "x.zip", "url": "u",
                                            "sha256": None},
                               "files": [{"name": "a", "sha256": "xyz"}]}]}, f)
    expect(["check", "--manifest", bad, "--root", root], 2, "bad.json",
           "scenes[0].files[0].sha256", "'xyz'")
    with open(bad, "w") as f:
        json.dump({"scenes": [{"folder": "../up", "source": "s", "changes": "none",
                               "files": []}]}, f)
    expect(["check", "--manifest", bad, "--root", root], 2, "scenes[0].folder", "'../up'")
    expect(["check", *m[:2], "--root", os.path.join(tmp, "no-such-root")], 2, "--root",
           "no such folder")
    env = dict(os.environ, SSAOBENCH_SCENES=root)
    expect(["check", "--manifest", manifest, "toy"], 0, "toy: ok", "$SSAOBENCH_SCENES", env=env)
    expect(["fetch", *m, "--mirror", os.path.join(tmp, "no-such-mirror"), "toy"], 2, "--mirror")
    for command in ("check", "fetch", "list"):
        expect([command, "--help"], 0, "usage:")
    expect(["list", "--manifest", manifest], 0, "toy", "converted")


def test_shared(shared):
    scenes = os.path.join(shared, "scenes")
    if not os.path.isdir(scenes):
        print(f"SKIP: the shared scenes are not present: {scenes}")
        sys.exit(SKIP)
    manifest_path = os.path.join(ROOT, "scenes", "manifest.json")
    out = expect(["check", "--root", scenes], 0)
    with open(manifest_path) as f:
        manifest = json.load(f)
    listed = {s["folder"]: s for s in manifest["scenes"]}
    folders = sorted(d for d in os.listdir(scenes) if os.path.isdir(os.path.join(scenes, d)))
    if sorted(listed) != folders:
        fail(f"the manifest lists {sorted(listed)}, {scenes} holds {folders}")
    for folder, s in listed.items():
        if f"{folder}: ok" not in out:
            fail(f"{folder} is not ok:\n{out}")
        kept = sorted(f["name"] for f in s["files"])
        if kept != listing(os.path.join(scenes, folder)):
            fail(f"{folder}: the manifest keeps {kept}, the folder holds "
                 f"{listing(os.path.join(scenes, folder))}")
    cards = os.path.join(ROOT, "scenes", "cards")
    for name in sorted(os.listdir(cards)):
        with open(os.path.join(cards, name)) as f:
            model = json.load(f).get("model", "")
        if not model.startswith("scenes:"):
            fail(f"scenes/cards/{name}: model {model!r} is not a scenes: path")
        folder, _, file = model[len("scenes:"):].partition("/")
        if folder not in listed or file not in [f["name"] for f in listed[folder]["files"]]:
            fail(f"scenes/cards/{name}: {model} is not a kept file of the manifest")
    print(out)


def main():
    if sys.argv[1:2] == ["--shared"] and len(sys.argv) == 3:
        test_shared(sys.argv[2])
    elif len(sys.argv) == 1:
        with tempfile.TemporaryDirectory() as tmp:
            test_fake(tmp)
    else:
        print(__doc__)
        sys.exit(2)
    print("PASS")


if __name__ == "__main__":
    main()
