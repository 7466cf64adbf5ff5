"""The registered results run, fill the keys the issue names, and pass their own checks."""
import math
import sys

import numpy as np
import pytest

MARGIN_KEYS = ("h2_g1star_gm_db", "h2_g1star_gm_freq", "h2_g1star_pm_deg", "h2_g1star_pm_freq", "h2_g1_stable",
               "hybrid_g1star_gm_db", "hybrid_g1star_pm_deg", "hybrid_g1star_pm_freq", "hybrid_g1_gm_db",
               "hybrid_g1_gm_freq", "hybrid_g1_pm_deg", "hybrid_g1_pm_freq", "hybrid_is_spr")


@pytest.fixture(scope="module")
def margins(results):
    return results["margins"]


def test_registry_entries():
    from replicate import registry

    names = [e.result for e in registry.entries(("forbes2012",))]
    assert names == ["model", "hybrid_parameters", "h2", "margins", "near_optimal", "tracking", "counterfactual"]


def test_whatif_is_the_documented_reading(values, P):
    """Issue 30 item 2: mu = 0.9 x the model's binding passive limit, the hub damping refitted to the
    printed omega_c, the H2 weights held; g1* is positive real there and the hybrid controller SPR."""
    w = {k[len("whatif_"):]: v for k, v in values["margins"].items() if k.startswith("whatif_")}
    m = values["model"]
    assert w["mu_passive_limit_binding"] == m["mu_passive_limit_binding"] and w["mu_fraction"] == 0.9
    assert w["mu"] == pytest.approx(0.9 * m["mu_passive_limit_binding"], rel=1e-12)
    assert w["omega_c"] == pytest.approx(P.hybrid.omega_c, rel=1e-3)
    assert w["hub_damping"] != pytest.approx(P.calibrated.hub_damping, rel=1e-2)  # refitted, not held
    assert w["g1star_is_pr"] and w["g1star_min_re"] >= 0 and w["hybrid_is_spr"]
    assert w["hybrid_gamma1_gamma2"] < 1
    assert not w["h2_g1_stable"] and w["hybrid_g1_stable"]  # the paper's Sec. V-C pair holds there too


def test_hybrid_parameters_keys(data_dir, P):
    from replicate.forbes2012.results.hybrid_parameters import compute

    v = compute({}, data_dir).values
    assert v["omega_c"] == pytest.approx(P.hybrid.omega_c, abs=1e-3)  # calibrated hub damping
    assert v["gamma1"] > 0 and v["omega_c_check_grid"] == pytest.approx(v["omega_c"], rel=0.01)
    lo, hi = v["omega_c_range"]
    assert lo < v["omega_c"] < hi


def test_margins_and_systems(margins):
    """Sec. V: the H2 controller destabilizes g1 (noncollocated), the hybrid controller
    stabilizes it and is SPR below omega_c with gamma1 gamma2 < 1 above; its margins on g1*
    and g1 are finite and positive; the four systems are written."""
    v = margins.values
    for k in MARGIN_KEYS:
        assert k in v
    assert v["h2_g1_stable"] is False and v["hybrid_g1_stable"] is True
    assert v["hybrid_delta2"] > 0 and 0 < v["hybrid_gamma1_gamma2"] < 1
    for k in ("h2_g1star_gm_db", "hybrid_g1star_gm_db", "hybrid_g1_gm_db"):
        assert 0 < v[k] < 40, k
    for k in ("h2_g1star_pm_deg", "hybrid_g1star_pm_deg", "hybrid_g1_pm_deg"):
        assert 0 < v[k] <= 180, k
    assert v["hybrid_dc_gain"] > 0  # not the zero controller (issue 13: no degenerate constant)
    assert set(margins.systems) == {"g1star", "g1", "h2_controller", "hybrid_controller"}


def test_g1_frequency_response_agrees_with_python_control(margins):
    """python-control's frequency response of g1 against the modal evaluation the results use."""
    control = pytest.importorskip("control")
    from replicate.core.lti import System
    from replicate.forbes2012.model import freqresp

    A, B, C, D = (np.array(margins.systems["g1"][k]) for k in "ABCD")
    w = np.logspace(-2, 4, 2001)
    ref = freqresp(System(A, B, C, D), w)
    fr = np.asarray(control.frequency_response(control.ss(A, B, C, D), w).complex).ravel()
    assert np.max(np.abs(fr - ref) / np.abs(ref)) < 1e-8


def test_margins_recomputed_from_systems_json(margins):
    """Any tool can recompute the margins from systems.json (u = -g2 y): closed-loop poles agree."""
    S = margins.systems

    def ss(d):
        return [np.array(d[k]) for k in "ABCD"]

    for p, c, key in (("g1star", "h2_controller", "h2_g1star_stable"), ("g1", "h2_controller", "h2_g1_stable"),
                      ("g1", "hybrid_controller", "hybrid_g1_stable")):
        Ap, Bp, Cp, _ = ss(S[p])
        Ac, Bc, Cc, _ = ss(S[c])
        A = np.block([[Ap, -Bp @ Cc], [Bc @ Cp, Ac]])
        assert (np.linalg.eigvals(A).real.max() < 0) == margins.values[key]


