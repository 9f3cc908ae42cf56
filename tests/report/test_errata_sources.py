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
from ftreport import errata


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


if __name__ == "__main__":
    unittest.main()
