#!/usr/bin/env python3
"""tpjb transient with transient.thermal: speed profiles, segments,
checkpoint and --resume (docs/theory/thermal_transient.md §4), on
florence-five-pad at THD (the journal's lumped capacity is the stored
state) and at TEHD (the pads' nodal temperatures too):

  * a profile of paper 000's fig. 12 kind (run-up 2000 -> 8000 rpm in
    20 s, 300 s held, shut-down to 4000 rpm in 10 s, 300 s held): rows on
    every corner (the steps land there), the speed of each row the
    profile's, and at each plateau's end `tpjb run`'s static THD solution
    at that speed (T_max within 0.1 K, h_min within 0.1 %);
  * a constant profile [[0 s, 8000 rpm], [100 s, 8000 rpm]] gives the
    single-speed run's transient.h5 bit for bit;
  * refusals (exit 2, located): a profile reaching 0 rpm
    (transient.speed[2][2]);
  * runs in segments (checkpoint_interval 30 s): the end within 0.01 K of
    the run in one segment; killed (SIGKILL) after its first segment's
    checkpoint, or stopped (SIGINT, exit 130, the files at the last
    checkpoint), then --resume: transient.h5 bit-identical to the
    uninterrupted run's; a checkpoint of another section refused;
  * --plots: thermal_temperatures and thermal_film (PNG, SVG), and with
    the rotating journal (20 s) thermal_morton and thermal_polar; no
    mechanical plots; orbit_1x (time x 2, m) and hot_spot (K) with
    |hot_spot| = journal_dT;
  * TEHD (florence-five-pad-tehd, 4 s in segments of 1 s): SIGKILL +
    --resume bit-identical (the pads' nodal temperatures in the
    checkpoint).

With the third argument `tehd-profile` (cli_transient_thermal_tehd_profile,
slow): florence-five-pad-tehd 30 minutes, 6000 rpm to 600 s, ramped to
8000 rpm at 660 s (the centrifugal growth with omega^2, the pads' bodies):
at the end `tpjb run`'s static TEHD solution at 8000 rpm (T_max within
0.1 K, h_min within 0.1 %).

Usage: test_transient_thermal_run_cli.py TPJB TRANSIENT_H5_DUMP [tehd-profile]"""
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
lib.lsan_suppress_plotting()  # --plots under an ASan build
CASE = "florence-five-pad"
THD = ["--set", "model.level=thd", "--set", "transient.thermal=true"]


def run(extra, case=CASE, base=THD, code=0):
    return lib.run_transient(TPJB, case, base, extra, code)


def h5(folder):
    return lib.h5_of(DUMP, folder)


