"""Cheap evaluations of Forbes & Damaren 2012's results for the counterfactual engine (issue
31; :mod:`replicate.runtime.counterfactual`). ``model_result(data_dir, needs)`` returns
``evaluate(overrides) -> {summary key: value}`` with printed inputs replaced (dotted paths of
``parameters.yaml`` -> SI values) by ``dataclasses.replace`` on the frozen parameters, through
the functions the model result uses (``model.natural_frequencies``, ``model.mu_passive_limits``,
``model.modal_residues``, ``model.mass_ratio_masses``, ``core.noncollocation.mass_ratio_bound``).

A printed input of the link changes the calibrated link too: the calibration (EI_factor,
payload rotary inertia) is refitted to the free modes 19.5 and 66.0 rad/s by
``calibration.fit_link`` (its own least squares, from its own start), as the link solutions of
issue 30 were found for the hub-inertia reading. The hub damping is held (it enters neither the
modes nor the residues).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.noncollocation import mass_ratio_bound
from replicate.forbes2012 import model
from replicate.forbes2012.calibration import fit_link
from replicate.forbes2012.model import binding_limit
from replicate.forbes2012.params import Params, load
from replicate.runtime.counterfactual import LazyValues

__all__ = ["apply", "model_result", "margins"]

_LINK = ("length", "thickness", "height", "youngs_modulus", "density", "payload_mass", "hub_inertia")
_LOOP = ("mu", "Kp")


def apply(P: Params, overrides: dict) -> Params:
    """``P`` with ``overrides`` (``link.<name>``, ``loop.<name>``, ``calibrated.<name>``) replaced."""
    sec = {"link": {}, "loop": {}, "calibrated": {}, "hybrid": {}}
    for path, v in overrides.items():
        head, _, name = path.partition(".")
        if head not in sec or (head == "link" and name not in _LINK) or (head == "loop" and name not in _LOOP) \
                or (head == "calibrated" and name not in ("EI_factor", "payload_rotary_inertia", "hub_damping")) \
                or (head == "hybrid" and name not in ("omega_c", "gamma1")):
            raise ValueError(f"no override for {path!r} in forbes2012")
        sec[head][name] = float(v)
    return replace(P, link=replace(P.link, **sec["link"]), loop=replace(P.loop, **sec["loop"]),
                   calibrated=replace(P.calibrated, **sec["calibrated"]), hybrid=replace(P.hybrid, **sec["hybrid"]))


def model_result(data_dir, needs):
    """The ``model`` result's natural frequencies (printed and calibrated link), passive limits
    of mu, [14]'s mass-ratio bound, and the residuals of its PR rows: ``min_flexible_residue``
    and ``min_flexible_residue_printed`` (the smallest c_alpha b_alpha of eq. (5) over the
    flexible modes at mu; g1* is positive real on the modal model only when it is >= 0)."""
    P0 = load(data_dir)
    n = P0.loop.n_modes

    def evaluate(overrides):
        P = apply(P0, overrides)
        refit = any(k.startswith("link.") for k in overrides) and not any(k.startswith("calibrated.") for k in overrides)
        memo = {}

        def calibrated():  # the refitted link, once per evaluation and only when read
            if "P" not in memo:
                Q = P
                if refit:
                    ei, jp = fit_link(P)
                    Q = replace(P, calibrated=replace(P.calibrated, EI_factor=ei, payload_rotary_inertia=jp))
                memo["P"] = Q
            return memo["P"]

        mu = P.loop.mu
        bp = P.beam_printed()

        def bc():
            return calibrated().beam()

        return LazyValues({
            "natural_frequencies_printed": lambda: model.natural_frequencies(bp, n).tolist(),
            "natural_frequencies": lambda: model.natural_frequencies(bc(), n).tolist(),
            "mu_passive_limit": lambda: model.mu_passive_limits(bc(), n),
            "mu_passive_limit_printed": lambda: model.mu_passive_limits(bp, n),
            "mu_passive_limit_binding": lambda: binding_limit(model.mu_passive_limits(bc(), n))[0],
            "mu_passive_limit_binding_printed": lambda: binding_limit(model.mu_passive_limits(bp, n))[0],
            "mu_star_mass_ratio_printed": lambda: mass_ratio_bound(*model.mass_ratio_masses(bp)),
            "mu_star_mass_ratio": lambda: mass_ratio_bound(*model.mass_ratio_masses(bc())),
            "min_flexible_residue": lambda: float(np.min(model.modal_residues(bc(), mu)[1:1 + n])),
            "min_flexible_residue_printed": lambda: float(np.min(model.modal_residues(bp, mu)[1:1 + n])),
            "EI_factor": lambda: calibrated().calibrated.EI_factor,
            "payload_rotary_inertia": lambda: calibrated().calibrated.payload_rotary_inertia})

    return evaluate


def margins(data_dir, needs):
    """The ``margins`` result's hybrid loops (an H2 synthesis and the GKYP SDP of
    ``hybrid_design.design_hybrid`` per evaluation, then the dense margins of the result's grid:
    about a second each, so its rows are declared ``expensive``): the margins and crossovers of
    the hybrid loop on g1* and g1, and ``hybrid_parameters/omega_c`` (where g1 stops being
    positive real, :func:`replicate.core.hybrid.passivity_loss_frequency` on the model result's
    grid) so that a candidate shows whether the calibrated omega_c row still holds."""
    import warnings

    from replicate.core import hybrid as hy
    from replicate.core.margins import MarginGridWarning, margins_dense
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid

    P0 = load(data_dir)
    grid, pr_grid = np.logspace(-2, 4, 40001), np.logspace(-2, 4, 20001)

    def evaluate(overrides):
        P = apply(P0, overrides)
        memo = {}

        def design():
            if "d" not in memo:
                pl = D.plants(P)
                syn = design_hybrid(P, pl)
                out = {}
                for name, plant in (("g1star", pl.g1star), ("g1", pl.g1)):
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore", MarginGridWarning)
                        d = margins_dense(lambda w: model.freqresp(plant, w) * model.freqresp(syn.g2, w), grid)
                    out[name] = d
                memo["d"] = out
            return memo["d"]

        def omega_c():
            pl = D.plants(P)
            return hy.passivity_loss_frequency(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D, pr_grid)

        keys = {}
        for name in ("g1star", "g1"):
            keys[f"hybrid_{name}_pm_deg"] = lambda n=name: design()[n]["pm_deg"]
            keys[f"hybrid_{name}_pm_freq"] = lambda n=name: design()[n]["pm_freq"]
            keys[f"hybrid_{name}_gm_db"] = lambda n=name: None if design()[n]["gm_db"] is None else abs(design()[n]["gm_db"])
            keys[f"hybrid_{name}_gm_freq"] = lambda n=name: design()[n]["gm_freq"]
        keys["hybrid_parameters/omega_c"] = omega_c
        return LazyValues(keys)

    return evaluate
