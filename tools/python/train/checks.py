"""The harness of the check_*.py scripts here: each check appends what it found wrong to a list of failures."""
import sys


def run(name, *checks):
    """Runs the checks, prints each failure and a summary line, and exits 1 if any failed."""
    failures = []
    for check in checks:
        check(failures)
    for f in failures:
        print("FAIL", f)
    print(f"{name} checks:", "failed" if failures else "all passed")
    sys.exit(1 if failures else 0)
