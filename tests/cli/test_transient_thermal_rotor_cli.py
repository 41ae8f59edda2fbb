#!/usr/bin/env python3
"""tpjb transient with transient.thermal on a rotor case
(docs/theory/thermal_transient.md §11) through the command line, on the
built-in rotor-paper000-w1-tehd (W1 on two TEHD five-pad bearings with
the supply plant), its first 3 s:

  * exit 0; transient.final per bearing (NDE, DE) with tpjb run's keys and
    the supply plant's (supply); transient.thermal with the run's step
    counts and bearings: [NDE, DE] with the bearing case's thermal keys;
  * transient.h5: /time (steps + 1 rows from 0), each bearing's series
    under /bearings/<name>/ (thermal/T_max, h_min, thermal/pads/T_max
    time x 5), the last rows equal to the summary (1e-12);
  * the loads: the NDE bearing (next to the overhung disc) carries more;
  * each bearing's heat balance in every row: pads = sump + stored, the
    journal's heat = its storage (adiabatic), 1e-3 of the dissipation;
  * refusals (exit 2, located FILE:LINE:COL: key): an HD bearing on the
    rotor (rotor.bearings[1].case), a journal unbalance in
    transient.thermal.rotating_journal (the rotor's drives it), a
    speed of 0 rpm in a profile with the rotating journals
    (transient.speed[2][2]); --resume with them from a folder without a
    checkpoint (exit 2);
  * a constant profile [[0 s, 8000 rpm], [1.5 s, 8000 rpm]] with the
    rotating journals: the single-speed run's transient.h5 and
    transient.morton bit for bit (thermal_transient.md §12).
    Speed profiles, segments and --resume without them:
    cli_transient_thermal_rotor_profile; with them:
    cli_transient_morton_resume;
  * the rotating journals (thermal_transient.md §12):
    transient.journal_temperature_difference per bearing, transient.morton,
    the last rows of journal_dT and bow_unbalance equal to the summary,
    /rotor/response_1x at the response nodes;
  * --plots (thermal_transient.md §12): per bearing thermal_temperatures,
    thermal_film, thermal_morton and thermal_polar (<figure>_<bearing>),
    and thermal_rotor_morton (PNG, SVG); the SVGs' lines read back: the
    bow's unbalance per bearing and the 1x amplitude at the response
    nodes, each bearing's dT and phase, are the series of transient.h5
    mapped onto the panels' boxes with the plot's ranges (0.06 px).

Usage: test_transient_thermal_rotor_cli.py TPJB TRANSIENT_H5_DUMP"""
import json
import os
import re
import struct
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "rotor-paper000-w1-tehd"
SETS = ["--set", "transient.duration=3 s"]
NAMES = ["NDE", "DE"]
lib.lsan_suppress_plotting()  # --plots under an ASan build


