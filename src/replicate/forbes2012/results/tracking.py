"""Result ``tracking``: the +/- pi/4 quintic slews of Sec. V-D of Forbes 2012 (Figs. 7-8,
Table I) under the hybrid and the H2 controller, simulated on three plants:

* ``ideal``: the calibrated model with exact mu-tip rate (g1*),
* ``filtered``: the rate from the derivative filter f(s) of eq. (6) (g1),
* ``testbed``: g1 plus the effects the paper names: 1 kHz sampling (zero-order hold),
  encoder quantization of theta, white strain-gauge noise on the tip deflection (seeded),
  residual gearbox Coulomb friction. Table I is compared with this one.

Control: ``tau = l u`` (``l``: the input lever of parameters.yaml), ``u = u_ff - K_p (rho_mu - rho_d) - g2 (y1 - rho_d')`` with the
rigid feedforward ``u_ff = (M_thth rho_d'' + b_h rho_d') / (J_theta l)`` (the
trajectory is ``rho_d = J_theta theta_d``); ``y1`` is the (filtered) mu-tip rate.
"""
from __future__ import annotations

import numpy as np

from replicate.core.lti import System
from replicate.runtime.result import Result, Series
from replicate.core.trajectories import quintic
from replicate.forbes2012 import design as D
from replicate.forbes2012.hybrid_design import design_hybrid
from replicate.forbes2012.model import fe_matrices, filter_ss, plant
from replicate.forbes2012.params import load

__all__ = ["compute", "reference", "simulate", "zoh"]

DIVERGED = 10.0  # |e| [m] beyond which a run is declared diverged and stopped


def reference(P, t):
    """rho_d, rho_d', rho_d'' [m, m/s, m/s^2] and theta_d [rad]: -pi/4 -> pi/4 -> -pi/4."""
    tr, L = P.trajectory, P.link.length
    T = tr.t_f + tr.dwell
    amp = tr.theta_b - tr.theta_a
    p1, v1, a1 = quintic(t, tr.t_f, amp)
    p2, v2, a2 = quintic(t - T, tr.t_f, -amp)
    th = tr.theta_a + p1 + np.where(t >= T, p2, 0.0)
    v = v1 + np.where(t >= T, v2, 0.0)
    a = a1 + np.where(t >= T, a2, 0.0)
    return L * th, L * v, L * a, th


def zoh(sys: System, dt: float):
    """Exact zero-order-hold discretization (Ad, Bd) by the matrix exponential."""
    from scipy.linalg import expm

    n, m = sys.A.shape[0], sys.B.shape[1]
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = sys.A, sys.B
    E = expm(M * dt)
    return E[:n, :n], E[:n, n:]


