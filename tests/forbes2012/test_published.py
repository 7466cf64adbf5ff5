"""Every number of data/forbes2012/published.yaml against a fresh in-process computation, the
verdict of every claim of data/forbes2012/claims.yaml, and the statements of the texts.

The per-row and per-claim tests are the shared harness's (replicate.testing): a number
outside its tolerance with a written deviation is a strict xfail carrying that reason
(visible with -ra); without one it fails. The verdict of each claim is computed from those
in-process statuses and must equal the one recorded in claims.yaml. The numbers a reason,
deviation, claim note, finding or erratum quotes are checked against the run for every paper
by tests/test_quoted_numbers.py (issue 29: it replaced this file's hand-kept QUOTES list); the
stability words and sign statements of the texts are checked here.
"""
import pytest

from replicate.params import load_yaml
from replicate.testing import Published

PUBLISHED = Published("forbes2012")
DATA = PUBLISHED.data
ENTRIES, BY_ID, CLAIMS = PUBLISHED.entries, PUBLISHED.by_id, PUBLISHED.claims
ERRATA = {e["id"]: e for e in load_yaml(DATA / "errata.yaml")}
FINDINGS = {f["id"]: f for f in load_yaml(DATA / "findings.yaml")["findings"]}
FIT = load_yaml(DATA / "weight_fit.yaml")  # written by replicate.forbes2012.weight_fit (its optimum: test_weight_fit)

# the shared harness's tests (replicate.testing), on conftest.py's in-process values
test_published_number = PUBLISHED.number_test("values")
test_claim_verdict_is_the_recorded_one = PUBLISHED.claim_test("values")


def test_claims_cover_the_papers_principal_claims():
    ids = [c["id"] for c in CLAIMS]
    assert ids[0] == "hybrid_stabilizes_g1" and "g1star_positive_real" in ids
    assert {"hybrid_margins_g1star", "hybrid_margins_g1", "hybrid_outperforms_h2"} <= set(ids)
    # the statements issue 30 found missing (item 8) and split off (item 7)
    assert {"first_mode", "g1_passive_below_omega_c", "h2_margins_g1star", "dc_tolerable_larger_omega_c",
            "open_loops_similar", "controller_features", "omega_o_30_reason"} <= set(ids)


def test_kinds_reviewed():
    """The labels issue 13 item 3 names, and every calibrated row names the code that fitted it."""
    kinds = {e["id"]: e["kind"] for e in ENTRIES}
    assert kinds["gamma1"] == "calibrated" and kinds["loop_mode2"] == "calibrated"
    assert kinds["h2_controller_stable"] == "by construction"
    assert all(kinds[k] == "calibrated" for k in ("h2_gm", "h2_gm_freq", "h2_pm", "h2_pm_freq", "omega_c"))
    # Table I cannot be re-enacted on the model (issue 30, item 6): its rows are illustrations
    assert all(e["kind"] == "illustration" for e in ENTRIES if e["result"] == "tracking"
               and not e["id"].startswith("input_"))
    for e in ENTRIES:
        if e.get("compare") in ("le", "ge"):
            assert "one-sided" in e["reason"] or "bound" in e["reason"], e["id"]
        if e["kind"] == "by construction":
            assert "by construction" in e["reason"].lower(), e["id"]


def test_calibrated_rows_are_the_fits_targets():
    """The `fit` of each calibrated row names the code whose targets are exactly these numbers:
    weight_fit.FIT_TARGETS (the H2 weights) and calibration.TARGETS (link, hub damping). Every
    fit target has its calibrated row, and the hybrid margins on g1* stay predictions."""
    from replicate.forbes2012.calibration import TARGETS
    from replicate.forbes2012.weight_fit import FIT_TARGETS, PREDICTIONS

    wf = {e["key"]: e for e in ENTRIES if e.get("fit") == "forbes2012/weight_fit"}
    assert set(wf) == set(FIT_TARGETS)
    for k, (v, kind, _) in FIT_TARGETS.items():
        assert wf[k]["kind"] == "calibrated" and wf[k]["value"] == v, k
        assert (wf[k].get("compare") == "le") == (kind == "le"), k
    for e in ENTRIES:
        if e["key"] in PREDICTIONS and e["result"] == "margins":
            assert e["kind"] == "prediction", e["id"]
    assert list(TARGETS["modes"]) == [BY_ID["first_mode_calibrated"]["value"], BY_ID["loop_mode2"]["value"]]
    assert TARGETS["omega_c"] == BY_ID["omega_c"]["value"]


