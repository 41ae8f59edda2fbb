#!/usr/bin/env python3
"""tpjb transient through the command line (the built-in case
florence-five-pad-transient: the rigid journal released 0.5 um off its
equilibrium at 8000 rpm, 50 ms, 501 samples, 5 segments of 10 ms).

Against independent references:
  * transient.h5: the datasets, their shapes and units; sample k at k dt;
  * the summary's final state equals the h5's last sample;
  * the summary's 1x orbit equals a direct DFT of the h5 samples (here);
  * the free decay (a two-channel Prony fit of X, Y here) equals the rotor
    mode of `tpjb stability` (full state space, same mass) within 1 %;
  * a run killed with SIGKILL after its first checkpoint, resumed, gives
    the uninterrupted run's transient.h5 bit for bit; so does a run
    stopped by SIGINT (exit 130) and resumed;
  * released at rest at the bearing centre, the journal settles at the
    static equilibrium of `tpjb run`;
  * a speed profile: the samples' speeds are the profile's, and after the
    ramp the journal rests at `tpjb run`'s equilibrium at the last speed;
  * a harmonic force at 1x: the steady orbit equals the linear response
    with `tpjb coeffs`' full matrices within 1 % and 1 deg;
  * refusals: a resume of another case, a resume without a checkpoint,
    a profile from rest with initial: equilibrium, --plots without -o,
    exit 2; a film closed at the start, exit 4 with the time and the pad;
  * --plots: the orbit, traces and pad tilts; on a ramp the waterfall too,
    not at a constant speed;
  * a film closing at the roughness (bearing.roughness just above the
    run's lowest h_min): exit 4 at a time between the uninterrupted run's
    samples that bracket the crossing.

Usage: test_transient_cli.py TPJB TRANSIENT_H5_DUMP"""
import cmath
import json
import math
import os
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check, close

lib.lsan_suppress_plotting()

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "florence-five-pad-transient"


def run(*args, **kw):
    return subprocess.run([TPJB, "transient", CASE] + list(args), capture_output=True,
                          text=True, **kw)


def dump(path):
    return lib.dump(DUMP, path)[0]


tmp = tempfile.mkdtemp(prefix="tpjb_transient_")
A, B, C = (os.path.join(tmp, n) for n in "ABC")

# ---- the uninterrupted run ---------------------------------------------------
r = run("-o", A, "--json")
check(r.returncode == 0, "run: exit %d: %s" % (r.returncode, r.stderr))
doc = json.loads(r.stdout)
tr = doc["transient"]
for k in ("simulated_s", "wall_s", "steps", "rejected_steps", "film_solves", "jacobians",
          "final", "orbits"):
    check(k in tr, "summary key transient.%s" % k)
with open(os.path.join(A, "summary.json")) as f:
    check(json.load(f)["transient"]["final"] == tr["final"], "summary.json == --json")
check(tr["simulated_s"] == 0.05 and tr["samples"] == 501 and not tr["stopped"],
      "simulated %s s, %s samples" % (tr["simulated_s"], tr["samples"]))
check(tr["steps"] > 100 and tr["jacobians"] > 0, "counters %s" % tr)
# the default films between exact solves: the expansion (transient.md T17)
# at the tolerance rtol; IDA's residuals answered by it, the exact solves
# (film_solves) the samples' and its checks, its renewals in `jacobians`
# (the exact path's Jacobian reuse, T16, is verify_transient_jacobian's)
fm = tr["films"]
check(fm["model"] == "expansion" and fm["tolerance"] == tr["rtol"],
      "films %s" % fm)
check(fm["expanded_residuals"] > tr["steps"] and fm["renewals"] >= 1 and
      fm["renewals"] <= tr["jacobians"] and fm["checks"] >= 1 and
      0.0 <= fm["largest_error"] < 10.0, "films %s, counters %s" % (fm, tr))
check(tr["film_solves"] < tr["steps"] + tr["samples"],
      "exact solves %s against %s steps + %s samples" % (tr["film_solves"], tr["steps"],
                                                          tr["samples"]))
