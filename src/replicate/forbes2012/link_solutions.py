"""Every solution of the link calibration in a stated box (issue 30, item 3; run by hand, not by the DAG).

:func:`replicate.forbes2012.calibration.fit_link` fits the effective bending stiffness
(``EI_factor``) and the payload rotary inertia ``J_p`` so that the free modes are 19.5 rad/s
(Sec. V-A) and 66.0 rad/s (Sec. V-C). The fit is not unique. :func:`search` runs its least
squares from a grid of starts over the box of ``parameters.yaml`` ``link_solutions`` (the
criterion written before this module) and returns every distinct solution, for each hub inertia
the section names (as printed, and the misprint reading ten times smaller).

    PYTHONPATH=src python -m replicate.forbes2012.link_solutions [--write]

prints the solutions with their modes and per-mode passive limits of mu and, with ``--write``,
stores them as ``link_solutions.solutions`` of ``parameters.yaml`` (each a documented choice; the
primary by the section's rule). ``tests/forbes2012/test_link_solutions.py`` holds the stored
list to a fresh search, and the model result recomputes each stored solution's modes and limits.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from replicate.forbes2012 import model
from replicate.forbes2012.calibration import TARGETS

__all__ = ["search", "solution_beam", "describe", "stored"]


def solution_beam(P, EI_factor: float, J_p: float, J_h: float) -> model.Beam:
    """The link of one solution: the printed geometry with ``EI_factor``, ``J_p`` [kg m^2] and hub ``J_h`` [kg m^2]."""
    return replace(P.link.beam(EI_factor, J_p), J_h=J_h)


def search(P, crit: dict, J_h: float, targets=TARGETS["modes"]) -> list:
    """Every distinct ``(EI_factor, J_p)`` with free modes at ``targets`` [rad/s] for hub inertia
    ``J_h`` [kg m^2], found from the criterion's grid of starts (``crit``: the validated
    ``link_solutions`` section, :func:`replicate.forbes2012.params.link_solutions`); sorted by J_p."""
    from scipy.optimize import least_squares

    (e_lo, e_hi), (j_lo, j_hi) = crit["box"]["EI_factor"], crit["box"]["payload_rotary_inertia"]
    lo, hi = np.log([e_lo, j_lo]), np.log([e_hi, j_hi])

    def res(p):
        return np.log(model.natural_frequencies(solution_beam(P, *np.exp(p), J_h), 2) / np.asarray(targets))

    found = []
    for a in np.linspace(lo[0], hi[0], crit["starts"]):
        for b in np.linspace(lo[1], hi[1], crit["starts"]):
            r = least_squares(res, [a, b], xtol=1e-14, ftol=1e-14, bounds=(lo, hi))
            if np.max(np.abs(r.fun)) > crit["residual"]:
                continue
            x = np.exp(r.x)
            if not any(np.all(np.abs(x / y - 1) <= crit["same"]) for y in found):
                found.append(x)
    return sorted(([float(x[0]), float(x[1])] for x in found), key=lambda s: s[1])


def describe(P, EI_factor: float, J_p: float, J_h: float, n: int = 2) -> dict:
    """Modes [rad/s] and per-mode passive limits of mu (None: passive for every mu) of one solution."""
    b = solution_beam(P, EI_factor, J_p, J_h)
    return {"natural_frequencies": model.natural_frequencies(b, n).tolist(),
            "mu_passive_limit": model.mu_passive_limits(b, n)}


def stored(data_dir) -> dict:
    """The validated ``link_solutions`` section of ``data_dir/parameters.yaml``."""
    from replicate.forbes2012.params import link_solutions
    from replicate.params import load_yaml

    path = Path(data_dir) / "parameters.yaml"
    return link_solutions(load_yaml(path), path)


def _solutions(P, crit) -> list:
    """The stored form of every solution (``SOLUTION_KEYS`` of params), the primary by the rule."""
    printed = P.link.hub_inertia
    out = []
    for J_h in crit["hub_inertia"]:
        for e, j in search(P, crit, J_h):
            rg = float(np.sqrt(j / P.link.payload_mass))
            d = describe(P, e, j, J_h)
            lim = [x for x in d["mu_passive_limit"] if x is not None]
            binding = min(lim) if lim else None
            misprint = abs(J_h / printed - 1) > 1e-12
            why = (f"{'misprint reading of the hub inertia (' + format(J_h, '.1e') + ' kg m^2, printed ' + format(printed, '.1e') + ')' if misprint else 'printed hub inertia'}; "
                   f"payload radius of gyration {rg:.3f} m against the {P.link.length:.2f} m link; binding passive mu "
                   f"{'none' if binding is None else format(binding, '.3f')}, "
                   f"{'above' if binding is None or binding > P.loop.mu else 'below'} the mu = {P.loop.mu} used")
            out.append({"name": f"EI x {e:.4g}, J_p = {j:.4g} kg m^2, J_h = {J_h:.2g} kg m^2", "hub_inertia": J_h,
                        "EI_factor": e, "payload_rotary_inertia": j, "primary": False, **d,
                        "reason": why, "_eligible": not misprint and rg < P.link.length})
    eligible = [s for s in out if s.pop("_eligible")]
    cal = (P.calibrated.EI_factor, P.calibrated.payload_rotary_inertia)
    pick = eligible[0] if len(eligible) == 1 else next(
        s for s in eligible if np.allclose((s["EI_factor"], s["payload_rotary_inertia"]), cal, rtol=crit["same"]))
    pick["primary"] = True
    pick["reason"] = "the primary (every result uses it): " + pick["reason"]
    return out


def _write(path: Path, sols: list) -> None:
    """Replace the ``solutions`` line of the ``link_solutions`` section, keeping the file's comments."""
    import json

    text = path.read_text()
    head, sep, tail = text.partition("\nlink_solutions:\n")
    lines = tail.split("\n")
    k = next(i for i, line in enumerate(lines) if line.startswith("  solutions:"))
    end = next((i for i in range(k + 1, len(lines)) if not lines[i].startswith("    ")), len(lines))
    del lines[k + 1:end]  # the block form written before, if any
    rows = ",\n      ".join(json.dumps(s) for s in sols)
    lines[k] = ("  solutions:\n    value: [\n      " + rows + "]\n    unit: ''\n    reason: \"every solution of the "
                "search in the box (python -m replicate.forbes2012.link_solutions --write; "
                "tests/forbes2012/test_link_solutions.py holds them to a fresh search)\"")
    from replicate.io.atomic import atomic_write_bytes

    atomic_write_bytes(path, (head + sep + "\n".join(lines)).encode())


if __name__ == "__main__":  # pragma: no cover - run by hand
    import sys

    from replicate.forbes2012.params import load
    from replicate.params import DATA_ROOT

    data = DATA_ROOT / "forbes2012"
    P = load(data)
    sols = _solutions(P, stored(data))
    for s in sols:
        print(s)
    if "--write" in sys.argv[1:]:
        _write(data / "parameters.yaml", sols)
        print("written:", data / "parameters.yaml")
