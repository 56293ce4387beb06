"""Shared by the command-line tests: a PASS/FAIL tally and a subprocess runner."""

import subprocess


class Tally:
    """Counts checks and prints one line each; `summary()` is the closing line ctest reads."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, condition, detail=""):
        if condition:
            self.passed += 1
            print("PASS", name)
        else:
            self.failed += 1
            print("FAIL", name, detail)

    def summary(self):
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0


def run(args, timeout=240):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)
