#!/usr/bin/env bash
# Input checks through the program (issue 16 items 9, 10, 17): the bare-
# number warning on stderr from check and run alike, with the key and the
# SI value; `check` of a rotor case names what it holds (elements, supports
# by kind), not "0 pads"; a too-large case file gets its size and the limit;
# the bearing commands refuse a rotor case without a tpjb bearing with one
# located line; a folder as the case gives the reason; the text summary
# prints n/a where the summary has null (never inf or nan).
# usage: test_input_cli.sh TPJB
set -u
TPJB=$1
fails=0 checks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { fails=$((fails + 1)); echo "FAIL $*"; }
expect() { # NAME EXIT FILE-WITH-TEXT TEXT COMMAND...
  local name=$1 want=$2 file=$3 text=$4; shift 4
  checks=$((checks + 1))
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [ "$got" = "$want" ] || { fail "$name: exit $got, expected $want"; sed 's/^/  /' "$tmp/err" | head -3; return; }
  checks=$((checks + 1))
  grep -qF -- "$text" "$tmp/$file" || { fail "$name: $file lacks '$text'"; sed 's/^/  /' "$tmp/$file" | head -3; }
}

W="--set bearing.journal_radius=50: bearing.journal_radius: warning: the bare number 50 is read as 50 m (a bare number is SI)"
expect check-warns 0 err "$W" "$TPJB" check plain-journal --set bearing.journal_radius=50
expect run-warns 0 err "$W" "$TPJB" run plain-journal --set bearing.journal_radius=50 --set "bearing.clearance=50 mm"
S="operating.speed: warning: the bare number 10000 is read as 10000 rad/s (95493 rpm)"
expect run-speed-warns 0 err "$S" "$TPJB" run plain-journal --set operating.speed=10000
# the warning is on stderr only: --json keeps stdout a JSON document
checks=$((checks + 1))
"$TPJB" run plain-journal --set operating.speed=10000 --json 2>/dev/null | python3 -c 'import json,sys; json.load(sys.stdin)' \
  || fail "run --json with a warning: stdout is not JSON"
# the reader's warning is also in the summary's warnings list (code
# INPUT_BARE_NUMBER, the same located text), and printed once, not twice
checks=$((checks + 1))
"$TPJB" run plain-journal --set operating.speed=10000 --json 2>"$tmp/err" >"$tmp/out"
python3 - "$tmp/out" "$S" <<'PY' || fail "summary warnings lack the bare-number entry: $(head -c 300 "$tmp/out")"
import json, sys
w = [e for e in json.load(open(sys.argv[1]))["warnings"] if e["code"] == "INPUT_BARE_NUMBER"]
assert len(w) == 1 and sys.argv[2] in w[0]["message"] and w[0]["pad"] is None and w[0]["severity"] == "warning", w
PY
checks=$((checks + 1))
[ "$(grep -cF -- "$S" "$tmp/err")" = 1 ] || fail "bare-number warning printed $(grep -cF -- "$S" "$tmp/err") times, expected once"
# no warning for values with units or in range
checks=$((checks + 1))
"$TPJB" check dtu-two-pad 2>"$tmp/err" >/dev/null; [ -s "$tmp/err" ] && fail "dtu-two-pad: unexpected stderr: $(cat "$tmp/err")"

# a bare temperature: exit 2 from check and run, with the same line
T="--set operating.supply.temperature=40: operating.supply.temperature: a temperature needs a unit, got the bare number 40 (write for example '40 degC' or '313.15 K')"
expect check-bare-T 2 err "$T" "$TPJB" check dtu-two-pad --set operating.supply.temperature=40
expect run-bare-T 2 err "$T" "$TPJB" run dtu-two-pad --set operating.supply.temperature=40
expect coeffs-bare-T 2 err "$T" "$TPJB" coeffs dtu-two-pad --set operating.supply.temperature=40
expect stability-bare-T 2 err "$T" "$TPJB" stability dtu-two-pad --set operating.supply.temperature=40

# rotor cases: what the rotor holds
cat >"$tmp/table-rotor.yaml" <<'YAML'
name: table rotor
rotor:
  material: {density: 7810 kg/m^3, E: 211 GPa, G: 81.2 GPa}
  sections:
    - {length: 0.5 m, outer_diameter: 50 mm, elements: 3}
    - {length: 0.5 m, outer_diameter: 50 mm, elements: 3}
  bearings:
    - {at: 0 m, table: [{speed: 1000 rpm, K: 1e7, C: 1e3}, {speed: 5000 rpm, K: 2e7, C: 2e3}]}
    - {at: 1 m, table: [{speed: 1000 rpm, K: 1e7, C: 1e3}, {speed: 5000 rpm, K: 2e7, C: 2e3}]}
analysis:
  speeds: {from: 1000 rpm, to: 5000 rpm, count: 5}
YAML
expect check-rotor-table 0 out "rotor: 2 sections, 6 elements, 0 discs, 2 bearings: 2 coefficient tables" \
  "$TPJB" check "$tmp/table-rotor.yaml"
checks=$((checks + 1)); grep -q "pads" "$tmp/out" && fail "check of a rotor case mentions pads: $(cat "$tmp/out")"
expect check-rotor-cases 0 out "2 bearings: 2 tpjb bearing cases" "$TPJB" check rotor-paper000-w1

# rotor cases: the rotor's own warnings, from check and from rotor
R="--set rotor.material.density=7.81: rotor.material.density: warning: the bare number 7.81 is read as 7.81 kg/m^3"
expect check-rotor-warns 0 err "$R" "$TPJB" check rotor-two-disc --set rotor.material.density=7.81
expect rotor-warns 0 err "$R" "$TPJB" rotor rotor-two-disc --set rotor.material.density=7.81
expect check-rotor-case-warns 0 err "$R" "$TPJB" check rotor-paper000-w1 --set rotor.material.density=7.81

