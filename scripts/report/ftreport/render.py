"""report.md and the self-contained index.html (figures as base64 data URIs)."""
from __future__ import annotations

import base64
import html as _html
import json

SEVERITY_TEXT = {"theorem": "changes a theorem", "headline": "changes a headline number or bound",
                 "cosmetic": "a cosmetic erratum"}
COLORS = {"holds": "#1a7f37", "holds-after-correction": "#9a6700", "fails": "#cf222e",
          "not-reproducible": "#8250df", "untested": "#6e7781"}


def _impact_text(x):
    """ [KIND] or [number: QUANTITY as printed B, corrected A] (empty without an impact)."""
    imp = x.get("impact")
    if not imp:
        return ""
    if imp.get("quantity"):
        return " [%s: %s as printed %s, corrected %s]" % (imp["kind"], imp["quantity"], _v(imp.get("before")),
                                                          _v(imp.get("after")))
    return " [%s]" % imp["kind"]


def _v(x, digits=6):
    if isinstance(x, float):
        return "%.*g" % (digits, x)
    if isinstance(x, (dict, list)):
        return json.dumps(x, ensure_ascii=False, sort_keys=True)
    if x is None:
        return "null"
    return str(x)


def _ev_text(c):
    return "; ".join("%s%s = %s" % ((e["run"] + ".") if e.get("run") else "", e["key"], _v(e["value"]))
                     for e in c["evidence"])


def _slack_text(c):
    s = c.get("slack")
    if not s or s.get("relative") is None:
        return ""
    return "%.3g (%s)" % (s["relative"], s["expression"])


def _src(e):
    return "%s:%d" % (e["source"], e["line"]) if e.get("line") else "reported by `%s`" % e["source"]


def _md_cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def _grade_line(c):
    g = c.get("grade") or {}
    return g.get("text", "")


def _verdict_words(c):
    return {"holds": "holds", "holds-after-correction": "holds only after a correction",
            "fails": "fails", "not-reproducible": "not reproducible from what the paper states",
            "untested": "not tested"}[c["verdict"]]


def findings(r):
    by_id = {c["id"]: c for c in r["claims"]}
    return [by_id[i] for i in r["summary"].get("findings", []) if i in by_id]


def _fig_titles(r):
    return {f["id"]: f for f in r["figures"]}


