"""The hybrid passivity/finite-gain controller g2 of Sec. IV-V of
Forbes 2012 by the exact convex formulation (one SDP, generalized KYP lemma), certified without a grid, and the
paper's side claims (SPR at all frequencies; a DC-gain constraint is infeasible;
omega_o = 30 rad/s performs worse). Its values are part of the ``margins`` result
(one cvxpy process instead of two keeps the DAG inside its time budget)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replicate.core import gkyp
from replicate.core.h2 import GeneralizedPlant, UnstableError, closed_loop, h2_norm
from replicate.core.lti import System, dcgain
from replicate.runtime.result import ComputeError
from replicate.forbes2012 import design as D

__all__ = ["HybridSynthesis", "HybridClaims", "claims", "design_hybrid"]


@dataclass(frozen=True)
class HybridSynthesis:
    """The hybrid controller g2 of Sec. IV and what it was designed from (:func:`design_hybrid`).

    Attributes
    ----------
    g2star : System
        The H2 controller g2* = {A*, B*, C*, 0} whose A*, B* the hybrid controller keeps.
    design : HybridDesign
        The solved design: the row C [N / state], the objective J, solver and status.
    L : numpy.ndarray
        (n, n) objective matrix of J(C) = (C - C*) L (C - C*)^T.
    W : System
        The Butterworth weight of the objective (order ``filter_order``, cutoff omega_o).
    """

    g2star: System
    design: D.HybridDesign
    L: np.ndarray
    W: System

    @property
    def g2(self) -> System:
        """The hybrid controller g2 = {A*, B*, C, 0}."""
        return D.controller_ss(self.g2star, self.design.C)


@dataclass(frozen=True)
class HybridClaims:
    """What :func:`claims` returns.

    Attributes
    ----------
    values, units : dict
        Summary values of the hybrid design and the side claims, and their units (same keys).
    certificate : dict
        The grid-free certificate of g2 (:func:`replicate.forbes2012.design.certify`).
    dc_status : str
        How the DC-gain constraint ended: ``"optimal"`` or the solver's infeasibility message.
    """

    values: dict
    units: dict
    certificate: dict
    dc_status: str


def design_hybrid(P, pl=None, omega_o=None, dc_min=None, method=None) -> HybridSynthesis:
    """The H2 controller g2* and the hybrid design on it for the parameters ``P``.

    Parameters
    ----------
    P : Params
        Forbes 2012 parameters (``P.hybrid``: omega_c [rad/s], gamma1 [m/(N s)], ...).
    pl : Plants, optional
        The plants of ``P`` (default ``design.plants(P)``).
    omega_o : float, optional
        Cutoff of the objective's weight [rad/s] (default ``P.hybrid.omega_o``).
    dc_min : float, optional
        Lower bound on |g2(0)| [N s/m] (the DC-gain constraint of Sec. V-E).
    method : {"gkyp", "socp"}, optional
        Default ``P.hybrid.design_method`` (always ``"gkyp"``, the exact SDP); ``"socp"`` gives
        the gridded SOCP, for the benchmark's comparison only.

    Returns
    -------
    HybridSynthesis
        g2*, the design, the objective matrix L and the weight W.

    Raises
    ------
    ComputeError
        If the H2 synthesis or the design's solver fails (infeasible included).
    """
    pl = D.plants(P) if pl is None else pl
    g2s = D.h2_controller(P, pl)
    h = P.hybrid
    W = D.butterworth(h.filter_order, h.omega_o if omega_o is None else omega_o)
    L = D.objective_matrix(g2s, W)
    if (h.design_method if method is None else method) == "gkyp":
        des = D.hybrid_gkyp(g2s, L, h.omega_c, h.gamma1, delta_min=h.delta_min, solver=h.solver, dc_min=dc_min,
                            eps=h.lmi_eps)
    else:
        des = D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, delta_min=h.delta_min, gamma_margin=h.gamma_margin,
                              points=h.grid_points, wmax=h.grid_max, solver=h.solver, dc_min=dc_min)
    return HybridSynthesis(g2star=g2s, design=des, L=L, W=W)


#: the larger omega_c [rad/s] of Sec. V-E's remark on the DC-gain constraint ("e.g., 100 or 1000 rad/s")
DC_OMEGA_C = (100.0, 1000.0)


def dc_feasibility(P, pl, syn: HybridSynthesis, omega_c: float, dc_min: float) -> tuple:
    """Is the hybrid design with ``|g2(0)| >= dc_min`` [N s/m] feasible at ``omega_c`` [rad/s]?

    Returns ``(True, "optimal")``, ``(False, "infeasible: ...")`` or, when neither is certified,
    ``(None, "solver error: ...")``. Infeasibility needs a certificate, not a failed solve: an
    'infeasible' status of the exact SDP, or else infeasibility of the gridded SOCP without
    back-off, which is a relaxation of it (fewer constraints), so its infeasibility proves the
    exact problem's (``P.hybrid`` gives gamma1 and the grid; ``syn`` the H2 controller and L)."""
    h = P.hybrid
    try:
        design_hybrid(P, pl, dc_min=dc_min)
        return True, "optimal"
    except ComputeError as exc:
        if "status 'infeasible'" in str(exc):
            return False, f"infeasible: {exc}"
        try:
            D.hybrid_convex(syn.g2star, syn.L, omega_c, h.gamma1, delta_min=h.delta_min, gamma_margin=0.0,
                            points=h.grid_points, wmax=h.grid_max, solver=h.solver, dc_min=dc_min)
        except ComputeError as exc2:
            if "status 'infeasible'" in str(exc2):
                return False, f"infeasible: exact SDP did not certify ({str(exc).split(' (')[0]}); gridded relaxation: {exc2}"
            return None, f"solver error: SDP {exc}; relaxation {exc2}"
        return None, f"solver error: SDP {exc}; its gridded relaxation is feasible"


