"""tpjb transient with transient.thermal.rotating_journal
(docs/theory/thermal_transient.md §8-§9, docs/user/output.md):
  * exit 0; summary.json's transient.journal_temperature_difference (one
    entry, bearing journal) equal to the last row of transient.h5's
    journal_dT and journal_phase;
  * the end's dT within 1 % and 1 deg of the frequency-domain estimate
    (120 s: two time constants of the n = 1 mode; verify_morton asserts
    the settled case at 2 %);
  * dT rises from 0 (the cold start) and the windows are periodic at the end;
  * without the mapping no journal_temperature_difference and no journal_dT
    dataset (the lumped journal);
  * a located refusal of phases out of range (exit 2);
  * film_capacity and film_substeps (thermal_transient.md §9, TT12) as
    case keys, on a coarse mesh at 4 phases, 3 revolutions, 2 s: the end's
    dT and phase at film_substeps 16, 32, 64 converge (the change halving
    the step falls by 3 to 5.5: BDF2, second order); film_capacity false
    runs with a 2-revolution window and gives another dT; a changed
    film_substeps refuses --resume (the keys in the case hash); bad values
    exit 2, located (FILE:LINE:COL: key: message with the range).
Usage: test_transient_morton_cli.py TPJB TRANSIENT_H5_DUMP"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import transient_lib as lib
from transient_lib import check

TPJB, DUMP = sys.argv[1], sys.argv[2]
CASE = "florence-five-pad"
SETS = ["--set", "model.level=thd", "--set", "transient.duration=120 s",
        "--set", "transient.thermal.rotating_journal.unbalance=2e-4"]


def h5(path):
    out = subprocess.run([DUMP, path], capture_output=True, text=True).stdout
    d = {}
    for line in out.splitlines():
        f = line.split()
        if len(f) < 3:
            continue
        d[f[0]] = (f[1][6:], [float.fromhex(x) if x != "nan" else math.nan for x in f[3:]])
    return d


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "o")
    r = subprocess.run([TPJB, "transient", CASE, *SETS, "-o", out], capture_output=True,
                       text=True)
    check(r.returncode == 0, "exit 0 (%d: %s)" % (r.returncode, r.stderr[-300:]))
    s = json.load(open(os.path.join(out, "summary.json")))
    jd = s["transient"]["journal_temperature_difference"]
    check(len(jd) == 1 and jd[0]["bearing"] == "journal", "one entry, the journal")
    d = h5(os.path.join(out, "transient.h5"))
    dT = d["/bearings/journal/thermal/journal_dT"][1]
    ph = d["/bearings/journal/thermal/journal_phase"][1]
    we = d["/bearings/journal/thermal/window_error"][1]
    print("dT %.5f K phase %.3f deg (frequency domain %.5f K %.3f deg), %d rows"
          % (jd[0]["dT_C"], jd[0]["phase_deg"], jd[0]["dT_frequency_domain_C"],
             jd[0]["phase_frequency_domain_deg"], len(dT)))
    check(d["/bearings/journal/thermal/journal_dT"][0] == "K", "units K")
    check(abs(jd[0]["dT_C"] - dT[-1]) < 1e-15, "summary dT = last row")
    check(abs(jd[0]["phase_deg"] - ph[-1] * 180 / math.pi) < 1e-9, "summary phase = last row")
    check(dT[0] == 0.0 and math.isnan(ph[0]), "cold start: dT 0, no phase")
    check(abs(jd[0]["dT_C"] - jd[0]["dT_frequency_domain_C"])
          < 0.01 * jd[0]["dT_frequency_domain_C"], "dT = frequency domain to 1 %")
    check(abs(jd[0]["phase_deg"] - jd[0]["phase_frequency_domain_deg"]) < 1.0,
          "phase = frequency domain to 1 deg")
    check(all(dT[k + 1] >= dT[k] - 1e-6 for k in range(len(dT) - 1)), "dT rises")
    check(we[-1] < 1e-3, "windows periodic at the end (%.2e)" % we[-1])
    check(jd[0]["dT_C"] > 0.05, "a hot spot (dT %.4f K)" % jd[0]["dT_C"])
    # the lumped journal
    out2 = os.path.join(tmp, "l")
    r = subprocess.run([TPJB, "transient", CASE, "--set", "model.level=thd", "--set",
                        "transient.duration=20 s", "--set", "transient.thermal=true",
                        "-o", out2], capture_output=True, text=True)
    check(r.returncode == 0, "lumped: exit 0")
    s2 = json.load(open(os.path.join(out2, "summary.json")))
    check("journal_temperature_difference" not in s2["transient"], "lumped: no dT entry")
    check("/bearings/journal/thermal/journal_dT" not in h5(os.path.join(out2, "transient.h5")),
          "lumped: no journal_dT dataset")
    # a refusal
    r = subprocess.run([TPJB, "transient", CASE, *SETS, "--set",
                        "transient.thermal.rotating_journal.phases=2", "-o",
                        os.path.join(tmp, "x")], capture_output=True, text=True)
    check(r.returncode == 2, "phases 2: exit 2 (%d)" % r.returncode)
    check("transient.thermal.rotating_journal.phases" in r.stderr and "[4, 1024]" in r.stderr,
          "phases 2: located, with the range (%s)" % r.stderr.strip()[:200])
    # film_capacity and film_substeps (TT12)
    FILM = [CASE, "--set", "model.level=thd", "--set", "mesh.circumferential=20", "--set",
            "mesh.axial=6", "--set", "mesh.film=6", "--set", "transient.duration=2 s",
            "--set", "transient.thermal.rotating_journal.unbalance=2e-4", "--set",
            "transient.thermal.rotating_journal.phases=4", "--set",
            "transient.thermal.rotating_journal.window_revolutions=3"]
    RJ = "transient.thermal.rotating_journal."

    def end_dT(*extra, folder=None):
        argv = [TPJB, "transient", *FILM, *extra, "--json"]
        if folder:
            argv += ["-o", folder]
        r = subprocess.run(argv, capture_output=True, text=True)
        check(r.returncode == 0, "%s: exit %d (%s)" % (extra, r.returncode, r.stderr[-300:]))
        if r.returncode:
            return math.nan, math.nan
        e = json.loads(r.stdout)["transient"]["journal_temperature_difference"][0]
        return e["dT_C"], e["phase_deg"]

    sub = {n: end_dT("--set", RJ + "film_substeps=%d" % n) for n in (16, 32, 64)}
    d1 = [abs(sub[32][i] - sub[16][i]) for i in (0, 1)]
    d2 = [abs(sub[64][i] - sub[32][i]) for i in (0, 1)]
    print("film_substeps 16, 32, 64: dT %s K, changes %.3e %.3e (ratio %.2f); phase changes "
          "%.3e %.3e deg" % ([sub[n][0] for n in (16, 32, 64)], d1[0], d2[0],
                             d1[0] / d2[0] if d2[0] > 0 else math.inf, d1[1], d2[1]))
    check(3.0 < d1[0] / d2[0] < 5.5 if d2[0] > 0 else False,
          "dT converges at second order in film_substeps")
    check(d2[1] < d1[1], "the phase converges in film_substeps")
    check(d1[0] < 1e-3 * sub[64][0], "dT within 1e-3 from 16 film steps")
    off = end_dT("--set", RJ + "film_capacity=false", "--set", RJ + "window_revolutions=2")
    print("film_capacity false: dT %.6f K (true, 16 steps: %.6f K)" % (off[0], sub[16][0]))
    check(off[0] > 0 and abs(off[0] - sub[16][0]) > 10 * d1[0],
          "film_capacity false: another dT (the film quasi-static)")
    ck = os.path.join(tmp, "ck")
    end_dT("--set", "transient.checkpoint_interval=1 s", folder=ck)
    r = subprocess.run([TPJB, "transient", *FILM, "--set", "transient.checkpoint_interval=1 s",
                        "--set", RJ + "film_substeps=4", "-o", ck, "--resume"],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "another case" in r.stderr,
          "film_substeps changed: --resume refused (%d: %s)" % (r.returncode, r.stderr[-200:]))
    base = open(os.path.join("cases", CASE + ".yaml")).read().rstrip("\n") + "\n"
    for value, extra, key, want in (
            ("film_substeps: 0", "", "film_substeps", "[1, 64]"),
            ("film_substeps: 2.5", "", "film_substeps", "integer"),
            ("film_substeps: 65", "", "film_substeps", "[1, 64]"),
            ("film_capacity: maybe", "", "film_capacity", "true or false"),
            ("film_substeps: 8", ", phases: 1024", "film_substeps", "<= 4096"),
            ("window_revolutions: 2", "", "window_revolutions", "film_capacity false")):
        f = os.path.join(tmp, "bad.yaml")
        text = "    rotating_journal: {unbalance: 2e-4, %s%s}" % (value, extra)
        with open(f, "w") as fo:
            fo.write(base + "transient:\n  duration: 2 s\n  thermal:\n" + text + "\n")
        line = base.count("\n") + 4
        val = key + ": " + value.split(": ")[1] if value.startswith(key) else key
        col = text.index(val) + len(key) + 3  # at the value (1-based)
        r = subprocess.run([TPJB, "transient", f, "--set", "model.level=thd"],
                           capture_output=True, text=True)
        loc = "bad.yaml:%d:%d: %s%s: " % (line, col, RJ, key)
        check(r.returncode == 2 and want in r.stderr and loc in r.stderr,
              "%s: exit %d, located at %s (%s)" % (value, r.returncode, loc,
                                                 r.stderr.strip()[-240:]))
lib.finish("cli_transient_morton")