def markdown(r) -> str:
    out = []
    figs = _fig_titles(r)
    out.append("# ftaudit verification report\n")
    out.append("Paper: %s\n" % r["paper"])
    p = r["provenance"]
    out.append("Profile `%s`; repository commit `%s`; ftaudit commit `%s`; compiler %s.\n"
               % (r["profile"], p.get("repository_commit"), p.get("commit", "unknown"),
                  p.get("compiler", "unknown")))
    v = r["summary"]["verdicts"]
    out.append("**%d claims:** %s.\n" % (
        r["summary"]["claims"], ", ".join("%d %s" % (n, k) for k, n in v.items())))
    out.append("## Findings\n")
    fs = findings(r)
    if not fs:
        out.append("No claim fails or needs a correction.\n")
    for i, c in enumerate(fs, 1):
        fig = ", ".join("%s (`%s`)" % (figs[f]["title"], f) for f in c.get("figures", []) if f in figs)
        out.append("%d. **%s** — %s (%s). %s Evidence: %s.%s Replay: `%s`\n" % (
            i, c["title"], _verdict_words(c), SEVERITY_TEXT.get(c.get("severity"), ""), c["finding"],
            _grade_line(c), (" Figure: %s." % fig) if fig else "", c["reproduce"]))
    out.append("## Verdicts\n")
    out.append("| claim | verdict | finding | evidence |")
    out.append("|---|---|---|---|")
    for c in r["claims"]:
        out.append("| [%s](#%s) | **%s** | %s | %s%s |" % (
            _md_cell(c["title"]), c["id"], c["verdict"], _md_cell(c["finding"]),
            _md_cell((c.get("grade") or {}).get("kind", "")),
            ("; " + _md_cell(c["margin"])) if c.get("margin") else ""))
    out.append("\n## Claims\n")
    for c in r["claims"]:
        out.append("<a id=\"%s\"></a>\n### %s — %s\n" % (c["id"], c["title"], c["verdict"]))
        out.append("*%s* (`%s`%s)\n" % (c["location"], c["id"],
                                        (", reading: " + c["reading"]) if c.get("reading") else ""))
        out.append("> %s\n" % c["quote"])
        out.append("**Finding.** %s\n" % c["finding"])
        out.append("**Evidence.** %s%s\n" % (_grade_line(c), (". " + c["margin"].capitalize()) if c.get("margin") else ""))
        out.append("<details><summary>Machine evidence</summary>\n")
        out.append("- Check: %s" % c["check"])
        if c.get("rule"):
            out.append("- Rule: `%s`" % c["rule"])
        if c.get("corrected_rule"):
            out.append("- Corrected rule: `%s`" % c["corrected_rule"])
        if c.get("not_reproducible_if"):
            out.append("- Not reproducible if: `%s`" % c["not_reproducible_if"])
        out.append("- Reason: %s" % c["reason"])
        out.append("- Values: %s" % _ev_text(c))
        if c.get("slack"):
            out.append("- Slack: %s" % (_slack_text(c) or "n/a"))
        if c.get("errata"):
            out.append("- Errata: %s" % ", ".join(c["errata"]))
        if c.get("sensitivity"):
            s = c["sensitivity"]
            out.append("- Sensitivity: %s over %d readings in [%s, %s]; closest %s = %s"
                       % (s["metric"], s["n"], _v(s["min"]), _v(s["max"]), s["closest"]["setting"],
                          _v(s["closest"]["value"])))
        out.append("- Reproduce: `%s`\n" % c["reproduce"])
        out.append("</details>\n")
    out.append("## Errata\n")
    if r["errata"]:
        for e in r["errata"]:
            out.append("- **%s** (%s): %s%s%s" % (e["id"], _src(e), e["text"],
                                                     (" Correction: " + e["correction"]) if e["correction"] else "",
                                                     _impact_text(e)))
    else:
        out.append("No erratum marker found.")
    for n in r.get("errata_notes", []):
        out.append("- note: %s" % n)
    out.append("\n## Sensitivity\n")
    metrics = sorted({m for row in r["sensitivity"] for m in row["metrics"]})
    out.append("| example | parameter | value | status | " + " | ".join(metrics) + " |")
    out.append("|---|---|---|---|" + "---|" * len(metrics))
    for row in r["sensitivity"]:
        out.append("| %s | %s | %s | %s | %s |" % (
            row["example"], row["parameter"], _md_cell(row["value"]),
            row["status"] + ("" if row["status"] == "ok" else ": " + _md_cell((row["reason"] or "")[:120])),
            " | ".join(_v(row["metrics"].get(m)) for m in metrics)))
    out.append("\n## Stages and runs\n")
    out.append("| stage | status | ok | failed |")
    out.append("|---|---|---|---|")
    for s in r["stages"]:
        out.append("| %s | %s | %d | %d |" % (s["id"], s["status"], s["ok"], s["failed"]))
    out.append("")
    for run in r["runs"]:
        if run["status"] != "ok":
            out.append("- `%s` FAILED: %s" % (run["id"], _md_cell(run["reason"])[:300]))
    out.append("\n## Figures\n")
    for f in r["figures"]:
        if f["status"] == "ok":
            out.append("![%s](%s)\n" % (f["title"], f["file"]))
        else:
            out.append("- %s not made: %s" % (f["id"], f["reason"]))
    out.append("\n## Provenance\n")
    out.append("```json\n%s\n```\n" % json.dumps(r["provenance"], indent=1, sort_keys=True, ensure_ascii=False))
    out.append("Wall time per stage (s): %s\n" % ", ".join(
        "%s %.1f" % kv for kv in r["timing"]["stages"].items()))
    return "\n".join(out) + "\n"


