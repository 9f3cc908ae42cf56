"""What the certify CLI tests of this folder share: the checks they collect and the run of the
executable under test.

  from cli_checks import Checks
  c = Checks(sys.argv[1])
  p = c.ftaudit("certify", ...)
  c.check(p.returncode == 0, "what must hold")
  c.finish()      # exit 1 naming the number of failures, else print "ok"
"""
import subprocess
import sys


class Checks:
    def __init__(self, exe):
        self.exe = exe
        self.failures = []

    def check(self, cond, what):
        if not cond:
            self.failures.append(what)
            print("FAIL:", what)

    def ftaudit(self, *args, timeout=600):
        return subprocess.run([self.exe, *args], capture_output=True, text=True, timeout=timeout)

    def finish(self):
        if self.failures:
            print("%d failure(s)" % len(self.failures))
            sys.exit(1)
        print("ok")
