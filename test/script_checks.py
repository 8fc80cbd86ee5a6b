"""The tally of the Python test scripts: check() each property, then finish() prints the count
and every failure, and exits 1 if any check failed."""
import sys

failures = []
passed = 0


def check(name, condition, detail=""):
    global passed
    if condition:
        passed += 1
    else:
        failures.append(f"{name}: {detail}")


def without_progress(stderr):
    """stderr without the CLI's Info lines, which any run past a second shows (a loaded machine
    makes any run that long)."""
    return "".join(l for l in stderr.splitlines(True) if not l.startswith("Info: "))


def finish():
    print(f"{passed} passed, {len(failures)} failed")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)