def claims(P, pl, syn: HybridSynthesis) -> HybridClaims:
    """Values, units and certificate of the hybrid design ``syn`` (:func:`design_hybrid` of
    ``P`` on the plants ``pl``) and the paper's side claims."""
    h = P.hybrid
    g2s, des, L, W = syn.g2star, syn.design, syn.L, syn.W
    g2 = syn.g2
    cert = D.certify(g2, h.omega_c, h.gamma1)
    if not (cert["delta2_certified"] and cert["gamma_certified"] and cert["stable"]):
        raise ComputeError(f"hybrid controller fails its grid-free certificate: {cert}")
    J0 = D.objective(np.zeros(g2s.n_states), g2s.C, L)
    J_int = D.objective_integral(g2s, des.C, W)
    J_printed = D.objective(des.C, g2s.C, D.objective_matrix_printed(g2s, W))
    # DC-gain constraint |g2(0)| >= |g2*(0)| (Sec. V-E)
    dc_star = abs(float(dcgain(g2s)[0, 0]))
    feasible, dc_status = dc_feasibility(P, pl, syn, h.omega_c, dc_star)
    if feasible is None:  # the row needs a certificate either way
        raise ComputeError(f"DC-gain constraint: {dc_status}")
    dc_infeasible = not feasible
    # Sec. V-E: "if omega_c were much larger (e.g., 100 or 1000 rad/s), then including |g2(j0)| >=
    # |g2*(j0)| may be tolerable": the same design with omega_c = 100 and 1000 rad/s, gamma1 = 0.85
    # and the H2 controller held (g2* does not depend on omega_c); the status certifies each
    dc_large = {f"{w:g}": dc_feasibility(P.with_hybrid(omega_c=w), pl, syn, w, dc_star) for w in DC_OMEGA_C}
    # omega_o = 30 rad/s (Sec. V-E): closed-loop H2 cost of the same weights with the rate
    # measured through the derivative filter (plant g1, where the hybrid theorem guarantees
    # stability; on g1* the hybrid loop need not be stable because g1* is not PR at mu = 0.6)

    G0 = D.h2_generalized_plant(P, pl)
    nf = pl.g1.n_states - pl.g1star.n_states
    G = GeneralizedPlant(pl.g1.A, np.vstack([G0.B1, np.zeros((nf, G0.B1.shape[1]))]), pl.g1.B,
                         np.hstack([G0.C1, np.zeros((G0.C1.shape[0], nf))]), pl.g1.C, G0.D12, G0.D21)
    des30 = design_hybrid(P, pl, omega_o=h.omega_o_alternative).design

    def cost(C):
        cl = closed_loop(G, g2s.A, g2s.B, np.atleast_2d(C))
        try:
            return h2_norm(cl.A, cl.B, cl.C)
        except UnstableError:  # this closed loop is unstable
            return None

    def mode2_damping(C):
        p = D.closed_loop_poles(pl.g1star, D.controller_ss(g2s, C))
        p = p[p.imag > 0]
        k = int(np.argmin(np.abs(np.abs(p) - 66.0)))
        return float(-p[k].real / abs(p[k]))


    lmi_delta = gkyp.band_real_part_min(g2.A, g2.B, g2.C, 0.0, h.omega_c, solver=h.solver)
    lmi_gamma = gkyp.band_gain_max(g2.A, g2.B, g2.C, 0.0, h.omega_c, solver=h.solver)
    values = {
        "design_method": h.design_method, "delta2_gkyp": lmi_delta.value, "gamma2_gkyp": lmi_gamma.value,
        "J": des.J, "J_zero_controller": J0, "J_relative": des.J / J0,
        "J_frequency_integral": J_int, "J_printed_lyapunov": J_printed,
        "C": des.C.tolist(), "delta2": cert["delta2"], "kappa2": cert["kappa2"], "gamma2": cert["gamma2"],
        "gamma1_gamma2": cert["gamma1_gamma2"], "delta2_certified": cert["delta2_certified"],
        "gamma_certified": cert["gamma_certified"], "hybrid_is_spr": cert["spr"],
        "dc_constraint_infeasible": dc_infeasible,
        **{f"dc_constraint_feasible_omega_c_{k}": v[0] for k, v in dc_large.items()},
        **{f"dc_constraint_status_omega_c_{k}": v[1] for k, v in dc_large.items()},
        "dc_gain": float(dcgain(g2)[0, 0]), "dc_gain_h2": dc_star,
        "closed_loop_h2_norm": cost(des.C), "closed_loop_h2_norm_omega_o_30": cost(des30.C),
        "closed_loop_h2_norm_h2": cost(g2s.C),
        "omega_o_30_worse": (None if cost(des30.C) is None or cost(des.C) is None
                             else bool(cost(des30.C) > cost(des.C))),
        "mode2_damping": mode2_damping(des.C), "mode2_damping_omega_o_30": mode2_damping(des30.C),
        # Sec. V-E's reason for omega_o = 30 performing worse: with 100 rad/s the hybrid controller
        # suppresses the second mode (66.0 rad/s), with 30 rad/s it ignores it
        "omega_o_100_more_mode2_damping": bool(mode2_damping(des.C) > mode2_damping(des30.C)),
    }
    units = {"design_method": "gkyp: one SDP, generalized KYP lemma (exact, no grid)",
             "delta2_gkyp": f"N s/m (inf Re g2 on |w| <= omega_c by an analysis SDP, status {lmi_delta.status})",
             "gamma2_gkyp": f"N s/m (sup |g2| on |w| >= omega_c by an analysis SDP, status {lmi_gamma.status})",
             "J": "(N s/m)^2 rad/s (H2 norm squared)", "J_zero_controller": "same as J", "J_relative": "-",
             "J_frequency_integral": "same as J", "J_printed_lyapunov": "same as J (erratum E1)",
             "C": "N / state", "delta2": "N s/m", "kappa2": "N s/m", "gamma2": "N s/m", "gamma1_gamma2": "-",
             "delta2_certified": "bool", "gamma_certified": "bool", "hybrid_is_spr": "bool",
             "dc_constraint_infeasible": "bool",
             **{f"dc_constraint_feasible_omega_c_{k}": f"bool (|g2(0)| >= |g2*(0)| with omega_c = {k} rad/s; null: "
                f"not certified)" for k in dc_large},
             **{f"dc_constraint_status_omega_c_{k}": "the certificate: optimal, infeasible: ..., or solver error: ..."
                for k in dc_large}, "dc_gain": "N s/m", "dc_gain_h2": "N s/m",
             "closed_loop_h2_norm": "- (w -> z, rate through f(s): plant g1)",
             "closed_loop_h2_norm_omega_o_30": "- (same, omega_o = 30 rad/s)",
             "closed_loop_h2_norm_h2": "- (same, H2 controller; null: unstable loop)", "omega_o_30_worse": "bool", "mode2_damping": "-",
             "mode2_damping_omega_o_30": "-",
             "omega_o_100_more_mode2_damping": "bool (closed-loop mode-2 damping, g1* loop: omega_o = 100 above 30 rad/s)"}
    return HybridClaims(values=values, units=units, certificate=cert, dc_status=dc_status)
