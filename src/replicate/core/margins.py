"""Gain and phase margins of a SISO loop on a dense frequency grid, every crossing.

``control.stability_margins`` reports one crossing per margin and can miss crossings on
sharp flexible-mode resonances; these functions list all of them (refined by bisection on
the grid) so the two can be cross-checked. The conventions are python-control's
(``control.margins.stability_margins``, version 0.10):

* the phase margin at a gain crossover is ``180 + arg L`` [deg] wrapped to (-180, 180]: a
  loop whose phase at the crossover is positive (above the real axis) gets a *negative*
  phase margin (python-control's ``typem1`` case, ``2 s / (s + 1)``: -120 deg);
* a phase crossover is a frequency where ``L`` meets the negative real axis, ``omega = 0``
  included: a finite ``L(0) < 0`` is a phase crossover at ``omega = 0`` with gain margin
  ``1 / |L(0)|`` (python-control's ``example21``: 0.01, i.e. -40 dB, at ``omega = 0``);
* no gain crossover is reported at ``omega = 0``;
* a loop with a pole at ``omega = 0`` (``L(0)`` infinite) has no phase crossover there,
  whatever the direction in which ``|L|`` grows (python-control's ``type2``: infinite gain
  margin, where MATLAB reports 0).

Discrete-time loops are evaluated on the unit circle, ``L(exp(j omega dt))`` for
``0 <= omega <= pi / dt`` (:func:`loop_response`, ``margins_dense(..., dt=dt)``), with the
same conventions; python-control's ``test_stability_margins_discrete`` cases run against it.

The grid is where crossings are *located*. A crossing the grid cannot see (below its first
positive frequency, or above its last one) is looked for by evaluating ``L`` over
:data:`PROBE_DECADES` decades beyond each end and, above that, from the asymptotic slope of
``|L|``; when one is found, :class:`MarginGridWarning` says where it is, and the crossing is
*not* in the result (the margins stay those of the grid: extend the grid to include it).

References
----------
python-control, ``control/margins.py`` (``stability_margins``) and its test cases
``control/tests/margin_test.py``, run against this module by
tests/core/test_peer_python_control.py.
Y. Bavafi-Toosi, "A note on the gain and phase margin concepts", Journal of Control and
Systems Engineering 3(1), 2015, 51-59 (the ``example*`` loops of those tests).
"""
from __future__ import annotations

import warnings

import numpy as np

__all__ = ["MarginGridWarning", "phase_crossovers", "gain_crossovers", "margins_dense", "loop_response", "PROBE_DECADES",
           "PROBE_POINTS_PER_DECADE", "DC_ZERO_REL", "DC_REAL_REL", "ASYMPTOTE_SLOPE_MIN", "PROBE_RESOLUTION"]

#: decades beyond each end of the grid over which ``L`` is evaluated for crossings outside it
PROBE_DECADES = 3
#: logarithmically spaced probe points per decade (a crossing found there is refined by bisection)
PROBE_POINTS_PER_DECADE = 40
#: ``|L(0)|`` at or below this times the largest ``|L|`` on the grid is a zero of ``L`` at
#: ``omega = 0`` (the round-off of an exact zero): no phase crossover there, infinite gain
#: margin. Forbes 2012's rate loops (a zero at DC): |L(0)| = 2e-16 .. 3e-10 against a largest
#: |L| of 0.38 .. 960, a ratio <= 3.1e-13 over both input scalings
DC_ZERO_REL = 1e-10
#: ``|Im L(0)|`` at or below this times ``|L(0)|`` counts as real (``L(0)`` of a real system
#: is real; a modal sum rounds it to ~cond(V) eps)
DC_REAL_REL = 1e-6
#: the log-log slope of ``|L|`` at the probe's upper end (an integer for a rational loop past
#: its last pole or zero) counts as rising or falling only beyond this [-]; below it ``|L|`` is
#: taken to tend to a constant (a biproper loop)
ASYMPTOTE_SLOPE_MIN = 0.5
#: on the probes beyond the grid, ``|Im L| <= PROBE_RESOLUTION |L|`` and
#: ``|log |L|| <= PROBE_RESOLUTION`` are on the line to round-off (the modal sum's relative
#: accuracy is ~cond(V) eps <= 2e-8): such points decide no crossing (a biproper loop whose
#: ``|L|`` tends to 1, python-control's ``example23``, would otherwise cross at 1e7-1e8 rad/s)
PROBE_RESOLUTION = 1e-7

_BISECTIONS = 40  # halvings of a log-frequency interval: 40001 points on 6 decades -> ~1e-16 relative


class MarginGridWarning(UserWarning):
    """A gain or phase crossing of the loop lies outside the frequency grid given to
    :func:`margins_dense`: below its first positive frequency or above its last one. The
    margins returned are those of the grid; the message names the crossing (its frequency
    [rad/s] and margin, or the asymptote it is predicted from)."""


