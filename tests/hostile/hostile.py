#!/usr/bin/env python3
"""Hostile corpus for Scaffold's loaders and savers (make hostile; docs/reliability.md).

Runs the real binary on special files, pathological shapes, a full disk (a 1 MiB tmpfs; needs
root) and saves killed with SIGKILL, and checks the promise: every bad input or unwritable
output exits 2 with a message, nothing hangs (each run has a timeout) or crashes (no signal,
no exit 1), and no file is lost or replaced (each protected file is hashed before and after).
Prints one line per case and a summary; writes the results as JSON (--json).
"""
import argparse
import hashlib
import json
import os
import random
import shutil
import signal
import stat
import subprocess
import sys
import time

BIN = None
WORK = None
RESULTS = []
BASELINE_MB = 0.0  # peak RSS of `scaffold --help`: the binary's own libraries


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run(args, timeout=60, stdin=None, env=None):
    """Runs BIN with args; returns (code, stderr, seconds, peak RSS in kB); code None on a hang.

    The peak RSS comes from GNU time, whose child is forked from a small process: a child of
    this (large) Python process would inherit its high-water mark across exec."""
    e = dict(os.environ)
    e.pop("DISPLAY", None)
    e.pop("WAYLAND_DISPLAY", None)
    if env:
        e.update(env)
    rss_file = os.path.join(WORK, ".rss")
    t0 = time.monotonic()
    p = subprocess.Popen(["/usr/bin/time", "-q", "-f", "%M", "-o", rss_file, BIN] + args,
                         stdin=stdin if stdin is not None else subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=e, start_new_session=True)
    try:
        _, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, "", timeout, 0
    secs = time.monotonic() - t0
    code = p.returncode
    try:
        with open(rss_file) as f:
            lines = f.read().split()
        rss = int(lines[-1])
        if any("signal" in x for x in lines):
            code = -int(lines[lines.index("signal") + 1]) if "signal" in lines else code
    except (OSError, ValueError, IndexError):
        rss = 0
    if code is not None and code > 128 and code - 128 < 65:
        code = -(code - 128)  # GNU time exits 128 + N for a command killed by signal N
    return code, err.decode(errors="replace"), secs, rss


def record(group, name, ok, detail, **extra):
    RESULTS.append(dict(group=group, name=name, ok=ok, detail=detail, **extra))
    print(f"{'ok  ' if ok else 'FAIL'} {group:10s} {name}: {detail}", flush=True)


def expect(group, name, args, code=2, words=None, protect=(), timeout=60, stdin=None, check=None, size=None):
    """One case: the exit code, the message, the protected files unchanged, no hang or crash.
    With `size` (the input's bytes), memory beyond the binary's own must stay within
    4 x size + 100 MB."""
    before = {p: (sha(p) if os.path.isfile(p) else os.lstat(p).st_mode) for p in protect}
    got, err, secs, rss = run(args, timeout, stdin)
    problems = []
    if got is None:
        problems.append("HANG")
    elif got < 0:
        problems.append(f"CRASH (signal {-got})")
    elif got != code:
        problems.append(f"exit {got}, expected {code}")
    if words and got is not None and words not in err:
        problems.append(f"message lacks {words!r}: {err.strip()[:200]!r}")
    for p, b in before.items():
        now = sha(p) if os.path.isfile(p) else (os.lstat(p).st_mode if os.path.lexists(p) else None)
        if now != b:
            problems.append(f"LOST OR REPLACED {p}")
    if check and not problems:
        c = check()
        if c:
            problems.append(c)
    extra = {}
    if size is not None:
        above = rss / 1024 - BASELINE_MB
        bound = 4 * size / 2**20 + 100
        extra = dict(input_mb=round(size / 2**20, 1), above_baseline_mb=round(above, 1), memory_bound_mb=round(bound, 1))
        if above > bound:
            problems.append(f"MEMORY {above:.0f} MB above the binary's own, bound {bound:.0f} MB")
    detail = "; ".join(problems) or f"exit {got} in {secs:.2f} s, {rss / 1024:.0f} MB" + (
        f" ({extra['above_baseline_mb']:.0f} MB above the binary's own; bound {extra['memory_bound_mb']:.0f}"
        f"{', the whole peak above it too' if extra and rss / 1024 > extra['memory_bound_mb'] else ''})" if extra else "")
    record(group, name, not problems, detail, seconds=round(secs, 3), peak_mb=round(rss / 1024, 1), hang=got is None,
           crash=got is not None and got < 0, lost=any("LOST" in p for p in problems), **extra)