def simulate(P, ctrl: System, kind: str, rng=None, general: bool = False):
    """One run; returns (t, channels dict, diverged flag).

    ``kind`` is ``"ideal"``, ``"filtered"`` or ``"testbed"``. The first two are linear and are
    stepped as one discrete closed-loop matrix (``general=False``); the test bed (and any
    run with ``general=True``) goes sample by sample through the nonlinear loop."""
    tb, lp, c = P.testbed, P.loop, P.calibrated
    dt = tb.sample_time
    T_end = 2 * (P.trajectory.t_f + P.trajectory.dwell)
    t = np.arange(0.0, T_end + 0.5 * dt, dt)
    beam = P.beam()
    pl = plant(beam, lp.mu, 0.0, c.modal_damping, lp.n_modes, c.hub_damping, lp.input_lever)  # Kp in the loop
    out = pl["out"]
    A, B = zoh(pl["gp"], dt)
    F = filter_ss(lp.omega_f, lp.zeta_f)
    Af, Bf = zoh(F, dt)
    Ac, Bc = zoh(ctrl, dt)
    M, _, Jt, _ = fe_matrices(beam)
    rho_d, rhod_d, rhodd_d, th_d = reference(P, t)
    u_ff = (M[0, 0] * rhodd_d + c.hub_damping * rhod_d) / Jt / lp.input_lever  # rigid tau_ff / lever
    n = A.shape[0]
    x = np.zeros(n)
    # start at rest at theta_a: shift the rigid modal coordinate (mass-normalized theta_0)
    x[0] = P.trajectory.theta_a / out["theta"][0]
    rho_mu0 = out["rho_mu"] @ x
    xf = np.zeros(2)
    xf[0] = rho_mu0 / lp.omega_f**2  # filter at rest on the constant input rho_mu(0)
    xc = np.zeros(ctrl.A.shape[0])
    q = 2 * np.pi / tb.encoder_counts
    N = t.size
    rec = {k: np.full(N, np.nan) for k in ("rho", "rho_dot", "rho_d", "rho_d_dot", "e", "e_dot", "u", "theta",
                                           "y1")}
    if kind in ("ideal", "filtered") and not general:
        return _simulate_linear(P, ctrl, kind, t, x, xf, xc, A, B, Af, Bf, Ac, Bc, F, out, u_ff, rho_d, rhod_d)
    diverged = False
    k_end = N
    for k in range(N):
        theta, rho, rho_mu = out["theta"] @ x, out["rho"] @ x, out["rho_mu"] @ x
        if kind == "testbed":
            th_m = np.round(theta / q) * q
            w_m = (rho - Jt * theta) + tb.strain_noise * rng.standard_normal()
            rho_mu_m = Jt * th_m + lp.mu * w_m
        else:
            rho_mu_m = rho_mu
        if kind == "ideal":
            y1 = out["rho_mu_dot"] @ x
        else:
            y1 = float((F.C @ xf)[0])
        e_mu, edot_mu = rho_mu_m - rho_d[k], y1 - rhod_d[k]
        u = u_ff[k] - lp.Kp * e_mu - float((ctrl.C @ xc)[0])
        u_fric = 0.0
        if kind == "testbed" and tb.coulomb_friction > 0:
            u_fric = -tb.coulomb_friction * np.tanh(float(out["theta_dot"] @ x) / 1e-3) / lp.input_lever
        rec["rho"][k], rec["rho_dot"][k] = rho, out["rho_dot"] @ x
        rec["theta"][k], rec["u"][k], rec["y1"][k] = theta, u, y1
        ek = rho - rho_d[k]
        if not np.isfinite(ek) or abs(ek) > DIVERGED:
            diverged, k_end = True, k
            break
        # advance: controller on the rate error, filter on the measured mu-tip position
        xc = Ac @ xc + Bc[:, 0] * edot_mu
        xf = Af @ xf + Bf[:, 0] * rho_mu_m
        x = A @ x + B[:, 0] * (u + u_fric)
    sl = slice(0, k_end)
    rec["rho_d"], rec["rho_d_dot"] = rho_d, rhod_d
    rec = {k: v[sl] for k, v in rec.items()}
    rec["e"] = rec["rho"] - rec["rho_d"]
    rec["e_dot"] = rec["rho_dot"] - rec["rho_d_dot"]
    return t[sl], rec, diverged


