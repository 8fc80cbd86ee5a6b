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


def finish():
    print(f"{passed} passed, {len(failures)} failed")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)