h = dump(os.path.join(A, "transient.h5"))
n = 501
want = {"/time": "s", "/speed_rpm": "rpm", "/bearings/journal/journal_x": "m",
        "/bearings/journal/journal_y": "m", "/bearings/journal/force_x": "N",
        "/bearings/journal/force_y": "N", "/bearings/journal/h_min": "m",
        "/bearings/journal/p_max": "Pa", "/bearings/journal/pads/tilt": "rad",
        "/bearings/journal/pads/pitch": "rad", "/bearings/journal/pads/pivot": "m"}
for name, unit in want.items():
    check(name in h and h[name][0] == unit, "dataset %s units %s" % (name, unit))
    if name in h:
        dims = "%dx5" % n if "/pads/" in name else "%d" % n
        check(h[name][1] == dims, "%s dims %s, expected %s" % (name, h[name][1], dims))
t = h["/time"][2]
check(all(abs(t[k] - k * 1e-4) <= 1e-15 for k in range(n)), "sample k at k dt")
check(all(abs(v - 8000.0) < 1e-9 for v in h["/speed_rpm"][2]), "speed 8000 rpm")
X, Y = h["/bearings/journal/journal_x"][2], h["/bearings/journal/journal_y"][2]

# the final state: the last sample
fin = tr["final"]
check(close(fin["journal"]["e_x_m"], X[-1], 1e-12, 1e-22), "final e_x %s %s" %
      (fin["journal"]["e_x_m"], X[-1]))
check(close(fin["journal"]["e_y_m"], Y[-1], 1e-12), "final e_y")
check(close(fin["h_min_m"], h["/bearings/journal/h_min"][2][-1], 1e-12), "final h_min")
check(close(fin["p_max_Pa"], h["/bearings/journal/p_max"][2][-1], 1e-12), "final p_max")
check(close(fin["film_force_N"][1], h["/bearings/journal/force_y"][2][-1], 1e-12),
      "final force_y")
tilt = h["/bearings/journal/pads/tilt"][2]
for i in range(5):
    check(close(fin["pads"][i]["tilt_rad"], tilt[5 * (n - 1) + i], 1e-12), "pad tilt %d" % i)
# released from equilibrium, the film carries the load again at the end
check(close(fin["film_force_N"][1], 2207.25, 1e-6) and abs(fin["film_force_N"][0]) < 1e-3,
      "film force at the end %s" % fin["film_force_N"])

# the orbit: a direct DFT of the last 5 revolutions' samples (mean removed)
orb = tr["orbits"][0]
w = 8000 * 2 * math.pi / 60
N = round(5 * 2 * math.pi / (w * 1e-4))
check(orb["samples"] == N and orb["bearing"] == "journal", "orbit window %s" % orb)
amp = []
for u in (X, Y):
    seg = u[n - N:]
    mean = sum(seg) / N
    z = sum((seg[j] - mean) * cmath.exp(-1j * w * t[n - N + j]) for j in range(N)) * 2 / N
    amp.append(z)
check(close(orb["amplitude_x_m"], abs(amp[0]), 1e-9), "1x |X| %s %s" %
      (orb["amplitude_x_m"], abs(amp[0])))
check(close(orb["amplitude_y_m"], abs(amp[1]), 1e-9), "1x |Y|")
check(abs(orb["phase_deg"] - math.degrees(cmath.phase(amp[0]))) < 1e-6, "1x phase X")
check(abs(orb["phase_y_deg"] - math.degrees(cmath.phase(amp[1]))) < 1e-6, "1x phase Y")
pp = max(max(X[n - N:]) - min(X[n - N:]), max(Y[n - N:]) - min(Y[n - N:]))
check(close(orb["peak_to_peak_m"], pp, 1e-12), "peak to peak")

