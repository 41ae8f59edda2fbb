#!/usr/bin/env python3
"""tpjb transient with transient.thermal.rotating_journal on a bearing
case in segments, with checkpoints and --resume (docs/theory/
thermal_transient.md §9 "Segments and resume"): florence-five-pad at THD
on a coarse mesh (20 x 6 x 6; 4 phases, 3 revolutions a window), 2e-4 kg
m, 10 s at 8000 rpm:

  * segments of 2 s against one segment: the same rows; each segment's
    first window goes on from the last window's state (warm start, film
    fields, counters), so every row's window_error is within 10 % of the
    one segment's (measured 2.5 %; a window from rest, the code before:
    1.5e-2 against 3.2e-4 at a segment's first row, 46 times), every
    row's journal dT within 2e-5 relative and its phase within 2e-3 deg
    of the one segment's (measured 3.6e-6 and 1.8e-4 deg, at a segment's
    first row: what the new bearing's cold-started static solve leaves,
    T_max 8e-4 K apart there; from rest 2.8e-4 and 1.6e-2 deg), the end's
    dT within 1e-5 and its phase within 5e-4 deg (measured 6.3e-7, 2.8e-5
    deg; from rest 5.8e-5, 3.3e-3 deg); the windows' count the one
    segment's;
  * DIR/checkpoint: format 2 with the record `morton 0 ROWS N` (width 0,
    the series' rows, N > 0 values of the window's state);
  * SIGKILL after the first segment's checkpoint, then --resume:
    transient.h5 bit for bit and summary.json equal (but wall_s and
    resumed) to the uninterrupted run in segments;
  * SIGINT after it: exit 130, the files at the checkpoint (the stopped
    summary's dT and phase the checkpoint's row); --resume: the same bit
    for bit;
  * a checkpoint without the record (format 2, as the code before wrote
    it): --resume reads it and starts the next window from rest (the
    rows to the checkpoint bit for bit, the next row's window_error above
    ten times the one segment's); an empty record with a stepping state
    and one with a value too many refused (exit 2, naming
    DIR/checkpoint); another unbalance refused (the case's hash).

Usage: test_transient_morton_bearing_resume_cli.py TPJB TRANSIENT_H5_DUMP"""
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
CASE = "florence-five-pad"
RJ = "transient.thermal.rotating_journal."
BASE = ["--set", "model.level=thd", "--set", "mesh.circumferential=20", "--set",
        "mesh.axial=6", "--set", "mesh.film=6", "--set", "transient.duration=10 s",
        "--set", RJ + "unbalance=2e-4", "--set", RJ + "phases=4", "--set",
        RJ + "window_revolutions=3"]
SEG = BASE + ["--set", "transient.checkpoint_interval=2 s"]
G = "/bearings/journal/thermal/"


def run(extra, code=0):
    return lib.run_transient(TPJB, CASE, extra, [], code)


def summary(folder):
    """summary.json without the wall time and the resumed flag."""
    s = json.load(open(os.path.join(folder, "summary.json")))
    for k in ("wall_s", "resumed"):
        s["transient"].pop(k, None)
    return s


def h5(folder):
    return lib.h5_of(DUMP, folder)


def records(folder):
    with open(os.path.join(folder, "checkpoint")) as f:
        return f.read().splitlines()


def write_records(folder, lines):
    with open(os.path.join(folder, "checkpoint"), "w") as f:
        f.write("\n".join(lines) + "\n")


