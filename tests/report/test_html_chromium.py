"""index.html renders in headless Chromium with every figure loaded, and a
screenshot is written.  Skipped (exit 77, CTest SKIP_RETURN_CODE) when Debian's
chromium is not installed (scripts/deps.sh --chromium installs it).

  test_html_chromium.py [--dir REPORT_DIR]   (default: a report of the synthetic fixture)
"""
import sys as _sys
_sys.dont_write_bytecode = True
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

from helpers import FAKE, generate

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--no-first-run", "--disable-component-update", "--disable-sync"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir")
    a = ap.parse_args()
    exe = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome") if shutil.which(n)), None)
    if exe is None:
        print("SKIP: chromium is not installed (scripts/deps.sh --chromium)")
        return 77
    tmp = tempfile.mkdtemp(prefix="ftreport-html-")
    d = a.dir
    if not d or not os.path.isfile(os.path.join(d, "index.html")):
        d = os.path.join(tmp, "rep")
        p = generate(d, FAKE, quick=True, extra=["--profile-set", "sensitivity_points=1"])
        if p.returncode != 0:
            print("FAIL: generator: " + p.stderr[-2000:])
            return 1
    page = os.path.abspath(os.path.join(d, "index.html"))
    with open(page) as f:
        n_img = len(re.findall(r"<img ", f.read()))
    prof = os.path.join(tmp, "profile")
    dom = subprocess.run([exe] + FLAGS + ["--user-data-dir=" + prof, "--virtual-time-budget=10000",
                                          "--dump-dom", "file://" + page],
                         capture_output=True, text=True, timeout=120)
    m = re.search(r"id=\"render-check\"[^>]*data-loaded=\"(\w+)\"", dom.stdout) or \
        re.search(r"data-loaded=\"(\w+)\"[^>]*id=\"render-check\"", dom.stdout)
    if not m:
        print("FAIL: no render-check element in the rendered DOM (exit %d): %s" % (dom.returncode, dom.stderr[-1000:]))
        return 1
    loaded = m.group(1)
    if loaded != str(n_img) or n_img == 0:
        print("FAIL: %s of %d figures loaded" % (loaded, n_img))
        return 1
    shot = os.path.join(tmp, "screenshot.png")
    subprocess.run([exe] + FLAGS + ["--user-data-dir=" + prof, "--window-size=1200,2400",
                                    "--screenshot=" + shot, "file://" + page],
                   capture_output=True, text=True, timeout=120)
    if not (os.path.isfile(shot) and os.path.getsize(shot) > 1000):
        print("FAIL: no screenshot written")
        return 1
    print("ok: %d of %d figures loaded; screenshot %s (%d bytes)" % (n_img, n_img, shot, os.path.getsize(shot)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
