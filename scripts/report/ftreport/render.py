"""report.md and the self-contained index.html (figures as base64 data URIs)."""
from __future__ import annotations

import base64
import html as _html
import json

COLORS = {"holds": "#1a7f37", "holds-after-correction": "#9a6700", "fails": "#cf222e",
          "not-reproducible": "#8250df", "untested": "#6e7781"}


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


def markdown(r) -> str:
    out = []
    out.append("# ftaudit verification report\n")
    out.append("Paper: %s\n" % r["paper"])
    p = r["provenance"]
    out.append("Profile `%s`; repository commit `%s`; ftaudit commit `%s`; compiler %s.\n"
               % (r["profile"], p.get("repository_commit"), p.get("commit", "unknown"),
                  p.get("compiler", "unknown")))
    v = r["summary"]["verdicts"]
    out.append("**%d claims:** %s; %d passes labelled weak evidence.\n" % (
        r["summary"]["claims"], ", ".join("%d %s" % (n, k) for k, n in v.items()),
        r["summary"]["weak_evidence"]))
    out.append("## Verdicts\n")
    out.append("| id | location | verdict | evidence | slack |")
    out.append("|---|---|---|---|---|")
    for c in r["claims"]:
        verdict = c["verdict"] + (" (weak evidence)" if c.get("weak_evidence") else "")
        out.append("| %s | %s | **%s** | %s | %s |" % (
            c["id"], _md_cell(c["location"]), verdict, _md_cell(_ev_text(c))[:400],
            _md_cell(_slack_text(c))))
    out.append("\n## Claims\n")
    for c in r["claims"]:
        out.append("### %s — %s\n" % (c["id"], c["verdict"]))
        out.append("*%s*\n" % c["location"])
        out.append("> %s\n" % c["quote"])
        out.append("- Check: %s" % c["check"])
        if c.get("rule"):
            out.append("- Rule: `%s`" % c["rule"])
        if c.get("corrected_rule"):
            out.append("- Corrected rule: `%s`" % c["corrected_rule"])
        out.append("- Reason: %s" % c["reason"])
        out.append("- Evidence: %s" % _ev_text(c))
        if c.get("slack"):
            out.append("- Slack: %s%s" % (_slack_text(c) or "n/a",
                                          (" — weak evidence: " + c.get("weak_reason", ""))
                                          if c.get("weak_evidence") else ""))
        if c.get("errata"):
            out.append("- Errata: %s" % ", ".join(c["errata"]))
        if c.get("sensitivity"):
            s = c["sensitivity"]
            out.append("- Sensitivity: %s over %d readings in [%s, %s]; closest %s = %s"
                       % (s["metric"], s["n"], _v(s["min"]), _v(s["max"]), s["closest"]["setting"],
                          _v(s["closest"]["value"])))
        out.append("- Reproduce: `%s`\n" % c["reproduce"])
    out.append("## Errata\n")
    if r["errata"]:
        for e in r["errata"]:
            out.append("- **%s** (%s): %s%s" % (e["id"], _src(e), e["text"],
                                                   (" Correction: " + e["correction"]) if e["correction"] else ""))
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