def _refine(fun, lo, hi, iters=_BISECTIONS):
    """A sign change of ``fun`` between ``lo`` and ``hi`` [rad/s], ``0 < lo < hi``, by
    bisection in log frequency."""
    flo = fun(lo)
    for _ in range(iters):
        mid = np.sqrt(lo * hi)
        fm = fun(mid)
        if np.sign(fm) == np.sign(flo):
            lo, flo = mid, fm
        else:
            hi = mid
    return np.sqrt(lo * hi)


def _log_abs(v):
    with np.errstate(divide="ignore"):  # |L| = 0 is -inf: below 1, a valid sign
        return np.log(np.abs(v))


def _crossing_points(f):
    """Indices ``k`` with a strict sign change of ``f`` between ``k`` and ``k + 1``, and the
    indices where ``f`` is exactly 0 (a crossing on a grid point, the two ends included)."""
    sg = np.sign(f)
    return np.nonzero(sg[:-1] * sg[1:] < 0)[0], np.nonzero(sg == 0)[0]


def _scan(L, w, v, res=0.0):
    """Every phase crossover (``L`` on the negative real axis) and gain crossover
    (``|L| = 1``) of ``L`` on the positive, increasing grid ``w`` with values ``v = L(w)``:
    two arrays [rad/s]. Points with ``|Im L| <= res |L|`` are left out of the phase scan and
    points with ``|log |L|| <= res`` out of the gain scan (``res = 0`` on the grid: every
    point counts; :data:`PROBE_RESOLUTION` on the probes, whose far ends can approach a line
    asymptotically to round-off)."""

    def one(x):
        return L(np.array([x]))[0]

    pc = []
    keep = np.abs(v.imag) > res * np.abs(v) if res > 0 else np.ones(v.shape, bool)
    wk, vk = w[keep], v[keep]
    between, on = _crossing_points(vk.imag)
    for k in between:
        if vk.real[k] < 0 or vk.real[k + 1] < 0:
            x = _refine(lambda y: one(y).imag, wk[k], wk[k + 1])
            if one(x).real < 0:
                pc.append(x)
    pc += [wk[k] for k in on if vk.real[k] < 0]
    m = _log_abs(v)
    keep = np.abs(m) > res if res > 0 else np.ones(m.shape, bool)
    wk, mk = w[keep], m[keep]
    between, on = _crossing_points(mk)
    gc = [_refine(lambda y: _log_abs(one(y)), wk[k], wk[k + 1]) for k in between] + [wk[k] for k in on]
    return np.sort(np.array(pc, dtype=float)), np.sort(np.array(gc, dtype=float))


def _positive_grid(omega):
    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or not np.all(np.isfinite(omega)) or np.any(omega < 0) or np.any(np.diff(omega) <= 0):
        raise ValueError("margins: omega must be a 1-D, finite, strictly increasing grid of frequencies >= 0 [rad/s]")
    w = omega[omega > 0]
    if w.size < 2:
        raise ValueError(f"margins: omega needs at least two positive frequencies, got {w.size}")
    return w


def phase_crossovers(L, omega) -> np.ndarray:
    """Frequencies [rad/s] on the grid where ``L(j omega)`` crosses the negative real axis.

    Parameters
    ----------
    L : callable
        ``L(omega)`` returns the complex loop response on an array of frequencies [rad/s].
    omega : array_like
        Strictly increasing grid [rad/s]; its points ``<= 0`` are ignored (a crossover at
        ``omega = 0`` is :func:`margins_dense`'s, from ``L(0)``).

    Returns
    -------
    ndarray
        Ascending crossover frequencies [rad/s]: each sign change of ``Im L`` between two
        grid points with ``Re L < 0`` at the bisected frequency, and each grid point (ends
        included) where ``Im L`` is exactly 0 and ``Re L < 0``.
    """
    w = _positive_grid(omega)
    return _scan(L, w, np.asarray(L(w)))[0]


def gain_crossovers(L, omega) -> np.ndarray:
    """Frequencies [rad/s] on the grid where ``|L(j omega)| = 1`` (sign changes of
    ``log |L|``, bisected, and grid points where it is exactly 0; ``L`` and ``omega`` as in
    :func:`phase_crossovers`)."""
    w = _positive_grid(omega)
    return _scan(L, w, np.asarray(L(w)))[1]


def _dc_value(L):
    """``L(0)``, or None when ``L`` has a pole there (an infinite or undefined value)."""
    try:
        with np.errstate(all="ignore"):
            v = complex(np.asarray(L(np.array([0.0])))[0])
    except (np.linalg.LinAlgError, ZeroDivisionError):
        return None
    return v if np.isfinite(v) else None


