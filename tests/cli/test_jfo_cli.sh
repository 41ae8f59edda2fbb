#!/usr/bin/env bash
# model.cavitation: jfo through the CLI (docs/theory/reynolds.md §7): run,
# coeffs and sweep exit 0 on a two axial-groove bearing, every pad's flows
# in the summary balance (lead = trail + sides to 1e-10 of the lead flow;
# under the Reynolds condition the top pad's do not), the case echo says
# jfo, THD runs with balanced flows, and the refusals (TEHD, an unfed
# 360 deg film) exit 2 located.
# usage: test_jfo_cli.sh TPJB
set -u
TPJB=$1
here=$(cd "$(dirname "$0")" && pwd)
HERE=$here
. "$here/post_lib.sh"
two=(--set bearing.geometry=two_axial_groove --set "bearing.groove_arc=4 deg"
     --set "bearing.journal_radius=0.2 m" --set "bearing.length=0.263 m"
     --set "bearing.clearance=194.6 um"
     --set "lubricant.viscosity={model: constant, mu: 0.019 Pa s}"
     --set "operating.speed=900 rpm" --set "operating.load=[0, -112.8 kN]"
     --set mesh.circumferential=60 --set mesh.axial=20)
# balance FILE WANT: WANT=1 every pad balances, 0 some pad does not
balance() {
  checks=$((checks + 1))
  python3 - "$1" "$2" <<'PY' || fails=$((fails + 1))
import json, sys
d = json.load(open(sys.argv[1]))
want = sys.argv[2] == "1"
worst = 0.0
for p in d["pads"]:
    f = p["flow_m3s"]
    r = abs(f["leading_edge"] - f["trailing_edge"] - f["side_leakage"]) / f["leading_edge"]
    worst = max(worst, r)
ok = (worst <= 1e-10) if want else (worst > 0.5)
if not ok:
    print("FAIL %s: worst pad imbalance %.3g (want %s)" % (sys.argv[1], worst, "balanced" if want else "unbalanced"))
sys.exit(0 if ok else 1)
PY
}
check run_jfo 0 "$TPJB" run plain-journal "${two[@]}" --set model.cavitation=jfo -o "$tmp/jfo" --json
cp "$tmp/out" "$tmp/jfo.json"
balance "$tmp/jfo.json" 1
balance "$tmp/jfo/summary.json" 1
checks=$((checks + 1))
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["model_options"]["cavitation"] == "jfo" else 1)' "$tmp/jfo.json" \
  || bad "summary model_options.cavitation is not jfo"
check run_reynolds 0 "$TPJB" run plain-journal "${two[@]}" -o "$tmp/rey" --json
cp "$tmp/out" "$tmp/rey.json"
balance "$tmp/rey.json" 0
check coeffs_jfo 0 "$TPJB" coeffs plain-journal "${two[@]}" --set model.cavitation=jfo -o "$tmp/cjfo"
check coeffs_jfo_json 0 "$TPJB" coeffs plain-journal "${two[@]}" --set model.cavitation=jfo --json
checks=$((checks + 1))
grep -q '"cavitation": *"jfo"' "$tmp/out" || bad "coeffs --json: no cavitation jfo"
check sweep_jfo 0 "$TPJB" sweep plain-journal "${two[@]}" --set model.cavitation=jfo \
  --sweep "operating.speed=900 rpm,1200 rpm" --no-plots --threads 1 -o "$tmp/sw"
check plain_fed 0 "$TPJB" run plain-journal --set model.cavitation=jfo \
  --set "model.cavitation_pressure=-30 kPa" -o "$tmp/pf" --json
cp "$tmp/out" "$tmp/pf.json"
checks=$((checks + 1))
python3 -c '
import json, sys
f = json.load(open(sys.argv[1]))["pads"][0]["flow_m3s"]
sys.exit(0 if abs(f["side_leakage"]) <= 1e-10 * f["leading_edge"] else 1)' "$tmp/pf.json" \
  || bad "plain journal under jfo: net side flow not 0"
check plain_unfed 2 "$TPJB" run plain-journal --set model.cavitation=jfo -o "$tmp/pu"
checks=$((checks + 1))
grep -q "model.cavitation: jfo on a 360 deg film needs an oil supply" "$tmp/err" || bad "unfed message: $(cat "$tmp/err")"
check thd_jfo 0 "$TPJB" run dtu-two-pad --set model.level=thd --set model.cavitation=jfo -o "$tmp/thd" --json
cp "$tmp/out" "$tmp/thd.json"
balance "$tmp/thd.json" 1
checks=$((checks + 1))
python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
ok = all(abs(p["heat_balance"]["dissipation_W"] - p["power_loss_W"]) <= 2e-3 * p["power_loss_W"]
         and abs(p["heat_balance"]["closure_W"]) <= 1e-6 * p["power_loss_W"] for p in d["pads"])
sys.exit(0 if ok else 1)' "$tmp/thd.json" || bad "THD jfo: dissipation differs from the friction power or the heat balance does not close"
check tehd_refused 2 "$TPJB" run florence-five-pad-tehd --set model.cavitation=jfo -o "$tmp/tehd"
checks=$((checks + 1))
grep -q "model.cavitation: jfo is implemented for model.level hd and thd (not tehd)" "$tmp/err" || bad "tehd message: $(cat "$tmp/err")"
echo "test_jfo_cli: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
