"""Result ``margins``: gain and phase margins of the four open loops of Sec. V-C of
Forbes 2012 (H2 and hybrid controllers on g1* and g1): every crossing on a dense grid and
closed-loop poles (python-control's ``stability_margins`` cross-checks them in the tests),
under both input scalings, with the H2 weight sweep and the modal-damping spread."""
from __future__ import annotations

import warnings

import numpy as np

from replicate.core.lti import FrequencyResponse
from replicate.core.margins import MarginGridWarning, margins_dense
from replicate.runtime.result import Result, system_dict
from replicate.forbes2012 import design as D
from replicate.forbes2012.hybrid_design import claims, design_hybrid
from replicate.forbes2012.model import freqresp
from replicate.forbes2012.params import load

__all__ = ["compute", "loop_margins", "gain_peak", "controller_shape", "weight_sweep", "WEIGHT_FACTORS", "loop_response"]

GRID = np.logspace(-2, 4, 40001)
# Bands in which Sec. V-C's gain increases of the controllers "at approximately 19.6 and 66.0
# rad/s" are looked for: split at the geometric mean of the two printed frequencies (~36 rad/s)
PEAK_BANDS = {"mode1": (10.0, 36.0), "mode2": (36.0, 130.0)}
# H2 weight sets of the sweep behind "the deviation that survives any weighting": the chosen
# (sigma_d, q_p, q_v) and each corner of the box x 1/10 .. x 10 around it
WEIGHT_FACTORS = ((1.0, 1.0, 1.0),) + tuple((a, b, c) for a in (0.1, 10.0) for b in (0.1, 10.0) for c in (0.1, 10.0))
SWEEP_GRID = np.logspace(-1, 3, 8001)


def loop_response(plant_ss, ctrl):
    """``w -> plant(jw) ctrl(jw)`` with both eigen-decompositions done once
    (:class:`replicate.core.lti.FrequencyResponse`; the margin search evaluates the loop at
    single frequencies many times)."""
    gp = FrequencyResponse(plant_ss.A, plant_ss.B, plant_ss.C, plant_ss.D)
    gc = FrequencyResponse(ctrl.A, ctrl.B, ctrl.C, ctrl.D)

    def L(w):
        return gp(w)[:, 0, 0] * gc(w)[:, 0, 0]

    return L