# ---------------------------------------------------------------------------------------------
# statements in texts (the numbers they quote: tests/test_quoted_numbers.py, every paper)


def _text(where, id_):
    if where == "published":
        e = BY_ID[id_]
        t = f"{e['reason']} {e.get('deviation', '')}"
    elif where == "claims":
        t = next(c for c in CLAIMS if c["id"] == id_).get("note", "")
    elif where == "findings":
        f = FINDINGS[id_]
        t = f"{f['finding']} {f.get('note', '')}"
    else:
        e = ERRATA[id_]
        t = f"{e['right']} {e['evidence']}"
    return " ".join(str(t).split())


def test_quoted_stability_statements_are_the_runs(values):
    """Texts that state a sign or a threshold rather than a number."""
    mg, tr = values["margins"], values["tracking"]
    ok = [r for r in mg["weight_sweep"] if r[3] is not None]
    assert len(ok) == len(mg["weight_sweep"]) == mg["weight_sweep_sets"]  # every design of the sweep solved
    assert all(r[6] < 36.0 for r in ok)
    assert "below 36 rad/s" in _text("published", "hyb_g1_gm_mode2_any_weight")
    assert mg["hybrid_g1star_stable"] and "The loop is stable" in _text("published", "hyb_g1star_gm")
    other = mg["hybrid_g1_pm_deg_by_scaling"]["tau_over_J_theta"], mg["hybrid_g1star_pm_deg_by_scaling"]["tau_over_J_theta"]
    assert other == (None, None) and "without any gain crossover" in _text("errata", "E5")
    from replicate.forbes2012.results.tracking import DIVERGED

    assert DIVERGED == 10.0 and tr["diverged_h2"] and tr["t_end_h2"] < 1.0
    assert "|e| > 10 m before 1 s" in _text("published", "hybrid_better_e_testbed")
    assert mg["hybrid_g1_stable"] and not mg["h2_g1_stable"]
    # E1: with the printed Lyapunov equation J is 0 exactly (the controller states are unobservable from
    # B_bar^T = [0, W.B^T]: W.D = 0), so the run's J_printed is a round-off residue (-7e-14 under Haswell,
    # -1.3e-13 under SkylakeX: 5e-20 J_int) and the text states a bound, not its digits. The bound: the quadratic
    # form of an L_bar block of the right one's scale carries round-off u |d|^T |L| |d| = 2.6e-9 (1e-15 J_int, d =
    # C - C*), so below 1e-12 J_int J is zero at every digit the computation determines, and the residue is 7
    # orders of magnitude inside
    assert "|J| < 1e-12 of the 2.36e+06" in _text("errata", "E1")
    assert abs(mg["hybrid_J_printed_lyapunov"]) < 1e-12 * mg["hybrid_J_frequency_integral"]


# ---------------------------------------------------------------------------------------------
# every stability word in the texts, against the run (issue 30, item 8)

