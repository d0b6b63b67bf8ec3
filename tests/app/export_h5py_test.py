#!/usr/bin/env python3
"""Reads `scaffold export --format robomimic` and `--format csv-runs` back (h5py, csv) and
checks them against the session's JSON: shapes, attributes and values.

Usage: export_h5py_test.py SCAFFOLD_BINARY WORK_DIR

The session is a small one made by `scaffold example`; one practice run is then edited so
that the file also holds what the example lacks: two overlapping feedback items (an advice
operator, then credit) and steps a teacher took over (action_mode 1).
"""
import csv
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

FAILURES = []
CHECKS = [0]


def expect(cond, what):
    CHECKS[0] += 1
    if not cond:
        FAILURES.append(what)
        print("FAIL:", what)


def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("command failed (%d): %s\n%s" % (r.returncode, " ".join(args), r.stderr))
    return r


def step_feedback(run_rec, settings):
    """Per step: (operator, credit, corrected action or None when it must come from the datasets).
    Computed from the feedback list as docs/export.md says: robot steps only, the later item wins."""
    n = len(run_rec["trace"]["x"])
    a = run_rec["trace"]["a"]
    mode = run_rec["trace"]["mode"]
    out = [(-1, 0, list(a[i])) for i in range(n)]
    lim = settings["limits"]
    for f in run_rec["feedback"]:
        for i in range(f["first"], f["last"] + 1):
            if mode[i] != 0:
                continue
            if f["credit"]:
                out[i] = (-1, 1, list(a[i]))
            elif f["op"] == 0:  # static rotational: omega -+ static_rot, clamped
                sign = -1.0 if f["param"] == 0 else 1.0
                w = min(max(a[i][1] + sign * settings["operators"]["static_rot"], lim["omega_min"]), lim["omega_max"])
                out[i] = (0, 0, [a[i][0], w])
            else:
                out[i] = (f["op"], 0, None)
    return out