# the free decay against tpjb stability's rotor mode: Prony, order 2, both
# channels (one recurrence u_k = a1 u_{k-1} + a2 u_{k-2}), 3-15 ms after
# the release (the pads' real modes, -1.3e3 1/s and faster, have died)
st = subprocess.run([TPJB, "stability", CASE, "--json"], capture_output=True, text=True)
check(st.returncode == 0, "stability exit %d" % st.returncode)
rm = json.loads(st.stdout)["stability"]["full_state_space"]["rotor_mode"]
S = [[0.0, 0.0], [0.0, 0.0]]
rhs = [0.0, 0.0]
for u in (X, Y):
    d = [(v - u[-1]) * 1e6 for v in u]
    for k in range(32, 151):
        row = (d[k - 1], d[k - 2])
        for i in range(2):
            rhs[i] += row[i] * d[k]
            for j in range(2):
                S[i][j] += row[i] * row[j]
det = S[0][0] * S[1][1] - S[0][1] * S[1][0]
a1 = (rhs[0] * S[1][1] - S[0][1] * rhs[1]) / det
a2 = (S[0][0] * rhs[1] - S[1][0] * rhs[0]) / det
zr = (a1 + cmath.sqrt(a1 * a1 + 4 * a2)) / 2
s = cmath.log(zr) / 1e-4
print("free decay: transient s = %.6g %+.6gi, stability %.6g %+.6gi" %
      (s.real, abs(s.imag), rm["eigenvalue_real_1_s"], rm["damped_frequency_rad_s"]))
check(close(abs(s.imag), rm["damped_frequency_rad_s"], 0.01), "damped frequency within 1 %")
check(close(s.real, rm["eigenvalue_real_1_s"], 0.01), "decay rate within 1 %")
check(close(tr["journal_mass_kg"], 2207.25 / 9.80665, 1e-12), "journal mass |W|/g")


# released at rest at the bearing centre, the journal settles at the static
# equilibrium of `tpjb run` (the decay over 20 ms is e^-10 of the rotor mode)
eq = json.loads(subprocess.run([TPJB, "run", CASE, "--json"], capture_output=True,
                               text=True).stdout)
r = run("--set", "transient.initial=rest", "--set", "transient.duration=20 ms",
        "--set", "transient.orbit_revolutions=1", "--json")
check(r.returncode == 0, "from rest: exit %d: %s" % (r.returncode, r.stderr))
if r.returncode == 0:
    fr = json.loads(r.stdout)["transient"]["final"]
    Cb = 70e-6
    for key in ("e_x_m", "e_y_m"):
        check(abs(fr["journal"][key] - eq["journal"][key]) < 1e-3 * Cb,
              "from rest %s %g vs equilibrium %g" % (key, fr["journal"][key],
                                                     eq["journal"][key]))
    for i in range(5):
        check(close(fr["pads"][i]["tilt_rad"], eq["pads"][i]["tilt_rad"], 1e-3),
              "from rest pad %d tilt %g vs %g" % (i + 1, fr["pads"][i]["tilt_rad"],
                                                 eq["pads"][i]["tilt_rad"]))

# ---- nothing excites the journal: its 1x orbit is below the resolution -------
# (an orbit of about 1e-19 m, rounding in the film forces: the phase of
# noise is unknown, so null, never a number)
r = run("-o", os.path.join(tmp, "rest"), "--json", "--set", "transient.duration=0.1 s",
        "--set", "transient.perturbation.displacement=[0, 0]",
        "--set", "transient.perturbation.velocity=[0, 0]")
check(r.returncode == 0, "rest: exit %d: %s" % (r.returncode, r.stderr))
ob = json.loads(r.stdout)["transient"]["orbits"][0] if r.returncode == 0 else {}
res = ob.get("resolution_m") or 0
check(res > 0 and ob.get("amplitude_m", 1) < res, "rest orbit %s below resolution %s"
      % (ob.get("amplitude_m"), res))
check(all(ob.get(k, 0) is None for k in ("phase_deg", "phase_y_deg", "ellipse_angle_deg",
                                          "whirl")), "rest orbit phases null: %s" % ob)