with tempfile.TemporaryDirectory() as tmp:
    one, A, Bk, Ci, D = (os.path.join(tmp, n) for n in ("one", "A", "B", "C", "D"))
    # ---- one segment against segments of 2 s --------------------------------
    run(BASE + ["-o", one])
    run(SEG + ["-o", A])
    h1, ha = h5(one), h5(A)
    t = ha["/time"][2]
    check(t == h1["/time"][2] and abs(t[-1] - 10.0) < 1e-12, "the same rows (%d)" % len(t))
    dT1, dTa = h1[G + "journal_dT"][2], ha[G + "journal_dT"][2]
    p1, pa = h1[G + "journal_phase"][2], ha[G + "journal_phase"][2]
    w1, wa = h1[G + "window_error"][2], ha[G + "window_error"][2]
    rdT = max(abs(b / a - 1.0) for a, b in zip(dT1[1:], dTa[1:]))
    dph = max(lib.dphase(math.degrees(b), math.degrees(a)) for a, b in zip(p1[1:], pa[1:]))
    wex = max(b / a for a, b in zip(w1[1:], wa[1:]))
    tm = max(abs(a - b) for a, b in zip(h1[G + "T_max"][2], ha[G + "T_max"][2]))
    print("segments of 2 s against one: every row's dT %.2e, phase %.2e deg, window_error "
          "ratio %.4f at most; T_max %.1e K" % (rdT, dph, wex, tm))
    check(rdT < 2e-5 and dph < 2e-3, "every row's dT and phase: the windows go on")
    check(wex < 1.1, "every row's window_error within 10 %% of one segment's (%.4f)" % wex)
    e1, ea = (summary(x)["transient"]["journal_temperature_difference"][0] for x in (one, A))
    rend = abs(ea["dT_C"] / e1["dT_C"] - 1.0)
    pend = lib.dphase(ea["phase_deg"], e1["phase_deg"])
    print("the end: dT %.6f K (one segment %.6f K, %.2e), phase %.5f deg (%.5f, %.2e deg)"
          % (ea["dT_C"], e1["dT_C"], rend, ea["phase_deg"], e1["phase_deg"], pend))
    check(rend < 1e-5 and pend < 5e-4, "the end's dT and phase")
    check(ea["windows"] == e1["windows"] == len(t) - 1,
          "windows %d (one segment %d)" % (ea["windows"], e1["windows"]))
    lines = records(A)
    mo = [ln.split() for ln in lines if ln.startswith("morton ")]
    ts = lib.thermal_state_time(A)
    rows = t.index(ts) + 1 if ts in t else -1
    check(lines[0] == "tpjb thermal transient checkpoint 2" and len(mo) == 1 and
          mo[0][1] == "0" and int(mo[0][2]) == rows and int(mo[0][3]) > 1000,
          "format 2, the record `morton 0 %d N` (%s)" % (rows, mo))
    # ---- SIGKILL after the first checkpoint, --resume ------------------------
    argv = [TPJB, "transient", CASE, *SEG]
    p, err, tc = lib.stop_after_segment(argv + ["-o", Bk], Bk, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "SIGKILL: %s" % p.returncode)
    r = run(SEG + ["-o", Bk, "--resume", "--json"])
    check(json.loads(r.stdout)["transient"].get("resumed") is True, "resumed")
    lib.same_h5_bits(ha, h5(Bk), "resumed after SIGKILL at %s s" % tc)
    check(summary(Bk) == summary(A), "SIGKILL: summary.json equal but the wall time")
    # ---- SIGINT: a clean stop at the checkpoint, --resume --------------------
    p, err, tc2 = lib.stop_after_segment(argv + ["-o", Ci], Ci, signal.SIGINT)
    check(p.returncode == 130 and "interrupted" in err and "--resume" in err,
          "SIGINT: exit %s (%s)" % (p.returncode, err.strip()[-300:]))
    hc = h5(Ci)
    tck = lib.thermal_state_time(Ci)
    check(hc["/time"][2][-1] == tck, "SIGINT: transient.h5 at the checkpoint (%s s, %s s)" %
          (hc["/time"][2][-1], tck))
    sc = json.load(open(os.path.join(Ci, "summary.json")))["transient"]
    k = t.index(tck) if tck in t else -1
    ec = sc["journal_temperature_difference"][0]
    check(sc["stopped"] is True and k > 0 and lib.close(ec["dT_C"], dTa[k], 1e-12) and
          abs(ec["phase_deg"] - math.degrees(pa[k])) < 1e-9,
          "SIGINT: the stopped summary's dT and phase the checkpoint's row")
    run(SEG + ["-o", Ci, "--resume"])
    lib.same_h5_bits(ha, h5(Ci), "resumed after SIGINT at %s s" % tc2)
    check(summary(Ci) == summary(A), "SIGINT: summary.json equal but the wall time")
    print("resume: SIGKILL after %s s, SIGINT after %s s: bit-identical" % (tc, tc2))
    # ---- a checkpoint without the record, and refusals ----------------------
    p, err, tc3 = lib.stop_after_segment(argv + ["-o", D], D, signal.SIGKILL)
    full = records(D)
    m = [i for i, ln in enumerate(full) if ln.startswith("morton ")]
    check(len(m) == 1 and full[m[0] + 1] == "" and full[m[0] + 3] == "end",
          "the record: its line, an empty series, the state, then end")
    bad = []
    for what, lines2 in (
            ("an empty record", full[:m[0]] + ["morton 0 %s 0" % full[m[0]].split()[2], "", ""]
             + full[m[0] + 3:]),
            ("a value too many", full[:m[0]] + ["morton 0 %s %d" % (
                full[m[0]].split()[2], int(full[m[0]].split()[3]) + 1), "",
                full[m[0] + 2] + " 0x0p+0"] + full[m[0] + 3:])):
        write_records(D, lines2)
        rr = run(SEG + ["-o", D, "--resume"], code=2)
        check("%s/checkpoint" % D in rr.stderr and "run it without --resume" in rr.stderr,
              "%s: refused, naming the checkpoint (%s)" % (what, rr.stderr.strip()))
        print("%s on --resume: %s" % (what, rr.stderr.strip().splitlines()[-1][:200]))
    write_records(D, full)
    rr = run(BASE + ["--set", "transient.checkpoint_interval=2 s", "--set",
                     RJ + "unbalance=3e-4", "-o", D, "--resume"], code=2)
    check("%s/checkpoint: written for another case or transient section" % D in rr.stderr,
          "another unbalance refused (%s)" % rr.stderr.strip())
    # the code before: no record, the next window from rest
    write_records(D, full[:m[0]] + full[m[0] + 3:])
    run(SEG + ["-o", D, "--resume"])
    hd = h5(D)
    kd = t.index(tc3) + 1
    check(hd["/time"][2] == t and
          all(x.hex() == y.hex() for x, y in zip(hd[G + "journal_dT"][2][:kd], dTa[:kd])),
          "without the record: the rows to the checkpoint (%d) bit for bit" % kd)
    wd = hd[G + "window_error"][2][kd]
    check(wd > 10.0 * w1[kd], "without the record: the next window from rest "
          "(window_error %.2e, one segment %.2e)" % (wd, w1[kd]))
    print("a checkpoint without the record: the window after %s s from rest (window_error "
          "%.2e against %.2e)" % (tc3, wd, w1[kd]))

lib.finish("cli_transient_morton_bearing_resume")
