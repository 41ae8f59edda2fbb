#!/usr/bin/env python3
"""File cycles of the library (docs/dev/code.md: no two files call each other).

Reads the object files of a build tree with nm: for each object, the global
functions it defines (T) and the symbols it uses (U), mapped back to its
source file (BUILD/src/<m>/CMakeFiles/<target>.dir/<file>.c.o ->
src/<m>/<file>.c). Prints every pair of source files where one calls a
function defined in the other, one line a pair, "A -> B: f, g" or
"A <-> B: ..." for a pair calling each other, and fails (exit 1) on such a
pair unless it is listed in the allow file (known cycles outside a change,
"A <-> B" a line, '#' comments); an allowed pair no longer found is
reported, not an error. Pairs with no calls either way are not printed.

  file_cycles.py BUILD_DIR [--allow FILE] [--quiet]
  file_cycles.py --self-test       (two objects calling each other, compiled
                                    here, must be found; exit 0 when they are)
"""
import os
import re
import subprocess
import sys
import tempfile


def objects(build):
    root = os.path.join(build, "src")
    for d, _, files in os.walk(root):
        for f in files:
            if f.endswith(".c.o"):
                yield os.path.join(d, f)


def source_of(obj, build):
    rel = os.path.relpath(obj, build)
    m = re.match(r"(.*)/CMakeFiles/[^/]+\.dir/(.*)\.o$", rel)
    return os.path.join(m.group(1), m.group(2)) if m else rel


def symbols(obj):
    out = subprocess.run(["nm", obj], check=True, capture_output=True,
                         text=True).stdout
    defined, used = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] == "T":
            defined.add(parts[2])
        elif len(parts) == 2 and parts[0] == "U":
            used.add(parts[1])
    return defined, used


def calls(build):
    """{(a, b): sorted functions of b that a calls}"""
    defs, uses = {}, {}
    for o in objects(build):
        src = source_of(o, build)
        d, u = symbols(o)
        defs.setdefault(src, set()).update(d)
        uses.setdefault(src, set()).update(u)
    owner = {}
    for src, d in defs.items():
        for s in d:
            owner.setdefault(s, src)
    edges = {}
    for a, u in uses.items():
        for s in u:
            b = owner.get(s)
            if b and b != a:
                edges.setdefault((a, b), set()).add(s)
    return {k: sorted(v) for k, v in edges.items()}, len(defs)


def report(edges, allow, quiet):
    cycles, seen = [], set()
    lines = []
    for (a, b) in sorted(edges):
        key = tuple(sorted((a, b)))
        if key in seen:
            continue
        seen.add(key)
        ab, ba = edges.get((a, b)), edges.get((b, a))
        if ab and ba:
            cycles.append(key)
            lines.append("%s <-> %s: %s | %s" % (a, b, ", ".join(ab),
                                                 ", ".join(ba)))
        else:
            x, y, f = (a, b, ab) if ab else (b, a, ba)
            lines.append("%s -> %s: %s" % (x, y, ", ".join(f)))
    if not quiet:
        print("\n".join(lines))
    bad = [c for c in cycles if c not in allow]
    for c in cycles:
        print("%s: %s <-> %s" % ("CYCLE" if c in bad else "allowed cycle",
                                 c[0], c[1]))
    for c in sorted(allow - set(cycles)):
        print("no longer a cycle (remove from the allow file): %s <-> %s" % c)
    return bad


def read_allow(path):
    allow = set()
    if not path:
        return allow
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                a, b = [p.strip() for p in line.split("<->")]
                allow.add(tuple(sorted((a, b))))
    return allow


def self_test():
    with tempfile.TemporaryDirectory() as t:
        d = os.path.join(t, "src", "m", "CMakeFiles", "m.dir")
        os.makedirs(d)
        srcs = {"a.c": "int b1(int);\nint a1(int x) { return x ? b1(x - 1) : 0; }\n",
                "b.c": "int a1(int);\nint b1(int x) { return x ? a1(x - 1) : 1; }\n",
                "c.c": "int a1(int);\nint c1(int x) { return a1(x); }\n"}
        for name, text in srcs.items():
            p = os.path.join(t, name)
            with open(p, "w") as f:
                f.write(text)
            subprocess.run(["cc", "-c", p, "-o", os.path.join(d, name + ".o")],
                           check=True)
        edges, n = calls(t)
        bad = report(edges, set(), True)
        want = [("src/m/a.c", "src/m/b.c")]
        ok = (n == 3 and bad == want and edges.get(("src/m/c.c", "src/m/a.c"))
              == ["a1"] and ("src/m/a.c", "src/m/c.c") not in edges)
        print("self-test:", "found the a.c <-> b.c cycle and c.c -> a.c only"
              if ok else "FAILED (%r, %r)" % (bad, edges))
        return 0 if ok else 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) < 2:
        print(__doc__)
        return 2
    build, allow, quiet = argv[1], None, False
    rest = argv[2:]
    while rest:
        if rest[0] == "--allow" and len(rest) > 1:
            allow, rest = rest[1], rest[2:]
        elif rest[0] == "--quiet":
            quiet, rest = True, rest[1:]
        else:
            print(__doc__)
            return 2
    edges, n = calls(build)
    if n == 0:
        print("no object files under %s/src" % build)
        return 1
    bad = report(edges, read_allow(allow), quiet)
    print("%d source files, %d calling pairs, %d new cycle(s)" %
          (n, len({tuple(sorted(k)) for k in edges}), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