check(tr["orbits"][0]["amplitude_m"] > tr["orbits"][0]["resolution_m"]
      and isinstance(tr["orbits"][0]["phase_deg"], float), "the perturbed orbit is resolved")

# ---- SIGKILL after the first checkpoint, then --resume -----------------------
ck = lib.kill_after_checkpoint([TPJB, "transient", CASE, "-o", B], B)
check(not os.path.exists(os.path.join(B, "summary.json")), "no summary after the kill")
check(ck["samples"] < 501, "checkpoint at %s samples" % ck["samples"])
r = run("-o", B, "--resume", "--json")
check(r.returncode == 0, "resume exit %d: %s" % (r.returncode, r.stderr))
rb = json.loads(r.stdout)["transient"] if r.returncode == 0 else {}
check(rb.get("resumed") is True and rb.get("samples") == 501, "resumed summary")
hb = dump(os.path.join(B, "transient.h5"))
lib.same_h5(h, hb, "resumed after SIGKILL")
check(rb.get("final") == tr["final"] and rb.get("orbits") == tr["orbits"],
      "resumed final state and orbit equal")
# the counters travel in the checkpoint: the resumed run's totals are the
# uninterrupted run's (the same segments, the same arithmetic)
for k in ("steps", "rejected_steps", "film_solves", "jacobians", "jacobians_reused",
          "factorizations"):
    check(rb.get(k) == tr.get(k), "resumed %s %s == %s" % (k, rb.get(k), tr.get(k)))

# a resume with another case is refused; so is one without a checkpoint
r = run("-o", B, "--resume", "--set", "operating.load=[0, -2500]")
check(r.returncode == 2 and "another case" in r.stderr, "resume of another case: %d %s" %
      (r.returncode, r.stderr))
r = run("-o", B, "--resume", "--set", "transient.rtol=1e-7")
check(r.returncode == 2 and "another case" in r.stderr, "resume with another section")
r = run("-o", os.path.join(tmp, "none"), "--resume")
check(r.returncode == 2 and "no checkpoint" in r.stderr, "resume without a checkpoint: "
      "%d %s" % (r.returncode, r.stderr))

# ---- SIGINT: a clean stop at the last checkpoint, exit 130, then resume ------
ck = lib.interrupt_after_checkpoint([TPJB, "transient", CASE, "-o", C], C)
hc = dump(os.path.join(C, "transient.h5"))
check(len(hc["/time"][2]) == ck["samples"], "after SIGINT the h5 holds the checkpoint's "
      "%s samples (%d)" % (ck["samples"], len(hc["/time"][2])))
r = run("-o", C, "--resume")
check(r.returncode == 0, "resume after SIGINT: %d %s" % (r.returncode, r.stderr))
hc = dump(os.path.join(C, "transient.h5"))
lib.same_h5(h, hc, "resumed after SIGINT")

# ---- a speed profile: 8000 -> 9000 rpm in 10 ms, then held -------------------
# /speed_rpm is the profile at every sample; 20 ms after the ramp (e^-10 of
# the rotor mode) the journal rests at `tpjb run`'s equilibrium at 9000 rpm
P = os.path.join(tmp, "profile")
r = run("-o", P, "--json", "--set", "transient.speed=[[0, 8000 rpm], [10 ms, 9000 rpm]]",
        "--set", "transient.duration=30 ms", "--set",
        "transient.perturbation.displacement=[0, 0]", "--set",
        "transient.orbit_revolutions=1")