def static(speed_rpm):
    r = subprocess.run([TPJB, "run", CASE, "--set", "model.level=thd", "--set",
                        "operating.speed=%.17g rpm" % speed_rpm, "--json"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "tpjb run at %g rpm: exit %d" % (speed_rpm, r.returncode))
    return json.loads(r.stdout)


def tehd_profile(tmp):
    te = os.path.join(tmp, "te")
    run(["--set", "transient.thermal=true", "--set", "transient.duration=1800 s", "--set",
         "transient.speed=[[0 s, 6000 rpm], [600 s, 6000 rpm], [660 s, 8000 rpm]]",
         "-o", te], case="florence-five-pad-tehd", base=[])
    th = json.load(open(os.path.join(te, "summary.json")))["transient"]["thermal"]
    r = subprocess.run([TPJB, "run", "florence-five-pad-tehd", "--json"], capture_output=True,
                       text=True)
    st = json.loads(r.stdout)
    dT, dh = th["T_max_C"] - st["T_max_C"], th["h_min_m"] / st["h_min_m"] - 1.0
    check(abs(dT) < 0.1 and abs(dh) < 1e-3 and abs(th["clearance_change_m"]) > 1e-6,
          "TEHD 6000 -> 8000 rpm: T_max %.4f C (static %.4f), h_min %.6g um (static %.6g)"
          % (th["T_max_C"], st["T_max_C"], 1e6 * th["h_min_m"], 1e6 * st["h_min_m"]))
    print("TEHD profile: T_max %+.1e K, h_min %+.1e from tpjb run at 8000 rpm" % (dT, dh))


if len(sys.argv) > 3 and sys.argv[3] == "tehd-profile":
    with tempfile.TemporaryDirectory() as tmp:
        tehd_profile(tmp)
    lib.finish("test_transient_thermal_run_cli tehd-profile", "failed")
    sys.exit(0)

with tempfile.TemporaryDirectory() as tmp:
    # ---- a speed profile: run-up, plateau, shut-down, plateau --------------
    prof = os.path.join(tmp, "prof")
    PROF = ["--set", "transient.duration=630 s", "--set",
            "transient.speed=[[0 s, 2000 rpm], [20 s, 8000 rpm], [320 s, 8000 rpm], "
            "[330 s, 4000 rpm]]"]
    run(PROF + ["-o", prof, "--plots"])
    d = h5(prof)
    t, sp = d["/time"][2], d["/speed_rpm"][2]
    Tm, hm = d["/bearings/journal/thermal/T_max"][2], d["/bearings/journal/h_min"][2]

    def profile(x):
        pts = [(0.0, 2000.0), (20.0, 8000.0), (320.0, 8000.0), (330.0, 4000.0)]
        for (a, wa), (b, wb) in zip(pts, pts[1:]):
            if x <= b:
                return wa + (wb - wa) * (x - a) / (b - a)
        return pts[-1][1]

    for corner in (20.0, 320.0, 330.0, 630.0):
        check(corner in t, "a row at the corner %g s" % corner)
    worst = max(abs(w - profile(x)) for x, w in zip(t, sp))
    check(worst < 1e-9, "each row's speed is the profile's (%.2e rpm off)" % worst)
    for tt, w in ((320.0, 8000.0), (630.0, 4000.0)):
        k = t.index(tt)
        st = static(w)
        dT = Tm[k] - 273.15 - st["T_max_C"]
        dh = hm[k] / st["h_min_m"] - 1.0
        check(abs(dT) < 0.1 and abs(dh) < 1e-3,
              "plateau %g rpm at %g s: T_max %.4f C (static %.4f), h_min %.6g um "
              "(static %.6g, %.1e)" % (w, tt, Tm[k] - 273.15, st["T_max_C"], 1e6 * hm[k],
                                       1e6 * st["h_min_m"], dh))
        print("profile: %g rpm plateau at %g s: T_max %+.1e K, h_min %+.1e from tpjb run"
              % (w, tt, dT, dh))
    lib.plots(prof, ("thermal_temperatures", "thermal_film"),
          ("thermal_morton", "thermal_polar", "transient_orbit", "transient_traces"))
    rot = os.path.join(tmp, "rot")
    run(["--set", "transient.duration=20 s", "--set",
         "transient.thermal.rotating_journal.unbalance=2e-4", "-o", rot, "--plots"],
        base=["--set", "model.level=thd"])
    lib.plots(rot, ("thermal_temperatures", "thermal_film", "thermal_morton", "thermal_polar"),
          ("transient_orbit",))
    dr = h5(rot)
    V, hot = dr["/bearings/journal/thermal/orbit_1x"], dr["/bearings/journal/thermal/hot_spot"]
    dT = dr["/bearings/journal/thermal/journal_dT"][2]
    check(V[1].endswith("x2") and V[0] == "m" and hot[0] == "K", "orbit_1x, hot_spot: %s %s"
          % (V[1], hot[0]))
    worst = max(abs(math.hypot(hot[2][2 * k], hot[2][2 * k + 1]) - dT[k])
                for k in range(1, len(dT)))
    check(worst < 1e-12, "|hot_spot| = journal_dT (%.1e K)" % worst)
    # ---- a constant profile equals the single-speed run bit for bit --------
    one, const = os.path.join(tmp, "one"), os.path.join(tmp, "const")
    run(["--set", "transient.duration=300 s", "--set", "transient.speed=8000 rpm",
         "-o", one])
    run(["--set", "transient.duration=300 s", "--set",
         "transient.speed=[[0 s, 8000 rpm], [100 s, 8000 rpm]]", "-o", const])
    lib.same_h5_bits(h5(one), h5(const), "constant profile")
    # ---- refusals ----------------------------------------------------------
    r = run(["--set", "transient.duration=100 s", "--set",
             "transient.speed=[[0 s, 8000 rpm], [10 s, 0 rpm]]"], code=2)
    check("transient.speed[2][2]: expected a speed > 0 rpm" in r.stderr,
          "0 rpm located: %s" % r.stderr.strip())
    # (a profile with the rotating journal is no longer refused: its windows
    # run at each step's speed, cli_transient_morton_profile)
    # ---- segments, checkpoint and --resume ---------------------------------
    SEG = ["--set", "transient.duration=300 s", "--set",
           "transient.checkpoint_interval=30 s"]
    A, Bk, Ci = (os.path.join(tmp, n) for n in ("A", "B", "C"))
    run(SEG + ["-o", A])
    ha, h1 = h5(A), h5(one)
    ta, t1 = ha["/bearings/journal/thermal/T_max"][2], h1["/bearings/journal/thermal/T_max"][2]
    check(abs(ta[-1] - t1[-1]) < 0.01, "10 segments end within 0.01 K of one (%.2e K)"
          % (ta[-1] - t1[-1]))
    argv = [TPJB, "transient", CASE, *THD, *SEG]
    p, err, tc = lib.stop_after_segment(argv + ["-o", Bk], Bk, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "SIGKILL: %s" % p.returncode)
    print("SIGKILL after the checkpoint at t = %s s" % tc)
    r = run(SEG + ["-o", Bk, "--resume", "--json"])
    check(json.loads(r.stdout)["transient"].get("resumed") is True, "resumed")
    lib.same_h5_bits(ha, h5(Bk), "THD resumed after SIGKILL")
    p, err, tc = lib.stop_after_segment(argv + ["-o", Ci], Ci, signal.SIGINT)
    check(p.returncode == 130 and "interrupted" in err and "--resume" in err,
          "SIGINT: exit %s (%s)" % (p.returncode, err.strip()))
    hc = h5(Ci)
    tlast = hc["/time"][2][-1]
    check(tlast == lib.thermal_state_time(Ci), "SIGINT: transient.h5 at the checkpoint (%g s, %s s)"
          % (tlast, lib.thermal_state_time(Ci)))
    run(SEG + ["-o", Ci, "--resume"])
    lib.same_h5_bits(ha, h5(Ci), "THD resumed after SIGINT")
    r = run(["--set", "transient.duration=200 s", "-o", A, "--resume"], code=2)
    check("written for another case or transient section" in r.stderr,
          "another section's checkpoint: %s" % r.stderr.strip())
    # ---- TEHD: the pads' nodal temperatures in the checkpoint --------------
    TE = ["--set", "transient.thermal=true", "--set", "transient.duration=4 s", "--set",
          "transient.checkpoint_interval=1 s"]
    TA, TB = os.path.join(tmp, "TA"), os.path.join(tmp, "TB")
    run(["-o", TA], case="florence-five-pad-tehd", base=TE)
    p, err, tc = lib.stop_after_segment([TPJB, "transient", "florence-five-pad-tehd", *TE, "-o",
                                     TB], TB, signal.SIGKILL)
    with open(os.path.join(TB, "checkpoint")) as f:
        ny = int([l for l in f if l.startswith("y ")][0].split()[1])
    check(ny > 5 * 1000, "TEHD checkpoint: %d states (the pads' nodes)" % ny)
    run(["-o", TB, "--resume"], case="florence-five-pad-tehd", base=TE)
    lib.same_h5_bits(h5(TA), h5(TB), "TEHD resumed after SIGKILL")
    print("TEHD: SIGKILL at the checkpoint of %s s, %d states" % (tc, ny))

lib.finish("test_transient_thermal_run_cli", "failed")
