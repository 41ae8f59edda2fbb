#!/usr/bin/env bash
# End-to-end tests of the tpjb program: commands, exit codes, the summary
# document's contract keys (docs/user/cli.md) and the results folder.
# usage: test_cli.sh TPJB
set -u
TPJB=$1
fails=0 checks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { # NAME EXPECTED_EXIT COMMAND...
  local name=$1 want=$2; shift 2
  checks=$((checks + 1))
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    fails=$((fails + 1))
    echo "FAIL $name: exit $got, expected $want"; sed 's/^/  stderr: /' "$tmp/err" | head -5
  fi
}
check version 0 "$TPJB" --version
grep -q '^tpjb ' "$tmp/out" || { fails=$((fails+1)); echo "FAIL version text"; }
check help 0 "$TPJB" --help
check run-help 0 "$TPJB" run --help
check no-command 2 "$TPJB"
check bad-command 2 "$TPJB" frobnicate
check bad-option 2 "$TPJB" run --frob
check cases 0 "$TPJB" cases
for c in dtu-two-pad florence-five-pad plain-journal; do
  grep -q "^$c " "$tmp/out" || { fails=$((fails+1)); echo "FAIL cases lists $c"; }
done
# the descriptions in one column, two spaces after the longest name
checks=$((checks + 1))
python3 - "$tmp/out" <<'PY' || { fails=$((fails+1)); echo "FAIL cases: descriptions not in one column"; }
import re, sys
rows = [l.rstrip("\n") for l in open(sys.argv[1]) if l.strip()]
cols = {re.match(r"\S+ +", l).end() for l in rows}
w = max(len(l.split()[0]) for l in rows)
assert cols == {w + 2}, (cols, w)
PY
check cases-show 0 "$TPJB" cases show plain-journal
grep -q 'bearing:' "$tmp/out" || { fails=$((fails+1)); echo "FAIL cases show text"; }
check cases-show-unknown 2 "$TPJB" cases show nope
check run-default 0 "$TPJB" run
grep -q 'converged' "$tmp/out" || { fails=$((fails+1)); echo "FAIL default summary"; }
# --json: only the document on stdout, with every contract key
check run-json 0 "$TPJB" run florence-five-pad --json
python3 - "$tmp/out" <<'PY' || fails=$((fails+1))
import json, math, sys
d = json.load(open(sys.argv[1]))
keys = ["case", "model", "converged", "iterations", "residual", "speed_hz",
        "load_N", "journal", "sommerfeld", "h_min_m", "p_max_Pa", "T_max_C",
        "power_loss_W", "flow_m3s", "pads", "timing_s"]
miss = [k for k in keys if k not in d]
miss += ["journal." + k for k in ["e_x_m", "e_y_m", "eccentricity_ratio",
         "attitude_angle_deg", "temperature_C"] if k not in d["journal"]]
miss += ["flow_m3s." + k for k in ["leading_edge", "side_leakage"] if k not in d["flow_m3s"]]
pk = ["index", "pivot_angle_deg", "tilt_rad", "pivot_deflection_m", "force_N",
      "h_min_m", "p_max_Pa", "T_max_C", "T_75_C", "inlet_temperature_C", "flow_m3s"]
for p in d["pads"]:
    miss += ["pads[].%s" % k for k in pk if k not in p]
    miss += ["pads[].flow_m3s." + k for k in ["leading_edge", "trailing_edge", "side_leakage"] if k not in p["flow_m3s"]]
if miss:
    print("FAIL summary keys missing:", sorted(set(miss))); sys.exit(1)
if not (d["converged"] is True and len(d["pads"]) == 5 and abs(d["speed_hz"] - 8000/60) < 1e-9):
    print("FAIL summary values", d["converged"], len(d["pads"]), d["speed_hz"]); sys.exit(1)
def walk(x):
    if isinstance(x, float) and not math.isfinite(x): raise SystemExit("FAIL non-finite number")
    if isinstance(x, dict): [walk(v) for v in x.values()]
    if isinstance(x, list): [walk(v) for v in x]
