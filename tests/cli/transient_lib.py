"""What the tests of `tpjb transient` share (test_transient_cli.py,
test_transient_jfo_cli.py, test_transient_rotor_cli.py, the thermal
ones): the check counter, runs, transient.h5 read through
transient_h5_dump, a run stopped (SIGKILL or SIGINT) after its first
checkpoint or a thermal segment, the comparison of two files, the plots
drawn (and an SVG's lines read back) and the LeakSanitizer suppressions
of the plotting libraries."""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

checks = 0
failures = 0


def lsan_suppress_plotting():
    """An ASan build: the plotting libraries (fontconfig, libltdl under
    PLplot's cairo driver) leak once per process; suppressed as in
    post_lib.sh."""
    supp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lsan-post.supp")
    os.environ["LSAN_OPTIONS"] = ("suppressions=%s:print_suppressions=0" % supp +
                                  (":" + os.environ["LSAN_OPTIONS"]
                                   if os.environ.get("LSAN_OPTIONS") else ""))


def check(cond, what):
    global checks, failures
    checks += 1
    if not cond:
        failures += 1
        print("FAIL:", what)


def finish(name, word="failures"):
    print("%s: %d checks, %d %s" % (name, checks, failures, word))
    sys.exit(1 if failures else 0)


def close(a, b, rel, abs_=0.0):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + abs_


