"""Errata from the project's documents.

Marker (agreed with the documents' authors): a line that starts an erratum is

    - **Erratum E<n>** (eq. 24): <what the paper prints and why it is wrong>.
      Correction: <the corrected form>.

i.e. a list item or heading whose text begins with `Erratum <ID>` in bold
(`**Erratum E3**`, `### Erratum B2: ...` are also accepted).  The erratum's
text runs until the next erratum marker, heading, or blank line followed by a
non-indented line.  `Correction:` (or `Corrected:`/`Fix:`) inside it gives the
correction.  Equation numbers are taken from `eq. N`, `eqs. N–M`, `(N)`.
"""
from __future__ import annotations

import os
import re

MARKER = re.compile(
    r"^\s*(?:[-*+]\s+|#{1,6}\s+)?\**\s*Erratum\s+([A-Za-z]*[0-9]+[a-z]?)\b\s*\**\s*[:.)\-–—]?\s*(.*)$")
# **Erratum (eq. 24, `T1_c1_for_c2`).** text      (docs/bounds.md style)
MARKER_PAREN = re.compile(r"^\s*(?:[-*+]\s+)?\*\*Erratum\s*\(([^)]*?)`([A-Za-z0-9_.:-]+)`\s*\)\.?\*\*\s*[:.]?\s*(.*)$")
# - **eq. 65 (`B_min_k_i1`)**: text                  (an item of an "Errata:" list)
MARKER_ITEM = re.compile(r"^\s*[-*+]\s+\*\*([^*`]*?)\(`([A-Za-z0-9_.:-]+)`\)\s*\*\*\s*[:.]?\s*(.*)$")
HEADING = re.compile(r"^\s*#{1,6}\s")
CORRECTION = re.compile(r"\*?\*?\b(Correction|Corrected|Fix)\b[^:.;]{0,40}?\*?\*?\s*[:：]\s*", re.I)
EQ = re.compile(r"\beqs?\.?\s*\(?(\d+)\)?(?:\s*[-–—]\s*(\d+))?|\((\d{1,2})\)", re.I)


def parse_text(text: str, source: str) -> list:
    lines = text.splitlines()
    out = []
    i = 0
    in_errata_list = False
    while i < len(lines):
        ln0 = lines[i]
        if re.match(r"^\s*(\*\*)?Errata(\*\*)?\s*:?\s*(\*\*)?\s*$", ln0):
            in_errata_list = True
        elif HEADING.match(ln0):
            in_errata_list = False
        m = MARKER.match(ln0)
        mp = MARKER_PAREN.match(ln0)
        mi = MARKER_ITEM.match(ln0) if in_errata_list else None
        if mp:
            ident, first = mp.group(2), "(%s) %s" % (mp.group(1).strip().rstrip(","), mp.group(3))
        elif mi:
            ident, first = mi.group(2), "(%s) %s" % (mi.group(1).strip(), mi.group(3))
        elif m:
            ident, first = m.group(1), m.group(2)
        else:
            i += 1
            continue
        body = [first]
        is_heading = bool(HEADING.match(lines[i]))
        j = i + 1
        while j < len(lines):
            ln = lines[j]
            if MARKER.match(ln) or MARKER_PAREN.match(ln) or HEADING.match(ln) or \
                    (in_errata_list and MARKER_ITEM.match(ln)):
                break
            if not ln.strip() and is_heading:
                j += 1
                continue
            if not ln.strip():
                # blank line: continue only if the next line is indented (same item)
                if j + 1 < len(lines) and lines[j + 1].startswith((" ", "\t")) \
                        and not MARKER.match(lines[j + 1]) and not MARKER_ITEM.match(lines[j + 1]):
                    body.append("")
                    j += 1
                    continue
                break
            if not is_heading and re.match(r"^\s*[-*+]\s+", ln) and not ln.startswith(("  ", "\t")):
                break   # next top-level list item
            body.append(ln.strip())
            j += 1
        text_all = " ".join(b for b in body if b).strip()
        text_all = re.sub(r"\s+", " ", text_all)
        correction = None
        cm = CORRECTION.search(text_all)
        if cm:
            correction = text_all[cm.end():].strip()
            desc = text_all[:cm.start()].strip()
        else:
            desc = text_all
        eqs = set()
        for em in EQ.finditer(text_all):
            if em.group(1):
                a = int(em.group(1))
                b = int(em.group(2)) if em.group(2) else a
                if 0 < a <= 100 and a <= b <= 100:
                    eqs.update(range(a, b + 1))
            elif em.group(3):
                eqs.add(int(em.group(3)))
        out.append({
            "id": ident, "source": source, "line": i + 1,
            "text": desc.rstrip(" .") + "." if desc else "",
            "correction": correction,
            "equations": sorted(eqs),
        })
        i = j
    return out


