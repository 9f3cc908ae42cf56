"""The report generator end to end on SYNTHETIC outputs (fixtures/fake_ftaudit.py):
schema, verdicts and evidence for every claim, self-contained HTML, identical
JSON apart from `timing` over two runs, failing/missing commands judged
`untested` with their exit code and stderr, mutated claims judged `fails`, and
errata of the docs cited.  The numbers are made up: this tests the machinery."""
import sys as _sys
_sys.dont_write_bytecode = True
import base64
import os
import re
import unittest

from helpers import FAKE, FakeFtauditTest, hermetic_root, load, strip_timing, validate

SMALL = ["--profile-set", "sensitivity_points=1"]
# two readings of one parameter: enough for the not-reproducible logic, few runs
FEW = ["--profile-set", 'sensitivity_parameters=["trigger.lambda3"]']
MUTANTS = os.path.join(os.path.dirname(FAKE), "mutated_claims.toml")
SHAPE = os.path.join(os.path.dirname(FAKE), "shape_mismatch_claim.toml")


class FakeReportTest(FakeFtauditTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.p1, cls.out = cls.generate_fake("a", extra=["--extra-claims", MUTANTS] + FEW)
        cls.r1 = load(cls.out) if cls.p1.returncode == 0 else None

    def test_generation_succeeds_and_shows_progress_per_stage(self):
        self.assertEqual(self.p1.returncode, 0, self.p1.stderr[-2000:])
        for stage in ("simulate", "lemmas", "bounds", "sweep", "falsify", "certify", "compare", "sensitivity", "claims",
                      "figures", "write"):
            self.assertRegex(self.p1.stderr, r"\[report \d+/11\] %s" % stage)

    def test_report_json_validates_against_the_schema(self):
        self.assertEqual(validate(self.r1), [])

    def test_every_claim_has_a_verdict_evidence_and_a_reproduce_command(self):
        self.assertGreaterEqual(len(self.r1["claims"]), 30)
        for c in self.r1["claims"]:
            self.assertIn(c["verdict"], ("holds", "holds-after-correction", "fails", "not-reproducible", "untested"))
            self.assertTrue(c["evidence"], c["id"])
            if c["verdict"] != "untested" and c["runs"]:
                self.assertIn("fake_ftaudit.py", c["reproduce"], c["id"])

    def test_mutated_claims_are_judged_fails(self):
        v = {c["id"]: c for c in self.r1["claims"]}
        for cid in ("mutant_x1_error_0_05_percent", "mutant_at_most_300_triggers", "mutant_lemma5_constant"):
            self.assertEqual(v[cid]["verdict"], "fails", (cid, v[cid]["reason"]))
            self.assertIsNotNone(v[cid]["failed_comparison"])
        # ...while their originals hold or are judged on the sensitivity (not fails)
        self.assertEqual(v["s41_x1_error"]["verdict"], "holds")
        self.assertEqual(v["lemma5"]["verdict"], "holds")

    def test_an_unreached_unspecified_number_is_not_reproducible_with_its_sensitivity(self):
        c = {c["id"]: c for c in self.r1["claims"]}["s41_triggers_aetm"]
        self.assertEqual(c["verdict"], "not-reproducible", c["reason"])
        self.assertLessEqual(c["sensitivity"]["min"], 715)
        self.assertGreaterEqual(c["sensitivity"]["max"], 715)

    def test_html_is_self_contained_with_every_figure_embedded(self):
        with open(os.path.join(self.out, "index.html")) as f:
            page = f.read()
        ok = [f for f in self.r1["figures"] if f["status"] == "ok"]
        self.assertGreaterEqual(len(ok), 16, [f["reason"] for f in self.r1["figures"] if f["status"] != "ok"])
        imgs = re.findall(r"<img [^>]*src='([^']*)'", page)
        self.assertEqual(len(imgs), len(ok))
        for src in imgs:
            self.assertTrue(src.startswith("data:image/png;base64,"))
            self.assertEqual(base64.b64decode(src.split(",", 1)[1])[:8], b"\x89PNG\r\n\x1a\n")
        self.assertNotRegex(page, r"(src|href)=['\"](https?:|//|file:)")
        self.assertNotIn("<link", page)
        for n in range(1, 17):   # the paper's Figures 1-16
            self.assertTrue(any(f["paper_figure"] == "Figure %d" % n for f in ok), n)

    def test_the_comparison_claims_show_figures_1_to_6_with_every_method_and_their_sensitivity(self):
        from ftreport import figures
        figs = {f["id"]: f for f in self.r1["figures"]}
        with open(os.path.join(self.out, "index.html")) as f:
            page = f.read()
        for c in self.r1["claims"]:
            if not c["id"].startswith("s41_compare_"):
                continue
            self.assertIn("cmp_sens_" + c["id"].rsplit("_", 1)[1], c["figures"])
            for fid in c["figures"]:
                self.assertEqual(figs[fid]["status"], "ok", (fid, figs[fid]["reason"]))
                self.assertIn("href='#f-%s'" % fid, page)
        methods = ["proposed", "rbfnn", "fts", "fteso"]
        for prefix in ("cmp_num", "cmp_arm"):
            self.assertEqual(figures.compare_figure_problems(self.r1["figures"], os.path.join(self.out, "figures"),
                                                             methods, prefix), [])

    def test_markdown_has_the_verdict_table(self):
        with open(os.path.join(self.out, "report.md")) as f:
            md = f.read()
        self.assertIn("| claim | verdict | finding | evidence |", md)
        for c in self.r1["claims"]:
            self.assertIn("](#%s) |" % c["id"], md)
        self.assertLess(md.index("## Findings"), md.index("## Verdicts"))

    def test_every_claim_has_a_title_a_filled_finding_and_a_grade(self):
        for c in self.r1["claims"]:
            self.assertTrue(c["title"] and c["finding"], c["id"])
            self.assertNotRegex(c["finding"], r"[{}]", c["id"])          # every field filled
            self.assertIn(c["grade"]["kind"], ("proved", "proved-on-horizon", "exhaustive", "swept", "single-run",
                                               "arithmetic", "formula-enclosure", "none"), c["id"])
            if c["grade"]["kind"] == "swept":
                self.assertIsInstance(c["grade"]["n"], int, c["id"])
                self.assertIn("95 %", c["grade"]["text"], c["id"])
        v = {c["id"]: c for c in self.r1["claims"]}
        # numbers come from the runs: the fake's 700 triggers, not the paper's 715
        self.assertIn("700 times", v["s41_triggers_aetm"]["finding"])
        self.assertIn("no Zeno behaviour, trivially", v["s41_event_intervals"]["finding"])

    def test_findings_list_every_failed_or_corrected_claim_ranked_by_severity(self):
        order = {"theorem": 0, "headline": 1, "cosmetic": 2}
        v = {c["id"]: c for c in self.r1["claims"]}
        f = self.r1["summary"]["findings"]
        expect = {c["id"] for c in self.r1["claims"]
                  if c["verdict"] in ("fails", "holds-after-correction", "not-reproducible")}
        self.assertEqual(set(f), expect)
        ranks = [order[v[i]["severity"]] for i in f]
        self.assertEqual(ranks, sorted(ranks))
        with open(os.path.join(self.out, "index.html")) as fh:
            page = fh.read()
        self.assertLess(page.index("id='findings'"), page.index("id='verdicts'"))
        for cid in f:
            self.assertIn("data-claim='%s'" % cid, page)
        # the machine evidence is folded under each claim
        self.assertEqual(page.count("<details>"), len(self.r1["claims"]))
        self.assertFalse("class='weak'" in page)   # the old label is replaced by grade + margin

    def test_two_runs_give_identical_json_apart_from_timing(self):
        import json
        with open(os.path.join(self.out, "report.json")) as f:
            first = json.load(f)
        # same place: commands cite the same paths
        p, out2 = self.generate_fake("a", extra=["--extra-claims", MUTANTS] + FEW)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        second = load(out2)
        self.assertEqual(strip_timing(first), strip_timing(second))
        self.assertIn("total_s", second["timing"])
        # timing really is separated: no timing key remains outside `timing`
        text = json.dumps(strip_timing(second))
        for key in ('"wall_s"', '"time_s"', '"samples_per_s"'):
            self.assertNotIn(key, text)

    def test_failing_commands_make_their_claims_untested_with_exit_code_and_stderr(self):
        p, out = self.generate_fake("fail", extra=SMALL + ["--extra-claims", SHAPE], no_figures=True,
                                    env={"FAKE_FTAUDIT_FAIL": "lemmas,bounds,sweep"})
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        r = load(out)
        self.assertEqual(validate(r), [])
        v = {c["id"]: c for c in r["claims"]}
        for cid in ("lemma5", "theorem1_T1", "theorem2_fixed_time", "s42_constraints"):
            self.assertEqual(v[cid]["verdict"], "untested", cid)
            self.assertIn("exit code 1", v[cid]["reason"])
            self.assertIn("not yet implemented", v[cid]["reason"])
        self.assertEqual(v["s41_constraints"]["verdict"], "holds")   # unaffected stages still judged
        self.assertEqual(v["shape_mismatch"]["verdict"], "untested")
        self.assertIn("unexpected shape", v["shape_mismatch"]["reason"])
        st = {s["id"]: s["status"] for s in r["stages"]}
        self.assertEqual(st["bounds"], "failed")
        self.assertEqual(st["simulate"], "ok")

    def test_a_missing_executable_gives_untested_claims_not_a_crash(self):
        p, out = self.generate_fake("none", extra=SMALL, no_figures=True, ftaudit="/nonexistent/ftaudit")
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        r = load(out)
        self.assertEqual(validate(r), [])
        for c in r["claims"]:
            if c["runs"]:
                self.assertEqual(c["verdict"], "untested", c["id"])
                self.assertIn("not an executable", c["reason"])
        self.assertEqual(r["summary"]["verdicts"]["holds"], 1)   # only the paper's own arithmetic

    def test_errata_of_the_docs_are_listed_and_cited_by_matching_claims(self):
        root = hermetic_root(self.tmp, "root")
        with open(os.path.join(root, "docs", "bounds.md"), "w") as f:
            f.write("# Bounds\n\n- **Erratum B1** (eq. 68): the printed T swaps γ1 and γ2.\n"
                    "  Correction: T ≤ 2/(γ1 θ (1 − v)) + 2/(γ2 θ (w − 1)).\n")
        p, out = self.generate_fake("err", extra=SMALL, no_figures=True, root=root)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        r = load(out)
        self.assertEqual([e["id"] for e in r["errata"]], ["B1", "T_gamma_swap"])
        self.assertIn("gamma1 theta (1-v)", r["errata"][1]["correction"])
        self.assertIn("γ1 θ", r["errata"][0]["correction"])
        v = {c["id"]: c for c in r["claims"]}
        self.assertIn("B1", v["theorem2_T_bound"]["errata"])
        self.assertEqual(v["theorem2_T_bound"]["verdict"], "holds-after-correction")
        self.assertIn("B1", v["theorem2_T_bound"]["reason"])
        self.assertIn("T_gamma_swap", v["theorem2_fixed_time"]["errata"])   # eq. 68 from the command
        self.assertTrue(any("reconstruction.md does not exist" in n for n in r["errata_notes"]))


if __name__ == "__main__":
    unittest.main()
