"""Every erratum document the report cites really yields its errata.

The report lists the errata of docs/reconstruction.md and docs/bounds.md with
their corrections. A document whose markers were lost or mangled
would silently drop them from the report; this test fails instead. Its mutated
twin: the same parser on a copy of the document with the markers removed must
find nothing.
"""
import os
import unittest

from helpers import ROOT
from ftreport import errata, registry, rules


class ErrataSources(unittest.TestCase):
    def test_reconstruction_and_bounds_each_yield_their_errata(self):
        for rel, minimum in (("docs/reconstruction.md", 8), ("docs/bounds.md", 8)):
            found, notes = errata.collect(ROOT, [rel])
            self.assertGreaterEqual(len(found), minimum, "%s: %s" % (rel, notes))

    def test_every_reconstruction_erratum_states_its_correction(self):
        # docs/bounds.md states its corrections in prose; `ftaudit bounds --json`
        # carries them as data and the report merges them from there.
        found, _ = errata.collect(ROOT, ["docs/reconstruction.md"])
        for e in found:
            self.assertTrue(e["correction"], "erratum %s has no 'Correction:'" % e["id"])

    def test_a_document_without_markers_yields_nothing(self):
        with open(os.path.join(ROOT, "docs", "reconstruction.md"), encoding="utf-8") as f:
            text = f.read().replace("**Erratum", "**Note")
        self.assertEqual(errata.parse_text(text, "mutated.md"), [])


class ErrataImpacts(unittest.TestCase):
    """[errata_impact.*] of the registry: every id names an erratum of the sources, numbers come
    from expressions over the runs, and a stale id or a broken expression is a registry error."""

    class FakeEv:
        def evaluate(self, expr, trace):
            if "broken" in expr:
                raise rules.Missing("no such key")
            return 4.25, None

    def test_every_impact_names_an_erratum_of_the_sources(self):
        reg = registry.load(os.path.join(ROOT, "scripts", "report", "claims.toml"))
        found, _ = errata.collect(ROOT, reg["report"]["errata_sources"])
        ids = {e["id"] for e in found}
        for eid, spec in reg.get("errata_impact", {}).items():
            self.assertIn(eid, ids, "errata_impact.%s names no erratum" % eid)
            self.assertIn(spec.get("kind"), ("cosmetic", "number", "theorem", "hypothesis"), eid)
            if spec["kind"] == "number":
                self.assertTrue(spec.get("quantity") and spec.get("before") and spec.get("after"), eid)

    def test_numbers_are_evaluated_and_a_broken_expression_is_an_error(self):
        errs = [{"id": "R6"}, {"id": "R1"}]
        bad = errata.attach_impacts(errs, {"R6": {"kind": "number", "quantity": "B", "before": "x", "after": "y"},
                                           "R1": {"kind": "cosmetic"}}, self.FakeEv(), rules)
        self.assertEqual(bad, [])
        self.assertEqual(errs[0]["impact"], {"kind": "number", "quantity": "B", "before": 4.25, "after": 4.25})
        self.assertEqual(errs[1]["impact"]["kind"], "cosmetic")
        bad = errata.attach_impacts([{"id": "R6"}], {"R99": {"kind": "cosmetic"},
                                                     "R6": {"kind": "number", "quantity": "B", "before": "broken",
                                                            "after": "y"}}, self.FakeEv(), rules)
        self.assertEqual(len(bad), 1, bad)  # the broken expression; the stale id is the test above's


if __name__ == "__main__":
    unittest.main()