def collect(root: str, sources: list) -> tuple[list, list]:
    """(errata, notes) from the documents that exist; a missing document is noted."""
    errata, notes = [], []
    for rel in sources:
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            notes.append("%s does not exist (yet): its errata cannot be listed" % rel)
            continue
        with open(path, encoding="utf-8") as f:
            found = parse_text(f.read(), rel)
        if not found:
            notes.append("%s has no erratum marker ('- **Erratum E<n>** ...')" % rel)
        errata.extend(found)
    # Two documents may use the same id: make ids unique by source.
    seen = {}
    for e in errata:
        seen.setdefault(e["id"], []).append(e)
    for ident, group in seen.items():
        if len(group) > 1:
            for e in group:
                e["id"] = "%s:%s" % (os.path.splitext(os.path.basename(e["source"]))[0], ident)
    return errata, notes


def merge_command_errata(doc_errata: list, summaries: dict, run_results: dict) -> list:
    """Doc errata plus the commands' errata; an id both give is listed once (the
    document's text, the command's correction when the document states none)."""
    cmd = from_commands(summaries, run_results)
    by_id = {e["id"]: e for e in doc_errata}
    out = list(doc_errata)
    for e in cmd:
        d = by_id.get(e["id"])
        if d is None:
            out.append(e)
            continue
        if not d.get("correction") and e.get("correction"):
            d["correction"] = e["correction"]
        d["equations"] = sorted(set(d["equations"]) | set(e["equations"]))
    return out


def from_commands(summaries: dict, run_results: dict) -> list:
    """Errata that a command reports in its JSON (`errata`: a list of objects with
    id, equation, printed, corrected, reason), e.g. `ftaudit bounds`.  The same
    erratum reported by several runs is listed once (first run in order)."""
    out, seen = [], set()
    for rid, s in summaries.items():
        if not isinstance(s, dict) or not isinstance(s.get("errata"), list):
            continue
        for e in s["errata"]:
            if not isinstance(e, dict) or "id" not in e:
                continue
            ident = str(e["id"])
            if ident in seen:
                continue
            seen.add(ident)
            eq_text = str(e.get("equation", ""))
            eqs = sorted({int(x) for x in re.findall(r"(?<!Theorem )(?<!Lemma )\b(\d+)\b", eq_text) if 0 < int(x) <= 100})
            text = "eq. %s: the paper prints %s. %s" % (eq_text, e.get("printed", "?"), e.get("reason", ""))
            if "visible_for_paper_parameters" in e:
                text += " (%s at the paper's parameters.)" % (
                    "changes a number" if e["visible_for_paper_parameters"] else "changes no number")
            out.append({"id": ident, "source": run_results[rid].display, "line": None,
                        "text": re.sub(r"\s+", " ", text).strip(),
                        "correction": e.get("corrected"), "equations": eqs})
    return out


def attach_impacts(errata_list: list, impacts: dict, ev, rules_mod) -> list:
    """Each erratum named in the registry's [errata_impact.<id>] gets `impact`: what changes
    (`kind`: cosmetic | number | theorem | hypothesis), and for a number the quantity with its
    value as printed (`before`) and corrected (`after`), evaluated from the runs (never typed).
    Returns the registry errors: an expression that cannot be evaluated. An id without its
    erratum is skipped (a root without that source); tests/report/test_errata_sources.py holds
    every id to the real sources."""
    errors = []
    by_id = {e["id"]: e for e in errata_list}
    for eid, spec in impacts.items():
        if eid not in by_id:  # a root without that source (test trees); the real tree is checked
            continue          # by tests/report/test_errata_sources.py

        imp = {"kind": spec.get("kind", "cosmetic"), "quantity": spec.get("quantity"), "before": None, "after": None}
        for side in ("before", "after"):
            if spec.get(side):
                try:
                    v, _ = ev.evaluate(spec[side], rules_mod.Trace())
                    imp[side] = v
                except (rules_mod.StageFailed, rules_mod.Missing) as exc:
                    errors.append("errata_impact.%s.%s: %s" % (eid, side, exc))
        by_id[eid]["impact"] = imp
    return errors