def _simulate_linear(P, ctrl, kind, t, x, xf, xc, A, B, Af, Bf, Ac, Bc, F, out, u_ff, rho_d, rhod_d):
    """The same loop as :func:`simulate` for the linear plants, as ``z+ = Phi z + Gamma r``."""
    Kp = P.loop.Kp
    n, nf, m = x.size, xf.size, xc.size
    cmu = out["rho_mu"]
    y1row = (np.concatenate([out["rho_mu_dot"], np.zeros(nf + m)]) if kind == "ideal"
             else np.concatenate([np.zeros(n), F.C[0], np.zeros(m)]))
    urow = np.concatenate([-Kp * cmu, np.zeros(nf), -ctrl.C[0]])
    b, bf, bc = B[:, 0], Bf[:, 0], Bc[:, 0]
    Phi = np.zeros((n + nf + m, n + nf + m))
    Phi[:n] = np.outer(b, urow)
    Phi[:n, :n] += A
    Phi[n:n + nf, :n] = np.outer(bf, cmu)
    Phi[n:n + nf, n:n + nf] = Af
    Phi[n + nf:] = np.outer(bc, y1row)
    Phi[n + nf:, n + nf:] += Ac
    r0 = u_ff + Kp * rho_d  # enters through b
    N = t.size
    Z = np.empty((N, n + nf + m))
    z = np.concatenate([x, xf, xc])
    gx = np.zeros(n + nf + m)
    gc = np.zeros(n + nf + m)
    gx[:n], gc[n + nf:] = b, bc
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(N):
            Z[k] = z
            z = Phi @ z + gx * r0[k] - gc * rhod_d[k]
        X = Z[:, :n]
        rec = {"rho": X @ out["rho"], "rho_dot": X @ out["rho_dot"], "theta": X @ out["theta"],
               "u": Z @ urow + r0, "y1": Z @ y1row, "rho_d": rho_d, "rho_d_dot": rhod_d}
        e = rec["rho"] - rho_d
        bad = np.nonzero(~np.isfinite(e) | (np.abs(e) > DIVERGED))[0]
    k_end = int(bad[0]) if bad.size else N
    rec = {k: v[:k_end] for k, v in rec.items()}
    rec["e"] = rec["rho"] - rec["rho_d"]
    rec["e_dot"] = rec["rho_dot"] - rec["rho_d_dot"]
    return t[:k_end], rec, bool(bad.size)


def _rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


BY_SCALING = tuple(f"rms_{q}_{c}{s}" for s in ("", "_ideal", "_filtered") for c in ("hybrid", "h2") for q in ("e", "edot")) + \
    tuple(f"rms_{q}_ratio_h2_hybrid{s}" for s in ("", "_ideal", "_filtered") for q in ("e", "edot"))


def rms_values(P) -> dict:
    """The RMS errors and H2/hybrid ratios of ``BY_SCALING`` for parameters ``P`` (one input
    scaling), controllers redesigned for it, no logs."""
    pl = D.plants(P)
    syn = design_hybrid(P, pl)
    g2s, des = syn.g2star, syn.design
    ctrls = {"hybrid": D.controller_ss(g2s, des.C), "h2": g2s}
    v = {}
    for kind in ("ideal", "filtered", "testbed"):
        suffix = "" if kind == "testbed" else f"_{kind}"
        for name, ctrl in ctrls.items():
            _, rec, div = simulate(P, ctrl, kind, np.random.default_rng(P.testbed.seed))
            v[f"rms_e_{name}{suffix}"] = None if div else _rms(rec["e"])
            v[f"rms_edot_{name}{suffix}"] = None if div else _rms(rec["e_dot"])
        for q in ("e", "edot"):
            a, b = v[f"rms_{q}_h2{suffix}"], v[f"rms_{q}_hybrid{suffix}"]
            v[f"rms_{q}_ratio_h2_hybrid{suffix}"] = None if a is None or b is None else a / b
    return {k: v[k] for k in BY_SCALING}