def dphase(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def dump(dump_exe, path):
    """transient.h5 as {dataset: (units, dims, values)} and {group: z_m}."""
    out = subprocess.run([dump_exe, path], capture_output=True, text=True)
    check(out.returncode == 0, "dump %s: %s" % (path, out.stderr))
    ds, attrs = {}, {}
    for line in out.stdout.splitlines():
        f = line.split(" ")
        if f[1].startswith("z_m="):
            attrs[f[0]] = float.fromhex(f[1][4:])
            continue
        ds[f[0]] = (f[1][6:], f[2][5:], [float.fromhex(x) for x in f[3:]])
    return ds, attrs


def start_and_wait_checkpoint(argv, folder, timeout=120):
    """Start argv (writing into folder) and return once folder/checkpoint
    exists (or the process ended)."""
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ck = os.path.join(folder, "checkpoint")
    t0 = time.time()
    while not os.path.exists(ck) and p.poll() is None and time.time() - t0 < timeout:
        time.sleep(0.002)
    return p


def _signal_after_checkpoint(argv, folder, sig):
    """Start argv and send sig once its first checkpoint exists. A run that
    ends before the signal reaches it (a short run, the poller descheduled
    on a loaded machine) says nothing of a stop: it is run again, in a
    cleared folder, up to 5 times. Returns the process and its stderr."""
    for _ in range(5):
        p = start_and_wait_checkpoint(argv, folder)
        if p.poll() is None:
            p.send_signal(sig)
            err = p.communicate()[1]
            if p.returncode != 0:  # 0: it ended as the signal came
                return p, err
        else:
            err = p.communicate()[1]
        print("  (the run ended before the signal: again)")
        shutil.rmtree(folder, ignore_errors=True)
    return p, err


def kill_after_checkpoint(argv, folder):
    """SIGKILL after the first checkpoint: checks it was killed mid-way;
    returns the checkpoint (JSON)."""
    p, _ = _signal_after_checkpoint(argv, folder, signal.SIGKILL)
    check(p.returncode == -signal.SIGKILL, "killed mid-way (%s)" % p.returncode)
    with open(os.path.join(folder, "checkpoint")) as f:
        return json.load(f)


def interrupt_after_checkpoint(argv, folder):
    """SIGINT after the first checkpoint: checks the clean stop (exit 130,
    the message naming --resume); returns the checkpoint (JSON)."""
    p, err = _signal_after_checkpoint(argv, folder, signal.SIGINT)
    check(p.returncode == 130 and "interrupted" in err and "--resume" in err,
          "SIGINT: exit %s: %s" % (p.returncode, err))
    with open(os.path.join(folder, "checkpoint")) as f:
        return json.load(f)


def same_h5(h, hb, what):
    """Both files hold the same datasets with bit-identical values."""
    check(sorted(hb) == sorted(h), "%s: datasets" % what)
    same = all(hb[k][2] == h[k][2] for k in h if k in hb)
    if not same:
        for k in h:
            if k in hb and hb[k][2] != h[k][2]:
                diff = max((abs(a - b) for a, b in zip(hb[k][2], h[k][2])), default=-1)
                print("  %s differs: %d vs %d values, largest difference %g" %
                      (k, len(hb[k][2]), len(h[k][2]), diff))
    check(same, "%s: transient.h5 bit-identical to the uninterrupted run's" % what)
    return same


def thermal_state_time(folder):
    """The time of DIR/checkpoint's thermal stepping state (None: none yet,
    or the cold start's)."""
    try:
        with open(os.path.join(folder, "checkpoint")) as f:
            for line in f:
                if line.startswith("step "):
                    v = line.split()
                    return float.fromhex(v[1]) if int(v[5]) >= 0 else None
    except (OSError, ValueError, IndexError):
        return None
    return None


def stop_after_segment(argv, folder, sig, timeout=300):
    """Start argv, send sig once DIR/checkpoint holds a thermal segment's
    state; returns (process, its stderr, the checkpoint's time)."""
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while thermal_state_time(folder) is None and p.poll() is None and time.time() - t0 < timeout:
        time.sleep(0.001)
    tc = thermal_state_time(folder)
    early = p.poll() is not None
    p.send_signal(sig)
    err = p.communicate()[1]
    check(not early, "%s mid-way (the run had ended)" % sig)
    return p, err, tc


def plots(folder, want, absent, where=""):
    """The plots drawn (PNG and SVG, non-empty, well-formed) and not others."""
    for name in want:
        for ext in ("png", "svg"):
            f = os.path.join(folder, "plots", name + "." + ext)
            ok = os.path.exists(f) and os.path.getsize(f) > 1000
            if ok and ext == "png":
                with open(f, "rb") as fh:
                    ok = fh.read(8) == b"\x89PNG\r\n\x1a\n"
            if ok and ext == "svg":
                try:
                    ok = ET.parse(f).getroot().tag.endswith("svg")
                except ET.ParseError:
                    ok = False
            check(ok, "plot %s.%s" % (name, ext))
    for name in absent:
        check(not os.path.exists(os.path.join(folder, "plots", name + ".png")),
              "no %s%s" % (name, where))


def svg_polylines(path):
    """The straight-line paths of an SVG (cairo's: "M x y L x y ..."), each
    as (style, [(x, y), ...]) in drawing order, in the page's coordinates
    (y down: a path's transform="matrix(a,b,c,d,e,f)" applied); curves
    (glyphs) left out."""
    out = []
    for el in ET.parse(path).getroot().iter():
        d, st = el.get("d"), el.get("style") or ""
        if not el.tag.endswith("path") or not d or "stroke:rgb" not in st:
            continue
        f = d.split()
        if any(w not in ("M", "L") for w in f[0::3]):
            continue
        a, b, c, dd, e, ff = 1.0, 0.0, 0.0, 1.0, 0.0, 0.0
        tr = el.get("transform") or ""
        if tr.startswith("matrix("):
            a, b, c, dd, e, ff = (float(x) for x in tr[7:-1].split(","))
        pts = [(float(f[k + 1]), float(f[k + 2])) for k in range(0, len(f) - 2, 3)]
        out.append((st, [(a * x + c * y + e, b * x + dd * y + ff) for x, y in pts]))
    return out


def check_drawn(svg, t, panels, what, tol=0.06):
    """The data lines of a time plot read back (transient_thermal_plot.c):
    panels, top first, each a list of the series drawn in it (the values as
    plotted up to a factor, NaN rows skipped), their lines the 1.5-wide
    paths in that order. Each line's points at x = the time mapped onto
    the line's own span (its first and last point: the window's ends), at
    y = the value mapped onto the panel's box (the left edge, a black
    vertical of the box's height) with the plot's range (the series' min
    to max, 5 % added each side): every point within tol pixels (PLplot
    draws on a grid of 32768 units across the page: 0.03 px at 900 px, the
    tolerance two of them; 3e-4 of a 200 px panel). Returns the largest
    difference."""
    lines = svg_polylines(svg)
    data = [p for st, p in lines if "stroke-width:1.5;" in st]
    edges = [p for st, p in lines if "stroke-width:1;" in st and "rgb(0%,0%,0%)" in st and
             len(p) == 2 and p[0][0] == p[1][0] and abs(p[0][1] - p[1][1]) > 50]
    nser = sum(len(s) for s in panels)
    check(len(data) == nser, "%s: %d lines drawn, %d series" % (what, len(data), nser))
    worst, k = 0.0, 0
    for ser in panels:
        fin = [v for s in ser for v in s if math.isfinite(v)]
        lo, hi = min(fin), max(fin)
        lo, hi = lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo)
        for s in ser:
            if k >= len(data):
                return worst
            pts = data[k]
            k += 1
            rows = [(tt, v) for tt, v in zip(t, s) if math.isfinite(v)]
            ok = 2 <= len(pts) <= len(rows) and hi > lo
            box = [e for e in edges if e[0][0] <= pts[0][0] + tol and
                   min(e[0][1], e[1][1]) - tol <= min(y for _, y in pts) and
                   max(y for _, y in pts) <= max(e[0][1], e[1][1]) + tol]
            ok = ok and len(box) >= 1 and (rows[0][0] != t[0] or abs(box[0][0][0] - pts[0][0]) < tol)
            if not ok:
                check(False, "%s: line %d: %d points, %d values, box %s" %
                      (what, k, len(pts), len(rows), box[:1]))
                continue
            ytop, ybot = min(box[0][0][1], box[0][1][1]), max(box[0][0][1], box[0][1][1])
            x0, x1, t0, t1 = pts[0][0], pts[-1][0], rows[0][0], rows[-1][0]
            want = [(x0 + (tt - t0) / (t1 - t0) * (x1 - x0),
                     ybot - (v - lo) / (hi - lo) * (ybot - ytop)) for tt, v in rows]
            # cairo merges a segment continuing its predecessor's direction:
            # each point drawn is a row's, each row on the line drawn
            j = 0
            for x, y in pts:
                while j < len(want) - 1 and abs(want[j + 1][0] - x) < abs(want[j][0] - x):
                    j += 1
                worst = max(worst, abs(x - want[j][0]), abs(y - want[j][1]))
            for x, y in want:
                m = 1
                while m < len(pts) - 1 and pts[m][0] < x:
                    m += 1
                (xa, ya), (xb, yb) = pts[m - 1], pts[m]
                yl = ya + (yb - ya) * (x - xa) / (xb - xa) if xb > xa else ya
                worst = max(worst, abs(y - yl))
    check(worst < tol, "%s: the lines drawn are the series (within %.3f px)" % (what, worst))
    return worst


def same_h5_bits(h, hb, what):
    """Both files hold the same datasets, every value the same bits (NaN
    included: a thermal run's cold-start row has no film)."""
    def bits(v):
        return [x.hex() for x in v]
    check(sorted(hb) == sorted(h), "%s: datasets" % what)
    bad = [k for k in h if k in hb and bits(hb[k][2]) != bits(h[k][2])]
    for k in bad:
        print("  %s differs" % k)
    check(not bad, "%s: transient.h5 bit-identical (%d datasets)" % (what, len(h)))


def run_transient(tpjb, case, base, extra, code=0):
    """tpjb transient CASE BASE... EXTRA...: checks the exit code (code)."""
    r = subprocess.run([tpjb, "transient", case, *base, *extra], capture_output=True,
                       text=True)
    check(r.returncode == code, "%s: exit %d (%s)" % (" ".join(extra), r.returncode,
                                                      r.stderr.strip()[-400:]))
    return r


def h5_of(dump_exe, folder):
    """folder/transient.h5's datasets (dump's first part)."""
    return dump(dump_exe, os.path.join(folder, "transient.h5"))[0]
