"""Running ftaudit commands: one place that executes a command, captures its exit
code, stdout (parsed as JSON) and stderr, and never raises for a failing
command (a failure is a value: the claims that need the run become `untested`
with the exit code and stderr as the reason)."""
from __future__ import annotations

import json
import os
import shlex
import subprocess
import time

# Keys whose values depend on the machine's speed, not on the inputs.  They are
# moved out of each command's output into report.json's `timing` section, so two
# reports differ only under `timing` (tests/report/test_report_fake.py checks it).
TIMING_KEYS = frozenset({
    "wall_s", "time_s", "samples_per_s", "elapsed_s", "cpu_s", "wall_time_s",
    "duration_s", "runtime_s", "timing", "sims_per_s",
    "evals_per_s", "median_ms", "time_ms", "wall_ms", "total_time_s", "total_wall_s",
})


def is_timing_key(k: str) -> bool:
    return (k in TIMING_KEYS or k.endswith("_wall_s") or k.endswith("_per_s")
            or k.endswith("_per_cpu_s") or k.endswith("_time_ms"))


def split_timing(obj):
    """(obj without timing keys, the timing keys' values in the same shape or None)."""
    if isinstance(obj, dict):
        clean, timing = {}, {}
        for k, v in obj.items():
            if is_timing_key(k):
                timing[k] = v
                continue
            c, t = split_timing(v)
            clean[k] = c
            if t not in (None, {}, []):
                timing[k] = t
        return clean, (timing or None)
    if isinstance(obj, list):
        pairs = [split_timing(v) for v in obj]
        clean = [p[0] for p in pairs]
        timing = [p[1] for p in pairs]
        return clean, (timing if any(t is not None for t in timing) else None)
    return obj, None


class RunResult:
    def __init__(self, run_id, argv, display, out_dir):
        self.id = run_id
        self.argv = argv            # the list executed
        self.display = display      # the command as cited (build/ftaudit ...)
        self.out_dir = out_dir
        self.rc = None
        self.stdout_json = None
        self.stderr_tail = ""
        self.error = None           # reason string when the run is unusable
        self.wall_s = 0.0

    @property
    def ok(self):
        return self.error is None

    def reason(self):
        return self.error


def run_command(run_id, exe, display_exe, args, out_dir=None, timeout=300, cwd=None, accept_exit=(0,)):
    """Runs `exe args...` (adding `--out out_dir` when out_dir is given). An exit code outside
    accept_exit makes the run unusable; a registry run lists 1 there when a stopped
    simulation (exit 1, its JSON still printed) is the evidence rather than a failure."""
    args = list(args)
    if out_dir is not None:
        os.makedirs(out_dir if os.path.isabs(out_dir) else os.path.join(cwd or ".", out_dir),
                    exist_ok=True)
        args += ["--out", out_dir]
    display = " ".join(shlex.quote(a) for a in [display_exe] + args)
    res = RunResult(run_id, [exe] + args, display, out_dir)
    t0 = time.monotonic()
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        res.error = "command not available: %s is not an executable file" % exe
        return res
    try:
        proc = subprocess.run([exe] + args, capture_output=True, text=True,
                              timeout=timeout, cwd=cwd)
    except subprocess.TimeoutExpired:
        res.wall_s = time.monotonic() - t0
        res.error = "timed out after %d s: %s" % (timeout, display)
        return res
    except OSError as exc:
        res.error = "could not execute %s: %s" % (display, exc)
        return res
    res.wall_s = time.monotonic() - t0
    res.rc = proc.returncode
    tail = proc.stderr.strip().splitlines()[-6:]
    res.stderr_tail = "\n".join(tail)
    if proc.returncode not in accept_exit:
        res.error = "exit code %d from `%s`: %s" % (
            proc.returncode, display, res.stderr_tail or "(no stderr)")
        return res
    try:
        res.stdout_json = json.loads(proc.stdout)
    except json.JSONDecodeError as exc:
        # Some commands may print progress lines before the JSON object.
        start = proc.stdout.find("{")
        try:
            res.stdout_json = json.loads(proc.stdout[start:]) if start >= 0 else None
        except json.JSONDecodeError:
            res.stdout_json = None
        if res.stdout_json is None:
            res.error = "`%s` exited 0 but its stdout is not JSON (%s): %r" % (
                display, exc.msg, proc.stdout[:200])
    return res