def same_bits(h, hb, what):
    """Both files hold the same datasets, every value the same bits (NaN
    included, which == would call different)."""
    check(sorted(hb) == sorted(h), "%s: datasets" % what)
    bad = [k for k in h if k in hb and
           [struct.pack("<d", x) for x in h[k][2]] != [struct.pack("<d", x) for x in hb[k][2]]]
    for k in bad:
        print("  %s differs" % k)
    check(not bad, "%s: transient.h5 bit for bit (%d datasets differ)" % (what, len(bad)))

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "o")
    r = subprocess.run([TPJB, "transient", CASE, *SETS, "-o", out, "--plots"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "exit %d: %s" % (r.returncode, r.stderr[-2000:]))
    s = json.load(open(os.path.join(out, "summary.json")))
    tr = s["transient"]
    th = tr["thermal"]
    fb = tr["final"]["bearings"]
    check([b["bearing"] for b in fb] == NAMES, "final bearings %s" % [b["bearing"] for b in fb])
    check([b["bearing"] for b in th["bearings"]] == NAMES, "thermal bearings")
    keys = {"journal", "film_force_N", "h_min_m", "p_max_Pa", "pads", "supply"}
    check(all(keys <= set(b) for b in fb), "final keys %s" % sorted(fb[0]))
    check(all({"header_pressure_Pa", "grooves", "total_flow_m3s"} <= set(b["supply"])
              for b in fb), "supply keys")
    check(all(len(b["supply"]["grooves"]) == 5 for b in fb), "5 grooves each")
    tkeys = {"T_max_C", "T_journal_C", "h_min_m", "heat", "pads", "settle_time_s"}
    check(all(tkeys <= set(b) for b in th["bearings"]), "thermal keys %s" %
          sorted(th["bearings"][0]))
    check(th["steps"] > 5 and "steps" not in th["bearings"][0], "the run's steps once")
    d, _ = lib.dump(DUMP, os.path.join(out, "transient.h5"))
    t = d["/time"][2]
    check(abs(t[-1] - 3.0) < 1e-12 and t[0] == 0.0, "times 0 .. %g" % t[-1])
    check(len(t) == th["steps"] + 1 == tr["samples"], "rows = steps + 1")
    loads = []
    for name, f, b in zip(NAMES, fb, th["bearings"]):
        g = "/bearings/%s/" % name
        Tm = d[g + "thermal/T_max"][2]
        hm = d[g + "h_min"][2]
        check(len(Tm) == len(t), "%s: %d rows" % (name, len(Tm)))
        check(d[g + "thermal/pads/T_max"][1] == "%dx5" % len(t), "%s: pads dims" % name)
        check(lib.close(Tm[-1] - 273.15, b["T_max_C"], 1e-12), "%s: T_max %r, summary %r" %
              (name, Tm[-1] - 273.15, b["T_max_C"]))
        check(lib.close(hm[-1], f["h_min_m"], 1e-12), "%s: h_min" % name)
        check(lib.close(hm[-1], b["h_min_m"], 1e-12), "%s: thermal h_min" % name)
        D = d[g + "thermal/dissipation"][2]
        hp, hs, sp = (d[g + "thermal/" + k][2] for k in ("heat_pads", "heat_sump", "stored_pads"))
        hj, sj = d[g + "thermal/heat_journal"][2], d[g + "thermal/stored_journal"][2]
        bp = max(abs(a - x - y) / z for a, x, y, z in zip(hp[1:], hs[1:], sp[1:], D[1:]))
        bj = max(abs(a - x) / z for a, x, z in zip(hj[1:], sj[1:], D[1:]))
        print("%s: T_max %.3f C, h_min %.3f um at 3 s; balance pads %.1e, journal %.1e" %
              (name, b["T_max_C"], 1e6 * f["h_min_m"], bp, bj))
        check(bp < 1e-3 and bj < 1e-3, "%s: balances %.1e %.1e" % (name, bp, bj))
        check(Tm[-1] > Tm[1] > 313.15, "%s: warms" % name)
        loads.append(f["film_force_N"][1])
    check(loads[0] > loads[1] > 0, "NDE carries more: %s" % loads)
    # the rotating journals and the loop in time (§12)
    jd = tr["journal_temperature_difference"]
    check([e["bearing"] for e in jd] == NAMES, "journal dT bearings %s" % jd)
    for name, e in zip(NAMES, jd):
        g = "/bearings/%s/thermal/" % name
        check(lib.close(d[g + "journal_dT"][2][-1], e["dT_C"], 1e-12), "%s: journal_dT" % name)
        check(e["dT_C"] > 0 and e["windows"] >= th["steps"],
              "%s: dT %r, windows %r" % (name, e["dT_C"], e["windows"]))
        bw = d[g + "bow_unbalance"][2]
        check(lib.close(bw[-2], e["bow_unbalance_kg_m"], 1e-12), "%s: bow %r %r" %
              (name, bw[-2:], e["bow_unbalance_kg_m"]))
    mo = tr["morton"]
    check(mo["verdict"] in ("stable", "unstable", "undecided") and mo["feedback"] is True and
          mo["plane_m"] == 0, "morton %s" % mo)
    check([x["at_m"] for x in mo["response"]] == [0, 0.215, 1.25, 2.285], "response nodes")
    rs = d["/rotor/response_1x"]
    check(rs[1] == "%dx4" % len(t), "response_1x dims %s" % rs[1])
    check(lib.close(rs[2][-4], mo["response"][0]["amplitude_1x_m"], 1e-12), "response row")
    print("journal dT %s; morton %s (%s)" % ([round(e["dT_C"], 5) for e in jd], mo["verdict"],
                                            mo["reason"]))
    # the plots of the loop (§12)
    lib.plots(out, ["thermal_%s_%s" % (f, n) for f in ("temperatures", "film", "morton", "polar")
                    for n in NAMES] + ["thermal_rotor_morton"],
              ["transient_time", "thermal_morton", "thermal_polar"])
    n, nr = len(t), len(mo["response"])
    bows = [d["/bearings/%s/thermal/bow_unbalance" % b][2][0::2] for b in NAMES]
    resp = [rs[2][j::nr] for j in range(nr)]
    w = lib.check_drawn(os.path.join(out, "plots", "thermal_rotor_morton.svg"), t, [bows, resp],
                        "thermal_rotor_morton")
    print("thermal_rotor_morton: %d + %d lines read back within %.3f px" % (len(bows), nr, w))
    for name in NAMES:
        g = "/bearings/%s/thermal/" % name
        w = lib.check_drawn(os.path.join(out, "plots", "thermal_morton_%s.svg" % name), t,
                            [[d[g + "journal_dT"][2]], [d[g + "journal_phase"][2]]],
                            "thermal_morton_" + name)
        print("thermal_morton_%s: dT and phase read back within %.3f px" % (name, w))

    # a constant profile: the single-speed run bit for bit (§12)
    cp = os.path.join(tmp, "cp")
    rc = subprocess.run([TPJB, "transient", CASE, *SETS, "--set",
                         "transient.speed=[[0 s, 8000 rpm], [1.5 s, 8000 rpm]]", "-o", cp],
                        capture_output=True, text=True)
    check(rc.returncode == 0, "constant profile: exit %d: %s" % (rc.returncode, rc.stderr[-500:]))
    same_bits(lib.dump(DUMP, os.path.join(out, "transient.h5"))[0],
                lib.dump(DUMP, os.path.join(cp, "transient.h5"))[0], "constant profile")
    mc = json.load(open(os.path.join(cp, "summary.json")))["transient"]
    check(mc["morton"] == mo and
          mc["journal_temperature_difference"] == tr["journal_temperature_difference"],
          "constant profile: the same transient.morton and journal dT")

    # refusals, located
    os.makedirs(os.path.join(tmp, "r"))  # a folder without a checkpoint
    text = open(os.path.join("cases", CASE + ".yaml")).read()
    files = {}
    for tag, old, new in (
            ("hd", "case: florence-five-pad-tehd", "case: florence-five-pad"),
            ("rotating", "    rotating_journal: {}\n", "    rotating_journal: {unbalance: 2e-4}\n"),
            ("profile", "  speed: 8000 rpm\n", "  speed: [[0 s, 8000 rpm], [3 s, 0 rpm]]\n")):
        check(old in text, "%s: the built-in has %r" % (tag, old))
        files[tag] = os.path.join(tmp, tag + ".yaml")
        with open(files[tag], "w") as fo:
            fo.write(text.replace(old, new, 1))
    for what, argv, pat in (
            ("an HD bearing", [files["hd"]],
             r"hd\.yaml:\d+:\d+: rotor\.bearings\[1\]\.case: model\.level is hd"),
            ("the rotating journal", [files["rotating"]],
             r"rotating\.yaml:\d+:\d+: transient\.thermal\.rotating_journal\.unbalance: a journal "
             r"unbalance is for a bearing case"),
            ("0 rpm in a speed profile", [files["profile"]],
             r"profile\.yaml:\d+:\d+: transient\.speed\[2\]\[2\]: expected a speed > 0 rpm"),
            ("--resume without a checkpoint", [CASE, "-o", os.path.join(tmp, "r"), "--resume"],
             r"no checkpoint to resume from")):
        rr = subprocess.run([TPJB, "transient", *argv, *SETS], capture_output=True, text=True)
        check(rr.returncode == 2, "%s: exit %d: %s" % (what, rr.returncode, rr.stderr))
        check(re.search(pat, rr.stderr) is not None, "%s: %s" % (what, rr.stderr.strip()))
        print("%s: exit %d: %s" % (what, rr.returncode, rr.stderr.strip().splitlines()[-1]))

lib.finish("cli_transient_thermal_rotor")