STABILITY_WORD = r"\b(?:unstable|stable|diverges|diverged|diverge)\b"
# (where, id) -> [(phrase holding the word, (result, summary key, the value the phrase states))]
H2_UNSTABLE = ("the H2 loop is unstable", ("margins", "h2_g1_stable", False))
H2_DIVERGES = ("the run diverges", ("tracking", "diverged_h2", True))
HYB_G1STAR_STABLE = ("margins", "hybrid_g1star_stable", True)
STABILITY_PHRASES = {
    ("errata", "E4"): [("though the loop is stable at the fitted weights", HYB_G1STAR_STABLE)],
    ("published", "g1star_pr"): [("though that loop is stable at the fitted weights", HYB_G1STAR_STABLE)],
    ("published", "hyb_g1star_gm"): [("The loop is stable", HYB_G1STAR_STABLE)],
    **{("published", k): [H2_UNSTABLE, H2_DIVERGES, ("the RMS is null (diverged)", H2_DIVERGES[1])] for k in ("rms_e_h2", "rms_edot_h2", "rms_e_ratio", "rms_edot_ratio")},
    ("published", "hybrid_better_e_testbed"): [("the H2 loop diverges", H2_DIVERGES[1])],
    ("published", "hybrid_better_edot_testbed"): [("the H2 run diverges", H2_DIVERGES[1])],
    ("published", "hybrid_better_e_ideal"): [("both loops are stable", ("tracking", "diverged_h2_ideal", False)),
                                             ("both loops are stable", ("tracking", "diverged_hybrid_ideal", False))],
    ("claims", "hybrid_outperforms_h2"): [("the H2 loop on g1 is unstable", H2_UNSTABLE[1]),
                                          ("makes g1 g2* unstable", H2_UNSTABLE[1]),
                                          ("the H2 run diverges", H2_DIVERGES[1])],
}


def _all_texts():
    """Every text of the verdict files that states a result in our words (not the paper's own words:
    ``printed``, ``claim``, ``quantity``), as ``{(where, id): text}``."""
    out = {("published", e["id"]): " ".join(f"{e.get('reason', '')} {e.get('deviation', '')}".split())
           for e in ENTRIES}
    out.update({("claims", c["id"]): " ".join(str(c.get("note", "")).split()) for c in CLAIMS})
    out.update({("errata", k): " ".join(f"{e['right']} {e['evidence']}".split()) for k, e in ERRATA.items()})
    out.update({("findings", k): " ".join(f"{f['finding']} {f.get('note', '')}".split()) for k, f in FINDINGS.items()})
    return out


def test_every_stability_word_is_mapped_to_the_run(values):
    """Each 'stable' / 'unstable' / 'diverges' of errata, published, claims and findings texts sits in
    a phrase of STABILITY_PHRASES, whose summary key the run must give the stated value."""
    import re

    unmapped, wrong = [], []
    for where, text in _all_texts().items():
        phrases = STABILITY_PHRASES.get(where, [])
        spans = [(m.start(), m.end()) for p, _ in phrases for m in re.finditer(re.escape(p), text)]
        for p, (result, key, stated) in phrases:
            assert p in text, f"{where}: no longer says {p!r}: drop it from STABILITY_PHRASES"
            if values[result][key] != stated:
                wrong.append(f"{where}: {p!r} but {result} {key} = {values[result][key]!r}")
        for m in re.finditer(STABILITY_WORD, text, flags=re.I):
            if not any(a <= m.start() < b for a, b in spans):
                unmapped.append(f"{where}: ...{text[max(0, m.start() - 50):m.end() + 20]}...")
    assert not unmapped, "stability words not mapped to a summary key (add them to STABILITY_PHRASES):\n" + "\n".join(unmapped)
    assert not wrong, "stability words the run contradicts:\n" + "\n".join(wrong)


def test_the_stability_scan_catches_a_stale_word(values):
    """The scan is not vacuous: E4 saying the loop is 'slightly unstable' would be caught, twice."""
    import re

    text = _all_texts()[("errata", "E4")].replace("though the loop is stable", "and the loop is slightly unstable")
    spans = [(m.start(), m.end()) for p, _ in STABILITY_PHRASES[("errata", "E4")] for m in re.finditer(re.escape(p), text)]
    assert not spans and re.search(STABILITY_WORD, text)
    assert values["margins"]["hybrid_g1star_stable"] is True  # 'slightly unstable' would contradict the run