walk(d)
PY
# --set with units, results folder
check run-out 0 "$TPJB" run plain-journal --set operating.speed="40 Hz" -o "$tmp/res"
for f in summary.json pad1.csv; do
  [ -s "$tmp/res/$f" ] || { fails=$((fails+1)); echo "FAIL results folder lacks $f"; }
done
python3 - "$tmp/res" <<'PY' || fails=$((fails+1))
import csv, json, sys
d = json.load(open(sys.argv[1] + "/summary.json"))
assert abs(d["speed_hz"] - 40.0) < 1e-9, d["speed_hz"]
rows = list(csv.DictReader(open(sys.argv[1] + "/pad1.csv")))
assert list(rows[0].keys()) == ["theta_deg", "z_m", "h_m", "p_Pa"], rows[0].keys()
pmax = max(float(r["p_Pa"]) for r in rows)
hmin = min(float(r["h_m"]) for r in rows)
assert abs(pmax - d["p_max_Pa"]) <= 1e-9 * pmax, (pmax, d["p_max_Pa"])
assert abs(hmin - d["pads"][0]["h_min_m"]) <= 1e-9 * hmin, (hmin, d["pads"][0]["h_min_m"])
PY
ls "$tmp/res" | grep -q tmp && { fails=$((fails+1)); echo "FAIL temporary file left"; }
# exit 3: no convergence, summary still written with converged false
check not-converged 3 "$TPJB" run dtu-two-pad --set solver.max_iter=1 --json
python3 -c "import json,sys; d=json.load(open('$tmp/out')); sys.exit(0 if d['converged'] is False and d['residual'] > 0 else 1)" \
  || { fails=$((fails+1)); echo "FAIL exit-3 summary"; }
# THD: the summary's thermal keys, the results folder's temperature
# fields, exit 3 when the outer iteration does not converge, a warning
check thd-run 0 "$TPJB" run dtu-two-pad --set model.level=thd --set mesh.circumferential=20 \
  --set mesh.axial=10 --set mesh.film=8 -o "$tmp/thd" --json
python3 - "$tmp/out" "$tmp/thd" <<'PY' || fails=$((fails+1))
import csv, json, sys
d = json.load(open(sys.argv[1]))
assert d["model"] == "thd" and d["converged"] is True
hb = d["heat_balance"]
assert abs(hb["closure_W"]) < 1e-8 * hb["dissipation_W"], hb
for p in d["pads"]:
    for k in ("T_max_C", "T_75_C", "inlet_temperature_C", "outlet_temperature_C",
              "T_max_at", "heat_balance", "starvation_risk"):
        assert k in p, k
assert d["stats"]["thd_iterations"] >= 2 and len(d["stats"]["thd_history_K"]) >= 2
rows = list(csv.DictReader(open(sys.argv[2] + "/pad2.csv")))
assert "T_face_C" in rows[0] and "T_mean_C" in rows[0], rows[0].keys()
tmax = max(float(r["T_mean_C"]) for r in rows)
assert tmax <= d["T_max_C"] + 1e-9, (tmax, d["T_max_C"])
cf = list(csv.DictReader(open(sys.argv[2] + "/pad2_crossfilm.csv")))
assert list(cf[0].keys()) == ["theta_deg", "xi", "y_m", "T_C"], cf[0].keys()
assert len(cf) == 20 * 8, len(cf)
PY
check thd-not-converged 3 "$TPJB" run dtu-two-pad --set model.level=thd --set solver.thd_max_iter=1 --json
python3 -c "import json,sys; d=json.load(open('$tmp/out')); sys.exit(0 if d['converged'] is False and d['stats']['thd_iterations'] == 1 else 1)" \
  || { fails=$((fails+1)); echo "FAIL THD exit-3 summary"; }
grep -q "THD: no convergence" "$tmp/err" || { fails=$((fails+1)); echo "FAIL THD exit-3 message"; }
check thd-starvation 0 "$TPJB" run dtu-two-pad --set model.level=thd --set mesh.circumferential=20 \
  --set mesh.axial=10 --set mesh.film=8 --set "model.mixing={form: carry_over, carry_over: 1}"
