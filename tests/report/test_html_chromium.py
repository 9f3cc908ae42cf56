"""index.html in a real browser (headless Chromium), at 1280 px and at 390 px
(phone): every image decoded (naturalWidth > 0), no horizontal scroll, every
internal link resolves, no script error, and the verdict counts of the page's
table equal report.json's; then report.pdf printed by headless Chromium from the
same HTML (--print-to-pdf) holds every claim in its extracted text (pdftotext:
one "Finding." per claim).  Screenshots of the top of the page at both widths
and of the PDF's first page are written to --screenshots DIR (default: the
report's directory, screenshots/).

Chromium and poppler-utils are part of scripts/deps.sh.  When CI is set in the
environment the test FAILS without them; outside CI it is skipped (exit 77,
CTest SKIP_RETURN_CODE) with a message.

  test_html_chromium.py [--dir REPORT_DIR] [--screenshots DIR]
    (default REPORT_DIR: a report of the synthetic fixture)
"""
import sys as _sys
_sys.dont_write_bytecode = True
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

from helpers import FAKE, generate

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--allow-file-access-from-files"]
WIDTHS = (1280, 390)
# headless windows are at least 500 px wide: the page is measured in an iframe of the width
HARNESS = """<!DOCTYPE html><html><head><meta charset='utf-8'><style>body{margin:0}
iframe{border:0;width:%dpx;height:%dpx;display:block}</style></head><body>
<iframe id='page' src='%s'></iframe><div id='out' data-state='pending'></div><script>
var f=document.getElementById('page');function poll(){var d=null;
try{d=f.contentDocument&&f.contentDocument.getElementById('render-check');}catch(e){}
if(d&&d.getAttribute('data-loaded')!=='pending'){var o=document.getElementById('out');
for(var i=0;i<d.attributes.length;i++){var a=d.attributes[i];if(a.name.indexOf('data-')===0)o.setAttribute(a.name,a.value);}
o.setAttribute('data-state','done');}else setTimeout(poll,100);}
f.addEventListener('load',poll);</script></body></html>"""


def find(names):
    return next((shutil.which(n) for n in names if shutil.which(n)), None)


def chromium(exe, prof, args, timeout=180):
    return subprocess.run([exe] + FLAGS + ["--user-data-dir=" + prof] + args,
                          capture_output=True, text=True, timeout=timeout)


