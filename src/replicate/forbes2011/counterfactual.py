"""Cheap evaluations of Forbes & Damaren 2011's two-link results for the counterfactual engine
(issue 31; :mod:`replicate.runtime.counterfactual`). Each factory ``<result>(data_dir, needs)``
returns ``evaluate(overrides) -> {summary key: value}``: the result's numbers with printed
inputs replaced (``overrides``: dotted path -> value in the file's unit; the two-link arm's
paths are ``twolink.<section>.<name>`` of ``data/forbes2011/twolink.yaml``, e.g.
``twolink.table3.w``), by ``dataclasses.replace`` on the frozen parameters and through the
functions the result itself uses.

* ``twolink_model``: Table 3 against itself (``twolink_model.table3_consistency``: I = h w^3/12
  and m = rho L h w), the tip positions (``model.tip``) and the modal residues of u -> rho_mu'
  (``twolink_model.residue_asymmetry`` on ``model.linearize``): about 2 ms an evaluation.
* ``twolink_decoupled``: the decoupled SPR design of eq. (8) redone on the changed arm
  (``twolink_decoupled.optimize``, SLSQP: about 0.4 s an evaluation, so its rows are declared
  ``expensive``); its J2, J2 squared and the damping corner of ``twolink_ordering``. At the
  printed inputs it is the result's own summary (``needs``), which the engine reads to try the
  printed output's patterns.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.errors import ComputeError
from replicate.forbes2011.results.twolink_model import residue_asymmetry, table3_consistency
from replicate.forbes2011.results.twolink_ordering import damping_corner
from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink.params import TwoLinkParams, load
from replicate.runtime.counterfactual import LazyValues

__all__ = ["apply", "twolink_model", "twolink_decoupled", "TABLE3", "CHOICES"]

#: the Table 3 names an override may give (``twolink.table3.<name>``)
TABLE3 = ("L", "m_link", "E", "h", "w", "I", "m_tip1", "J_tip1", "m_tip2", "J_tip2")
#: the choices an override may give (``twolink.choices.<name>``): the density of the mass check
CHOICES = ("density",)


def apply(P: TwoLinkParams, overrides: dict) -> TwoLinkParams:
    """``P`` with ``overrides`` (``twolink.table3.<name>``, ``twolink.manoeuvre.mu``,
    ``twolink.choices.density``) replaced."""
    sec = {"table3": {}, "manoeuvre": {}, "choices": {}}
    for path, v in overrides.items():
        head, sub, name = (path.split(".") + ["", "", ""])[:3]
        ok = head == "twolink" and path.count(".") == 2 and (
            (sub == "table3" and name in TABLE3) or (sub == "manoeuvre" and name == "mu")
            or (sub == "choices" and name in CHOICES))
        if not ok:
            raise ValueError(f"no override for {path!r} in forbes2011")
        sec[sub][name] = float(v)
    return replace(P, table3=replace(P.table3, **sec["table3"]), manoeuvre=replace(P.manoeuvre, **sec["manoeuvre"]),
                   choices=replace(P.choices, **sec["choices"]))


def twolink_model(data_dir, needs):
    """The ``twolink_model`` result's Table 3 consistency keys, tip positions at theta_a and
    theta_b, and the modal residue ratios of u -> rho_mu' at mu and at mu = 1 (with
    ``mu1_not_passive``, the link-2 payload x10 ratio), each computed when read."""
    P0 = load(data_dir)

    def evaluate(overrides):
        P = apply(P0, overrides)
        t3, mv = P.table3, P.manoeuvre
        memo = {}

        def lin(payload_scale=1.0):
            if payload_scale not in memo:
                memo[payload_scale] = mdl.linearize(P.arm(payload_scale=payload_scale), np.array(mv.theta_b), mv.mu)
            return memo[payload_scale]

        def tip(theta):
            arm = P.arm()
            q = np.zeros(arm.nq)
            q[:2] = theta
            return mdl.tip(arm, q).tolist()

        def ratio(mu, payload_scale=1.0):
            return float(np.min(residue_asymmetry(lin(payload_scale), mu)[1]))

        c3 = table3_consistency(t3, P.choices.density)
        keys = {k: (lambda k=k: c3[k]) for k in c3}
        keys.update({
            "tip_theta_a": lambda: tip(mv.theta_a), "tip_theta_b": lambda: tip(mv.theta_b),
            "passivity_mu08_residue_ratio_min": lambda: ratio(mv.mu),
            "passivity_mu1_residue_ratio_min": lambda: ratio(1.0),
            "mu1_not_passive": lambda: bool(ratio(1.0) < -0.1),
            "passivity_mu08_residue_ratio_min_payload_x10": lambda: ratio(mv.mu, 10.0)})
        return LazyValues(keys)

    return evaluate


def twolink_decoupled(data_dir, needs):
    """The ``twolink_decoupled`` result's J2 and J2 squared and ``twolink_ordering``'s
    ``decoupled_damping_corner`` (key ``twolink_ordering/decoupled_damping_corner``): the
    decoupled design redone on the changed arm (``twolink_decoupled.optimize``); at the printed
    inputs the summaries of ``needs`` (the same design)."""
    from replicate.forbes2011.results.twolink_decoupled import optimize
    from replicate.forbes2011.twolink import controllers as dz
    from replicate.forbes2011.twolink import evaluation

    P0 = load(data_dir)
    base = {}
    if "twolink_decoupled" in needs:
        base = {"J2": needs["twolink_decoupled"]["J2"], "J2_squared": needs["twolink_decoupled"]["J2_squared"]}
    if "twolink_ordering" in needs:
        base["twolink_ordering/decoupled_damping_corner"] = needs["twolink_ordering"]["decoupled_damping_corner"]

    def evaluate(overrides):
        if not overrides and len(base) == 3:
            return dict(base)
        P = apply(P0, overrides)
        memo = {}

        def design():
            if "r" not in memo:
                S = evaluation.setup(data_dir, {})
                S.P, S.arm = P, P.arm()
                S.lin = mdl.linearize(S.arm, np.array(P.manoeuvre.theta_b), P.manoeuvre.mu)
                try:
                    memo["r"] = optimize(S)
                except ComputeError as exc:  # no converged design on this arm: no value
                    raise ValueError(str(exc)) from None
            return memo["r"]

        def corner():
            p1, p2, _ = dz.decoupled_params(design().x)
            return damping_corner(evaluation.frequency_data(*dz.decoupled_ss(p1, p2)))

        return LazyValues({"J2": lambda: float(design().J2), "J2_squared": lambda: float(design().J2) ** 2,
                           "twolink_ordering/decoupled_damping_corner": corner})

    return evaluate