CSS = (
    "*{box-sizing:border-box}"
    "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#1f2328;"
    "line-height:1.45;overflow-wrap:anywhere}"
    "table{border-collapse:collapse;width:100%;font-size:0.9em}td,th{border:1px solid #d0d7de;padding:4px 6px;"
    "vertical-align:top;text-align:left}th{background:#f6f8fa}.scroll{overflow-x:auto;max-width:100%}"
    ".v{color:#fff;border-radius:4px;padding:1px 6px;white-space:nowrap;font-weight:600}"
    "code{font-size:0.85em;background:#f6f8fa;padding:1px 3px;word-break:break-all;white-space:pre-wrap}"
    "pre{white-space:pre-wrap;word-break:break-all;font-size:0.8em}"
    "blockquote{border-left:4px solid #d0d7de;margin:0.5em 0;padding:0 1em;color:#57606a}"
    "figure{margin:1em 0}img{max-width:100%;height:auto;border:1px solid #d0d7de}"
    ".note{color:#57606a;font-size:0.9em}.finding{margin:0.6em 0 1.2em}.finding h3{margin:0 0 0.2em;font-size:1.05em}"
    "ol.findings>li{margin-bottom:1em}nav.toc{background:#f6f8fa;padding:0.5em 1em;border-radius:6px}"
    "nav.toc li{display:inline;margin-right:1em}details{margin:0.4em 0 1em}summary{cursor:pointer;color:#0969da}"
    ".claim{border-top:1px solid #d0d7de;padding-top:0.5em}"
    "@media (max-width:600px){body{margin:0.5em auto}.hide-narrow{display:none}td,th{padding:3px}}"
    "@media print{body{max-width:none;margin:0}nav.toc,.noprint{display:none}details{display:block}"
    "details>*{display:block}.claim,figure,ol.findings>li{break-inside:avoid}a{color:inherit;text-decoration:none}}"
)


def _badge(c):
    return "<span class='v' style='background:%s'>%s</span>" % (COLORS[c["verdict"]], _html.escape(c["verdict"]))


def _fig_links(c, figs):
    e = _html.escape
    ok = {f["id"]: f for f in figs if f["status"] == "ok"}
    links = ["<a href='#f-%s'>%s</a>" % (e(f), e(ok[f]["title"])) for f in c.get("figures", []) if f in ok]
    return ("Figure: " + "; ".join(links)) if links else ""