check(r.returncode == 0, "profile: exit %d: %s" % (r.returncode, r.stderr))
if r.returncode == 0:
    fr = json.loads(r.stdout)["transient"]["final"]
    hp = dump(os.path.join(P, "transient.h5"))
    tp, sp = hp["/time"][2], hp["/speed_rpm"][2]
    check(len(sp) == 301 and all(abs(sp[k] - (8000 + 1000 * min(tp[k] / 0.01, 1.0))) < 1e-9
                                 for k in range(len(sp))), "profile speed at the samples")
    e9 = json.loads(subprocess.run([TPJB, "run", CASE, "--json", "--set",
                                    "operating.speed=9000 rpm"], capture_output=True,
                                   text=True).stdout)
    Cb = 70e-6
    moved = abs(e9["journal"]["e_y_m"] - eq["journal"]["e_y_m"])
    check(moved > 2e-3 * Cb, "9000 rpm equilibrium differs from 8000's by %g m" % moved)
    for key in ("e_x_m", "e_y_m"):
        check(abs(fr["journal"][key] - e9["journal"][key]) < 1e-4 * Cb,
              "after the ramp %s %g vs equilibrium at 9000 rpm %g" %
              (key, fr["journal"][key], e9["journal"][key]))
    for i in range(5):
        check(close(fr["pads"][i]["tilt_rad"], e9["pads"][i]["tilt_rad"], 1e-3),
              "after the ramp pad %d tilt" % (i + 1))


# ---- a harmonic force at 1x against the linear response ----------------------
# F_X = 100 N cos(phi + 30 deg): the steady 1x orbit equals the solution of
# (K - w^2 M + i w C) q = F with tpjb coeffs' full matrices (the pads' tilts
# with their inertia, the journal mass on X, Y) within 1 % and 1 deg
def csolve(A, b):
    n_ = len(b)
    A = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c_ in range(n_):
        piv = max(range(c_, n_), key=lambda i: abs(A[i][c_]))
        A[c_], A[piv] = A[piv], A[c_]
        for i in range(n_):
            if i != c_:
                f_ = A[i][c_] / A[c_][c_]
                A[i] = [A[i][j] - f_ * A[c_][j] for j in range(n_ + 1)]
    return [A[i][n_] / A[i][i] for i in range(n_)]


# (the exact films: the subject is the transient's own 1x response)
r = run("--json", "--set", "transient.forces=[{amplitude: [100 N, 0], frequency: 1x, "
        "phase: 30 deg}]", "--set", "transient.perturbation.displacement=[0, 0]",
        "--set", "transient.orbit_revolutions=2", "--set", "transient.film_model=exact")
check(r.returncode == 0, "forces: exit %d: %s" % (r.returncode, r.stderr))
cf = subprocess.run([TPJB, "coeffs", CASE, "--json"], capture_output=True, text=True)
check(cf.returncode == 0, "coeffs exit %d" % cf.returncode)
if r.returncode == 0 and cf.returncode == 0:
    ob = json.loads(r.stdout)["transient"]["orbits"][0]
    full = json.loads(cf.stdout)["coefficients_full"]
    Kf, Cf, Mf = full["K"], full["C"], [row[:] for row in full["M"]]
    mj = 2207.25 / 9.80665
    Mf[0][0] += mj
    Mf[1][1] += mj
    nd = len(Kf)
    Z = [[Kf[i][j] - w * w * Mf[i][j] + 1j * w * Cf[i][j] for j in range(nd)]
         for i in range(nd)]
    F = [0j] * nd
    F[0] = 100.0 * cmath.exp(1j * math.radians(30.0))
    q = csolve(Z, F)
    print("1x force response: transient |X| %.6g |Y| %.6g, linear %.6g %.6g" %
          (ob["amplitude_x_m"], ob["amplitude_y_m"], abs(q[0]), abs(q[1])))
    check(close(ob["amplitude_x_m"], abs(q[0]), 0.01), "force |X| %g vs linear %g" %
          (ob["amplitude_x_m"], abs(q[0])))
    check(close(ob["amplitude_y_m"], abs(q[1]), 0.01), "force |Y| %g vs linear %g" %
          (ob["amplitude_y_m"], abs(q[1])))
    dph = (ob["phase_deg"] - math.degrees(cmath.phase(q[0])) + 180) % 360 - 180
    check(abs(dph) < 1.0, "force phase X %g vs linear %g" %
          (ob["phase_deg"], math.degrees(cmath.phase(q[0]))))
    dph = (ob["phase_y_deg"] - math.degrees(cmath.phase(q[1])) + 180) % 360 - 180
    check(abs(dph) < 1.0, "force phase Y %g vs linear %g" %
          (ob["phase_y_deg"], math.degrees(cmath.phase(q[1]))))