def check_session(binary, work, example_args, has_left_out):
    """Makes a session with `scaffold example EXAMPLE_ARGS`, edits it, exports and checks it."""
    os.makedirs(work)
    made = os.path.join(work, "example.json")
    run([binary, "example"] + example_args + ["--out", made])
    with open(made) as f:
        s = json.load(f)

    # The edit: the latest practice run with a full trace gets an operator item on steps 2-10,
    # credit on 6-14 (overlapping: credit wins on 6-10) and teacher-driven steps 12 and 13.
    edited = [r for r in s["history"] if r["kind"] == "practice" and r["full_trace"]][-1]
    n_ds = len(s["datasets"])
    edited["feedback"] = [
        {"first": 2, "last": 10, "credit": False, "op": 0, "param": 0, "added": [0] * n_ds},
        {"first": 6, "last": 14, "credit": True, "op": -1, "param": -1, "added": [0] * n_ds},
    ]
    edited["trace"]["mode"][12] = 1
    edited["trace"]["mode"][13] = 1
    # A demonstration that reached its end made a stretch's demonstration (of the edited run,
    # from step 3), as a take-over or the baseline's answer is: it did not reach the finish line.
    # (The session with left-out runs keeps no demonstration's full trace.)
    stretch = next((r for r in s["history"] if r["kind"] == "demo" and r["full_trace"] and r["outcome"] == "success"),
                   None)
    expect((stretch is None) == has_left_out, "a demonstration with its full trace to make a stretch's")
    if stretch:
        stretch["stretch"] = {"run": edited["id"], "step": 3}
    session = os.path.join(work, "s.json")
    with open(session, "w") as f:
        json.dump(s, f)

    h5 = os.path.join(work, "s.hdf5")
    run([binary, "export", session, "--format", "robomimic", "--out", h5])
    runs_csv = os.path.join(work, "runs.csv")
    run([binary, "export", session, "--format", "csv-runs", "--out", runs_csv])

    full = [r for r in s["history"] if r["full_trace"]]
    left_out = [r["id"] for r in s["history"] if not r["full_trace"]]
    settings = s["settings"]
    expect(len(full) >= 3 and (len(left_out) >= 1) == has_left_out, "the session's full-trace and left-out runs")
    if has_left_out:  # the teacher's own operator items, checked against the learner's points below
        expect(any(op >= 0 for r in full if r is not edited for op in step_ops(r)), "the example has operators")
    else:
        expect(any(r["kind"] == "demo" for r in full), "the session has demonstrations with full traces")

    with h5py.File(h5, "r") as f:
        data = f["data"]
        expect(list(data.attrs["runs_without_full_trace"]) == left_out, "runs_without_full_trace lists the left-out runs")
        expect(data.attrs["scaffold_format"] == "scaffold-robomimic" and int(data.attrs["scaffold_format_version"]) == 2,
               "the format and its version")
        expect(int(data.attrs["total"]) == sum(len(r["trace"]["x"]) for r in full), "total is the sum of the steps")
        env_args = json.loads(data.attrs["env_args"])
        kw = env_args["env_kwargs"]
        expect(env_args["env_name"] == "scaffold", "env_name")
        expect(kw["track"] == s["track"] and kw["learner"] == settings, "env_args holds the track and settings")
        expect(kw["camera"]["width"] == 320 and kw["camera"]["fov_deg"] == 130, "env_args holds the camera")
        expect(sorted(data.keys(), key=lambda k: int(k[5:])) == ["demo_%d" % k for k in range(len(full))],
               "one demo per full-trace run")

        by_course, demos, stretches, practice = {}, [], [], []
        for k, r in enumerate(full):
            key = "demo_%d" % k
            g = data[key]
            tr = r["trace"]
            n = len(tr["x"])
            course = r["region"] or "full"
            by_course.setdefault(course, []).append(key)
            (practice if r["kind"] != "demo" else stretches if "stretch" in r else demos).append(key)
            st = r.get("stretch", {"run": -1, "step": -1})
            expect(int(g.attrs["stretch_run"]) == st["run"] and int(g.attrs["stretch_step"]) == st["step"],
                   key + " stretch_run and stretch_step")
            expect(int(g.attrs["num_samples"]) == n, key + " num_samples")
            expect(int(g.attrs["run_id"]) == r["id"] and g.attrs["kind"] == r["kind"], key + " run id and kind")
            expect(g.attrs["course"] == course and g.attrs["policy"] == r["policy"], key + " course and policy")
            expect(g.attrs["outcome"] == r["outcome"] and int(g.attrs["seed"]) == r["seed"], key + " outcome and seed")
            expect(g["actions"].shape == (n, 2) and g["actions"].dtype == np.float64, key + " actions shape")
            expect(np.array_equal(g["actions"][()], np.array(tr["a"])), key + " actions equal the trace's a")
            expect(np.array_equal(g["obs/features"][()], np.array(tr["z"])), key + " obs/features equal z")
            pose = np.column_stack([tr["x"], tr["y"], tr["theta"]])
            expect(np.array_equal(g["obs/pose"][()], pose), key + " obs/pose equals x, y, theta")
            expect(int(g["obs/pose"].attrs["analysis_only"]) == 1, key + " obs/pose marked analysis only")
            rewards = np.zeros(n)
            rewards[-1] = 1.0 if r["outcome"] == "success" and "stretch" not in r else 0.0
            dones = np.zeros(n, dtype=np.int64)
            dones[-1] = 1
            expect(np.array_equal(g["rewards"][()], rewards), key + " rewards")
            expect(np.array_equal(g["dones"][()], dones), key + " dones")
            expect(np.array_equal(g["action_mode"][()], np.array(tr["mode"])), key + " action_mode equals mode")

            fb = step_feedback(r, settings)
            expect(list(g["feedback_operator"][()]) == [x[0] for x in fb], key + " feedback_operator")
            expect(list(g["credit"][()]) == [x[1] for x in fb], key + " credit")
            corrected = g["actions_corrected"][()]
            known = [i for i, x in enumerate(fb) if x[2] is not None]
            expect(np.array_equal(corrected[known], np.array([fb[i][2] for i in known]).reshape(-1, 2)),
                   key + " actions_corrected (executed, credit, static operator)")
            # Other operators: the learner stored each corrected point in a dataset at the step's z.
            points = {}
            for d in s["datasets"]:
                for p in d["points"]:
                    if p[8] == 2 and p[11] == r["id"]:
                        points[tuple(p[0:6])] = p[6:8]
            single = [i for i, x in enumerate(fb) if x[2] is None and
                      sum(1 for f in r["feedback"] if f["first"] <= i <= f["last"]) == 1]
            for i in single:
                expect(tuple(tr["z"][i]) in points and list(corrected[i]) == points[tuple(tr["z"][i])],
                       "%s step %d: actions_corrected equals the learner's point" % (key, i))

        expect(key_of(full, edited, data) is not None, "the edited run is exported")
        g = data[key_of(full, edited, data)]
        expect(list(g["feedback_operator"][0:16]) == [-1, -1] + [0] * 4 + [-1] * 10, "edited run: operators, credit wins")
        expect(list(g["credit"][0:16]) == [0] * 6 + [1] * 6 + [0, 0, 1, 0], "edited run: credit, not on taken-over steps")

        mask = f["mask"]
        for course, keys in by_course.items():
            expect([k.decode() for k in mask[course][()]] == keys, "mask/" + course)
        expect([k.decode() for k in mask["demonstrations"][()]] == demos, "mask/demonstrations")
        expect([k.decode() for k in mask["stretches"][()]] == stretches and len(stretches) == (1 if stretch else 0),
               "mask/stretches")
        expect([k.decode() for k in mask["practice"][()]] == practice, "mask/practice")
        expect(sorted(mask.keys()) == sorted(list(by_course) + ["demonstrations", "stretches", "practice"]),
               "no other masks")
        if stretch:
            g = data[key_of(full, stretch, data)]
            expect(g["rewards"][-1] == 0.0 and g.attrs["outcome"] == "success", "a stretch's success is no reward")

        expect(sorted(f["datasets"].keys()) == sorted(d["name"] for d in s["datasets"]), "2N learner datasets")
        expect(list(f["datasets"].attrs["selection_inv_bandwidth"]) == s["selection_bandwidth"]["inv_bandwidth"],
               "selection's inverse bandwidth")
        for j, d in enumerate(s["datasets"]):
            g = f["datasets"][d["name"]]
            expect(list(g.attrs["inv_bandwidth"]) == d["bandwidth"]["inv_bandwidth"], d["name"] + " inv_bandwidth")
            pts = np.array(d["points"], dtype=np.float64).reshape(-1, 12)
            m = len(d["points"])
            expect(int(g.attrs["index"]) == j, d["name"] + " index")
            expect(g["obs"].shape == (m, 6) and g["actions"].shape == (m, 2) and g["origin"].shape == (m, 4),
                   d["name"] + " shapes")
            expect(np.array_equal(g["obs"][()], pts[:, 0:6]), d["name"] + " obs")
            expect(np.array_equal(g["actions"][()], pts[:, 6:8]), d["name"] + " actions")
            expect(np.array_equal(g["origin"][()], pts[:, 8:12].astype(np.int32)), d["name"] + " origin")

        # csv-runs: the same steps, one row each.
        with open(runs_csv, newline="") as c:
            rows = list(csv.reader(c))
        expect(rows[0][0:5] == ["run_id", "kind", "course", "policy", "step"] and len(rows[0]) == 24, "csv-runs header")
        expect(rows[0][22:] == ["stretch_run", "stretch_step"], "csv-runs header's stretch columns")
        expect(len(rows) - 1 == int(data.attrs["total"]), "csv-runs: one row per step")
        i = 1
        for k, r in enumerate(full):
            g = data["demo_%d" % k]
            n = len(r["trace"]["x"])
            block = rows[i:i + n]
            i += n
            expect(all(int(row[0]) == r["id"] and int(row[4]) == t for t, row in enumerate(block)), "csv-runs ids")
            num = np.array([[float(x) for x in row[5:]] for row in block])
            expect(np.array_equal(num[:, 0], np.array(r["trace"]["t"])), "csv-runs t")
            expect(np.array_equal(num[:, 4:10], g["obs/features"][()]), "csv-runs z")
            expect(np.array_equal(num[:, 10:12], g["actions"][()]), "csv-runs v, omega")
            expect(np.array_equal(num[:, 12], g["action_mode"][()]), "csv-runs action_mode")
            expect(np.array_equal(num[:, 13], g["feedback_operator"][()]), "csv-runs feedback_operator")
            expect(np.array_equal(num[:, 15:17], g["actions_corrected"][()]), "csv-runs corrected")
            expect(np.all(num[:, 17] == g.attrs["stretch_run"]) and np.all(num[:, 18] == g.attrs["stretch_step"]),
                   "csv-runs stretch columns")



def main():
    binary, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    # Every run with its full trace (demonstrations too), and one whose oldest runs keep only
    # their path (keep_full_traces 5).
    check_session(binary, os.path.join(work, "all"), ["--seed", "2", "--demos", "1", "--region-runs", "0",
                                                     "--full-runs", "1"], False)
    check_session(binary, os.path.join(work, "some"), ["--seed", "2", "--demos", "1", "--region-runs", "1",
                                                      "--full-runs", "2"], True)
    print("%d checks, %d failed" % (CHECKS[0], len(FAILURES)))
    return 1 if FAILURES else 0


def key_of(full, run_rec, data):
    for k, r in enumerate(full):
        if r["id"] == run_rec["id"]:
            return "demo_%d" % k
    return None


def step_ops(r):
    return [f["op"] for f in r["feedback"] if not f["credit"]]


if __name__ == "__main__":
    sys.exit(main())