def compute(options, data_dir) -> Result:
    """The +/- pi/4 quintic slews of Sec. V-D (Figs. 7-8, Table I) under the hybrid
    and the H2 controller on the ideal, filtered and testbed plants (module docstring).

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
        rms tip error [m] and rate error [m/s] per controller and plant (null: diverged),
        their ratios, the testbed sensitivity; logs ``<plant>_<controller>``.
    """
    P = load(data_dir)
    pl = D.plants(P)
    syn = design_hybrid(P, pl)
    g2s, des = syn.g2star, syn.design
    ctrls = {"hybrid": D.controller_ss(g2s, des.C), "h2": g2s}
    values, series = {}, []
    units_f = {"rho": "m", "rho_dot": "m/s", "rho_d": "m", "rho_d_dot": "m/s", "e": "m", "e_dot": "m/s",
               "u": "N", "theta": "rad", "y1": "m/s"}
    for kind in ("ideal", "filtered", "testbed"):
        for name, ctrl in ctrls.items():
            rng = np.random.default_rng(P.testbed.seed)
            t, rec, div = simulate(P, ctrl, kind, rng)
            suffix = "" if kind == "testbed" else f"_{kind}"
            values[f"rms_e_{name}{suffix}"] = None if div else _rms(rec["e"])
            values[f"rms_edot_{name}{suffix}"] = None if div else _rms(rec["e_dot"])
            values[f"diverged_{name}{suffix}"] = div
            values[f"t_end_{name}{suffix}"] = float(t[-1]) if t.size else 0.0
            chans = {"/tip": {k: rec[k] for k in ("rho", "rho_dot", "rho_d", "rho_d_dot")},
                     "/error": {"e": rec["e"], "e_dot": rec["e_dot"]},
                     "/control": {"u": rec["u"], "y1": rec["y1"], "theta": rec["theta"]}}
            series.append(Series(f"{kind}_{name}", t, chans, units=units_f,
                                 solver={"method": "exact ZOH discretization, fixed step", "dt": P.testbed.sample_time,
                                         "plant": kind, "controller": name, "seed": P.testbed.seed}))
    # sensitivity of the hybrid test-bed RMS to the chosen (unprinted) test-bed effects
    from dataclasses import replace

    sens = []
    for fn, ff in ((0.0, 0.0), (4.0, 1.0), (1.0, 4.0)):
        Ps = replace(P, testbed=replace(P.testbed, strain_noise=fn * P.testbed.strain_noise,
                                        coulomb_friction=ff * P.testbed.coulomb_friction))
        _, rec, div = simulate(Ps, ctrls["hybrid"], "testbed", np.random.default_rng(P.testbed.seed))
        sens.append([fn * P.testbed.strain_noise, ff * P.testbed.coulomb_friction,
                     None if div else _rms(rec["e"]), None if div else _rms(rec["e_dot"])])
    values["testbed_sensitivity_hybrid"] = sens
    # continuous-time closed-loop stability of the ideal and filtered loops (u = -g2 y)
    for kind, pm in (("ideal", pl.g1star), ("filtered", pl.g1)):
        for name, ctrl in ctrls.items():
            values[f"max_pole_real_{name}_{kind}"] = float(np.max(D.closed_loop_poles(pm, ctrl).real))
    for suffix in ("", "_ideal", "_filtered"):
        a, b = values[f"rms_e_h2{suffix}"], values[f"rms_e_hybrid{suffix}"]
        values[f"rms_e_ratio_h2_hybrid{suffix}"] = None if a is None or b is None else a / b
        a, b = values[f"rms_edot_h2{suffix}"], values[f"rms_edot_hybrid{suffix}"]
        values[f"rms_edot_ratio_h2_hybrid{suffix}"] = None if a is None or b is None else a / b
    # every tracking number under both input scalings (errata E5: a hypothesis)
    other = rms_values(P.for_scaling(P.scaling.other))
    for k in BY_SCALING:
        values[f"{k}_by_scaling"] = {P.scaling.primary: values[k], P.scaling.other: other[k]}
    tr = P.trajectory
    values.update({"theta_a": tr.theta_a, "theta_b": tr.theta_b, "t_f": tr.t_f, "dwell": tr.dwell})
    units = {k: ("m (null: diverged)" if k.startswith("rms_e_") and "ratio" not in k else
                 "m/s (null: diverged)" if k.startswith("rms_edot_") and "ratio" not in k else
                 "- (null: a run diverged)" if "ratio" in k else "bool" if k.startswith("diverged") else "rad" if k.startswith("theta") else
                 "1/s (largest real part of the continuous closed-loop poles)" if k.startswith("max_pole") else "s")
             for k in values}
    for k in BY_SCALING:
        units[f"{k}_by_scaling"] = "{scaling: value} (tau: u = tau; tau_over_J_theta: u = tau / J_theta); " + units[k]
    units["testbed_sensitivity_hybrid"] = "rows [strain noise m, Coulomb friction N m, rms e m, rms e' m/s] (hybrid)"
    return Result(values=values, units=units, series=tuple(series),
                  provenance={"solver": des.solver, "divergence_threshold_m": DIVERGED})