# the same under the film expansion (T17): expanded about the orbit's centre
# (the static solution at each checkpoint segment's start, the mean of the
# last period), its 1x on the weak Y axis within 1 % and 1 deg of the linear
# response (renewed at the segments' starts on the orbit it was -2.6 %) with
# its samples exact (each checks the expansions, T17 "Samples"); with the
# samples from the expansion (the default) the complex 1x on Y within 1 %
# of the linear response plus 0.25 film_tol C_b: the expansion's own error
# in the motion between its 50-step checks (force within film_tol of the
# force scales, the force of a change of each coordinate by C_b; measured
# 0.18 film_tol C_b on this 2 film_tol C_b orbit)
r = run("--json", "--set", "transient.forces=[{amplitude: [100 N, 0], frequency: 1x, "
        "phase: 30 deg}]", "--set", "transient.perturbation.displacement=[0, 0]",
        "--set", "transient.orbit_revolutions=2", "--set", "transient.film_model=expansion",
        "--set", "transient.sample_films=exact")
check(r.returncode == 0, "forces, expansion: exit %d: %s" % (r.returncode, r.stderr))
if r.returncode == 0 and cf.returncode == 0:
    ob = json.loads(r.stdout)["transient"]["orbits"][0]
    check(json.loads(r.stdout)["transient"]["films"]["samples"] == "exact",
          "sample_films=exact: transient.films.samples")
    print("1x force response, expansion: |X| %.6g |Y| %.6g" %
          (ob["amplitude_x_m"], ob["amplitude_y_m"]))
    check(close(ob["amplitude_x_m"], abs(q[0]), 0.01), "expansion: force |X| %g vs linear %g" %
          (ob["amplitude_x_m"], abs(q[0])))
    check(close(ob["amplitude_y_m"], abs(q[1]), 0.01), "expansion: force |Y| %g vs linear %g" %
          (ob["amplitude_y_m"], abs(q[1])))
    dph = (ob["phase_y_deg"] - math.degrees(cmath.phase(q[1])) + 180) % 360 - 180
    check(abs(dph) < 1.0, "expansion: force phase Y %g vs linear %g" %
          (ob["phase_y_deg"], math.degrees(cmath.phase(q[1]))))
r = run("--json", "--set", "transient.forces=[{amplitude: [100 N, 0], frequency: 1x, "
        "phase: 30 deg}]", "--set", "transient.perturbation.displacement=[0, 0]",
        "--set", "transient.orbit_revolutions=2")
check(r.returncode == 0, "forces, expansion samples: exit %d: %s" % (r.returncode, r.stderr))
if r.returncode == 0 and cf.returncode == 0:
    sj = json.loads(r.stdout)["transient"]
    ob = sj["orbits"][0]
    check(sj["films"]["samples"] == "expansion", "default: transient.films.samples %s" %
          sj["films"]["samples"])
    qy = ob["amplitude_y_m"] * cmath.exp(1j * math.radians(ob["phase_y_deg"]))
    err = abs(qy - q[1])
    Cb = 70e-6  # florence-five-pad's C_b
    bound = 0.01 * abs(q[1]) + 0.25 * sj["films"]["tolerance"] * Cb
    print("1x force response, expansion samples: |Y| %.6g, phase %.4g deg; off the linear "
          "by %.3g m (%.3g film_tol C_b), bound %.3g m" %
          (ob["amplitude_y_m"], ob["phase_y_deg"], err,
           err / (sj["films"]["tolerance"] * Cb), bound))
    check(err <= bound, "expansion samples: 1x on Y %g m off the linear response, bound %g" %
          (err, bound))
    check(sj["film_solves"] * 10 < sj["samples"],
          "expansion samples: %d film solves for %d samples" % (sj["film_solves"], sj["samples"]))

