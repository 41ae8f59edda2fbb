#!/usr/bin/env python3
"""tpjb transient with transient.thermal on a rotor case along a speed
profile, in segments, with --resume and --plots
(docs/theory/thermal_transient.md §11), on rotor-paper000-w1-thd (W1 on
two THD five-pad bearings, statically determinate: the loads of R16):

  * a profile of plateaus (4000 rpm to 150 s, up to 8000 rpm at 160 s,
    held to 350 s, down to 6000 rpm at 360 s, held to 550 s): a row on
    every corner, each row's speed the profile's; at each plateau's end
    each bearing's T_max, journal temperature and h_min at `tpjb run`'s
    static THD solution of that bearing at that speed and the rotor's load
    (T_max and T_journal within 0.1 K, h_min within 0.1 %), and the
    bearing loads the rotor's static solution (`tpjb rotor`, 1e-9);
  * a constant profile: transient.h5 bit-identical to the single-speed run;
  * segments (checkpoint_interval 100 s): DIR/checkpoint with both
    bearings' parts; killed (SIGKILL) after the first segment's checkpoint,
    or stopped (SIGINT: exit 130, the files at the last checkpoint), then
    --resume: transient.h5 bit-identical to the uninterrupted run's; the
    checkpoint of another section refused (exit 2);
  * --plots: thermal_temperatures_<bearing> and thermal_film_<bearing>
    (PNG, SVG) for both bearings, no mechanical plots;
  * a speed of 0 in the profile refused, located (exit 2).

Usage: test_transient_thermal_rotor_profile_cli.py TPJB TRANSIENT_H5_DUMP"""
import json
import os
import signal
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
lib.lsan_suppress_plotting()  # --plots under an ASan build
CASE = "rotor-paper000-w1-thd"
BASE = ["--set", "transient.thermal=true"]
NAMES = ["NDE", "DE"]
MESH = ["--set", "model.level=thd", "--set", "mesh.circumferential=30", "--set",
        "mesh.axial=10", "--set", "mesh.film=10"]
PTS = [(0.0, 4000.0), (150.0, 4000.0), (160.0, 8000.0), (350.0, 8000.0), (360.0, 6000.0)]
PROF = ["--set", "transient.duration=550 s", "--set",
        "transient.speed=[%s]" % ", ".join("[%g s, %g rpm]" % p for p in PTS)]


def run(extra, code=0):
    return lib.run_transient(TPJB, CASE, BASE, extra, code)


def h5(folder):
    return lib.h5_of(DUMP, folder)


def profile(x):
    for (a, wa), (b, wb) in zip(PTS, PTS[1:]):
        if x <= b:
            return wa + (wb - wa) * (x - a) / (b - a)
    return PTS[-1][1]