def w(path, text, mode="w"):
    with open(path, mode) as f:
        f.write(text)
    return path


def leftovers(folder, keep):
    """Every entry of `folder` but those named in `keep`: hidden temporaries, and also
    visible ones such as a video encoder's "X.mp4.part.mp4"."""
    return sorted(n for n in os.listdir(folder) if n not in keep)


# ---- inputs ---------------------------------------------------------------------------

def special_paths():
    d = os.path.join(WORK, "special")
    os.makedirs(d, exist_ok=True)
    fifo = os.path.join(d, "fifo.json")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    link = os.path.join(d, "link-to-fifo.json")
    if not os.path.lexists(link):
        os.symlink(fifo, link)
    dangling = os.path.join(d, "dangling.json")
    if not os.path.lexists(dangling):
        os.symlink(os.path.join(d, "nowhere.json"), dangling)
    return {"FIFO": fifo, "link to a FIFO": link, "dangling link": dangling, "/dev/zero": "/dev/zero",
            "/dev/null": "/dev/null", "folder": d, "/proc/self/mem": "/proc/self/mem"}


def inputs(session, track, csv):
    for what, p in special_paths().items():
        expect("input", f"session is {what}", ["inspect", p], timeout=10)
        expect("input", f"track is {what}", ["evaluate", session, "--track", p, "--runs", "1"], timeout=10)
        expect("input", f"dataset is {what}", ["import", "--dataset", f"left={p}", "--out",
                                                os.path.join(WORK, "never.json")], timeout=10)
        expect("input", f"render session is {what}", ["render", p, "--out", os.path.join(WORK, "never.png")], timeout=10)
        expect("input", f"workstation session is {what}", [p], timeout=10)  # no display: says so, exits 2
    raw = os.path.join(os.fsencode(WORK), b"caf\xe9.csv")
    shutil.copy(csv, raw)
    expect("input", "non-UTF-8 dataset name", ["import", "--dataset", "left=" + os.fsdecode(raw), "--out",
                                               os.path.join(WORK, "latin1.json")], code=0)
    expect("input", "workstation without a display", [session], words="needs a display", timeout=10)


# ---- pathological shapes --------------------------------------------------------------