def _probe(L, w_end, direction, w_max=None):
    """``L`` at :data:`PROBE_POINTS_PER_DECADE` points per decade over :data:`PROBE_DECADES`
    decades beyond ``w_end`` (``direction`` +1 above, -1 below), ascending, ``w_end``
    included, never above ``w_max`` (a discrete loop's Nyquist frequency, which is then the
    last point); non-finite values dropped."""
    n = PROBE_DECADES * PROBE_POINTS_PER_DECADE
    k = np.arange(1, n + 1) if direction > 0 else np.arange(-n, 0)
    w = np.sort(np.append(w_end * 10.0 ** (k / PROBE_POINTS_PER_DECADE), w_end))
    if w_max is not None:
        w = np.unique(np.append(w[w < w_max], w_max))
    v = np.asarray(L(w))
    keep = np.isfinite(v)
    return w[keep], v[keep]


def _outside(L, w, v, dc, w_max=None):
    """Messages for the crossings of ``L`` outside the positive grid ``w`` (values ``v``);
    ``dc`` is ``L(0)`` (None: a pole; 0: a zero); ``w_max``: the Nyquist frequency of a
    discrete loop (nothing lies above it, and no asymptote is extrapolated)."""
    msgs = []

    def fmt(x):
        return f"{x:.6g}"

    with np.errstate(all="ignore"):
        for direction, end, side in ((-1, w[0], "below"), (1, w[-1], "above")):
            if direction > 0 and w_max is not None and end >= w_max:
                continue  # the grid reaches the Nyquist frequency: nothing above it
            wp, vp = _probe(L, end, direction, w_max if direction > 0 else None)
            pc, gc = _scan(L, wp, vp, PROBE_RESOLUTION)
            pc, gc = pc[pc != end], gc[gc != end]  # a crossing on the end point is the grid's
            for x in pc:
                gm = -20 * np.log10(abs(L(np.array([x]))[0]))
                msgs.append(f"phase crossover at {fmt(x)} rad/s (gain margin {gm:.4g} dB) {side} the grid's "
                            f"{'first positive' if side == 'below' else 'last'} frequency {fmt(end)} rad/s")
            for x in gc:
                pm = _pm_deg(L(np.array([x])))[0]
                msgs.append(f"gain crossover at {fmt(x)} rad/s (phase margin {pm:.4g} deg) {side} the grid's "
                            f"{'first positive' if side == 'below' else 'last'} frequency {fmt(end)} rad/s")
            m = _log_abs(vp)
            if side == "below":
                m0 = np.inf if dc is None else _log_abs(dc)  # |L(0)|: a pole is +inf, a zero -inf
                if np.sign(m0) * np.sign(m[0]) < 0:
                    msgs.append(f"gain crossover between 0 and {fmt(wp[0])} rad/s (|L| = "
                                f"{'inf' if dc is None else fmt(abs(dc))} at 0, {fmt(abs(vp[0]))} at "
                                f"{fmt(wp[0])} rad/s), below the grid's first positive frequency {fmt(end)} rad/s")
            elif m.size >= 2 and w_max is None:
                slope = (m[-1] - m[-2]) / np.log(wp[-1] / wp[-2])
                if abs(slope) >= ASYMPTOTE_SLOPE_MIN and np.sign(m[-1]) * np.sign(slope) < 0:
                    at = wp[-1] * np.exp(-m[-1] / slope)
                    msgs.append(f"gain crossover predicted near {fmt(at)} rad/s from the asymptote (|L| = "
                                f"{fmt(abs(vp[-1]))} at {fmt(wp[-1])} rad/s, log-log slope {slope:.3g}), above the "
                                f"grid's last frequency {fmt(end)} rad/s")
    return msgs


def _pm_deg(v):
    """``180 + arg v`` [deg] wrapped to (-180, 180]."""
    a = np.degrees(np.angle(v))  # (-180, 180]
    return np.where(a > 0, a - 180.0, a + 180.0)


def loop_response(sys):
    """``L(omega)`` of a SISO :class:`replicate.core.lti.System` for :func:`margins_dense`:
    ``G(j omega)`` in continuous time, ``G(exp(j omega dt))`` on the unit circle in discrete
    time (``dt`` its sampling period [s]); pass ``dt=sys.dt`` to :func:`margins_dense` then."""
    from replicate.core.lti import System, evalfr

    if not isinstance(sys, System):
        raise TypeError(f"loop_response needs a core.lti.System, got {type(sys).__name__}")
    if sys.n_inputs != 1 or sys.n_outputs != 1:
        raise ValueError(f"loop_response: margins are for SISO loops, got {sys.n_outputs} x {sys.n_inputs}")
    if sys.is_discrete and (sys.dt is True or not sys.dt > 0):
        raise ValueError("loop_response: a discrete loop needs its sampling period dt [s] for frequencies in rad/s")

    def L(omega):
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        pts = np.exp(1j * w * sys.dt) if sys.is_discrete else 1j * w
        with np.errstate(all="ignore"):
            try:
                return evalfr(sys.A, sys.B, sys.C, sys.D, pts)[:, 0, 0]
            except np.linalg.LinAlgError:  # a pole on the axis / circle at one of the points
                return np.array([evalfr(sys.A, sys.B, sys.C, sys.D, [p])[0, 0, 0] if _regular(sys, p) else np.inf
                                 for p in pts])
    return L


