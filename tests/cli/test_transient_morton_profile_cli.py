"""tpjb transient with transient.thermal.rotating_journal along a speed
profile, a bearing case (docs/theory/thermal_transient.md §4, §9):
  * a constant profile [[0 s, 8000 rpm], [10 s, 8000 rpm]] writes the
    single-speed run's transient.h5 bit for bit;
  * 6000 rpm to 20 s, ramped to 8000 rpm at 25 s, held to 150 s (about
    four n = 1 time constants of the journal, 31 s): rows on both
    corners at the profile's speeds; the hot spot at the 6000 rpm plateau's
    end well below the end's (the orbit grows with the speed); at the end
    dT and phase within 1 % and 1 deg of the frequency-domain estimate at
    8000 rpm (the test of cli_transient_morton), and within 0.5 % and
    0.1 deg of an independent run at 8000 rpm from cold over the same
    150 s (both have forgotten their start: the state at the end is the
    one of 8000 rpm), whose frequency-domain estimate it shares to 1e-4;
  * a speed of 0 rpm in the profile is still refused, located (exit 2).
With `rotor` (thermal_transient.md §12, morton.md M12): the built-in
rotor-paper000-w1-tehd (its unbalance, the bow fed back), 6000 rpm to
120 s, ramped to 8000 rpm at 130 s, held to 190 s (1.9 of the journals'
n = 1 time constants of 31 s):
  * rows on both corners at the profile's speeds, the journals' n = 1
    state carried across (dT continuous: no jump at the corners beyond
    the steps' own change);
  * each bearing's final dT and phase within 1.5 % and 1 deg of its
    frequency-domain estimate under the last window (8000 rpm);
  * the verdict: the last third (from 126.7 s) holds the ramp's end, the
    last plateau (60 s) is longer than the time constant: fitted over the
    plateau from 130 s, stable.
Usage: test_transient_morton_profile_cli.py TPJB TRANSIENT_H5_DUMP [rotor]"""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "florence-five-pad"
SETS = ["--set", "model.level=thd", "--set",
        "transient.thermal.rotating_journal.unbalance=2e-4"]
G = "/bearings/journal/thermal/"


def same_bits(h, hb, what):
    """Both files hold the same datasets, every value the same bits (NaN
    included, which == would call different)."""
    check(sorted(hb) == sorted(h), "%s: datasets" % what)
    bad = [k for k in h if k in hb and
           [struct.pack("<d", x) for x in h[k][2]] != [struct.pack("<d", x) for x in hb[k][2]]]
    for k in bad:
        print("  %s differs" % k)
    check(not bad, "%s: transient.h5 bit for bit (%d datasets differ)" % (what, len(bad)))


def run(args, code=0):
    r = subprocess.run([TPJB, "transient", CASE, *SETS, *args], capture_output=True, text=True)
    check(r.returncode == code, "exit %d (%d: %s)" % (code, r.returncode, r.stderr[-300:]))
    return r


def jd(folder):
    return json.load(open(os.path.join(folder, "summary.json")))["transient"][
        "journal_temperature_difference"][0]




def rotor(tmp):
    out = os.path.join(tmp, "rotor")
    r = subprocess.run([TPJB, "transient", "rotor-paper000-w1-tehd", "--set",
                        "transient.duration=190 s", "--set",
                        "transient.speed=[[0 s, 6000 rpm], [120 s, 6000 rpm], [130 s, 8000 rpm]]",
                        "-o", out], capture_output=True, text=True)
    check(r.returncode == 0, "rotor: exit 0 (%d: %s)" % (r.returncode, r.stderr[-300:]))
    tr = json.load(open(os.path.join(out, "summary.json")))["transient"]
    d = lib.dump(DUMP, os.path.join(out, "transient.h5"))[0]
    t, rpm = d["/time"][2], d["/speed_rpm"][2]
    for tc, wc in ((120.0, 6000.0), (130.0, 8000.0)):
        k = [i for i in range(len(t)) if t[i] == tc]
        check(len(k) == 1 and abs(rpm[k[0]] - wc) < 1e-9,
              "rotor: a row on the corner %g s at %g rpm" % (tc, wc))
    for e in tr["journal_temperature_difference"]:
        b = e["bearing"]
        dT = d["/bearings/%s/thermal/journal_dT" % b][2]
        print("rotor %s: dT %.6f K %.4f deg, frequency domain %.6f K %.4f deg; tau %.2f s; "
              "at 120 s %.6f K" % (b, e["dT_C"], e["phase_deg"], e["dT_frequency_domain_C"],
                                   e["phase_frequency_domain_deg"],
                                   e["journal_time_constant_s"], dT[t.index(120.0)]))
        check(abs(e["dT_C"] - dT[-1]) < 1e-15, "rotor %s: summary dT = last row" % b)
        check(lib.close(e["dT_C"], e["dT_frequency_domain_C"], 0.015),
              "rotor %s: dT = frequency domain to 1.5 %%" % b)
        check(lib.dphase(e["phase_deg"], e["phase_frequency_domain_deg"]) < 1.0,
              "rotor %s: phase = frequency domain to 1 deg" % b)
        # across the corners dT moves by the step's change, not a reset
        k = t.index(120.0)
        check(abs(dT[k + 1] - dT[k]) < 0.1 * dT[k], "rotor %s: dT carried across" % b)
    mo = tr["morton"]
    print("rotor: morton %s: %s (from %g s, %d points)" % (mo["verdict"], mo["reason"],
                                                          mo["fit_from_s"], mo["fit_points"]))
    check(mo["verdict"] == "stable", "rotor: stable")
    check(mo["reason"].startswith("the last plateau (8000 rpm): "), "rotor: the plateau's fit")
    check(mo["fit_from_s"] == 130.0 and mo["fit_to_s"] == 190.0, "rotor: fitted 130-190 s")


