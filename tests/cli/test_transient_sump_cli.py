#!/usr/bin/env python3
"""tpjb transient with transient.thermal.sump: the oil tank whose
temperature is the supply temperature (docs/theory/thermal_transient.md
§13), on florence-five-pad at THD (8000 rpm, 600 s from cold, a 20 L tank
with a 400 W/K cooler at 40 C, 20 W/K to ambient, a 500 W pump):

  * the tank's balance at every row: C dT/dt (its storage) = drains' heat
    + pump - cooler - ambient (round-off); the drains' heat is the
    bearing's heat_oil + heat_pads (THD: its pads store nothing);
  * the whole run's energy over time: the integral of dissipation + pump =
    the integrals of cooler + ambient + the journal's loss + the energy
    stored in tank and journal (C_t (T_t - T_0) + C_J (T_J - T_0)), the
    integrals by the trapezoidal rule over the error-controlled steps
    (asserted 0.5 % of the input);
  * every row's supply temperature the tank's within the step's solve
    tolerance (tol / 10 = 0.005 K);
  * the end: the tank settled (tau = rho c V / (UA + hA) = 82 s, 7 tau) at
    the closed-form steady state (dissipation + pump + UA T_c + hA T_a) /
    (UA + hA) within 0.05 K, and the bearing equals `tpjb run`'s static
    THD solution at the final supply temperature (T_max within 0.1 K,
    h_min within 0.1 %);
  * the huge-UA limit (UA = 1e9 W/K, coolant at the case's 40 C supply
    temperature): the run without a tank (T_max at the end within 1e-3 K,
    the tank within 1e-4 K of the coolant);
  * a rotor case (rotor-paper000-w1-tehd, 3 s, one tank for both TEHD
    bearings): the drains' heat the sum of both bearings' heat_oil and
    pads' back convection heat_sump, the tank's balance at every row;
  * bad keys exit 2, located: a negative volume, volume 0 without cooler
    and loss, an unknown key, a volume in the wrong unit, a missing
    volume;
  * segments of 60 s (the run's end within 0.01 K of one segment's);
    SIGKILL after a segment's checkpoint and --resume: transient.h5 (with
    /sump/) bit-identical to the uninterrupted segmented run's, the
    summary's tank energies equal.

Usage: test_transient_sump_cli.py TPJB TRANSIENT_H5_DUMP"""
import json
import os
import signal
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "florence-five-pad"
BASE = ["--set", "model.level=thd", "--set", "transient.duration=600 s"]
SUMP = ["--set", "transient.thermal.sump.volume=20 L",
        "--set", "transient.thermal.sump.cooler_UA=400 W/K",
        "--set", "transient.thermal.sump.coolant_temperature=40 degC",
        "--set", "transient.thermal.sump.ambient_hA=20 W/K",
        "--set", "transient.thermal.sump.pump_power=500 W"]
J = "/bearings/journal/"


def run(extra, code=0, base=BASE):
    r = subprocess.run([TPJB, "transient", CASE, *base, *extra], capture_output=True,
                       text=True)
    check(r.returncode == code, "%s: exit %d, expected %d (%s)"
          % (" ".join(extra), r.returncode, code, r.stderr.strip()[-400:]))
    return r


