"""Result ``h2_optimal``: the unconstrained H2-optimal (LQG) controller for the same
weights (Sec. 4 of Forbes & Damaren 2011: "the performance index we have chosen yields a
traditional H2 controller that is not SPR"). Kp is a design variable here too: J2 of the
LQG controller is minimized over Kp (bounded scalar search), so J2 is the lower bound of
every SPR design with the same weights."""
from __future__ import annotations

from replicate.runtime.result import Values
from replicate.forbes2011.optimize import lqg_J2  # noqa: F401  (re-exported; defined with the other J2 maps)
from replicate.forbes2011.evaluation import design_result
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "lqg_J2"]


def compute(options, data_dir, needs):
    """The unconstrained H2-optimal (LQG) controller, J2 minimized over Kp (module
    docstring): the lower bound of every SPR design.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).
    needs : dict
        ``{"calibration": values}``: the fitted weight families and every family's designs
        (``families``, ``primary``).

    Returns
    -------
    Result
        J2 [-], Kp [N/m], ``is_spr`` (its SPR certificate), responses, roll-off frequency and
        robustness map, J2 and SPR-ness under every family; log ``responses``; ``systems.json``.
    """
    from replicate.forbes2011.results import table2

    from replicate.forbes2011.optimize import lqg_optimum

    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    J, Kp, (Ac, Bc, Cc), res = lqg_optimum(M)
    extra = Values()
    extra.add("converged", bool(res.success), "bool (minimize_scalar over log Kp converged)")
    extra.add("J2_by_family", table2.by_family(needs, "h2_optimal"), "{weight family: J2 [-]}")
    extra.add("is_spr_by_family", {k: f["h2_optimum_spr"] for k, f in needs["calibration"]["families"].items()},
              "{weight family: bool (the H2 optimum is SPR)}")
    extra.add("family", P.primary, "weight family (parameters.yaml primary)")
    return design_result(P, M, Kp, Ac, Bc, Cc, extra, spr_key="is_spr",
                         provenance={"optimizer": "scipy minimize_scalar (bounded) over log Kp", "nfev": int(res.nfev)})