def _regular(sys, p) -> bool:
    return bool(np.linalg.cond(p * np.eye(sys.n_states) - sys.A) < 1e15) if sys.n_states else True


def margins_dense(L, omega, *, dt=None) -> dict:
    """Every phase and gain crossover with its margin (conventions in the module docstring).

    Parameters
    ----------
    L : callable
        ``L(omega)`` returns the complex loop response on an array of frequencies [rad/s]:
        ``L(j omega)`` of a continuous loop, ``L(exp(j omega dt))`` on the unit circle of a
        discrete one (:func:`loop_response` builds it from a :class:`replicate.core.lti.System`);
        it must accept any frequency >= 0 (``omega = 0`` and the probes beyond the grid's ends
        included; a pole at 0 may return inf or nan, or raise ``LinAlgError``).
    omega : array_like
        Strictly increasing grid [rad/s], >= 0, with at least two positive points; the
        crossings are located on it (bisection between grid points, exact on grid points).
        Discrete time: at most the Nyquist frequency ``pi / dt``.
    dt : float, optional
        Sampling period [s] of a discrete loop (None: continuous). The frequencies then end
        at ``pi / dt`` (the unit circle's upper half): the probe above the grid stops there,
        and no asymptote is extrapolated.

    Returns
    -------
    dict
        ``phase_crossovers`` [rad/s] (ascending; ``0.0`` first when ``L(0) < 0``),
        ``gain_margins_db`` (``-20 log10 |L|`` at each: positive = the gain may rise by that
        much, negative = it may fall), ``gain_crossovers`` [rad/s], ``phase_margins_deg``
        (``180 + arg L`` wrapped to (-180, 180]), the smallest-magnitude ``gm_db`` /
        ``pm_deg`` with their frequencies ``gm_freq`` / ``pm_freq`` [rad/s] (None when no
        crossing: an infinite margin) and ``outside_grid``: the messages of the
        :class:`MarginGridWarning` raised (an empty list when none).

    Warns
    -----
    MarginGridWarning
        Once per crossing found outside the grid (module docstring).
    """
    w = _positive_grid(omega)
    w_max = None
    if dt is not None:
        if not (np.isfinite(dt) and dt > 0):
            raise ValueError(f"margins: dt must be a positive sampling period [s], got {dt!r}")
        w_max = np.pi / dt
        if w[-1] > w_max * (1 + 1e-12):
            raise ValueError(f"margins: omega reaches {w[-1]:.6g} rad/s, above the Nyquist frequency pi/dt = "
                             f"{w_max:.6g} rad/s of the discrete loop")
    v = np.asarray(L(w))
    wpc, wgc = _scan(L, w, v)
    gms = -20 * np.log10(np.abs(L(wpc))) if wpc.size else np.array([])
    pms = _pm_deg(L(wgc)) if wgc.size else np.array([])
    dc = _dc_value(L)
    if dc is not None and abs(dc) <= DC_ZERO_REL * np.max(np.abs(v)):
        dc = 0.0
    if dc is not None and dc.real < 0 and abs(dc.imag) <= DC_REAL_REL * abs(dc):
        wpc = np.insert(wpc, 0, 0.0)
        gms = np.insert(gms, 0, -20 * np.log10(abs(dc)))
    msgs = _outside(L, w, v, dc, w_max)
    for msg in msgs:
        warnings.warn(f"margins_dense: {msg} (not in the result: extend the grid)", MarginGridWarning, stacklevel=2)
    out = {"phase_crossovers": wpc.tolist(), "gain_margins_db": gms.tolist(),
           "gain_crossovers": wgc.tolist(), "phase_margins_deg": pms.tolist(),
           "gm_db": None, "gm_freq": None, "pm_deg": None, "pm_freq": None, "outside_grid": msgs}
    if wpc.size:
        k = int(np.argmin(np.abs(gms)))
        out["gm_db"], out["gm_freq"] = float(gms[k]), float(wpc[k])
    if wgc.size:
        k = int(np.argmin(np.abs(pms)))
        out["pm_deg"], out["pm_freq"] = float(pms[k]), float(wgc[k])
    return out