def attrs(dom):
    m = re.search(r"<div id=\"out\"([^>]*)>", dom)
    return dict(re.findall(r"data-([\w-]+)=\"([^\"]*)\"", m.group(1))) if m else {}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir")
    ap.add_argument("--screenshots")
    a = ap.parse_args()
    exe = find(("chromium", "chromium-browser", "google-chrome"))
    pdftotext, pdftoppm = find(("pdftotext",)), find(("pdftoppm",))
    if exe is None or pdftotext is None:
        what = "chromium" if exe is None else "pdftotext (poppler-utils)"
        if os.environ.get("CI"):
            print("FAIL: %s is not installed, and CI is set: scripts/deps.sh installs it" % what)
            return 1
        print("SKIP: %s is not installed (scripts/deps.sh installs it; in CI this test fails)" % what)
        return 77
    tmp = tempfile.mkdtemp(prefix="ftreport-html-")
    d = a.dir
    if not d or not os.path.isfile(os.path.join(d, "index.html")):
        d = os.path.join(tmp, "rep")
        p = generate(d, FAKE, quick=True, extra=["--profile-set", "sensitivity_points=1"])
        if p.returncode != 0:
            print("FAIL: generator: " + p.stderr[-2000:])
            return 1
    d = os.path.abspath(d)
    page = os.path.join(d, "index.html")
    with open(os.path.join(d, "report.json")) as f:
        report = json.load(f)
    shots = os.path.abspath(a.screenshots or os.path.join(d, "screenshots"))
    os.makedirs(shots, exist_ok=True)
    with open(page) as f:
        n_img = len(re.findall(r"<img ", f.read()))
    failures = []
    want = {k: n for k, n in report["summary"]["verdicts"].items() if n}
    for w in WIDTHS:
        harness = os.path.join(tmp, "harness-%d.html" % w)
        with open(harness, "w") as f:
            f.write(HARNESS % (w, 3000, "file://" + page))
        prof = os.path.join(tmp, "profile-%d" % w)
        dom = chromium(exe, prof, ["--window-size=%d,3000" % max(w, 500), "--virtual-time-budget=15000",
                                   "--dump-dom", "file://" + harness])
        r = attrs(dom.stdout)
        if r.get("state") != "done":
            failures.append("%d px: the page's render check did not run (exit %d): %s"
                            % (w, dom.returncode, dom.stderr[-800:]))
            continue
        if int(r["loaded"]) != n_img or n_img == 0:
            failures.append("%d px: %s of %d images decoded" % (w, r["loaded"], n_img))
        if int(r["viewport"]) != w:
            failures.append("%d px: the page was laid out %s px wide" % (w, r["viewport"]))
        if int(r["scroll-width"]) > int(r["viewport"]):
            failures.append("%d px: horizontal scroll (content %s px wide)" % (w, r["scroll-width"]))
        if r["broken-links"] != "none":
            failures.append("%d px: internal links without target: %s" % (w, r["broken-links"]))
        if r["errors"] != "0":
            failures.append("%d px: %s script error(s)" % (w, r["errors"]))
        counts = dict((k, int(v)) for k, v in re.findall(r"([\w-]+):(\d+)", r["counts"]))
        if counts != want:
            failures.append("%d px: verdict counts on the page %s != report.json %s" % (w, counts, want))
        shot = os.path.join(shots, "report-top-%dpx.png" % w)
        harness_top = os.path.join(tmp, "top-%d.html" % w)
        with open(harness_top, "w") as f:
            f.write(HARNESS % (w, 1000, "file://" + page))
        chromium(exe, prof, ["--window-size=%d,1000" % max(w, 500), "--virtual-time-budget=8000",
                             "--hide-scrollbars", "--screenshot=" + shot, "file://" + harness_top])
        if not (os.path.isfile(shot) and os.path.getsize(shot) > 1000):
            failures.append("%d px: no screenshot written" % w)
        print("%d px: %s of %d images, content %s px wide, %s links ok, counts %s"
              % (w, r["loaded"], n_img, r["scroll-width"], r["links"], r["counts"]))
    pdf = os.path.join(d, "report.pdf")
    if not os.path.isfile(pdf):   # the generator prints it with --pdf; otherwise it removes a stale one
        chromium(exe, os.path.join(tmp, "profile-pdf"), ["--no-pdf-header-footer",
                                                         "--print-to-pdf=" + pdf, "file://" + page])
    if not os.path.isfile(pdf) or os.path.getsize(pdf) < 1000:
        failures.append("no report.pdf")
    else:
        text = subprocess.run([pdftotext, "-layout", pdf, "-"], capture_output=True, text=True,
                              timeout=120).stdout
        n = len(re.findall(r"\bFinding\.", text))
        if n != len(report["claims"]):
            failures.append("report.pdf: %d claims in the extracted text, report.json has %d"
                            % (n, len(report["claims"])))
        if "%d claims" % len(report["claims"]) not in text:
            failures.append("report.pdf: the claim count line is missing")
        if pdftoppm:
            subprocess.run([pdftoppm, "-png", "-r", "60", "-f", "1", "-l", "1", "-singlefile", pdf,
                            os.path.join(shots, "report-pdf-page1")], capture_output=True, timeout=120)
        print("report.pdf: %d bytes, %d claims in its text" % (os.path.getsize(pdf), n))
    if failures:
        for f_ in failures:
            print("FAIL: " + f_)
        return 1
    print("ok: screenshots in %s" % shots)
    return 0


if __name__ == "__main__":
    sys.exit(main())