def test_dense_margins_agree_with_python_control(margins):
    """python-control's stability_margins (on an FRD of each loop: a transfer function of this
    14th-order loop overflows) finds crossings that the dense search lists too."""
    control = pytest.importorskip("control")
    from replicate.core.lti import System
    from replicate.forbes2012.model import freqresp

    S = margins.systems
    ss = {k: System(*(np.array(S[k][m]) for m in "ABCD")) for k in S}
    w = np.logspace(-2, 4, 1201)
    loops = {"h2_g1star": ("g1star", "h2_controller"), "h2_g1": ("g1", "h2_controller"),
             "hybrid_g1star": ("g1star", "hybrid_controller"), "hybrid_g1": ("g1", "hybrid_controller")}
    for name, (p, c) in loops.items():
        d = margins.values["all_crossings"][name]
        _, _, _, wpc, wgc, _ = control.stability_margins(control.frd(freqresp(ss[p], w) * freqresp(ss[c], w), w))
        if np.isfinite(wpc):
            assert min(abs(np.array(d["phase_crossovers"]) - wpc)) < 1e-2 * wpc, name
        if np.isfinite(wgc):
            assert min(abs(np.array(d["gain_crossovers"]) - wgc)) < 1e-2 * wgc, name


def test_tracking_runs(data_dir, results):
    from replicate.forbes2012.results.tracking import compute

    r = results["tracking"]
    v = r.values
    for k in ("rms_e_hybrid", "rms_edot_hybrid", "rms_e_h2", "rms_edot_h2"):
        assert k in v
    # Table I: the hybrid controller tracks the noncollocated tip; the H2 controller on the
    # filtered rate diverges (None), with the ideal rate it tracks; errors of the order of mrad
    assert v["rms_e_hybrid"] is not None and 1e-4 < v["rms_e_hybrid"] < 1e-2
    assert v["rms_e_h2"] is None and v["rms_e_h2_ideal"] is not None and v["rms_e_h2_ideal"] < 1e-2
    assert v["diverged_hybrid"] is False and v["diverged_hybrid_filtered"] is False
    assert v["diverged_h2_ideal"] is False
    assert len(r.series) == 6
    # deterministic: a second run gives the same numbers (seeded noise)
    assert compute({}, data_dir).values == v


def test_figure_modules_import_no_solver():
    import importlib

    before = set(sys.modules)
    for m in ("fig3", "fig4", "fig5_6", "fig7_8"):
        importlib.import_module(f"replicate.forbes2012.figures.{m}")
    new = set(sys.modules) - before
    assert not {m for m in new if m.split(".")[0] in ("control", "cvxpy") or m.startswith("scipy.signal")}


def test_published_yaml_loads_and_covers_issue_keys(data_dir):
    from replicate.check import load_published

    entries = load_published(data_dir / "published.yaml")
    keys = {e["key"] for e in entries}
    for k in MARGIN_KEYS + ("omega_c", "gamma1", "rms_e_hybrid", "rms_edot_hybrid", "rms_e_h2", "rms_edot_h2"):
        assert k in keys, k


def test_infeasible_design_fails_the_result_visibly(tmp_path, data_dir):
    import shutil

    from replicate.runtime.result import ComputeError
    from replicate.forbes2012.results.margins import compute

    shutil.copy(data_dir / "parameters.yaml", tmp_path / "parameters.yaml")
    p = tmp_path / "parameters.yaml"
    p.write_text(p.read_text().replace("delta_min: {value: 1.0e-3", "delta_min: {value: 50.0", 1))
    # the SDP is infeasible; Clarabel either certifies it or fails numerically: either way no number
    with pytest.raises(ComputeError, match=r"GKYP SDP: solver CLARABEL returned status '(infeasible|None)"):
        compute({}, tmp_path)


def test_cli_reports_bad_omega_c_in_one_line(tmp_path, data_dir):
    import os
    import shutil
    import subprocess

    root = tmp_path / "root"
    (root / "data" / "forbes2012").mkdir(parents=True)
    shutil.copy(data_dir / "parameters.yaml", root / "data" / "forbes2012" / "parameters.yaml")
    p = root / "data" / "forbes2012" / "parameters.yaml"
    p.write_text(p.read_text().replace("omega_c: {value: 8.25", "omega_c: {value: -8.25", 1))
    env = dict(os.environ, REPLICATE_ROOT=str(root))
    r = subprocess.run([sys.executable, "-m", "replicate", "compute", "forbes2012", "model", "--config",
                        str(data_dir.parents[1] / "workflow" / "config.yaml")],
                       capture_output=True, text=True, env=env)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert "omega_c" in last and "Traceback" not in r.stderr


@pytest.mark.parametrize("name", ["fig5_6", "fig7_8"])
def test_figures_draw_what_the_paper_ran(name, monkeypatch, tmp_path):
    """Issue 30 item 9: fig5_6 leaves out g1 g2* (the paper calls its open loop meaningless); fig7_8
    marks where the H2 run diverges and labels the ideal-rate runs as another experiment."""
    import importlib
    from pathlib import Path

    results = Path(__file__).resolve().parents[2] / "results" / "forbes2012"
    if not (results / "tracking" / "summary.json").is_file() or not (results / "margins" / "systems.json").is_file():
        pytest.skip("results not built (run snakemake first)")
    mod = importlib.import_module(f"replicate.forbes2012.figures.{name}")
    got = {}
    monkeypatch.setattr(mod, "save", lambda fig, png, pdf: got.setdefault("fig", fig))
    mod.plot(results, tmp_path / "x.png", tmp_path / "x.pdf")
    ax = got["fig"].axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    if name == "fig5_6":
        assert labels == ["g1* g2* (Fig. 5)", "g1* g2 (Fig. 5)", "g1 g2 (Fig. 6)"]
        assert len(ax.get_lines()) == 3 + 1  # three loops and the 0 dB line
    else:
        assert any("diverged, stopped at" in x for x in labels)
        assert all("not the paper's experiment" in x for x in labels if x.startswith("ideal"))
        assert any(abs(line.get_xdata()[0] - line.get_xdata()[-1]) == 0 and line.get_color() == "r"
                   for line in ax.get_lines())  # the vertical line where H2 is stopped
    import matplotlib.pyplot as plt

    plt.close(got["fig"])