with tempfile.TemporaryDirectory() as tmp:
    if len(sys.argv) > 3 and sys.argv[3] == "rotor":
        rotor(tmp)
        lib.finish("cli_transient_morton_profile_rotor")
    # ---- a constant profile: the single-speed run bit for bit --------------
    one, const = os.path.join(tmp, "one"), os.path.join(tmp, "const")
    run(["--set", "transient.duration=20 s", "--set", "transient.speed=8000 rpm", "-o", one])
    run(["--set", "transient.duration=20 s", "--set",
         "transient.speed=[[0 s, 8000 rpm], [10 s, 8000 rpm]]", "-o", const])
    h1 = lib.dump(DUMP, os.path.join(one, "transient.h5"))[0]
    same_bits(h1, lib.dump(DUMP, os.path.join(const, "transient.h5"))[0],
                "constant profile")
    check(jd(one) == jd(const), "constant profile: the same summary entry")
    # ---- 6000 -> 8000 rpm, held; against the frequency domain and 8000 rpm --
    prof, ref = os.path.join(tmp, "prof"), os.path.join(tmp, "ref")
    run(["--set", "transient.duration=150 s", "--set",
         "transient.speed=[[0 s, 6000 rpm], [20 s, 6000 rpm], [25 s, 8000 rpm]]", "-o", prof])
    run(["--set", "transient.duration=150 s", "--set", "transient.speed=8000 rpm", "-o", ref])
    d = lib.dump(DUMP, os.path.join(prof, "transient.h5"))[0]
    t, rpm = d["/time"][2], d["/speed_rpm"][2]
    dT, ph = d[G + "journal_dT"][2], d[G + "journal_phase"][2]
    for tc, wc in ((20.0, 6000.0), (25.0, 8000.0)):
        k = [i for i in range(len(t)) if t[i] == tc]
        check(len(k) == 1 and abs(rpm[k[0]] - wc) < 1e-9,
              "a row on the corner %g s at %g rpm" % (tc, wc))
    k20 = t.index(20.0) if 20.0 in t else -1
    e, r = jd(prof), jd(ref)
    print("at 20 s (6000 rpm): dT %.5f K, %.3f deg; end (8000 rpm): dT %.6f K %.4f deg, "
          "frequency domain %.6f K %.4f deg; the 8000 rpm run %.6f K %.4f deg (fd %.6f K); "
          "%d rows" % (dT[k20], ph[k20] * 180 / math.pi, e["dT_C"], e["phase_deg"],
                       e["dT_frequency_domain_C"], e["phase_frequency_domain_deg"],
                       r["dT_C"], r["phase_deg"], r["dT_frequency_domain_C"], len(t)))
    check(abs(e["dT_C"] - dT[-1]) < 1e-15, "summary dT = last row")
    check(dT[k20] < 0.8 * e["dT_C"], "6000 rpm: a smaller hot spot (%.4f K)" % dT[k20])
    check(lib.close(e["dT_C"], e["dT_frequency_domain_C"], 0.01),
          "dT = frequency domain at 8000 rpm to 1 %")
    check(lib.dphase(e["phase_deg"], e["phase_frequency_domain_deg"]) < 1.0,
          "phase = frequency domain to 1 deg")
    check(lib.close(e["dT_C"], r["dT_C"], 0.005), "dT = the 8000 rpm run's to 0.5 %")
    check(lib.dphase(e["phase_deg"], r["phase_deg"]) < 0.1, "phase = the 8000 rpm run's to 0.1 deg")
    check(lib.close(e["dT_frequency_domain_C"], r["dT_frequency_domain_C"], 1e-4),
          "the frequency-domain estimates at 8000 rpm to 1e-4")
    check(e["window_error"] < 1e-3, "windows periodic at the end (%.1e)" % e["window_error"])
    # ---- 0 rpm in the profile: refused, located ----------------------------
    r0 = run(["--set", "transient.duration=30 s", "--set",
              "transient.speed=[[0 s, 8000 rpm], [10 s, 0 rpm]]", "-o",
              os.path.join(tmp, "x")], code=2)
    check("transient.speed[2][2]: expected a speed > 0 rpm" in r0.stderr,
          "0 rpm located: %s" % r0.stderr.strip())
lib.finish("cli_transient_morton_profile")