# released 2 um off the equilibrium with the same force, one segment of
# 100 ms: the expansion starts at the release state (the static solution's
# is off there), is renewed along the decay and then, once the orbit is
# steady, about its centre (the mean of the last period); the 1x on Y within
# 1 % and 1 deg of the linear response (+31 %, +31 deg renewed on the
# orbit; +0.05 %, +0.15 deg measured)
r = run("--json", "--set", "transient.forces=[{amplitude: [100 N, 0], frequency: 1x, "
        "phase: 30 deg}]", "--set", "transient.perturbation.displacement=[2 um, 2 um]",
        "--set", "transient.orbit_revolutions=2", "--set", "transient.film_model=expansion",
        "--set", "transient.duration=100 ms", "--set", "transient.checkpoint_interval=100 ms")
check(r.returncode == 0, "forces, released, expansion: exit %d: %s" % (r.returncode, r.stderr))
if r.returncode == 0 and cf.returncode == 0:
    ob = json.loads(r.stdout)["transient"]["orbits"][0]
    print("1x force response, released, expansion: |X| %.6g |Y| %.6g" %
          (ob["amplitude_x_m"], ob["amplitude_y_m"]))
    check(close(ob["amplitude_y_m"], abs(q[1]), 0.01),
          "released, expansion: force |Y| %g vs linear %g" % (ob["amplitude_y_m"], abs(q[1])))
    dph = (ob["phase_y_deg"] - math.degrees(cmath.phase(q[1])) + 180) % 360 - 180
    check(abs(dph) < 1.0, "released, expansion: force phase Y %g vs linear %g" %
          (ob["phase_y_deg"], math.degrees(cmath.phase(q[1]))))

# ---- refusals -----------------------------------------------------------------
r = run("--set", "transient.speed=[[0, 0 rpm], [10 ms, 9000 rpm]]")
check(r.returncode == 2 and "transient.initial: initial: equilibrium needs a speed > 0" in
      r.stderr, "profile from 0: %s" % r.stderr)
r = run("--plots")
check(r.returncode == 2 and "--plots needs -o DIR" in r.stderr, "--plots: %s" % r.stderr)
# --plots: the three pictures, both formats, drawn from transient.h5
r = run("--plots", "-o", os.path.join(tmp, "P"), "--set", "transient.duration=10 ms",
        "--set", "transient.orbit_revolutions=1")
check(r.returncode == 0, "--plots exit %d: %s" % (r.returncode, r.stderr))
for name in ("transient_orbit", "transient_traces", "transient_pads"):
    for ext in ("png", "svg"):
        f = os.path.join(tmp, "P", "plots", name + "." + ext)
        check(os.path.exists(f) and os.path.getsize(f) > 1000, "plot %s" % f)
check(not os.path.exists(os.path.join(tmp, "P", "plots", "transient_waterfall.png")),
      "no waterfall at a constant speed")
# a ramp: the waterfall too
r = run("--plots", "-o", os.path.join(tmp, "W"), "--set", "transient.duration=20 ms",
        "--set", "transient.speed=[[0, 8000 rpm], [20 ms, 9000 rpm]]",
        "--set", "transient.orbit_revolutions=1")
check(r.returncode == 0, "--plots on a ramp: exit %d: %s" % (r.returncode, r.stderr))
for ext in ("png", "svg"):
    f = os.path.join(tmp, "W", "plots", "transient_waterfall." + ext)
    check(os.path.exists(f) and os.path.getsize(f) > 1000, "plot %s" % f)
r = run("--set", "transient.rtol=5")
check(r.returncode == 2 and "--set transient.rtol=5: transient.rtol: must be in" in r.stderr,
      "bad rtol: %s" % r.stderr)
r = subprocess.run([TPJB, "transient", "florence-five-pad"], capture_output=True, text=True)
check(r.returncode == 2 and "no transient section" in r.stderr, "no section: %s" % r.stderr)
# the journal started beyond the bearing clearance: the film is closed
r = run("--set", "transient.perturbation.displacement=[0, -80 um]")
check(r.returncode == 4 and "t = 0" in r.stderr and "pad" in r.stderr,
      "closed film: exit %d: %s" % (r.returncode, r.stderr))