def _dense(L, grid, where, notes):
    """:func:`margins_dense` with its :class:`MarginGridWarning` (a crossing outside ``grid``)
    caught and each message appended to ``notes`` as ``"where: message"`` (the summary's
    ``margin_grid_warnings``); the margins stay those of the grid."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MarginGridWarning)  # recorded from d["outside_grid"]
        d = margins_dense(L, grid)
    if notes is not None:
        notes.extend(f"{where}: {m}" for m in d["outside_grid"])
    return d


BY_SCALING = ("h2_g1star_gm_db", "h2_g1star_gm_freq", "h2_g1star_pm_deg", "h2_g1star_pm_freq", "h2_g1_stable",
              "hybrid_g1star_gm_db", "hybrid_g1star_gm_freq", "hybrid_g1star_pm_deg", "hybrid_g1star_pm_freq",
              "hybrid_g1star_stable", "hybrid_g1_gm_db", "hybrid_g1_gm_freq", "hybrid_g1_pm_deg", "hybrid_g1_pm_freq",
              "hybrid_g1_stable", "hybrid_J_relative", "hybrid_gamma1_gamma2", "hybrid_is_spr",
              "h2_controller_min_phase_deg", "hybrid_controller_min_phase_deg", "h2_controller_peak_mode1_freq",
              "h2_controller_peak_mode2_freq", "hybrid_controller_peak_mode1_freq",
              "hybrid_controller_peak_mode2_freq", "hybrid_gain_below_h2")


def scaling_values(P, notes=None, where="") -> dict:
    """The margins, stability and controller-shape numbers of ``BY_SCALING`` for parameters ``P``
    (one input scaling: ``P.for_scaling(...)``), controllers redesigned for it; crossings
    outside the grid are appended to the list ``notes`` (:func:`_dense`), labelled ``where``."""
    pl = D.plants(P)
    syn = design_hybrid(P, pl)
    g2s, des, L = syn.g2star, syn.design, syn.L
    g2 = D.controller_ss(g2s, des.C)
    v = {}
    for name, (p, c) in {"h2_g1star": (pl.g1star, g2s), "h2_g1": (pl.g1, g2s), "hybrid_g1star": (pl.g1star, g2),
                         "hybrid_g1": (pl.g1, g2)}.items():
        d = _dense(loop_response(p, c), GRID, f"{where} {name}".strip(), notes)
        v[f"{name}_gm_db"] = None if d["gm_db"] is None else abs(d["gm_db"])
        v[f"{name}_gm_freq"] = d["gm_freq"]
        v[f"{name}_pm_deg"] = d["pm_deg"]
        v[f"{name}_pm_freq"] = d["pm_freq"]
        v[f"{name}_stable"] = bool(np.max(D.closed_loop_poles(p, c).real) < 0)
    v["hybrid_J_relative"] = des.J / D.objective(np.zeros(g2s.n_states), g2s.C, L)
    cert = D.certify(g2, P.hybrid.omega_c, P.hybrid.gamma1)
    v["hybrid_gamma1_gamma2"] = cert["gamma1_gamma2"]
    v["hybrid_is_spr"] = cert["spr"]
    wph = np.linspace(10.0, 30.0, 2001)
    v["h2_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2s, wph))).min())
    v["hybrid_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2, wph))).min())
    v.update(controller_shape(g2s, g2))
    return {k: v[k] for k in BY_SCALING}


def weight_sweep(P, pl, factors=WEIGHT_FACTORS, notes=None):
    """For each H2 weight set ``(sigma_d, q_p, q_v) * factor``: redesign g2* and the hybrid g2
    and return rows ``[sigma_d, q_p, q_v, J(C)/J(0), |GM| of the hybrid loop on g1* [dB] (None:
    infinite), its frequency, the frequency of the smallest |GM| of the hybrid loop on g1,
    hybrid-g1 stable, min phase of g2* over 10-30 rad/s [deg], gain peak of g2* in 10-36 rad/s, ""]``; a weight set whose synthesis or design fails gives None entries and
    its message (``[..., message]`` as last element). Crossings outside the grid are appended
    to the list ``notes`` (:func:`_dense`)."""
    from dataclasses import replace

    from replicate.runtime.result import ComputeError

    rows = []
    for f in factors:
        w = P.h2
        Pw = replace(P, h2=replace(w, sigma_d=w.sigma_d * f[0], q_p=w.q_p * f[1], q_v=w.q_v * f[2]))
        base = [Pw.h2.sigma_d, Pw.h2.q_p, Pw.h2.q_v]
        try:
            syn = design_hybrid(Pw, pl)
            g2s, des, L = syn.g2star, syn.design, syn.L
        except ComputeError as exc:
            rows.append(base + [None] * 7 + [str(exc)])
            continue
        g2 = D.controller_ss(g2s, des.C)
        ms = _dense(loop_response(pl.g1star, g2), SWEEP_GRID, f"weight_sweep {list(f)} hybrid_g1star", notes)
        mg = _dense(loop_response(pl.g1, g2), SWEEP_GRID, f"weight_sweep {list(f)} hybrid_g1", notes)
        J0 = D.objective(np.zeros(g2s.n_states), g2s.C, L)
        stable = bool(np.max(D.closed_loop_poles(pl.g1, g2).real) < 0)
        wph = np.linspace(10.0, 30.0, 401)
        rows.append(base + [des.J / J0, None if ms["gm_db"] is None else abs(ms["gm_db"]), ms["gm_freq"],
                            mg["gm_freq"], stable, float(np.degrees(np.angle(freqresp(g2s, wph))).min()),
                            gain_peak(g2s, PEAK_BANDS["mode1"]), ""])
    return rows


def gain_peak(ctrl, band, points=4001):
    """Frequency [rad/s] of the largest interior local maximum of ``|ctrl(jw)|`` in ``band``;
    None when ``|ctrl|`` has no local maximum there (no gain increase)."""
    w = np.logspace(np.log10(band[0]), np.log10(band[1]), points)
    g = np.abs(freqresp(ctrl, w))
    k = np.nonzero((g[1:-1] > g[:-2]) & (g[1:-1] >= g[2:]))[0] + 1
    return None if k.size == 0 else float(w[k[np.argmax(g[k])]])


def controller_shape(g2s, g2) -> dict:
    """What Sec. V-C reads off Fig. 4: |g2| < |g2*| at all frequencies and the gain peaks of both.

    ``|g2| < |g2*|`` is checked on a dense grid (1e-3 to 1e5 rad/s) and at the two ends: DC
    (the grid starts there) and w -> inf, where both strictly proper controllers fall as
    ``|C B*| / w``, so the ratio tends to ``|C B*| / |C* B*|``.
    """
    w = np.logspace(-3, 5, 20001)
    ratio = np.abs(freqresp(g2, w)) / np.abs(freqresp(g2s, w))
    hf = abs(float((g2.C @ g2.B)[0, 0])) / abs(float((g2s.C @ g2s.B)[0, 0]))
    out = {"hybrid_over_h2_gain_max": float(max(ratio.max(), hf)), "hybrid_over_h2_gain_hf": hf,
           "hybrid_gain_below_h2": bool(ratio.max() < 1.0 and hf < 1.0)}
    for name, c in (("h2", g2s), ("hybrid", g2)):
        for m, band in PEAK_BANDS.items():
            out[f"{name}_controller_peak_{m}_freq"] = gain_peak(c, band)
    return out


def loop_margins(plant_ss, ctrl) -> dict:
    """Dense-grid margins (every crossing) and closed-loop stability of ``u = -g2 y``
    (python-control's ``stability_margins`` cross-checks them in tests/forbes2012/test_results.py:
    its import alone costs ~2 s, too much for a DAG job). A crossing outside the grid is in
    ``dense["outside_grid"]`` (its MarginGridWarning caught)."""
    dense = _dense(loop_response(plant_ss, ctrl), GRID, "", None)
    poles = D.closed_loop_poles(plant_ss, ctrl)
    return {"dense": dense, "stable": bool(np.max(poles.real) < 0), "max_pole_real": float(np.max(poles.real))}


def compute(options, data_dir) -> Result:
    """Gain and phase margins of the four open loops of Sec. V-C (H2 and hybrid
    controllers on g1* and g1), the hybrid design's claims, the H2 weight sweep and the
    modal-damping spread (module docstring).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2012/``: ``parameters.yaml`` (beam, loop, H2 weights, hybrid design,
        testbed).

    Returns
    -------
    Result
        Per loop: every crossing, margins [dB, deg] and their frequencies [rad/s], closed-loop
        poles; under both input scalings; ``systems.json`` (g1*, g1, the H2 and hybrid controllers).
    """
    P = load(data_dir)
    pl = D.plants(P)
    syn = design_hybrid(P, pl)
    g2s, des = syn.g2star, syn.design
    g2 = D.controller_ss(g2s, des.C)
    hc = claims(P, pl, syn)
    hv, hu, cert, dc_status = hc.values, hc.units, hc.certificate, hc.dc_status
    loops = {"h2_g1star": (pl.g1star, g2s), "h2_g1": (pl.g1, g2s),
             "hybrid_g1star": (pl.g1star, g2), "hybrid_g1": (pl.g1, g2)}
    values, detail, grid_notes = {}, {}, []
    for name, (p, c) in loops.items():
        m = loop_margins(p, c)
        d = m["dense"]
        grid_notes.extend(f"{name}: {msg}" for msg in d["outside_grid"])
        # |GM| in dB: the distance to instability (Sec. V-C quotes a 'gain decrease of 5.1 dB')
        values[f"{name}_gm_db"] = None if d["gm_db"] is None else abs(d["gm_db"])
        values[f"{name}_gm_freq"] = d["gm_freq"]
        values[f"{name}_gm_direction"] = None if d["gm_db"] is None else ("increase" if d["gm_db"] > 0 else "decrease")
        values[f"{name}_pm_deg"] = d["pm_deg"]
        values[f"{name}_pm_freq"] = d["pm_freq"]
        values[f"{name}_stable"] = m["stable"]
        detail[name] = {"phase_crossovers": d["phase_crossovers"], "gain_margins_db": d["gain_margins_db"],
                        "gain_crossovers": d["gain_crossovers"], "phase_margins_deg": d["phase_margins_deg"],
                        "max_closed_loop_pole_real": m["max_pole_real"]}
    values["hybrid_is_spr"] = cert["spr"]
    values["all_crossings"] = detail
    units = {k: ("dB (|GM|; null: infinite)" if k.endswith("gm_db") else "deg (null: no gain crossover)"
                 if k.endswith("pm_deg") else "rad/s" if k.endswith("freq") else "bool" if k.endswith(
                     ("stable", "spr")) else "increase|decrease") for k in values if k != "all_crossings"}
    units["all_crossings"] = "every crossing (dense grid), rad/s, dB, deg, and the largest closed-loop pole real part 1/s"
    for k, v in hv.items():
        values.setdefault(f"hybrid_{k}" if not k.startswith("hybrid_") else k, v)
        units.setdefault(f"hybrid_{k}" if not k.startswith("hybrid_") else k, hu[k])
    # sensitivity of the loops' stability to the unstated modal damping (each redesigned)
    from dataclasses import replace

    sens = []
    for z in (0.005, 0.01, 0.02, 0.05):
        Pz = replace(P, calibrated=replace(P.calibrated, modal_damping=z))
        plz = D.plants(Pz)
        synz = design_hybrid(Pz, plz)
        g2sz, desz = synz.g2star, synz.design
        g2z = D.controller_ss(g2sz, desz.C)
        sens.append([z] + [float(np.max(D.closed_loop_poles(a, b).real))
                           for a, b in ((plz.g1star, g2z), (plz.g1, g2z), (plz.g1star, g2sz), (plz.g1, g2sz))])
    values["max_pole_real_vs_modal_damping"] = sens
    # every margin and shape number under both input scalings (errata E5: a hypothesis)
    by = {sc: scaling_values(P.for_scaling(sc), grid_notes, f"by_scaling {sc}") for sc in (P.scaling.primary, P.scaling.other)}
    for k in BY_SCALING:
        values[f"{k}_by_scaling"] = {sc: by[sc][k] for sc in by}
        units[f"{k}_by_scaling"] = f"{{scaling: value}}, u = tau ('tau') and u = tau / J_theta ('tau_over_J_theta'); {units.get(k, '')}"
    values["primary_scaling"] = P.scaling.primary
    units["primary_scaling"] = "tau | tau_over_J_theta (parameters.yaml scaling.primary and its criterion)"
    # the unstated modal damping with the controllers held fixed (issue 13, item 2 of what is wrong)
    spread = []
    for z in (0.008, 0.01, 0.012):
        plz = D.plants(P, modal_damping=z)
        row = [z]
        for p, c in ((plz.g1star, g2s), (plz.g1star, g2), (plz.g1, g2)):
            d = _dense(loop_response(p, c), GRID, f"modal_damping {z} fixed controllers", grid_notes)
            row += [None if d["gm_db"] is None else abs(d["gm_db"]), d["gm_freq"], d["pm_deg"]]
        spread.append(row)
    values["margins_vs_modal_damping_fixed_controllers"] = spread
    units["margins_vs_modal_damping_fixed_controllers"] = (
        "rows [zeta, then |GM| dB, its freq rad/s, PM deg for H2-g1*, hybrid-g1*, hybrid-g1], controllers of the "
        "chosen zeta held fixed")
    # the deviation that survives any weighting (issue 13 item 4): g1* is not PR at mu = 0.6,
    # whatever the H2 weights; its consequences on the hybrid loops, over a weight sweep
    sweep = weight_sweep(P, pl, notes=grid_notes)
    ok = [r for r in sweep if r[3] is not None]
    values["weight_sweep"] = sweep
    values["weight_sweep_designs"] = len(ok)
    values["hybrid_g1star_gm_infinite_any_weight"] = bool(any(r[4] is None for r in ok))
    m2 = PEAK_BANDS["mode2"]
    values["hybrid_g1_min_gm_at_mode2_any_weight"] = bool(any(r[6] is not None and m2[0] <= r[6] <= m2[1] for r in ok))
    values["hybrid_g1star_gm_db_max_over_weights"] = max((r[4] for r in ok if r[4] is not None), default=None)
    values["weight_sweep_sets"] = len(sweep)
    values["h2_controller_min_phase_deg_min_over_weights"] = min(r[8] for r in ok) if ok else None
    pk = [r[9] for r in ok if r[9] is not None]
    values["h2_controller_peak_mode1_freq_range_over_weights"] = [min(pk), max(pk)] if pk else None
    g = np.abs(freqresp(g2, [0.0, 10 * P.hybrid.omega_c]))
    values["hybrid_rolloff"] = float(g[1] / g[0])
    units.update({"weight_sweep": ("rows [sigma_d, q_p 1/m, q_v s/m, J(C)/J(0), |GM| hybrid-g1* dB (null: infinite), "
                                   "its freq rad/s, freq of smallest |GM| hybrid-g1 rad/s, hybrid-g1 stable, "
                                   "min phase g2* 10-30 rad/s deg, peak of |g2*| 10-36 rad/s, message] for the chosen "
                                   "weights and each corner of x 0.1 .. x 10"),
                  "weight_sweep_sets": "- (weight sets tried)",
                  "h2_controller_min_phase_deg_min_over_weights": "deg (lowest g2* phase in 10-30 rad/s over the sweep)",
                  "h2_controller_peak_mode1_freq_range_over_weights": "rad/s ([min, max] of the g2* peak over the sweep)",
                  "hybrid_rolloff": "- (|g2(j 10 omega_c)| / |g2(0)|)",
                  "weight_sweep_designs": "- (weight sets whose H2 and hybrid designs succeeded)",
                  "hybrid_g1star_gm_infinite_any_weight": "bool (some weight set gives an infinite GM on g1*)",
                  "hybrid_g1_min_gm_at_mode2_any_weight": "bool (some weight set puts the smallest |GM| on g1 in 36-130 rad/s)",
                  "hybrid_g1star_gm_db_max_over_weights": "dB (largest finite |GM| on g1* over the sweep)"})
    units["max_pole_real_vs_modal_damping"] = ("rows [zeta, hybrid-g1*, hybrid-g1, H2-g1*, H2-g1] largest closed-loop "
                                               "pole real part 1/s (controllers redesigned for each zeta)")
    # controller phase near the first mode (Sec. V-C: g2* dips below -135 deg, g2 to -65 deg)
    wph = np.linspace(10.0, 30.0, 2001)
    values["h2_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2s, wph))).min())
    values["hybrid_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2, wph))).min())
    # the passive-mu what-if reading (issue 30, item 2; replicate.forbes2012.whatif): here, not a
    # result of its own, so that it shares this job's cvxpy import (the DAG's time budget)
    from replicate.forbes2012.whatif import reading_values

    wv, wu = reading_values(P)
    values.update({f"whatif_{k}": v for k, v in wv.items()})
    units.update({f"whatif_{k}": f"{u} (passive-mu what-if reading)" for k, u in wu.items()})
    values["margin_grid_warnings"] = grid_notes
    units["margin_grid_warnings"] = ("every MarginGridWarning of the margin searches, 'loop: message' (a crossing "
                                     "outside the frequency grid, not in the margins reported)")
    values["omega_o"] = P.hybrid.omega_o
    values["filter_order"] = P.hybrid.filter_order
    shape = controller_shape(g2s, g2)
    values.update(shape)
    units.update({k: "rad/s (largest local max of |g2| in " + "-".join(f"{b:g}" for b in PEAK_BANDS[k.split("_")[-2]])
                  + " rad/s; null: none)" for k in shape if k.endswith("_freq")})
    units.update({"hybrid_over_h2_gain_max": "- (max over w of |g2| / |g2*|, w -> inf included)",
                  "hybrid_over_h2_gain_hf": "- (lim w -> inf |g2| / |g2*|)", "hybrid_gain_below_h2": "bool",
                  "filter_order": "- (Butterworth w(s), design input)"})
    units.update({"h2_controller_min_phase_deg": "deg (min over 10-30 rad/s)",
                  "hybrid_controller_min_phase_deg": "deg (min over 10-30 rad/s)", "omega_o": "rad/s (design input)"})
    systems = {"g1star": system_dict(pl.g1star.A, pl.g1star.B, pl.g1star.C, pl.g1star.D),
               "g1": system_dict(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D),
               "h2_controller": system_dict(g2s.A, g2s.B, g2s.C, g2s.D),
               "hybrid_controller": system_dict(g2.A, g2.B, g2.C, g2.D)}
    return Result(values=values, units=units, systems=systems,
                  provenance={"solver": des.solver, "status": des.status, "iterations": des.iterations,
                              "solve_seconds": round(des.seconds, 4), "dc_constraint_status": dc_status,
                              "margins": "dense grid 40001 pts (python-control cross-check in the tests)",
                              "sign_convention": "u = -g2 y"})