def static(speed_rpm, load_N):
    """The bearing case alone (the rotor's bearing: florence-five-pad at THD
    on the rotor's film mesh) at speed and the rotor's load."""
    r = subprocess.run([TPJB, "run", "florence-five-pad", *MESH, "--set",
                        "operating.speed=%.17g rpm" % speed_rpm, "--set",
                        "operating.load=[0, %.17g N]" % -load_N, "--json"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "tpjb run at %g rpm: exit %d %s" % (speed_rpm, r.returncode,
                                                                r.stderr[-300:]))
    return json.loads(r.stdout)


with tempfile.TemporaryDirectory() as tmp:
    # ---- the profile: each plateau's end at the static solutions -----------
    prof = os.path.join(tmp, "prof")
    run(PROF + ["-o", prof, "--plots"])
    d = h5(prof)
    t, sp = d["/time"][2], d["/speed_rpm"][2]
    for corner in (150.0, 160.0, 350.0, 360.0, 550.0):
        check(corner in t, "a row at the corner %g s" % corner)
    worst = max(abs(w - profile(x)) for x, w in zip(t, sp))
    check(worst < 1e-9, "each row's speed is the profile's (%.2e rpm off)" % worst)
    r = subprocess.run([TPJB, "rotor", CASE, "--set", "analysis.speeds=[8000 rpm]",
                        "--set", "analysis.run=[static]", "--json"], capture_output=True,
                       text=True)
    check(r.returncode == 0, "tpjb rotor: exit %d" % r.returncode)
    loads = [-b["load_N"][1] for b in json.loads(r.stdout)["static"]["bearings"]]
    s = json.load(open(os.path.join(prof, "summary.json")))["transient"]
    for name, f in zip(NAMES, s["final"]["bearings"]):
        check(f["bearing"] == name, "final %s" % f["bearing"])
    for i, name in enumerate(NAMES):
        W = s["final"]["bearings"][i]["film_force_N"][1]
        check(lib.close(W, loads[i], 1e-9), "%s: load %.6f N, the rotor's %.6f N" %
              (name, W, loads[i]))
    for tt, w in ((150.0, 4000.0), (350.0, 8000.0), (550.0, 6000.0)):
        k = t.index(tt)
        for i, name in enumerate(NAMES):
            g = "/bearings/%s/" % name
            Tm = d[g + "thermal/T_max"][2][k] - 273.15
            Tj = d[g + "thermal/T_journal"][2][k] - 273.15
            hm = d[g + "h_min"][2][k]
            st = static(w, loads[i])
            dT, dj = Tm - st["T_max_C"], Tj - st["journal"]["temperature_C"]
            dh = hm / st["h_min_m"] - 1.0
            check(abs(dT) < 0.1 and abs(dj) < 0.1 and abs(dh) < 1e-3,
                  "%s, %g rpm plateau at %g s: T_max %.4f C (static %.4f), T_journal "
                  "%.4f C (%.4f), h_min %.6g um (static %.6g)"
                  % (name, w, tt, Tm, st["T_max_C"], Tj, st["journal"]["temperature_C"], 1e6 * hm,
                     1e6 * st["h_min_m"]))
            print("%s: %g rpm plateau at %g s: T_max %+.1e K, T_journal %+.1e K, h_min "
                  "%+.1e from tpjb run" % (name, w, tt, dT, dj, dh))
    print("profile: %d steps, rows on the corners" % (len(t) - 1))
    lib.plots(prof, ["thermal_%s_%s" % (f, n) for f in ("temperatures", "film") for n in NAMES],
          ("thermal_temperatures", "thermal_morton_NDE", "transient_orbit",
           "transient_traces"))
    # ---- a constant profile equals the single-speed run bit for bit --------
    one, const = os.path.join(tmp, "one"), os.path.join(tmp, "const")
    run(["--set", "transient.duration=100 s", "--set", "transient.speed=8000 rpm", "-o", one])
    run(["--set", "transient.duration=100 s", "--set",
         "transient.speed=[[0 s, 8000 rpm], [50 s, 8000 rpm]]", "-o", const])
    lib.same_h5_bits(h5(one), h5(const), "constant profile")
    # ---- segments, checkpoint and --resume ---------------------------------
    SEG = PROF + ["--set", "transient.checkpoint_interval=100 s"]
    A, Bk, Ci = (os.path.join(tmp, n) for n in ("A", "B", "C"))
    run(SEG + ["-o", A])
    ha = h5(A)
    with open(os.path.join(A, "checkpoint")) as fc:
        parts = [ln.split() for ln in fc if ln.startswith("parts ")]
    check(len(parts) == 1 and parts[0][1] == "2", "checkpoint parts: %s" % parts)
    check(ha["/bearings/NDE/thermal/T_max"][2][-1] != ha["/bearings/DE/thermal/T_max"][2][-1],
          "two bearings' series")
    dseg = max(abs(a - b) for n in NAMES for a, b in
               zip(ha["/bearings/%s/thermal/T_max" % n][2][-1:],
                   d["/bearings/%s/thermal/T_max" % n][2][-1:]))
    check(dseg < 0.01, "segments: T_max at the end %.1e K from one segment's" % dseg)
    argv = [TPJB, "transient", CASE, *BASE, *SEG]
    p, err, tc = lib.stop_after_segment(argv + ["-o", Bk], Bk, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "SIGKILL: %s" % p.returncode)
    r = run(SEG + ["-o", Bk, "--resume", "--json"])
    check(json.loads(r.stdout)["transient"].get("resumed") is True, "resumed")
    lib.same_h5_bits(ha, h5(Bk), "resumed after SIGKILL at %s s" % tc)
    p, err, tc2 = lib.stop_after_segment(argv + ["-o", Ci], Ci, signal.SIGINT)
    check(p.returncode == 130 and "interrupted" in err and "--resume" in err,
          "SIGINT: exit %s (%s)" % (p.returncode, err.strip()))
    tlast = h5(Ci)["/time"][2][-1]
    check(tlast == lib.thermal_state_time(Ci), "SIGINT: transient.h5 at the checkpoint (%g s, %s s)"
          % (tlast, lib.thermal_state_time(Ci)))
    run(SEG + ["-o", Ci, "--resume"])
    lib.same_h5_bits(ha, h5(Ci), "resumed after SIGINT at %s s" % tc2)
    r = run(["--set", "transient.duration=200 s", "--set", "transient.speed=8000 rpm",
             "-o", A, "--resume"], code=2)
    check("another case or transient section" in r.stderr,
          "another section's checkpoint: %s" % r.stderr.strip())
    print("resume: SIGKILL after %s s, SIGINT after %s s: bit-identical" % (tc, tc2))
    # ---- refusals ----------------------------------------------------------
    r = run(["--set", "transient.duration=100 s", "--set",
             "transient.speed=[[0 s, 8000 rpm], [10 s, 0 rpm]]"], code=2)
    check("transient.speed[2][2]: expected a speed > 0 rpm" in r.stderr,
          "0 rpm located: %s" % r.stderr.strip())

lib.finish("cli_transient_thermal_rotor_profile")
