#!/usr/bin/env python3
"""tpjb transient with transient.thermal.rotating_journal on a rotor case
(the Morton loop closed in time, docs/theory/thermal_transient.md §12) in
segments, with checkpoints and --resume, on rotor-paper000-w1-thd (W1 on
two THD five-pad bearings, its unbalance), 10 s at 8000 rpm:

  * segments of 3 s (4 segments) against one segment: the same rows;
    T_max within 0.01 K, each bearing's dT within 1e-3 relative, its phase
    within 0.05 deg, its bow within 1e-3 relative (each segment's first
    static solve starts from a new rotor's cold guess: the results agree
    to the steps' solve tolerance, not to the bit, §4); the windows'
    warm start and film fields carried over each segment's start (every
    window_error after the first window at most 1.5 times one segment's
    plus 5 % of the first window's, which starts from rest: 1e-3) and
    their counts carried (the segments' windows add up to the one
    segment's, at least one a step);
  * DIR/checkpoint: format 2, the `morton` record (its width 4 per
    bearing + the response nodes, its rows the series');
  * SIGKILL after the first segment's checkpoint, then --resume:
    transient.h5 bit for bit and summary.json equal (but wall_s and
    resumed) to the uninterrupted run in segments;
  * SIGINT after it: exit 130, the files at the checkpoint (the stopped
    summary's journal dT the checkpoint's row); --resume: the same bit
    for bit;
  * refused on --resume (exit 2, naming DIR/checkpoint): a changed
    morton_feedback, a changed rotor unbalance (the case's hash), and a
    checkpoint of format 1 without the loop's record.

Usage: test_transient_morton_resume_cli.py TPJB TRANSIENT_H5_DUMP"""
import json
import math
import os
import signal
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "rotor-paper000-w1-thd"
NAMES = ["NDE", "DE"]
BASE = ["--set", "transient.thermal.rotating_journal={}", "--set", "transient.duration=10 s",
        "--set", "transient.speed=8000 rpm"]
SEG = BASE + ["--set", "transient.checkpoint_interval=3 s"]


def run(extra, code=0):
    r = subprocess.run([TPJB, "transient", CASE, *extra], capture_output=True, text=True)
    check(r.returncode == code, "%s: exit %d (%s)" % (" ".join(extra[-3:]), r.returncode,
                                                      r.stderr.strip()[-400:]))
    return r


def h5(folder):
    return lib.dump(DUMP, os.path.join(folder, "transient.h5"))[0]


def same_h5(h, hb, what):
    def bits(v):
        return [x.hex() for x in v]
    check(sorted(hb) == sorted(h), "%s: datasets" % what)
    bad = [k for k in h if k in hb and bits(hb[k][2]) != bits(h[k][2])]
    for k in bad[:10]:
        print("  %s differs" % k)
    check(not bad, "%s: transient.h5 bit-identical (%d datasets)" % (what, len(h)))


def summary(folder):
    """summary.json without the wall time and the resumed flag."""
    s = json.load(open(os.path.join(folder, "summary.json")))
    for k in ("wall_s", "resumed"):
        s["transient"].pop(k, None)
    return s


state_time = lib.thermal_state_time
stop_after_segment = lib.stop_after_segment