# a rotor case without a tpjb bearing (rotor-two-disc: constant
# coefficients) has nothing for the bearing commands: one located line
# that says so and exit 2, not the bearing's "journal_radius ... 0 m"
N="rotor-two-disc:1:1: a rotor case without a tpjb bearing (no bearing section, and its supports are constant coefficients, coefficient tables or rigid): no bearing to solve; run it with tpjb rotor"
for cmd in run coeffs stability; do
  expect "$cmd-rotor-no-bearing" 2 err "$N" "$TPJB" $cmd rotor-two-disc
  checks=$((checks + 1)); grep -q "journal_radius" "$tmp/err" && fail "$cmd rotor-two-disc: $(cat "$tmp/err")"
done
expect envelope-rotor-no-bearing 2 err "$N" "$TPJB" envelope rotor-two-disc \
  --set 'envelope.pad_clearance=[-1 um, 1 um]'
expect check-rotor-no-bearing 0 out "rotor-two-disc: ok (two-disc rotor" "$TPJB" check rotor-two-disc

# a rotor its supports do not hold (a support of zero stiffness): the
# case's problem, exit 2 (was 1, an internal error), from rotor and transient
U="rotor: the static stiffness is singular (rcond"
expect rotor-unsupported 2 err "$U" "$TPJB" rotor rotor-two-disc --set 'rotor.bearings[1].K=0'
expect transient-unsupported 2 err "$U" "$TPJB" transient rotor-two-disc --set 'rotor.bearings[1].K=0' \
  --set transient.duration=0.01 --set 'transient.speed=1000 rpm'

# the sweep: section is checked by check, run, coeffs, stability and
# transient as tpjb sweep plans it: a typo in a swept key was "ok"
"$TPJB" cases show dtu-two-pad >"$tmp/swept.yaml"
printf 'sweep:\n  operating.sped: [10 Hz, 20 Hz]\n' >>"$tmp/swept.yaml"
K="swept.yaml: sweep.operating.sped, value 1 ('10 Hz'): --set operating.sped=10 Hz: operating.sped: unknown key (expected one of: speed,"
for cmd in check run coeffs stability; do
  expect "$cmd-sweep-typo" 2 err "$K" "$TPJB" $cmd "$tmp/swept.yaml"
done
expect transient-sweep-typo 2 err "$K" "$TPJB" transient "$tmp/swept.yaml" --set transient.duration=0.01
expect sweep-typo 2 err "$K" "$TPJB" sweep "$tmp/swept.yaml" -o "$tmp/swept-out"
# a value the reader refuses: the same line from check as from sweep
sed -i 's/operating.sped: \[10 Hz, 20 Hz\]/operating.speed: [10 Hz, -20 Hz]/' "$tmp/swept.yaml"
V="sweep.operating.speed, value 2 ('-20 Hz'): --set operating.speed=-20 Hz: operating.speed: must be > 0 rad/s"
expect check-sweep-value 2 err "$V" "$TPJB" check "$tmp/swept.yaml"
# a good section: check is ok, run runs the base case
sed -i 's/-20 Hz\]/20 Hz]/' "$tmp/swept.yaml"
expect check-sweep-ok 0 out "swept.yaml: ok (" "$TPJB" check "$tmp/swept.yaml"
expect run-sweep-ok 0 out "20 Hz (1200 rpm), converged" "$TPJB" run "$tmp/swept.yaml"

# a folder given as the case: the reason, from check and run alike
mkdir "$tmp/folder.yaml"
expect check-folder 2 err "folder.yaml: cannot read: Is a directory" "$TPJB" check "$tmp/folder.yaml"
expect run-folder 2 err "folder.yaml: cannot read: Is a directory" "$TPJB" run "$tmp/folder.yaml"

# the text summary prints n/a, never inf or nan: S at zero load is not
# defined (null in the summary), the reduced coefficients at a whirl
# frequency where the pads' w^2 M overflows, a growth rate of no root
expect zero-load-S 0 out "Sommerfeld      n/a" "$TPJB" run dtu-two-pad --set 'operating.load=[0, 0]'
expect coeffs-huge-freq 0 out "n/a" "$TPJB" coeffs dtu-two-pad --freq 1e300x
expect stability-huge-mass 0 out "growth rate n/a 1/s" "$TPJB" stability dtu-two-pad --mass 1e30
for a in "run dtu-two-pad --set operating.load=[0,0]" "coeffs dtu-two-pad --freq 1e300x" \
         "stability dtu-two-pad --mass 1e30"; do
  checks=$((checks + 1))
  "$TPJB" $a >"$tmp/out" 2>/dev/null
  grep -qiwE -- "-?(nan|inf)" "$tmp/out" && fail "tpjb $a prints: $(grep -iwE -- '-?(nan|inf)' "$tmp/out" | head -2)"
done
# a slow speed is not printed as 0 rpm
expect slow-rpm 0 out "(0.06 rpm)" "$TPJB" run florence-five-pad --set 'operating.speed=0.06 rpm' \
  --set 'operating.load=[0, -20 N]'

# a case file above the limit: its size and the limit
python3 -c "open('$tmp/big.yaml','w').write('# ' + 'x' * (5 << 20) + '\n')"
size=$(stat -c %s "$tmp/big.yaml")
expect too-large 2 err "the case is too large ($size bytes = 5.0 MiB; the limit is 4194304 bytes = 4 MiB)" \
  "$TPJB" check "$tmp/big.yaml"
expect too-large-run 2 err "($size bytes = 5.0 MiB; the limit is 4194304 bytes = 4 MiB)" "$TPJB" run "$tmp/big.yaml"

echo "test_input_cli: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