def html(r, figs) -> str:
    e = _html.escape
    parts = []
    parts.append("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
                 "<title>ftaudit verification report</title><style>"
                 "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#1f2328}"
                 "table{border-collapse:collapse;width:100%;font-size:0.9em}td,th{border:1px solid #d0d7de;padding:4px 6px;vertical-align:top}"
                 "th{background:#f6f8fa}.v{color:#fff;border-radius:4px;padding:1px 6px;white-space:nowrap;font-weight:600}"
                 "code{font-size:0.85em;background:#f6f8fa;padding:1px 3px;word-break:break-all}blockquote{border-left:4px solid #d0d7de;margin:0;padding:0 1em;color:#57606a}"
                 "figure{margin:1em 0}img{max-width:100%;border:1px solid #d0d7de}.weak{color:#9a6700;font-size:0.85em}"
                 "</style></head><body>")
    parts.append("<h1>ftaudit verification report</h1><p>%s</p>" % e(r["paper"]))
    p = r["provenance"]
    parts.append("<p>Profile <b>%s</b>; repository commit <code>%s</code>; ftaudit commit <code>%s</code>; %s.</p>"
                 % (e(r["profile"]), e(str(p.get("repository_commit"))), e(str(p.get("commit", "unknown"))),
                    e(str(p.get("compiler", "compiler unknown")))))
    v = r["summary"]["verdicts"]
    parts.append("<p>" + " ".join("<span class='v' style='background:%s'>%d %s</span>" % (COLORS[k], n, e(k))
                                  for k, n in v.items()) + "</p>")
    parts.append("<h2 id='verdicts'>Verdicts</h2><table><tr><th>id</th><th>location</th><th>verdict</th>"
                 "<th>evidence</th><th>slack</th></tr>")
    for c in r["claims"]:
        parts.append("<tr><td><a href='#c-%s'>%s</a></td><td>%s</td><td><span class='v' style='background:%s'>%s</span>%s</td>"
                     "<td>%s</td><td>%s</td></tr>" % (
                         e(c["id"]), e(c["id"]), e(c["location"]), COLORS[c["verdict"]], e(c["verdict"]),
                         "<br><span class='weak'>weak evidence</span>" if c.get("weak_evidence") else "",
                         e(_ev_text(c))[:600], e(_slack_text(c))))
    parts.append("</table><h2>Claims</h2>")
    for c in r["claims"]:
        parts.append("<h3 id='c-%s'>%s <span class='v' style='background:%s'>%s</span></h3><p><i>%s</i></p>"
                     "<blockquote>%s</blockquote><ul><li>Check: %s</li>" % (
                         e(c["id"]), e(c["id"]), COLORS[c["verdict"]], e(c["verdict"]), e(c["location"]),
                         e(c["quote"]), e(c["check"])))
        if c.get("rule"):
            parts.append("<li>Rule: <code>%s</code></li>" % e(c["rule"]))
        if c.get("corrected_rule"):
            parts.append("<li>Corrected rule: <code>%s</code></li>" % e(c["corrected_rule"]))
        parts.append("<li>Reason: %s</li><li>Evidence: %s</li>" % (e(c["reason"]), e(_ev_text(c))))
        if c.get("slack"):
            parts.append("<li>Slack: %s%s</li>" % (e(_slack_text(c) or "n/a"),
                                                   (" — <span class='weak'>weak evidence: %s</span>" % e(c.get("weak_reason", "")))
                                                   if c.get("weak_evidence") else ""))
        if c.get("errata"):
            parts.append("<li>Errata: %s</li>" % ", ".join("<a href='#e-%s'>%s</a>" % (e(x), e(x)) for x in c["errata"]))
        parts.append("<li>Reproduce: <code>%s</code></li></ul>" % e(c["reproduce"]))
    parts.append("<h2>Errata</h2>")
    if r["errata"]:
        parts.append("<ul>")
        for x in r["errata"]:
            parts.append("<li id='e-%s'><b>%s</b> (%s): %s%s</li>" % (
                e(x["id"]), e(x["id"]), e(_src(x)), e(x["text"]),
                (" <b>Correction:</b> " + e(x["correction"])) if x["correction"] else ""))
        parts.append("</ul>")
    else:
        parts.append("<p>No erratum marker found.</p>")
    for n in r.get("errata_notes", []):
        parts.append("<p class='weak'>%s</p>" % e(n))
    parts.append("<h2>Sensitivity</h2><table>")
    metrics = sorted({m for row in r["sensitivity"] for m in row["metrics"]})
    parts.append("<tr><th>example</th><th>parameter</th><th>value</th><th>status</th>" +
                 "".join("<th>%s</th>" % e(m) for m in metrics) + "</tr>")
    for row in r["sensitivity"]:
        parts.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td>%s</tr>" % (
            e(row["example"]), e(row["label"]), e(row["value"]),
            e(row["status"]) + ("" if row["status"] == "ok" else ": " + e((row["reason"] or "")[:200])),
            "".join("<td>%s</td>" % e(_v(row["metrics"].get(m))) for m in metrics)))
    parts.append("</table><h2>Figures</h2>")
    n_img = 0
    for f in figs:
        if f["status"] == "ok":
            with open(f["path"], "rb") as fh:
                b64 = base64.b64encode(fh.read()).decode("ascii")
            n_img += 1
            parts.append("<figure id='f-%s'><img alt='%s' src='data:image/png;base64,%s'><figcaption>%s</figcaption></figure>"
                         % (e(f["id"]), e(f["title"]), b64, e(f["title"])))
        else:
            parts.append("<p class='weak'>Figure %s not made: %s</p>" % (e(f["id"]), e(f["reason"] or "")))
    parts.append("<h2>Stages, runs and provenance</h2><table><tr><th>stage</th><th>status</th><th>ok</th><th>failed</th><th>wall s</th></tr>")
    for s in r["stages"]:
        parts.append("<tr><td>%s</td><td>%s</td><td>%d</td><td>%d</td><td>%.1f</td></tr>" % (
            e(s["id"]), e(s["status"]), s["ok"], s["failed"], r["timing"]["stages"].get(s["id"], 0.0)))
    parts.append("</table><ul>")
    for run in r["runs"]:
        parts.append("<li><code>%s</code>: %s</li>" % (
            e(run["command"]), "ok" if run["status"] == "ok" else "<b>failed</b>: " + e(run["reason"] or "")))
    parts.append("</ul><pre>%s</pre>" % e(json.dumps(r["provenance"], indent=1, sort_keys=True, ensure_ascii=False)))
    # Render check for the headless-browser test: counts the figures that loaded.
    parts.append("<div id='render-check' data-total='%d' data-loaded='pending'></div>" % n_img)
    parts.append("<script>window.addEventListener('load',function(){var im=document.images,n=0;"
                 "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)n++;}"
                 "var d=document.getElementById('render-check');d.setAttribute('data-loaded',String(n));"
                 "d.textContent='figures loaded: '+n+' of '+im.length;});</script>")
    parts.append("</body></html>\n")
    return "".join(parts)