def shapes(session, track, csv):
    d = os.path.join(WORK, "shapes")
    os.makedirs(d, exist_ok=True)
    base = json.load(open(session))
    head = '{"format":"scaffold-track","version":1,"width":1.5,"robot_radius":0.3,"start":{"x":0,"y":0,"heading_deg":0},"segments":['
    seg = '{"type":"straight","length":1.0}'
    big = w(os.path.join(d, "track_1e6.json"), head + ",".join([seg] * 1_000_000) + "]}")
    empty = w(os.path.join(d, "track_1e6_empty.json"), head + ",".join(["{}"] * 1_000_000) + "]}")
    for f, label in ((big, "1e6 real segments"), (empty, "1e6 {} segments")):
        mb = os.path.getsize(f) / 1e6
        expect("shape", f"track of {label} ({mb:.0f} MB)", ["import", "--track", f, "--dataset", f"left={csv}", "--out",
                                                            os.path.join(d, "x.json")], words="more than the limit of 10000",
               size=os.path.getsize(f))
    # Sessions with a million small objects in each bulk place.
    text = json.dumps(base, separators=(",", ":"))
    for where, inner, words in (("history", "{}", 'missing required field "id"'),
                                ("points", "[0,0,0,0,0,0,0,0,0,-1,-1,0]", "more than the limit of 200000 points")):
        key = f'"{where}":['
        s = text.replace(key, key + ",".join([inner] * 1_000_000) + ",", 1)
        f = w(os.path.join(d, f"session_1e6_{where}.json"), s)
        expect("shape", f"session with 1e6 objects in {where} ({os.path.getsize(f) / 1e6:.0f} MB)",
               ["inspect", f], code=2, words=words, size=os.path.getsize(f))
    # 10^7 points (293 MB): beyond the file size limit, refused before any read.
    f = os.path.join(d, "session_1e7_points.json")
    with open(f, "w") as o:
        i = text.index('"points":[') + len('"points":[')
        o.write(text[:i])
        row = "[0,0,0,0,0,0,0,0,0,-1,-1,0],"
        chunk = row * 100_000
        for _ in range(100):
            o.write(chunk)
        o.write(text[i:])
    expect("shape", f"session of 1e7 points ({os.path.getsize(f) / 1e6:.0f} MB)", ["inspect", f],
           words="larger than the limit of 256 MiB", size=os.path.getsize(f))
    os.remove(f)
    # Other shapes.
    cases = {
        "nesting 100000 deep": "[" * 100_000 + "]" * 100_000,
        "a 30 MB string": '{"format":"' + "x" * 30_000_000 + '"}',
        "a number of 1e6 digits": '{"version":' + "9" * 1_000_000 + "}",
        "number overflow": '{"version":1e99999}',
        "duplicate keys": text.replace('"phase":', '"phase":1,"phase":', 1),
        "NUL in a string": text.replace('"left"', '"le\\u0000ft"', 1),
        "invalid UTF-8": text[:100] + "\xff" + text[100:],
        "version 2000000000": text.replace('"version":1', '"version":2000000000'),
        "truncated": text[: len(text) // 2],
        "empty": "",
        "a BOM then the session": "\ufeff" + text,
    }
    for name, body in cases.items():
        f = os.path.join(d, "case.json")
        with open(f, "wb") as o:
            o.write(body.encode("utf-8", "surrogateescape") if "\xff" not in body else body.encode("latin-1", "replace"))
        expect("shape", name, ["inspect", f], code=0 if name == "a BOM then the session" else 2, size=os.path.getsize(f))
    # CSV shapes.
    header = "v,omega,a,b,c,d,target_v,target_omega\n"
    csvs = {
        "150000 identical rows": (header + "0.5,0.1,0.01,0.2,-0.3,-0.75,0.5,0.1\n" * 150_000, 0),
        "a 100 MB line": ("1" * 100_000_000, 2),
        "1e160": (header + "1,1e160,0,0,0,0,0,0\n", 2),
        "1e400": (header + "1,1e400,0,0,0,0,0,0\n", 2),
        "NUL byte": (header + "1,2,3\x004,5,6,7,8\n", 2),
        "BOM": ("\ufeff" + header + "1,2,3,4,5,6,7,8\n", 0),
        "200001 rows": (header + "0,0,0,0,0,0,0,0\n" * 200_001, 2),
    }
    for name, (body, code) in csvs.items():
        f = w(os.path.join(d, "case.csv"), body)
        expect("shape", f"CSV {name}", ["import", "--dataset", f"left={f}", "--out", os.path.join(d, "c.json")], code=code,
               timeout=120, size=os.path.getsize(f))
    # Accepted sessions at the size limits, made by import from random rows: 130,000 points
    # (a 34 MB session) and 200,000 (the limit of points): opened within 10 s.
    rng = random.Random(3)
    for n in (130_000, 200_000):
        rows = "".join(",".join(f"{rng.gauss(0, 1):.17g}" for _ in range(8)) + "\n" for _ in range(n))
        f = w(os.path.join(d, f"random{n}.csv"), header + rows)
        out = os.path.join(d, f"random{n}.json")
        expect("shape", f"import of {n} random rows", ["import", "--dataset", f"left={f}", "--out", out], code=0,
               timeout=120, size=os.path.getsize(f))
        expect("shape", f"inspect of {n} random points ({os.path.getsize(out) / 1e6:.0f} MB)", ["inspect", out], code=0,
               timeout=120, size=os.path.getsize(out))
    # Every tuning setting at its limit (448 candidates, 100 folds, 1000 held-out points,
    # k_select 16), 16 primitives, 199,000 random points, no bandwidths: everything is tuned on
    # opening, within the update's work budget, and said so.
    s = json.load(open(session))
    s["history"] = [dict(h, feedback=[]) for h in s["history"][:1]]
    s["settings"].update(cv_folds=100, tune_max_points=1000, k_select=16, tune_max_train_points=20000,
                         tune_global_grid=[10 ** (-3 + 6 * i / 27) for i in range(28)],
                         tune_dim_factors=[4.0, 2.0, 1.4142135623730951], tune_sweeps=10)
    prims = [f"p{i}" for i in range(16)]
    s["primitives"] = prims
    def point():  # z, a, then a demonstration's origin
        return ([rng.uniform(0, 3.5), rng.uniform(-5, 5)] + [rng.uniform(-1, 1) for _ in range(4)] +
                [rng.uniform(0, 3.5), rng.uniform(-5, 5), 0, -1, -1, 1])
    s["datasets"] = [dict(name=n, points=[point() for _ in range(199_000 // 32)]) for n in prims + [p + ".feedback" for p in prims]]
    s.pop("selection_bandwidth", None)
    f = w(os.path.join(d, "tuning_limits.json"), json.dumps(s))
    expect("shape", "inspect at every tuning limit, 199,000 points, no bandwidths", ["inspect", f], code=0,
           words="tuning stopped at its work budget", timeout=30, size=os.path.getsize(f))
    expect("shape", "predict 1e154", ["predict", session], stdin=open(w(os.path.join(d, "q.csv"), "1e154,0,0,0,0,0\n")),
           words="stdin:1: column 1")


# ---- outputs --------------------------------------------------------------------------

def outputs(session, csv):
    d = os.path.join(WORK, "outputs")
    os.makedirs(d, exist_ok=True)
    sp = special_paths()
    good = w(os.path.join(d, "good.csv"), "keep me\n")
    os.chmod(good, 0o600)
    link_good = os.path.join(d, "link-to-good.csv")
    if not os.path.lexists(link_good):
        os.symlink(good, link_good)
    writers = {
        "export": lambda out: ["export", session, "--dataset", "left", "--out", out],
        "export robomimic": lambda out: ["export", session, "--format", "robomimic", "--out", out],
        "import": lambda out: ["import", "--dataset", f"left={csv}", "--out", out],
        "render": lambda out: ["render", session, "--out", out, "--size", "320x240"],
        "screenshot": lambda out: ["screenshot", session, "--out", out, "--size", "640x400"],
        "video": lambda out: ["video", session, "--out", out, "--size", "160x120"],
    }
    # The video writer needs a name ending in .mp4 or .avi: its own special files.
    vfifo = os.path.join(d, "pipe.mp4")
    if not os.path.exists(vfifo):
        os.mkfifo(vfifo)
    vlink = os.path.join(d, "link-to-pipe.mp4")
    if not os.path.lexists(vlink):
        os.symlink(vfifo, vlink)
    vdir = os.path.join(d, "folder.mp4")
    os.makedirs(vdir, exist_ok=True)
    vdev = os.path.join(d, "null.mp4")
    if not os.path.exists(vdev):
        os.mknod(vdev, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a second /dev/null
    video_special = {"FIFO": vfifo, "link to a FIFO": vlink, "/dev/null": vdev, "folder": vdir}
    for wname, cmd in writers.items():
        for what in ("FIFO", "link to a FIFO", "/dev/null", "folder"):
            p = video_special[what] if wname == "video" else sp[what]
            expect("output", f"{wname} --out {what}", cmd(p), protect=[p] if what != "folder" else [])
        if wname != "video":
            expect("output", f"{wname} --out /dev/full", cmd("/dev/full"), protect=["/dev/full"])
        expect("output", f"{wname} into a missing folder", cmd(os.path.join(d, "missing", "x.mp4")))
    expect("output", "export through a link (written through, mode kept)", writers["export"](link_good), code=0,
           check=lambda: None if os.path.islink(link_good) and stat.S_IMODE(os.stat(good).st_mode) == 0o600
           else "link replaced or mode changed")
    long = os.path.join(d, "n" * 250 + ".csv")
    expect("output", "a 255-byte output name", writers["export"](long), code=0)
    expect("output", "reproduce --out a file", ["reproduce", "--quick", "--out", good], protect=[good])
    expect("output", "reproduce --out a FIFO", ["reproduce", "--quick", "--out", sp["FIFO"]], protect=[sp["FIFO"]])
    foreign = os.path.join(d, "foreign")
    os.makedirs(foreign, exist_ok=True)
    w(os.path.join(foreign, "notes.txt"), "mine")
    expect("output", "reproduce into a folder of other files", ["reproduce", "--quick", "--out", foreign],
           protect=[os.path.join(foreign, "notes.txt")], words="which this output does not write")


# ---- a full disk ----------------------------------------------------------------------

def fill(mnt):
    """Fills the file system at mnt with a file `filler` until a write fails; returns its path."""
    filler = os.path.join(mnt, "filler")
    fd = os.open(filler, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
    try:
        while os.write(fd, b"\0" * 4096) > 0:
            pass
    except OSError:
        pass
    os.close(fd)
    return filler


def full_disk(session, csv):
    mnt = os.path.join(WORK, "full")
    os.makedirs(mnt, exist_ok=True)
    if os.geteuid() != 0 or subprocess.call(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", mnt]) != 0:
        record("full disk", "all", True, "skipped (needs root to mount a tmpfs)")
        return
    try:
        targets = {
            "session (import)": (["import", "--dataset", f"left={csv}", "--out"], "s.json"),
            "CSV (export)": (["export", session, "--dataset", "left", "--out"], "d.csv"),
            "HDF5 (export robomimic)": (["export", session, "--format", "robomimic", "--out"], "d.hdf5"),
            "PNG (render)": (["render", session, "--size", "2000x2000", "--out"], "r.png"),
            "PNG (screenshot)": (["screenshot", session, "--size", "2000x1500", "--out"], "w.png"),
            "video": (["video", session, "--size", "640x480", "--out"], "v.mp4"),
            "report folder (reproduce)": (["reproduce", "--quick", "--out"], "rep"),
        }
        for name, (cmd, fname) in targets.items():
            p = os.path.join(mnt, fname)
            protect = []
            if fname != "rep":
                w(p, "the old file, which must stay\n")
                protect = [p]
            # Fill the disk but for 100 KiB.
            filler = fill(mnt)
            os.truncate(filler, max(0, os.path.getsize(filler) - 100 * 1024))
            keep = {"filler", fname} if fname != "rep" else {"filler"}
            # A report folder's message names the file in the folder asked for, not in the hidden
            # staging folder it was being written into.
            expect("full disk", name, cmd + [p], protect=protect, timeout=300, words=p + "/" if fname == "rep" else None,
                   check=lambda: "left behind: " + str(leftovers(mnt, keep)) if leftovers(mnt, keep) else None)
            os.remove(filler)
            if os.path.isfile(p):
                os.remove(p)
        # No space at all: the video encoder cannot even open its file; the message names the
        # system's reason.
        p = os.path.join(mnt, "v.mp4")
        w(p, "the old file, which must stay\n")
        filler = fill(mnt)
        expect("full disk", "video, no space at all", targets["video"][0] + [p], protect=[p], timeout=120,
               words="No space left on device",
               check=lambda: "left behind: " + str(leftovers(mnt, {"filler", "v.mp4"})) if leftovers(mnt, {"filler", "v.mp4"}) else None)
        os.remove(filler)
        os.remove(p)
    finally:
        subprocess.call(["umount", mnt])


# ---- kill -9 during saves -------------------------------------------------------------

def killed(session, csv, rounds):
    d = os.path.join(WORK, "killed")
    os.makedirs(d, exist_ok=True)
    rng = random.Random(14)
    savers = {
        "session (import)": (["import", "--dataset", f"left={csv}", "--out"], "s.json"),
        "CSV (export)": (["export", session, "--dataset", "left", "--out"], "d.csv"),
        "PNG (render)": (["render", session, "--size", "1600x1200", "--out"], "r.png"),
        "PNG (screenshot)": (["screenshot", session, "--out"], "w.png"),
        "video": (["video", session, "--size", "320x240", "--out"], "v.mp4"),
        "report folder (reproduce)": (["reproduce", "--quick", "--out"], "rep"),
    }
    e = dict(os.environ)
    e.pop("DISPLAY", None)
    for name, (cmd, fname) in savers.items():
        p = os.path.join(d, fname)
        # The old output, and the new one as an uninterrupted run writes it.
        t0 = time.monotonic()
        code, err, secs, _ = run(cmd + [p], timeout=600)
        if code != 0:
            record("kill -9", name, False, f"reference run failed: {err.strip()[:200]}")
            continue
        full = time.monotonic() - t0

        def digest(x):
            if os.path.isdir(x):
                return {n: sha(os.path.join(x, n)) for n in sorted(os.listdir(x))}
            return sha(x)
        ref = digest(p)
        bad = []
        n = rounds if fname != "rep" else max(2, rounds // 5)
        for i in range(n):
            before = digest(p)
            proc = subprocess.Popen([BIN] + cmd + [p], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=e)
            # Kill at a random moment, weighted towards the end where the writing happens.
            time.sleep(full * (1 - rng.random() ** 2) if fname != "rep" else max(0.0, full - rng.uniform(0, 4)))
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            if not os.path.exists(p):
                bad.append(f"round {i}: output absent")
                continue
            now = digest(p)
            if now != before and now != ref:
                bad.append(f"round {i}: output is neither the old nor a complete new one")
        # The next uninterrupted save removes what killed ones left.
        run(cmd + [p], timeout=600)
        left = leftovers(d, {f for _, f in savers.values()})
        if left:
            bad.append(f"temporaries left after the next save: {left}")
        record("kill -9", f"{name}, {n} kills", not bad, "; ".join(bad) or "output always whole; no temporaries left",
               lost=bool(bad))


def main():
    global BIN, WORK
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--json")
    a = ap.parse_args()
    BIN, WORK = os.path.abspath(a.binary), os.path.abspath(a.work)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    track = os.path.join(src, "resources", "tracks", "paper.json")
    global BASELINE_MB
    BASELINE_MB = run(["--help"])[3] / 1024
    print(f"the binary's own peak RSS (scaffold --help): {BASELINE_MB:.0f} MB", flush=True)
    # A session with runs (for render, video, screenshot): the quick reproduction's.
    print("making a session with the quick reproduction ...", flush=True)
    code, err, _, _ = run(["reproduce", "--quick", "--out", os.path.join(WORK, "quick")], timeout=900)
    if code != 0:
        sys.exit("the quick reproduction failed: " + err)
    session = os.path.join(WORK, "quick", "session.json")
    csv = os.path.join(WORK, "left.csv")
    run(["export", session, "--dataset", "left", "--out", csv])
    inputs(session, track, csv)
    shapes(session, track, csv)
    outputs(session, csv)
    full_disk(session, csv)
    killed(session, csv, a.rounds)
    n = len(RESULTS)
    summary = dict(cases=n, passed=sum(r["ok"] for r in RESULTS), hangs=sum(r.get("hang", False) for r in RESULTS),
                   crashes=sum(r.get("crash", False) for r in RESULTS), lost=sum(r.get("lost", False) for r in RESULTS),
                   over_memory=sum("MEMORY" in r["detail"] for r in RESULTS), baseline_mb=round(BASELINE_MB, 1),
                   load_average=os.getloadavg()[0])
    print(json.dumps(summary))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(dict(summary=summary, results=RESULTS), f, indent=1)
    sys.exit(0 if summary["passed"] == n else 1)


if __name__ == "__main__":
    main()
