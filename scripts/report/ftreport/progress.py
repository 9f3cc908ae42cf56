"""Progress of the report on stderr: one line per stage, notes, and its duration."""
from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, n_stages):
        self.n = n_stages
        self.i = 0
        self.t0 = time.monotonic()
        self.ts = self.t0

    def stage(self, name, what=""):
        self.i += 1
        self.ts = time.monotonic()
        print("[report %d/%d] %-11s %s" % (self.i, self.n, name, what), file=sys.stderr, flush=True)

    def note(self, msg):
        print("               %s" % msg, file=sys.stderr, flush=True)

    def done(self, summary=""):
        dt = time.monotonic() - self.ts
        print("               done in %.1f s %s" % (dt, summary), file=sys.stderr, flush=True)
        return dt
