#!/usr/bin/env python3
"""Checks of the rotor plots (issue 7), for test_rotor_cli.sh.

  rotor_plot_check.py plots DIR W H [png|svg|both] [quick]
      every rotor plot that DIR's files call for exists in DIR/plots (and
      no other rotor plot): PNG of W x H and not blank, SVG well-formed
      with drawing; no temporary files left. quick: the PNG's size from
      its header only (no decoding: pure-Python decoding takes a third of
      a second a picture)
  rotor_plot_check.py same-png A B
      two PNG files decode to the same pixels

The expected plots follow from the folder's files, as docs/user/output.md
describes them: rotor_model always; campbell with rows in campbell.csv;
critical_map with rows in critical_map.csv; mode_shapes (mode_shapes_2, ...
six modes a page) for the modes of mode_shapes.csv at the speed nearest the
top of the operating range (else the highest); bode_nodeN and orbit_nodeN
for every node of unbalance_response.csv. PNG decoding and the blank test
are post_check.py's. Exit status 0 when every check passes.
"""
import csv
import json
import os
import struct
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import post_check  # noqa: E402  (check_png, png_decode, fail, fails)

fail = post_check.fail


def rows(d, name):
    p = os.path.join(d, name)
    if not os.path.exists(p):
        return []
    with open(p, newline="") as f:
        return list(csv.DictReader(f))


def expected(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    if summary.get("kind") != "rotor":
        fail("%s/summary.json: kind is %r, expected 'rotor'" % (d, summary.get("kind")))
    want = ["rotor_model"]
    if rows(d, "campbell.csv"):
        want.append("campbell")
    if rows(d, "critical_map.csv"):
        want.append("critical_map")
    ms = rows(d, "mode_shapes.csv")
    if ms:
        speeds = sorted({float(r["speed_rpm"]) for r in ms})
        op = summary.get("operating_range_rpm")
        if op and op[1] > op[0]:
            s = min(speeds, key=lambda v: abs(v - op[1]))
        else:
            s = speeds[-1]
        modes = {int(r["mode"]) for r in ms if float(r["speed_rpm"]) == s}
        pages = (len(modes) + 5) // 6
        want += ["mode_shapes"] + ["mode_shapes_%d" % p for p in range(2, pages + 1)]
    nodes = []
    for r in rows(d, "unbalance_response.csv"):
        if r["node"] not in nodes:
            nodes.append(r["node"])
    for n in nodes:
        want += ["bode_node%s" % n, "orbit_node%s" % n]
    return want


def check_svg(p):
    try:
        root = ET.parse(p).getroot()
    except ET.ParseError as e:
        fail("%s: not XML: %s" % (p, e))
        return
    if not root.tag.endswith("svg"):
        fail("%s: root element %s" % (p, root.tag))
    paths = [e for e in root.iter() if e.tag.endswith("path")]
    if len(paths) < 20:
        fail("%s: only %d path elements (blank?)" % (p, len(paths)))


def png_size(p):
    with open(p, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise ValueError("not a PNG")
    return struct.unpack(">II", head[16:24])


def plots(d, w, h, formats, quick=False):
    exts = {"png": ["png"], "svg": ["svg"], "both": ["png", "svg"]}[formats]
    want = expected(d)
    pdir = os.path.join(d, "plots")
    if not os.path.isdir(pdir):
        fail("no folder " + pdir)
        return
    have = set(os.listdir(pdir))
    for name in want:
        for ext in ("png", "svg"):
            p = os.path.join(pdir, name + "." + ext)
            if ext not in exts:
                if name + "." + ext in have:
                    fail("%s: written, but only %s was asked for" % (p, formats))
                continue
            if not os.path.isfile(p) or os.path.getsize(p) == 0:
                fail("missing plot " + p)
                continue
            if ext == "png" and quick:
                try:
                    if png_size(p) != (w, h):
                        fail("%s: %dx%d, expected %dx%d" % ((p,) + png_size(p) + (w, h)))
                except (OSError, ValueError) as e:
                    fail("%s: %s" % (p, e))
            elif ext == "png":
                post_check.check_png(p, w, h)
            else:
                check_svg(p)
    known = set(n + "." + e for n in want for e in ("png", "svg"))
    extra = sorted(f for f in have if f not in known and not f.startswith("."))
    if extra:
        fail("%s: unexpected plots %s" % (pdir, extra))
    left = [f for f in have if ".tmp" in f]
    if left:
        fail("temporary files left in plots/: %s" % left)
    print("rotor plots: %d expected in %s (%s)" % (len(want), d, ", ".join(want)))


def main():
    cmd = sys.argv[1]
    if cmd == "plots":
        plots(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]),
              sys.argv[5] if len(sys.argv) > 5 else "both",
              len(sys.argv) > 6 and sys.argv[6] == "quick")
    elif cmd == "same-png":
        post_check.same_png(sys.argv[2], sys.argv[3])
    else:
        fail("unknown check " + cmd)
    sys.exit(1 if post_check.fails else 0)


if __name__ == "__main__":
    main()