def html(r, figs) -> str:
    e = _html.escape
    parts = []
    parts.append("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
                 "<meta name='viewport' content='width=device-width, initial-scale=1'>"
                 "<title>ftaudit verification report</title><style>%s</style></head><body>" % CSS)
    parts.append("<h1>ftaudit verification report</h1><p>%s</p>" % e(r["paper"]))
    p = r["provenance"]
    parts.append("<p class='note'>Profile <b>%s</b>; repository commit <code>%s</code>; ftaudit commit <code>%s</code>; %s.</p>"
                 % (e(r["profile"]), e(str(p.get("repository_commit"))), e(str(p.get("commit", "unknown"))),
                    e(str(p.get("compiler", "compiler unknown")))))
    v = r["summary"]["verdicts"]
    parts.append("<p id='verdict-counts'>%d claims: " % r["summary"]["claims"] + " ".join(
        "<span class='v' data-verdict='%s' data-count='%d' style='background:%s'>%d %s</span>"
        % (e(k), n, COLORS[k], n, e(k)) for k, n in v.items()) + "</p>")
    parts.append("<nav class='toc'><b>Contents</b><ul><li><a href='#findings'>Findings</a></li>"
                 "<li><a href='#verdicts'>Verdicts</a></li><li><a href='#claims'>Claims</a></li>"
                 "<li><a href='#errata'>Errata</a></li><li><a href='#sensitivity'>Sensitivity</a></li>"
                 "<li><a href='#figures'>Figures</a></li><li><a href='#provenance'>Runs and provenance</a></li></ul></nav>")
    # Findings first: what fails or needs a correction, ranked by what it changes
    parts.append("<h2 id='findings'>Findings</h2>")
    fs = findings(r)
    if not fs:
        parts.append("<p>No claim fails or needs a correction.</p>")
    else:
        parts.append("<p class='note'>Every claim that fails, holds only after a correction, or is not "
                     "reproducible, ranked by what it changes (declared per claim in claims.toml). The "
                     "numbers are filled in from this report's runs.</p><ol class='findings'>")
        for c in fs:
            fl = _fig_links(c, figs)
            parts.append("<li class='finding' data-claim='%s'><h3><a href='#c-%s'>%s</a> %s</h3>"
                         "<p>%s <i>(%s.)</i></p><p class='note'>Evidence: %s.%s</p>"
                         "<p class='note'>Replay: <code>%s</code></p></li>" % (
                             e(c["id"]), e(c["id"]), e(c["title"]), _badge(c), e(c["finding"]),
                             e(SEVERITY_TEXT.get(c.get("severity"), "")), e(_grade_line(c)),
                             (" " + fl) if fl else "", e(c["reproduce"])))
        parts.append("</ol>")
    parts.append("<h2 id='verdicts'>Verdicts</h2><div class='scroll'><table><tr><th>claim</th><th>verdict</th>"
                 "<th>finding</th><th class='hide-narrow'>evidence</th></tr>")
    for c in r["claims"]:
        parts.append("<tr data-verdict='%s'><td><a href='#c-%s'>%s</a></td><td>%s</td><td>%s</td>"
                     "<td class='hide-narrow'>%s%s</td></tr>" % (
                         e(c["verdict"]), e(c["id"]), e(c["title"]), _badge(c), e(c["finding"]),
                         e((c.get("grade") or {}).get("kind", "")),
                         ("<br><span class='note'>%s</span>" % e(c["margin"])) if c.get("margin") else ""))
    parts.append("</table></div><h2 id='claims'>Claims</h2>")
    for c in r["claims"]:
        fl = _fig_links(c, figs)
        parts.append("<section class='claim' id='c-%s'><h3>%s %s</h3><p class='note'><i>%s</i> · <code>%s</code>%s</p>"
                     "<blockquote>%s</blockquote><p><b>Finding.</b> %s</p><p><b>Evidence.</b> %s%s</p>%s" % (
                         e(c["id"]), e(c["title"]), _badge(c), e(c["location"]), e(c["id"]),
                         (" · reading: " + e(c["reading"])) if c.get("reading") else "",
                         e(c["quote"]), e(c["finding"]), e(_grade_line(c)),
                         (". " + e(c["margin"][:1].upper() + c["margin"][1:]) + ".") if c.get("margin") else "",
                         ("<p class='note'>%s</p>" % fl) if fl else ""))
        parts.append("<details><summary>Machine evidence (rule, values, slack, replay)</summary><ul><li>Check: %s</li>"
                     % e(c["check"]))
        if c.get("rule"):
            parts.append("<li>Rule: <code>%s</code></li>" % e(c["rule"]))
        if c.get("corrected_rule"):
            parts.append("<li>Corrected rule: <code>%s</code></li>" % e(c["corrected_rule"]))
        if c.get("not_reproducible_if"):
            parts.append("<li>Not reproducible if: <code>%s</code></li>" % e(c["not_reproducible_if"]))
        parts.append("<li>Reason: %s</li><li>Values: %s</li>" % (e(c["reason"]), e(_ev_text(c))))
        if c.get("slack"):
            parts.append("<li>Slack: %s</li>" % e(_slack_text(c) or "n/a"))
        if c.get("errata"):
            parts.append("<li>Errata: %s</li>" % ", ".join("<a href='#e-%s'>%s</a>" % (e(x), e(x)) for x in c["errata"]))
        parts.append("<li>Reproduce: <code>%s</code></li></ul></details></section>" % e(c["reproduce"]))
    parts.append("<h2 id='errata'>Errata</h2>")
    if r["errata"]:
        parts.append("<ul>")
        for x in r["errata"]:
            parts.append("<li id='e-%s'><b>%s</b> (%s): %s%s%s</li>" % (
                e(x["id"]), e(x["id"]), e(_src(x)), e(x["text"]),
                (" <b>Correction:</b> " + e(x["correction"])) if x["correction"] else "",
                (" <b>%s</b>" % e(_impact_text(x))) if x.get("impact") else ""))
        parts.append("</ul>")
    else:
        parts.append("<p>No erratum marker found.</p>")
    for n in r.get("errata_notes", []):
        parts.append("<p class='note'>%s</p>" % e(n))
    parts.append("<h2 id='sensitivity'>Sensitivity</h2><div class='scroll'><table>")
    metrics = sorted({m for row in r["sensitivity"] for m in row["metrics"]})
    parts.append("<tr><th>example</th><th>parameter</th><th>value</th><th>status</th>" +
                 "".join("<th>%s</th>" % e(m) for m in metrics) + "</tr>")
    for row in r["sensitivity"]:
        parts.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td>%s</tr>" % (
            e(row["example"]), e(row["label"]), e(row["value"]),
            e(row["status"]) + ("" if row["status"] == "ok" else ": " + e((row["reason"] or "")[:200])),
            "".join("<td>%s</td>" % e(_v(row["metrics"].get(m))) for m in metrics)))
    parts.append("</table></div><h2 id='figures'>Figures</h2>")
    n_img = 0
    for f in figs:
        if f["status"] == "ok":
            with open(f["path"], "rb") as fh:
                b64 = base64.b64encode(fh.read()).decode("ascii")
            n_img += 1
            parts.append("<figure id='f-%s'><img alt='%s' src='data:image/png;base64,%s'><figcaption>%s</figcaption></figure>"
                         % (e(f["id"]), e(f["title"]), b64, e(f["title"])))
        else:
            parts.append("<p class='note'>Figure %s not made: %s</p>" % (e(f["id"]), e(f["reason"] or "")))
    parts.append("<h2 id='provenance'>Stages, runs and provenance</h2><div class='scroll'><table><tr><th>stage</th><th>status</th><th>ok</th><th>failed</th><th>wall s</th></tr>")
    for s in r["stages"]:
        parts.append("<tr><td>%s</td><td>%s</td><td>%d</td><td>%d</td><td>%.1f</td></tr>" % (
            e(s["id"]), e(s["status"]), s["ok"], s["failed"], r["timing"]["stages"].get(s["id"], 0.0)))
    parts.append("</table></div><ul>")
    for run in r["runs"]:
        parts.append("<li><code>%s</code>: %s</li>" % (
            e(run["command"]), "ok" if run["status"] == "ok" else "<b>failed</b>: " + e(run["reason"] or "")))
    parts.append("</ul><pre>%s</pre>" % e(json.dumps(r["provenance"], indent=1, sort_keys=True, ensure_ascii=False)))
    # Render check for the headless-browser test (tests/report/test_html_chromium.py):
    # figures decoded, horizontal overflow, internal links, verdict counts, errors.
    parts.append("<div id='render-check' class='noprint' data-total='%d' data-loaded='pending'></div>" % n_img)
    parts.append("<script>var ftErrors=0;window.addEventListener('error',function(){ftErrors++;});"
                 "window.addEventListener('load',function(){var im=document.images,n=0;"
                 "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)n++;}"
                 "var bad=[],a=document.querySelectorAll('a[href^=\"#\"]');"
                 "for(var j=0;j<a.length;j++){var id=decodeURIComponent(a[j].getAttribute('href').slice(1));"
                 "if(!document.getElementById(id))bad.push(id);}"
                 "var counts={},rows=document.querySelectorAll('tr[data-verdict]');"
                 "for(var k=0;k<rows.length;k++){var v=rows[k].getAttribute('data-verdict');counts[v]=(counts[v]||0)+1;}"
                 "var de=document.documentElement,d=document.getElementById('render-check');"
                 "d.setAttribute('data-loaded',String(n));d.setAttribute('data-images',String(im.length));"
                 "d.setAttribute('data-viewport',String(window.innerWidth));"
                 "d.setAttribute('data-scroll-width',String(Math.max(de.scrollWidth,document.body.scrollWidth)));"
                 "d.setAttribute('data-broken-links',bad.join(' ')||'none');"
                 "d.setAttribute('data-links',String(a.length));"
                 "d.setAttribute('data-counts',JSON.stringify(counts).replace(/\"/g,''));"
                 "d.setAttribute('data-errors',String(ftErrors));"
                 "d.textContent='figures loaded: '+n+' of '+im.length;});</script>")
    parts.append("</body></html>\n")
    return "".join(parts)