def result(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    return lib.dump(DUMP, os.path.join(folder, "transient.h5"))[0], s["transient"]


def trap(t, v, k0=1):
    """The integral over the rows k0.. (the first step: its end value, the
    implicit step's)."""
    tot = 0.0
    for k in range(k0, len(t)):
        h = t[k] - t[k - 1]
        tot += h * (v[k] if k == 1 else 0.5 * (v[k - 1] + v[k]))
    return tot


with tempfile.TemporaryDirectory() as tmp:
    d1 = os.path.join(tmp, "sump")
    run(SUMP + ["-o", d1])
    h, tr = result(d1)
    sd = tr["thermal"]["sump"]
    t = h["/time"][2]
    Tt, Ts = h["/sump/T_tank"][2], h["/sump/T_supply"][2]
    qin, qc, qa, st = (h["/sump/" + n][2] for n in ("heat_in", "heat_cooler",
                                                    "heat_ambient", "stored"))
    diss, oil, pads = (h[J + "thermal/" + n][2] for n in ("dissipation", "heat_oil",
                                                          "heat_pads"))
    jl, sj = h[J + "thermal/journal_loss"][2], h[J + "thermal/stored_journal"][2]
    TJ = h[J + "thermal/T_journal"][2]
    n = len(t)
    check(n > 10 and len(Tt) == n, "rows: %d and %d" % (n, len(Tt)))
    T0, P = Tt[0], 500.0
    check(abs(T0 - 313.15) < 1e-12, "initial tank %.6f K" % T0)
    worst_tank = worst_in = worst_sup = 0.0
    for k in range(1, n):
        worst_tank = max(worst_tank, abs(st[k] - (qin[k] + P - qc[k] - qa[k])) / diss[k])
        worst_in = max(worst_in, abs(qin[k] - (oil[k] + pads[k])) / diss[k])
        worst_sup = max(worst_sup, abs(Ts[k] - Tt[k]))
    check(worst_tank < 1e-10, "tank balance %.2e of the dissipation" % worst_tank)
    check(worst_in < 1e-12, "drains' heat vs oil + pads %.2e" % worst_in)
    check(worst_sup <= 0.005, "supply vs tank %.2e K (> 0.005 K)" % worst_sup)
    print("rows %d: tank balance %.1e, drains %.1e, |T_supply - T_tank| <= %.1e K"
          % (n, worst_tank, worst_in, worst_sup))
    # the whole run's energy
    Ct, Cj = sd["capacity_J_K"], tr["thermal"]["journal_capacity_J_K"]
    e_in = trap(t, diss) + P * t[-1]
    e_out = trap(t, qc) + trap(t, qa) + trap(t, jl)
    e_st = Ct * (Tt[-1] - T0) + Cj * (TJ[-1] - T0)
    closure = trap(t, [diss[k] - oil[k] - pads[k] - (jl[k] + sj[k]) if k else 0.0
                       for k in range(n)])
    rel = (e_in - e_out - e_st - closure) / e_in
    check(abs(rel) < 5e-3, "energy over the run: %.3e of the input" % rel)
    check(abs(sd["energy_to_cooler_J"] - trap(t, qc)) < 1e-6 * e_in,
          "summary energy_to_cooler_J %.6g vs %.6g" % (sd["energy_to_cooler_J"],
                                                      trap(t, qc)))
    print("energy: in %.6g J, out %.6g J, stored %.6g J (tank %.6g): %.2e of the input"
          % (e_in, e_out, e_st, Ct * (Tt[-1] - T0), rel))
    # the end: the closed-form steady tank, the static bearing there
    Tinf = (diss[-1] + P + 400.0 * 313.15 + 20.0 * 293.15) / 420.0
    check(abs(Tt[-1] - Tinf) < 0.05, "tank %.4f K, steady %.4f K" % (Tt[-1], Tinf))
    check(abs(sd["T_tank_C"] + 273.15 - Tt[-1]) < 1e-9, "summary T_tank_C")
    r = subprocess.run([TPJB, "run", CASE, "--set", "model.level=thd", "--set",
                        "operating.supply.temperature=%.17g K" % Ts[-1], "--json"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "tpjb run at the final supply: exit %d" % r.returncode)
    sr = json.loads(r.stdout)
    Tm, hm = h[J + "thermal/T_max"][2][-1], h[J + "h_min"][2][-1]
    dT, dh = Tm - 273.15 - sr["T_max_C"], hm / sr["h_min_m"] - 1.0
    check(abs(dT) < 0.1 and abs(dh) < 1e-3,
          "end: T_max %.4f C (static %.4f C), h_min %.6g um (static %.6g um)"
          % (Tm - 273.15, sr["T_max_C"], 1e6 * hm, 1e6 * sr["h_min_m"]))
    print("end: tank %.4f C (steady %.4f C), T_max %+.1e K, h_min %+.1e from tpjb run "
          "at %.4f C" % (Tt[-1] - 273.15, Tinf - 273.15, dT, dh, Ts[-1] - 273.15))

    # the huge-UA limit: today's fixed supply temperature
    d2, d3 = os.path.join(tmp, "ua"), os.path.join(tmp, "fixed")
    run(["--set", "transient.thermal.sump.volume=20 L",
         "--set", "transient.thermal.sump.cooler_UA=1e9 W/K", "-o", d2])
    run(["--set", "transient.thermal=true", "-o", d3])
    ha, _ = result(d2)
    hf, _ = result(d3)
    ta, tf = ha[J + "thermal/T_max"][2], hf[J + "thermal/T_max"][2]
    dlim = abs(ta[-1] - tf[-1])
    dtank = max(abs(x - 313.15) for x in ha["/sump/T_tank"][2])
    check(dlim < 1e-3, "huge UA: T_max %.6f K vs fixed supply %.6f K" % (ta[-1], tf[-1]))
    check(dtank < 1e-4, "huge UA: tank %.2e K off the coolant" % dtank)
    check("/sump/T_tank" not in hf, "no tank: no /sump/")
    print("huge UA: T_max %.1e K from the fixed supply's run, tank within %.1e K"
          % (dlim, dtank))

    # a rotor case: one tank for both TEHD bearings (rotor-paper000-w1-tehd, 3 s)
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases",
                       "rotor-paper000-w1-tehd.yaml")
    with open(src) as f:
        text = f.read()
    check("  thermal:\n    rotating_journal: {}\n" in text, "the rotor case's transient section")
    yml = os.path.join(tmp, "rotor-sump.yaml")
    with open(yml, "w") as f:
        f.write(text.replace("duration: 240 s", "duration: 3 s").replace(
            "  thermal:\n    rotating_journal: {}\n", "  thermal:\n    sump: {volume: 50 L, cooler_UA: 2000 W/K, "
            "ambient_hA: 30 W/K, pump_power: 300 W}\n"))
    d4 = os.path.join(tmp, "rotor")
    r = subprocess.run([TPJB, "transient", yml, "-o", d4], capture_output=True, text=True)
    check(r.returncode == 0, "rotor case: exit %d (%s)" % (r.returncode, r.stderr[-300:]))
    hr, trr = result(d4)
    names = [b["bearing"] for b in trr["thermal"]["bearings"]]
    check(len(names) == 2, "rotor case: bearings %s" % names)
    qin, qc, qa, st = (hr["/sump/" + n][2] for n in ("heat_in", "heat_cooler",
                                                     "heat_ambient", "stored"))
    wt = wi = 0.0
    for k in range(1, len(qin)):
        drains = sum(hr["/bearings/%s/thermal/%s" % (b, q)][2][k]
                     for b in names for q in ("heat_oil", "heat_sump"))
        wi = max(wi, abs(qin[k] - drains) / qin[k])
        wt = max(wt, abs(st[k] - (qin[k] + 300.0 - qc[k] - qa[k])) / qin[k])
    check(wi < 1e-12, "rotor: drains' heat vs both bearings' oil + pads' sump %.2e" % wi)
    check(wt < 1e-10, "rotor: tank balance %.2e" % wt)
    for b in names:
        sup = hr["/bearings/%s/thermal/T_max" % b][2]
        check(len(sup) == len(qin), "rotor: %s rows" % b)
    print("rotor case: %d rows, drains = both bearings' oil + pads' back convection "
          "(%.1e), tank balance %.1e, T_tank %.4f C" % (len(qin), wi, wt,
                                                       trr["thermal"]["sump"]["T_tank_C"]))

    # bad keys: exit 2, located
    bad = [("transient.thermal.sump.volume=-1 L", "transient.thermal.sump.volume"),
           ("transient.thermal.sump.volume=0 L", "transient.thermal.sump.volume"),
           ("transient.thermal.sump.colour=1", "transient.thermal.sump.colour"),
           ("transient.thermal.sump.volume=3 m", "transient.thermal.sump.volume"),
           ("transient.thermal.sump.cooler_UA=5 W/K", "volume")]
    for kv, where in bad:
        r = run(["--set", kv, "-o", os.path.join(tmp, "bad")], code=2)
        check(where in r.stderr, "%s: %s" % (kv, r.stderr.strip()[-300:]))
    print("bad keys: %d refused (exit 2)" % len(bad))

    # segments of 60 s, SIGKILL after a segment's checkpoint, --resume: the
    # uninterrupted segmented run's transient.h5 bit for bit (the tank's
    # series in the checkpoint); the segmented run within 0.01 K of one
    SEG = SUMP + ["--set", "transient.checkpoint_interval=60 s"]
    d5, d6 = os.path.join(tmp, "seg"), os.path.join(tmp, "kill")
    run(SEG + ["-o", d5])
    h5s, _ = result(d5)
    dseg = abs(h5s["/sump/T_tank"][2][-1] - Tt[-1])
    check(dseg < 0.01, "10 segments: tank %.2e K from one segment's" % dseg)
    argv = [TPJB, "transient", CASE, *BASE, *SEG, "-o", d6]
    p, _, tk = lib.stop_after_segment(argv, d6, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "SIGKILL mid-way: %s" % p.returncode)
    r = run(SEG + ["-o", d6, "--resume", "--json"])
    check(json.loads(r.stdout)["transient"].get("resumed") is True, "resumed")
    hk, trk = result(d6)
    check(sorted(h5s) == sorted(hk), "resumed: the datasets")
    diff = [k for k in h5s if k in hk and [x.hex() for x in h5s[k][2]] !=
            [x.hex() for x in hk[k][2]]]  # bits, NaN included (row 0 has no film)
    check(not diff, "tank resumed after SIGKILL at %s s: bit-identical, differ: %s"
          % (tk, diff))
    check(trk["thermal"]["sump"]["energy_to_cooler_J"] ==
          json.load(open(os.path.join(d5, "summary.json")))["transient"]["thermal"]["sump"][
              "energy_to_cooler_J"], "resumed: the summary's energy_to_cooler_J")
    print("segments: tank %.1e K from one segment's; SIGKILL at %s s + --resume: "
          "bit-identical" % (dseg, tk))

lib.finish("test_transient_sump_cli")