grep -q "warning: THD: a pad needs more oil" "$tmp/err" || { fails=$((fails+1)); echo "FAIL starvation warning"; }
grep -q "starvation risk" "$tmp/out" || { fails=$((fails+1)); echo "FAIL starvation in the table"; }
# the modal pad model's error in the printed summary, with a request for
# more Ritz vectors above 2 % (3.8 % at 20000 rpm with 16, 0.95 % at
# 8000 rpm: docs/theory/tehd.md section 2)
check tehd-modal-20k 0 "$TPJB" run florence-five-pad-tehd --set operating.speed="20000 rpm" \
  --set tehd.reduction=modal
grep -q "modal pads      16 Ritz vectors, error 3.8 %.*raise tehd.modes" "$tmp/out" \
  || { fails=$((fails+1)); echo "FAIL modal error request"; }
check tehd-modal-8k 0 "$TPJB" run florence-five-pad-tehd --set tehd.reduction=modal
grep -q "modal pads      16 Ritz vectors, error 0.95 %" "$tmp/out" && ! grep -q "raise tehd.modes" "$tmp/out" \
  || { fails=$((fails+1)); echo "FAIL modal error line"; }
# exit 4: journal outside the clearance in given-position mode
check no-solution 4 "$TPJB" run tests/cli/position-outside.yaml
# exit 2: bad input through the run command too
check bad-set 2 "$TPJB" run --set bearing.length=-1
check check-ok 0 "$TPJB" check cases/dtu-two-pad.yaml
# tpjb plot of a transient or envelope folder: what it is and what draws
# its plots, exit 2 (not "summary.json: pads: expected a list ...")
"$TPJB" transient florence-five-pad-transient -o "$tmp/tr" >/dev/null 2>&1
check plot-transient-folder 2 "$TPJB" plot "$tmp/tr"
checks=$((checks + 1))
grep -qF "is a results folder of tpjb transient, which tpjb plot does not redraw (its plots are drawn by the command: tpjb transient CASE -o $tmp/tr --plots)" "$tmp/err" \
  || { fails=$((fails+1)); echo "FAIL plot-transient-folder: $(cat "$tmp/err")"; }
"$TPJB" envelope florence-five-pad --set 'envelope.pad_clearance=[-5 um, 5 um]' -o "$tmp/en" >/dev/null 2>&1
check plot-envelope-folder 2 "$TPJB" plot "$tmp/en"
checks=$((checks + 1))
grep -qF "is a results folder of tpjb envelope" "$tmp/err" \
  || { fails=$((fails+1)); echo "FAIL plot-envelope-folder: $(cat "$tmp/err")"; }
# a transient sampled every 100 s: the consistent initial condition is
# found on the system's time scale, not on 1e-3 of the output interval
# (IDACalcIC failed at t = 0, exit 3); the journal released at its
# equilibrium stays there: h_min and the film force are the static solve's
# to the integrator's tolerance (rtol 1e-6)
"$TPJB" run dtu-two-pad --json >"$tmp/static.json" 2>/dev/null
check transient-long-interval 0 "$TPJB" transient dtu-two-pad --set 'transient.duration=200 s' \
  --set 'transient.output_interval=100 s' --json
checks=$((checks + 1))
python3 - "$tmp/out" "$tmp/static.json" <<'PY' || { fails=$((fails+1)); echo "FAIL transient-long-interval: not the equilibrium"; }
import json, sys
t = json.load(open(sys.argv[1]))["transient"]
s = json.load(open(sys.argv[2]))
f = t["final"]
assert t["samples"] == 3 and f["time_s"] == 200, (t["samples"], f["time_s"])
assert abs(f["h_min_m"] / s["h_min_m"] - 1) < 1e-6, (f["h_min_m"], s["h_min_m"])
assert abs(f["film_force_N"][1] - 700) < 700e-6 and abs(f["film_force_N"][0]) < 700e-6, f["film_force_N"]
PY
echo "test_cli: $checks checks, $fails failed"
[ "$fails" = 0 ]
