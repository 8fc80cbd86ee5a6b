#!/usr/bin/env python3
"""Hostile input to the CLI (issue 8): every reproducer gets the documented exit code and message,
leaves no file that existed before the run changed, and ends (no crash, no hang) within the time
limit it is given. Subprocess timeouts here are hang guards, not speed assertions.

usage: test_hostile_input.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import math
import os
import signal
import stat
import subprocess
import sys
import tempfile
import time

BIN, DATA = sys.argv[1], sys.argv[2]
TMP = tempfile.mkdtemp()
sys.path.insert(0, DATA)
from check_mesh import check  # noqa: E402  (the copied independent checker)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from moved_check import check_moved  # noqa: E402
from script_checks import check as check_that, finish, without_progress  # noqa: E402



def run(*args, timeout=120):
    """Exit status, stdout, and stderr without the progress lines of a run past a second."""
    p = subprocess.run([BIN, *map(str, args)], capture_output=True, timeout=timeout)
    return p.returncode, p.stdout.decode("utf-8", "replace"), without_progress(p.stderr.decode("utf-8", "replace"))


def path(name):
    return os.path.join(TMP, name)


def write(name, content):
    mode = "wb" if isinstance(content, bytes) else "w"
    with open(path(name), mode) as f:
        f.write(content)
    return path(name)


def ring(points):
    return "(" + ", ".join(f"{x!r} {y!r}" for x, y in points + [points[0]]) + ")"


def leftovers():
    """Temporary files of the CLI left in TMP."""
    return [f for f in os.listdir(TMP) if ".submap-" in f]


def expect(name, args, code, message, timeout=120):
    rc, so, se = run(*args, timeout=timeout)
    check_that(name, rc == code and se.startswith(message), f"rc={rc} (want {code}) {se[:300]!r}")
    return rc, so, se


RECT = write("rect.wkt", "POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0))")
TRIANGLE = write("triangle.wkt", "POLYGON ((0 0, 6 0, 3 5, 0 0))")

# --- Crashes: malformed WKT and out-of-range indices get exit 2 and a message with the place.
reader = {
    "no rings": ("POLYGON ()", "error: WKT, line 1, column 10: the POLYGON has no rings"),
    "empty ring": ("POLYGON (())", "error: WKT, line 1, column 11: ring 0 is empty"),
    "empty hole": ("POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0), ())", "error: WKT, line 1, column 38: ring 1 is empty"),
    "missing y": ("POLYGON ((0 0, 8, 8 4, 0 4, 0 0))",
                  "error: WKT, line 1, column 17: ring 0, point 1: expected its y coordinate, got ','"),
    "missing y, second line": ("POLYGON (\n(0 0, 8 0, 8 4,\n0, 0 0))",
                               "error: WKT, line 3, column 2: ring 0, point 3: expected its y coordinate, got ','"),
    "trailing garbage": ("POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0)) x",
                         "error: WKT, line 1, column 37: unexpected text after the polygon: 'x'"),
    "nan": ("POLYGON ((0 0, 1 0, nan 1, 0 0))", "error: WKT, line 1, column 21: ring 0, point 2: 'nan' is not a finite number"),
    "overflow": ("POLYGON ((0 0, 1e400 0, 1 1, 0 0))",
                 "error: WKT, line 1, column 16: ring 0, point 1: '1e400' is out of the range of double precision"),
    "underflow": ("POLYGON ((0 0, 1e-400 0, 1 1, 0 0))",
                  "error: WKT, line 1, column 16: ring 0, point 1: '1e-400' is out of the range of double precision"),
    "beyond 1e100": ("POLYGON ((0 0, 1e101 0, 1 1, 0 0))",
                     "error: WKT, line 1, column 16: ring 0, point 1: 1e101 is outside the supported range [-1e100, 1e100]"),
    "curve coordinate 1e308": ("CURVEPOLYGON (CIRCULARSTRING (0 0, 1e308 1, 0 0))",
                               "error: WKT, line 1, column 36: ring 0, point 1: 1e308 is outside the supported range"),
    "two numbers in one token": ("POLYGON ((0 0, 1.0.0 0, 1 1, 0 0))",
                                 "error: WKT, line 1, column 16: ring 0, point 1: expected a number, got '1.0.0'"),
    "three coordinates": ("POLYGON ((0 0 1, 1 0 1, 1 1 1, 0 0 1))",
                          "error: WKT, line 1, column 15: ring 0, point 0 has 3 coordinates; only x y is supported"),
    "empty text": ("  \n ", "error: WKT: the text is empty"),
    "EMPTY": ("POLYGON EMPTY", "error: WKT, line 1, column 9: the POLYGON is empty"),
}
for name, (text, message) in reader.items():
    expect(name, [write("r.wkt", text), "--size", "0.5", "--output", path("r.off")], 2, message)
check_that("no mesh from bad text", not os.path.exists(path("r.off")))
for flag in ("--vertex-type", "--intervals"):
    for value in ("99999999999999999999999=END" if flag == "--vertex-type" else "18446744073709551616=3",):
        expect(flag + " overflow", [RECT, "--size", "0.5", "--output", path("x.off"), flag, value], 2,
               f"error: {flag}: '{value.split('=')[0]}' is out of range for a vertex index")

# A byte-order mark and CR LF line ends are text, not errors.
rc, so, se = run(write("bom.wkt", b"\xef\xbb\xbfPOLYGON ((0 0, 6 0,\r\n 6 4, 0 4, 0 0))\r\n"), "--size", "0.5",
                 "--output", path("bom.off"), "--quiet")
check_that("BOM and CRLF", rc == 0 and not check(path("bom.wkt"), path("bom.off"))["failures"], se)

# Binary input: a clean error, and a report that is valid JSON.
rc, so, se = run(write("binary.wkt", bytes(range(256)) * 4), "--size", "0.5", "--output", path("b.off"),
                 "--report", path("b.json"))
try:
    report = json.load(open(path("b.json"), encoding="utf-8"))
except (ValueError, OSError) as e:
    report = {"error": str(e)}
check_that("binary input", rc == 2 and se.startswith("error: WKT, line 1, column 1: expected POLYGON, CURVEPOLYGON, MULTIPOLYGON or GEOMETRYCOLLECTION, got")
           and report.get("exit_code") == 2, (rc, se[:200], report))

# A usage error still writes the report it was asked for.
rc, so, se = run(RECT, "--size", "0.5", "--output", path("u.off"), "--frobnicate", "--report", path("u.json"))
report = json.load(open(path("u.json"))) if os.path.exists(path("u.json")) else {}
check_that("usage error report", rc == 2 and report.get("status") == "error" and report.get("exit_code") == 2
           and "unknown option --frobnicate" in report.get("error", ""), (rc, report))

# --- Silently wrong: numbers derived from the geometry that overflow are refused, named.
expect("vertex at 1e100", [write("big.wkt", "POLYGON ((0 0, 1e100 0, 1e100 1, 0 1, 0 0))"), "--size", "1",
                           "--output", path("x.off")], 2, "error: at element size 1 an edge would need 1e+100 intervals")
expect("1e6 x 1e-6 sliver", [write("sliver.wkt", "POLYGON ((0 0, 1e6 0, 1e6 1e-6, 0 1e-6, 0 0))"), "--size", "1e-4",
                             "--output", path("x.off")], 2, "error: at element size 1e-04 an edge would need 1e+10 intervals")
expect("1 x 1e-12 sliver", [write("sliver2.wkt", "POLYGON ((0 0, 1 0, 1 1e-12, 0 1e-12, 0 0))"), "--size", "1e-9",
                            "--output", path("x.off")], 2, "error: at element size 1e-09 an edge would need 1e+09 intervals")
# Memory: the estimate from the assigned intervals (1e8 quads) against the limit, before the fill.
expect("1e3 x 1e-3 sliver", [write("sliver3.wkt", "POLYGON ((0 0, 1000 0, 1000 0.001, 0 0.001, 0 0))"), "--size", "1e-4",
                             "--output", path("x.off"), "--memory-limit", "8G"], 2,
       "error: at element size 1e-04 the mesh would have about 1e+08 quads and 2e+07 boundary nodes, needing about 24 GB "
       "of memory; the memory limit is 8.59 GB")
expect("circle at 1e-7", [write("circle.wkt", "CURVEPOLYGON (CIRCULARSTRING (1 0, -1 0, 1 0))"), "--size", "1e-7",
                          "--output", path("x.off")], 2, "error: at element size 1e-07 the mesh would have about 3.14e+14 quads")
expect("1.44e8 quads", [write("square.wkt", "POLYGON ((0 0, 12000 0, 12000 12000, 0 12000, 0 0))"), "--size", "1",
                        "--output", path("x.off"), "--memory-limit", "16G"], 2,
       "error: at element size 1 the mesh would have about 1.44e+08 quads and 48000 boundary nodes, needing about 31.7 GB "
       "of memory; the memory limit is 17.2 GB")
expect("/dev/zero", ["/dev/zero", "--size", "1", "--output", path("x.off")], 2,
       "error: cannot read '/dev/zero': it is longer than 256 MiB")
expect("a directory as input", [TMP, "--size", "1", "--output", path("x.off")], 2, f"error: cannot read '{TMP}': it is a directory")

# --- Files: nothing that existed before a run is changed by a failed run.
def existing(name, content=b"precious\n"):
    p = write(name, content)
    return p, os.stat(p).st_mtime_ns


svg, before = existing("old.svg")
expect("refused face keeps --svg", [TRIANGLE, "--size", "0.5", "--output", path("t.off"), "--svg", svg], 3,
       "error: corner assignment")
check_that("old svg untouched", open(svg, "rb").read() == b"precious\n" and os.stat(svg).st_mtime_ns == before)
off, before = existing("old.off")
expect("refused face keeps --output", [TRIANGLE, "--size", "0.5", "--output", off], 3, "error: corner assignment")
check_that("old off untouched", open(off, "rb").read() == b"precious\n")
expect("--svg /dev/null", [TRIANGLE, "--size", "0.5", "--output", path("t.off"), "--svg", "/dev/null"], 2,
       "error: --svg '/dev/null' is not a regular file")
check_that("/dev/null still a device", stat.S_ISCHR(os.stat("/dev/null").st_mode))
for flag in ("--svg", "--report", "--output"):
    inp = write("in.off", "POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0))")  # a WKT file named like a mesh
    target = inp if flag != "--output" else os.path.join(TMP, ".", "in.off")
    args = [inp, "--size", "0.5", "--output", path("i.off")] if flag != "--output" else [inp, "--size", "0.5"]
    expect(f"{flag} is the input", args + [flag, target], 2, f"error: {flag} '{target}' is the input file")
    check_that(f"{flag}: input intact", open(inp).read() == "POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0))")
os.symlink(path("in.off"), path("link.svg"))
expect("--svg a link to the input", [path("in.off"), "--size", "0.5", "--output", path("i.off"), "--svg", path("link.svg")], 2,
       f"error: --svg '{path('link.svg')}' is the input file")
os.mkdir(path("d.off"))
expect("--output a directory", [RECT, "--size", "0.5", "--output", path("d.off")], 2, f"error: --output '{path('d.off')}' is a directory")
check_that("directory kept", os.path.isdir(path("d.off")))
expect("same path twice", [RECT, "--size", "0.5", "--output", path("m.off"), "--svg", path("m.off")], 2,
       f"error: --svg '{path('m.off')}' is also the target of --output '{path('m.off')}'")
check_that("no output from a refused command line", not os.path.exists(path("m.off")))
expect("unwritable folder", [RECT, "--size", "0.5", "--output", path("no/such/dir.off")], 2,
       f"error: cannot write '{path('no/such/dir.off')}'")
# Success replaces the old file, with the mode a new file gets.
rc, so, se = run(RECT, "--size", "0.5", "--output", off, "--quiet")
check_that("success replaces", rc == 0 and open(off).read().startswith("OFF"), se)
mask = os.umask(0)
os.umask(mask)
check_that("output mode", stat.S_IMODE(os.stat(off).st_mode) == 0o666 & ~mask, oct(os.stat(off).st_mode))

# A run killed by SIGTERM while it writes (a 4e6-quad square, seconds of output) leaves its
# targets as they were and no temporary file.
off, before = existing("killed.off")
p = subprocess.Popen([BIN, write("big_square.wkt", "POLYGON ((0 0, 2000 0, 2000 2000, 0 2000, 0 0))"), "--size", "1",
                      "--no-smooth", "--output", off, "--report", path("killed.json")],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
deadline = time.time() + 60
while not leftovers() and p.poll() is None and time.time() < deadline:
    time.sleep(0.01)
writing = bool(leftovers())
p.send_signal(signal.SIGTERM)
p.wait(timeout=60)
check_that("SIGTERM while writing", writing and p.returncode == -signal.SIGTERM and open(off, "rb").read() == b"precious\n"
           and not os.path.exists(path("killed.json")) and not leftovers(), (writing, p.returncode, leftovers()))

# --- Valid input far from the origin meshes as it does at the origin.
def shifted(points, dx, dy):
    return [(x + dx, y + dy) for x, y in points]


hexagon = [(math.cos(k * math.pi / 3) * 5, math.sin(k * math.pi / 3) * 5) for k in range(6)]
quad = [(0, 0), (4, 1), (5, 4), (-1, 3)]
def check_far(wkt, off, dx, dy):
    return check_moved(check, wkt, off, dx, dy)


far = {
    "hexagon at UTM": ("POLYGON (" + ring(shifted(hexagon, 5e5, 5e6)) + ")", 0.5, 5e5, 5e6),
    "skew quad at 1e5": ("POLYGON (" + ring(shifted(quad, 1e5, 1e5)) + ")", 0.4, 1e5, 1e5),
    "plate with a round hole at UTM": ("CURVEPOLYGON ((500000 5000000, 500010 5000000, 500010 5000006, 500000 5000006, 500000 5000000), "
                                       "CIRCULARSTRING (500006 5000003, 500004 5000003, 500006 5000003))", 0.5, 5e5, 5e6),
    "rectangle at 1e15": ("POLYGON ((1e15 1e15, 1000000000000006 1e15, 1000000000000006 1000000000000004, "
                          "1e15 1000000000000004, 1e15 1e15))", 0.5, 1e15, 1e15),
}
for name, (text, size, dx, dy) in far.items():
    f = write("far.wkt", text)
    rc, so, se = run(f, "--size", size, "--output", path("far.off"), "--quiet")
    result = check_far(f, path("far.off"), dx, dy) if rc == 0 else {"failures": ["no mesh"]}
    check_that(name, rc == 0 and not result["failures"], (rc, se[:200], result["failures"]))
check_that("rectangle at 1e15 has 96 quads", result.get("quads") == 96, result.get("quads"))
rc, so, se = run(write("E_far.wkt", "POLYGON (" + ring(shifted([(0, 0), (4, 0), (4, 1), (1, 1), (1, 2), (3, 2), (3, 3), (1, 3),
                                                                  (1, 4), (4, 4), (4, 5), (0, 5)], 1e15, 1e15)) + ")"),
                 "--size", "0.5", "--output", path("E.off"), "--quiet", timeout=60)
check_that("letter E at 1e15", rc == 0 and not check_far(path("E_far.wkt"), path("E.off"), 1e15, 1e15)["failures"], se[:200])

# --- Bounded time: heavy inputs end, meshed or refused naming the stage, within --time-limit.
limit = 5
heavy = {
    "1,000 square holes": write("holes1000.wkt", "POLYGON (" + ring([(0, 0), (100, 0), (100, 64), (0, 64)]) + ", " + ", ".join(
        ring([(2 + 2.4 * i, 2 + 2.4 * j), (2 + 2.4 * i, 3 + 2.4 * j), (3 + 2.4 * i, 3 + 2.4 * j), (3 + 2.4 * i, 2 + 2.4 * j)])
        for i in range(40) for j in range(25)) + ")"),
    "400 circular holes": write("circles.wkt", "CURVEPOLYGON ((0 0, 82 0, 82 82, 0 82, 0 0), " + ", ".join(
        f"CIRCULARSTRING ({3 + 4 * i + 1} {3 + 4 * j}, {3 + 4 * i - 1} {3 + 4 * j}, {3 + 4 * i + 1} {3 + 4 * j})"
        for i in range(20) for j in range(20)) + ")"),
    "zigzag of 1e5 vertices": write("zigzag.wkt", "POLYGON (" + ring([(0, 0), (49999.0, 0)] +
                                                                    [(float(i), 10.0 + i % 2) for i in range(49999, -1, -1)]) + ")"),
    "ring of 2,000 arcs": write("arcs.wkt", "CURVEPOLYGON (CIRCULARSTRING (" + ", ".join(
        f"{10 * math.cos(math.pi * k / 2000)!r} {10 * math.sin(math.pi * k / 2000)!r}" for k in range(4000)) + ", 10.0 0.0))"),
}
for name, f in heavy.items():
    start = time.time()
    rc, so, se = run(f, "--size", "0.5", "--output", path("heavy.off"), "--time-limit", limit, "--quiet", timeout=120)
    elapsed = time.time() - start
    # Meshed and valid; refused as not submappable or by the time limit (exit 3); or refused
    # before the fill by the memory its counts would take (exit 2, as a size too small is).
    ok = rc == 0 and not check(f, path("heavy.off"))["failures"] if rc == 0 else \
        (rc == 3 and se.startswith("error: ") and "internal error" not in se) or \
        (rc == 2 and se.startswith("error: with the ") and "of memory; this machine has" in se)
    check_that(name, ok, f"rc={rc} {se[:200]!r}")
    print(f"  {name}: rc {rc} after {elapsed:.1f} s (limit {limit} s): {se.strip()[:120]}")
# A finely sampled circle forces its spacing on the mesh: meshed, with a warning that says so.
rc, so, se = run(write("fine_circle.wkt", "POLYGON (" + ring([(1000 * math.cos(2 * math.pi * k / 2000), 1000 * math.sin(2 * math.pi * k / 2000))
                                                              for k in range(2000)]) + ")"), "--size", "50", "--output", path("c.off"), "--quiet")
check_that("fine circle warns", rc == 0 and "warning: the mesh has 250000 quads where the size asks for about 1257: its 2000 "
           "boundary vertices are all nodes, so their spacing sets the mesh's: simplify the boundary for a coarser mesh" in se, se[:300])

finish()
