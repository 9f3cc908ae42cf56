#!/usr/bin/env python3
"""The (e1(0), e2(0)) plane of a `ftaudit certify --box ... --boxes-csv FILE` run, each box
coloured by its outcome (safe green, violating red, undecided grey), drawn by gnuplot
(pngcairo).

usage: certify_box_figure.py BOXES_CSV OUT.png [TITLE]
Exit 2 on bad arguments (naming them), 1 when gnuplot fails or is missing."""
import csv
import os
import shutil
import subprocess
import sys

COLOURS = {"safe": "#2ca02c", "violating": "#d62728", "undecided": "#9a9a9a"}


def main(argv):
    if len(argv) not in (3, 4):
        print("certify_box_figure.py: error: usage: certify_box_figure.py BOXES_CSV OUT.png [TITLE]", file=sys.stderr)
        return 2
    src, png = argv[1], argv[2]
    title = argv[3] if len(argv) == 4 else "certify --box: outcome per box of initial errors"
    try:
        with open(src, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as exc:
        print("certify_box_figure.py: error: invalid BOXES_CSV = %s (%s)" % (src, exc), file=sys.stderr)
        return 2
    need = {"e1_lo", "e1_hi", "e2_lo", "e2_hi", "outcome"}
    if not rows or not need <= set(rows[0]):
        print("certify_box_figure.py: error: invalid BOXES_CSV = %s (allowed: a --boxes-csv file with columns %s)"
              % (src, ", ".join(sorted(need))), file=sys.stderr)
        return 2
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        print("certify_box_figure.py: gnuplot is not installed", file=sys.stderr)
        return 1
    b = [[float(r[k]) for k in ("e1_lo", "e1_hi", "e2_lo", "e2_hi")] + [r["outcome"]] for r in rows]
    x0, x1 = min(r[0] for r in b), max(r[1] for r in b)
    y0, y1 = min(r[2] for r in b), max(r[3] for r in b)
    px, py = 0.05 * (x1 - x0 or 1e-12), 0.05 * (y1 - y0 or 1e-12)
    lines = ["set encoding utf8", "set terminal pngcairo size 700,600 font 'DejaVu Sans,10' noenhanced",
             "set output '%s'" % png.replace("'", "''"), "set title '%s'" % title.replace("'", "''"),
             "set xlabel 'e1(0)'", "set ylabel 'e2(0)'", "set xrange [%.17g:%.17g]" % (x0 - px, x1 + px),
             "set yrange [%.17g:%.17g]" % (y0 - py, y1 + py), "set key outside right"]
    for i, (a, c, d, e, out) in enumerate(b, start=1):
        lines.append("set object %d rect from %.17g,%.17g to %.17g,%.17g fc rgb '%s' fs solid 0.8 border lc rgb 'black'"
                     % (i, a, d, c, e, COLOURS.get(out, "#000000")))
    # an empty plot carrying the legend
    lines.append("plot " + ", ".join("NaN with boxes fs solid 0.8 lc rgb '%s' title '%s'" % (col, name)
                                     for name, col in COLOURS.items()))
    gp = png + ".gp"
    with open(gp, "w") as f:
        f.write("\n".join(lines) + "\nunset output\n")
    p = subprocess.run([gnuplot, gp], capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(png):
        print("certify_box_figure.py: gnuplot failed: %s" % p.stderr.strip()[-300:], file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