# ---- a film closing at the roughness (bearing.roughness): exit 4 -----------------
# The uninterrupted run's h_min dips to its minimum within the first 10 ms;
# with the roughness just above that minimum the run stops there, with the
# time, the pad and h_min, between the samples of the uninterrupted run
# that bracket the crossing.
hm = h["/bearings/journal/h_min"][2]
kmin = min(range(n), key=lambda k: hm[k])
rough = hm[kmin] + 0.2 * (min(hm[:kmin]) - hm[kmin]) if kmin > 0 else None
check(rough is not None and 0 < t[kmin] < 0.05, "h_min's minimum inside the run (%s)" % kmin)
if rough is not None:
    R_ = os.path.join(tmp, "rough")
    r = run("-o", R_, "--set", "bearing.roughness=%r" % rough)
    k1 = next(k for k in range(n) if hm[k] <= rough)
    import re
    m = re.search(r"at t = ([0-9.e+-]+) s: pad (\d+): h_min = ([0-9.e+-]+) m <= the roughness "
                  r"([0-9.e+-]+) m", r.stderr)
    check(r.returncode == 4 and m is not None, "closed at the roughness: exit %d: %s" %
          (r.returncode, r.stderr))
    # a run that stopped at a closed film did not complete: the summary and
    # its printed header say so
    check("(complete)" not in r.stdout and "interrupted" not in r.stderr,
          "exit-4 header and message: %s %s" % (r.stdout[:120], r.stderr))
    sj = os.path.join(R_, "summary.json")
    if os.path.exists(sj):
        with open(sj) as f:
            check(json.load(f).get("completed") is False, "exit-4 summary completed false")
    if m:
        tf, hf, rf = float(m.group(1)), float(m.group(3)), float(m.group(4))
        print("roughness %.6g m: closed at t = %.6g s (samples %.4g..%.4g s), pad %s" %
              (rough, tf, t[k1 - 1], t[k1], m.group(2)))
        check(t[k1 - 1] - 1e-4 <= tf <= t[k1] + 1e-4, "closing time %g within [%g, %g]" %
              (tf, t[k1 - 1], t[k1]))
        check(close(rf, rough, 1e-4) and hf <= rf * (1 + 1e-4), "h_min %g <= roughness %g" %
              (hf, rf))
        hr = dump(os.path.join(R_, "transient.h5"))["/bearings/journal/h_min"][2]
        check(len(hr) < n and all(v > rough for v in hr),
              "the file holds the samples before the closing (%d), all above it" % len(hr))
    # below the run's minimum the film stays open
    r = run("--set", "bearing.roughness=%r" % (0.999 * hm[kmin]), "--set",
            "transient.duration=%r" % (t[kmin] + 2e-3), "--set", "transient.orbit_revolutions=1")
    check(r.returncode == 0, "roughness below the minimum: exit %d %s" % (r.returncode,
                                                                         r.stderr))
    # the same closing under the film expansion (transient.md T17: the films
    # are exact within twice the roughness, so that the closing is found at
    # IDA's trial states): exit 4 at a time between the same samples
    r = run("--set", "bearing.roughness=%r" % rough, "--set", "transient.film_model=expansion")
    me = re.search(r"at t = ([0-9.e+-]+) s: pad (\d+): h_min = ([0-9.e+-]+) m <= the roughness",
                   r.stderr)
    check(r.returncode == 4 and me is not None, "expansion: closed at the roughness: exit %d: %s"
          % (r.returncode, r.stderr))
    if me:
        te = float(me.group(1))
        print("expansion: closed at t = %.6g s, pad %s" % (te, me.group(2)))
        check(t[k1 - 1] - 1e-4 <= te <= t[k1] + 1e-4, "expansion: closing time %g within "
              "[%g, %g]" % (te, t[k1 - 1], t[k1]))

subprocess.run(["rm", "-rf", tmp])
lib.finish("test_transient_cli", "failed")
