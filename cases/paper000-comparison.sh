#!/usr/bin/env bash
# Paper 000's comparisons (Giannetti et al., Machines 2022, figs. 13-16) as
# tables, from the built-in case florence-five-pad-tehd:
#   clearance_vs_speed.csv  average radial clearance change of the five pads
#                           (TEHD) against speed, 8000 to 20000 rpm (fig. 13)
#   midplane_8000rpm.csv    film thickness, pressure and temperature along
#                           the pads at mid-length, 8000 rpm, for HD (at the
#                           supply temperature, and hd_eff at the effective
#                           film temperature of the TEHD solution), THD and
#                           TEHD (figs. 14-16)
# usage: bash cases/paper000-comparison.sh [OUTDIR] (default paper000-out);
# needs build/tpjb (bash scripts/demo builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-paper000-out}
tpjb=${TPJB:-build/tpjb}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "speed_rpm,converged,clearance_change_m,hot_clearance_m,journal_growth_m,h_min_m,T_max_C,pinned_cells"
  for rpm in 8000 10000 12000 14000 16000 18000 20000; do
    # exit 3: not converged: the row is still written, with
    # converged = false (every speed converges; pinned_cells counts the
    # degenerate cavitation cells held by the outer iteration,
    # docs/theory/thd.md section 1.2)
    rc=0
    "$tpjb" run florence-five-pad-tehd --set operating.speed="$rpm rpm" --json > "$tmp/s.json" 2> "$tmp/err" || rc=$?
    if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then cat "$tmp/err" >&2; exit "$rc"; fi
    python3 - "$tmp/s.json" "$rpm" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
t = d["tehd"]
print(f'{sys.argv[2]},{str(d["converged"]).lower()},{t["clearance_change_m"]:.6e},{t["hot_clearance_m"]:.6e},'
      f'{t["journal_growth_m"]:.6e},{d["h_min_m"]:.6e},{d["T_max_C"]:.4f},'
      f'{sum(p["pinned_cells"] for p in d["pads"])}')
PY
  done
} > "$tmp/clearance.csv"
mv "$tmp/clearance.csv" "$out/clearance_vs_speed.csv"
for level in hd thd tehd; do
  "$tpjb" run florence-five-pad-tehd --set model.level=$level -o "$tmp/$level" > /dev/null
done
# HD at the effective film temperature of the TEHD solution (the
# isothermal design reference; plain HD uses the supply temperature)
teff=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["effective_temperature_C"])' "$tmp/tehd/summary.json")
"$tpjb" run florence-five-pad-tehd --set model.level=hd \
  --set operating.supply.temperature="$teff degC" -o "$tmp/hd_eff" > /dev/null
python3 - "$tmp" "$out/midplane_8000rpm.csv" <<'PY'
import csv, json, os, sys
tmp, dest = sys.argv[1], sys.argv[2]
rows = {}
for level in ("hd", "hd_eff", "thd", "tehd"):
    d = json.load(open(f"{tmp}/{level}/summary.json"))
    for p in range(1, len(d["pads"]) + 1):
        data = list(csv.DictReader(open(f"{tmp}/{level}/pad{p}.csv")))
        zmin = min(abs(float(r["z_m"])) for r in data)
        for r in data:
            if abs(abs(float(r["z_m"])) - zmin) > 1e-12 or float(r["z_m"]) < 0:
                continue
            key = (p, round(float(r["theta_deg"]), 6))
            e = rows.setdefault(key, {})
            e[f"h_{level}_m"] = float(r["h_m"])
            e[f"p_{level}_Pa"] = float(r["p_Pa"])
            e[f"T_{level}_C"] = float(r.get("T_mean_C", d["supply_temperature_C"]))
cols = [f"{q}_{l}_{u}" for q, u in (("h", "m"), ("p", "Pa"), ("T", "C"))
        for l in ("hd", "hd_eff", "thd", "tehd")]
with open(dest + ".tmp", "w") as f:
    f.write("pad,theta_deg," + ",".join(cols) + "\n")
    for (p, th) in sorted(rows):
        e = rows[(p, th)]
        f.write(f"{p},{th}," + ",".join(f"{e.get(c, float('nan')):.6g}" for c in cols) + "\n")
os.replace(dest + ".tmp", dest)
PY
echo "written $out/clearance_vs_speed.csv and $out/midplane_8000rpm.csv"