with tempfile.TemporaryDirectory() as tmp:
    one, A, Bk, Ci = (os.path.join(tmp, n) for n in ("one", "A", "B", "C"))
    # ---- one segment against segments of 3 s --------------------------------
    run(BASE + ["-o", one])
    run(SEG + ["-o", A])
    h1, ha = h5(one), h5(A)
    s1, sa = summary(one)["transient"], summary(A)["transient"]
    t = ha["/time"][2]
    check(t == h1["/time"][2] and abs(t[-1] - 10.0) < 1e-12, "the same rows (%d)" % len(t))
    with open(os.path.join(A, "checkpoint")) as f:
        lines = f.read().splitlines()
    check(lines[0] == "tpjb thermal transient checkpoint 2", "format 2: %r" % lines[0])
    mo = [ln.split() for ln in lines if ln.startswith("morton ")]
    nresp = len(s1["morton"]["response"])
    ts = state_time(A)
    rows = t.index(ts) + 1 if ts in t else -1
    check(len(mo) == 1 and int(mo[0][1]) == 4 * len(NAMES) + nresp and int(mo[0][2]) == rows
          and int(mo[0][3]) > 0, "the morton record %s (rows %d at %s s)" % (mo, rows, ts))
    segs = [x for x in t if x > 0 and any(abs(x - e) < 1e-9 for e in (3.25, 6.25, 9.25))]
    check(len(segs) == 3, "three segment ends in the rows (%s)" % segs)
    worst = {}
    for i, name in enumerate(NAMES):
        g = "/bearings/%s/thermal/" % name
        dTm = abs(ha[g + "T_max"][2][-1] - h1[g + "T_max"][2][-1])
        e1, ea = (x["journal_temperature_difference"][i] for x in (s1, sa))
        rdT = abs(ea["dT_C"] / e1["dT_C"] - 1.0)
        dph = lib.dphase(ea["phase_deg"], e1["phase_deg"])
        rbw = abs(ea["bow_unbalance_kg_m"] / e1["bow_unbalance_kg_m"] - 1.0)
        check(dTm < 0.01 and rdT < 1e-3 and dph < 0.05 and rbw < 1e-3,
              "%s: segments against one: T_max %.1e K, dT %.1e, phase %.1e deg, bow %.1e"
              % (name, dTm, rdT, dph, rbw))
        we, w1 = ha[g + "window_error"][2], h1[g + "window_error"][2]
        excess = max(a - 1.5 * b for a, b in zip(we[2:], w1[2:]))
        check(excess < 0.05 * we[1], "%s: every window after the first as periodic as one "
              "segment's (1.5 times + %.1e; the first, from rest, %.1e, the largest later "
              "%.1e)" % (name, excess, we[1], max(w1[2:])))
        check(ea["windows"] == e1["windows"] >= sa["steps"] and
              ea["mechanical_steps"] > 0.9 * e1["mechanical_steps"],
              "%s: windows %d (one segment %d, steps %d), mechanical steps %d (%d)"
              % (name, ea["windows"], e1["windows"], sa["steps"], ea["mechanical_steps"],
                 e1["mechanical_steps"]))
        worst[name] = (dTm, rdT, dph, rbw)
    check(sa["morton"]["verdict"] == s1["morton"]["verdict"], "the same verdict %s" %
          sa["morton"]["verdict"])
    print("segments of 3 s against one (T_max K, dT, phase deg, bow): %s" %
          {k: ["%.1e" % x for x in v] for k, v in worst.items()})
    # ---- SIGKILL after the first checkpoint, --resume ------------------------
    argv = [TPJB, "transient", CASE, *SEG]
    p, err, tc = stop_after_segment(argv + ["-o", Bk], Bk, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "SIGKILL: %s" % p.returncode)
    r = run(SEG + ["-o", Bk, "--resume", "--json"])
    check(json.loads(r.stdout)["transient"].get("resumed") is True, "resumed")
    same_h5(ha, h5(Bk), "resumed after SIGKILL at %s s" % tc)
    check(summary(Bk) == summary(A), "SIGKILL: summary.json equal but the wall time")
    # ---- SIGINT: a clean stop at the checkpoint, --resume --------------------
    p, err, tc2 = stop_after_segment(argv + ["-o", Ci], Ci, signal.SIGINT)
    check(p.returncode == 130 and "interrupted" in err and "--resume" in err,
          "SIGINT: exit %s (%s)" % (p.returncode, err.strip()[-300:]))
    hc = h5(Ci)
    tck = state_time(Ci)
    check(hc["/time"][2][-1] == tck, "SIGINT: transient.h5 at the checkpoint (%s s, %s s)" %
          (hc["/time"][2][-1], tck))
    sc = json.load(open(os.path.join(Ci, "summary.json")))["transient"]
    k = hc["/time"][2].index(tck)
    check(sc["stopped"] is True and
          hc["/bearings/NDE/thermal/journal_dT"][2][-1] ==
          ha["/bearings/NDE/thermal/journal_dT"][2][k] and
          lib.close(sc["journal_temperature_difference"][0]["dT_C"],
                    ha["/bearings/NDE/thermal/journal_dT"][2][k], 1e-12),
          "SIGINT: the stopped summary's dT the checkpoint's row")
    run(SEG + ["-o", Ci, "--resume"])
    same_h5(ha, h5(Ci), "resumed after SIGINT at %s s" % tc2)
    check(summary(Ci) == summary(A), "SIGINT: summary.json equal but the wall time")
    print("resume: SIGKILL after %s s, SIGINT after %s s: bit-identical" % (tc, tc2))
    # ---- refusals on --resume -----------------------------------------------
    text = open(os.path.join("cases", CASE + ".yaml")).read()
    old = "    - {at: 0, amount: 1.0e-4 kg m, phase: 0 deg}\n"
    check(old in text, "the built-in's unbalance")
    other = os.path.join(tmp, "other.yaml")
    with open(other, "w") as fo:
        fo.write(text.replace(old, old.replace("1.0e-4", "2.0e-4"), 1))
    for what, argv2 in (
            ("morton_feedback false", [CASE, *SEG, "--set",
                                       "transient.thermal.rotating_journal.morton_feedback=false"]),
            ("another unbalance", [other, *SEG])):
        rr = subprocess.run([TPJB, "transient", *argv2, "-o", A, "--resume"],
                            capture_output=True, text=True)
        check(rr.returncode == 2 and "%s/checkpoint: written for another case or transient "
              "section" % A in rr.stderr, "%s: exit %d (%s)" % (what, rr.returncode,
                                                               rr.stderr.strip()))
        print("%s on --resume: exit %d: %s" % (what, rr.returncode,
                                               rr.stderr.strip().splitlines()[-1][:140]))
    # a checkpoint of format 1 (before the loop's record)
    out, skip = [], 0
    for ln in lines:
        if skip:
            skip -= 1
            continue
        if ln.startswith("morton "):
            skip = 2
            continue
        out.append(ln)
    out[0] = "tpjb thermal transient checkpoint 1"
    with open(os.path.join(A, "checkpoint"), "w") as fo:
        fo.write("\n".join(out) + "\n")
    rr = run(SEG + ["-o", A, "--resume"], code=2)
    check("no state of the Morton loop" in rr.stderr and "format 1" in rr.stderr,
          "format 1: %s" % rr.stderr.strip())
    print("format 1 on --resume: %s" % rr.stderr.strip().splitlines()[-1][:160])

lib.finish("cli_transient_morton_resume")
