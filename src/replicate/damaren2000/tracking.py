"""Sampled-data tracking of the periodic quintic (Damaren 2000, Sec. 5, Figs. 4-6).

The DSP loop of Sec. 5: every Ts the encoders (4000 x 4 counts/rev) are read, rho_mu is
formed, its rate is the simple difference, and the torque f is held (ZOH) until the next
sample. Between samples the linear plant (eq. 40, with the friction and modal damping of
``parameters.yaml``) is propagated exactly by its matrix exponential, so the only
approximations are the ones the experiment had: sampling, quantization, differencing.

Control laws (``law``):

- ``pd``: f = -Kd s_mu, s_mu = rho~'_mu + Lambda rho~_mu, rho~_mu = rho_mu - rho_d (Sec. 5,
  which prints rho_mu' for rho~'_mu: ``s_rate='output'``, errata.yaml sec5_s_mu_rate)
- ``ff``: f = M_t rho_d'' - Kd s_mu (eq. 30 with Y_mu^T H_sp -> Kd, as in Sec. 5)
- ``adaptive``: f = W(v_r') a_hat - Kd s_mu, a_hat' = -Gamma W s_mu, W = v_r' (eq. 41 with
  the sign of eqs. 37 and 39; eq. 41 prints +Gamma, see errata.yaml), v_r = rho_d' -
  Lambda rho~_mu (eq. 31)
- ``adaptive2``: W = [v_r', v_r], a_hat = [M_t_hat, D_t_hat] (Sec. 5, after eq. 41)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replicate.runtime.result import Series
from replicate.core.trajectories import periodic_quintic
from replicate.damaren2000 import model
from replicate.damaren2000.params import Apparatus, ControlLaw, Params, Trajectory

__all__ = ["simulate", "Run", "LAWS", "steady_peak", "time_constant", "time_constant_fit",
           "time_constant_quasistatic", "series", "setup", "Setup"]

LAWS = ("pd", "ff", "adaptive", "adaptive2")


@dataclass(frozen=True)
class Run:
    t: np.ndarray
    theta: np.ndarray  # (N, 3) true disk angles [rad]
    rho_d: np.ndarray
    rho_mu: np.ndarray  # measured (quantized) mu-output [rad]
    f: np.ndarray  # torque [N m]
    a_hat: np.ndarray  # (N, n_par) estimates

    @property
    def tip_error(self):
        """theta3 - rho_d [rad] (Figs. 4, 6)."""
        return self.theta[:, 2] - self.rho_d

    @property
    def rho_mu_error(self):
        """rho~_mu = rho_mu - rho_d [rad] (Fig. 6)."""
        return self.rho_mu - self.rho_d


def simulate(a: Apparatus, c: ControlLaw, traj: Trajectory, mu: float, law: str, periods: int,
             *, gamma_sign: float = -1.0, Gamma_D: float | None = None, a_hat0=None,
             quantize: bool = True, s_rate: str = "error") -> Run:
    """Simulate ``periods`` periods (2T each) of the sampled loop.

    Parameters
    ----------
    a, c, traj : apparatus, controller and trajectory parameters
    mu : float
        mu of the output rho_mu [-].
    law : {"pd", "ff", "adaptive", "adaptive2"}
    gamma_sign : float
        -1 is eqs. (37)/(39); +1 is eq. (41) as printed (an erratum; diverges).
    Gamma_D : float
        Adaptation gain of D_t_hat for ``adaptive2`` [kg m^2] (parameters.yaml choices.Gamma_D;
        default: the number of Gamma).
    s_rate : {"error", "output"}
        Rate in the filtered error s_mu: "error" is s_mu = rho~_mu' + Lambda rho~_mu (eq. 39);
        "output" is Sec. 5 as printed, s_mu = rho_mu' + Lambda rho~_mu (an erratum for
        tracking; the two agree when rho_d = 0).
    """
    if law not in LAWS:
        raise ValueError(f"unknown law {law!r} (known: {', '.join(LAWS)})")
    if not 0.0 <= mu <= 1.0:
        raise ValueError(f"mu must lie in [0, 1], got {mu}")
    if s_rate not in ("error", "output"):
        raise ValueError(f"s_rate must be 'error' or 'output', got {s_rate!r}")
    Ts = c.Ts
    N = int(round(periods * 2 * traj.T / Ts))
    t = np.arange(N) * Ts
    rd, rd1, rd2 = periodic_quintic(t, traj.T, traj.amplitude)
    rd_l, rd1_l, rd2_l = rd.tolist(), rd1.tolist(), rd2.tolist()
    Ad, Bd, _ = model.discretize(a, mu, Ts, damped=True, friction=True)
    b = Bd[:, 0]
    q = 2 * np.pi / c.encoder_counts
    n_par = 2 if law == "adaptive2" else 1
    Gam = [c.Gamma, c.Gamma if Gamma_D is None else Gamma_D][:n_par]
    ah = [0.0] * n_par if a_hat0 is None else [float(v) for v in np.ravel(a_hat0)][:n_par]
    Kd, Lam, Mt, gs = c.Kd, c.Lambda, a.M_t, gamma_sign * Ts
    x = np.zeros(6)
    X = np.full((N, 6), np.nan)
    rho = np.full(N, np.nan)
    f_log = np.full(N, np.nan)
    ah_log = np.full((N, n_par), np.nan)
    prev = None
    for k in range(N):
        x0, x1, x2 = x[0], x[1], x[2]
        th1, th3 = float(x0), float(x0 + x1 + x2)
        if quantize:
            th1, th3 = round(th1 / q) * q, round(th3 / q) * q
        r = mu * th3 + (1 - mu) * th1
        r_dot = 0.0 if prev is None else (r - prev) / Ts
        prev = r
        e = r - rd_l[k]
        e_dot = r_dot - rd1_l[k]
        s = (e_dot if s_rate == "error" else r_dot) + Lam * e
        if law == "pd":
            f = -Kd * s
        elif law == "ff":
            f = Mt * rd2_l[k] - Kd * s
        else:
            W = (rd2_l[k] - Lam * e_dot, rd1_l[k] - Lam * e)[:n_par]
            f = sum(w * h for w, h in zip(W, ah)) - Kd * s
        X[k], rho[k], f_log[k], ah_log[k] = x, r, f, ah
        if n_par and law in ("adaptive", "adaptive2"):
            ah = [h + gs * g * w * s for h, g, w in zip(ah, Gam, W)]
        x = Ad @ x + b * f
        if not np.max(np.abs(x)) <= 1e6:
            break
    theta = X[:, :3] @ np.array([[1.0, 0, 0], [1, 1, 0], [1, 1, 1]]).T
    return Run(t, theta, rd, rho, f_log, ah_log)


def steady_peak(run: Run, signal: np.ndarray, period: float, last: bool = False) -> float:
    """Peak |signal| after the first period (``last``: over the last period only) [rad]."""
    mask = run.t >= (run.t[-1] - period if last else period)
    v = np.abs(signal[mask])
    return float(np.max(v)) if np.all(np.isfinite(v)) else None


def time_constant(t: np.ndarray, y: np.ndarray, period: float):
    """Adaptation time constant [s]: first time y reaches (1 - 1/e) of its final value (mean
    over the last period), starting from y(0) = 0 (Sec. 5: 'average time constant')."""
    final = float(np.mean(y[t >= t[-1] - period]))
    hit = np.nonzero(y >= (1 - np.exp(-1)) * final)[0]
    return float(t[hit[0]]) if hit.size else None, final


def time_constant_fit(t: np.ndarray, y: np.ndarray, period: float) -> float:
    """Time constant [s] of the least-squares fit y ~ y_f (1 - exp(-t / tau)) over the first
    two periods, with y_f the mean over the last period (an 'average' time constant)."""
    from scipy.optimize import minimize_scalar

    final = float(np.mean(y[t >= t[-1] - period]))
    m = t <= 2 * period
    res = minimize_scalar(lambda tau: float(np.sum((y[m] - final * (1 - np.exp(-t[m] / tau))) ** 2)),
                          bounds=(1e-3, 10 * period), method="bounded", options={"xatol": 1e-6})
    return float(res.x)


def time_constant_quasistatic(Kd: float, Gamma: float, traj: Trajectory) -> float:
    """tau = Kd / (Gamma <rho_d''^2>) [s]: with the rigid error quasi-static,
    Kd s ~ (a_hat - M_t) rho_d'' so a_hat' ~ -(Gamma/Kd) rho_d''^2 (a_hat - M_t);
    <(60 x - 180 x^2 + 120 x^3)^2> = 120/7 over a quintic."""
    mean_acc2 = (traj.amplitude / traj.T**2) ** 2 * 120.0 / 7.0
    return Kd / (Gamma * mean_acc2)


@dataclass(frozen=True)
class Setup:
    """What every tracking result (Figs. 4-6) starts from; returned by :func:`setup`.

    Attributes
    ----------
    params : Params
        Everything ``parameters.yaml`` holds (controller, trajectory, Table 2 rows, ...).
    apparatus : Apparatus
        The simulated apparatus: Table 1 (or one Table 2 row with the Table 1 friction b1,
        b3) with the modal damping zeta [-] calibrated on Table 2.
    periods : int
        Trajectory periods to simulate (option ``periods``) [-], at least 2.
    period : float
        The trajectory period 2T [s].
    """

    params: Params
    apparatus: Apparatus
    periods: int
    period: float


def setup(options, data_dir, needs, row: int | None = None) -> Setup:
    """The :class:`Setup` of a tracking result.

    Parameters
    ----------
    options : dict
        The result's options: ``periods`` (default 5, at least 2).
    data_dir : path
        ``data/damaren2000``.
    needs : dict
        Summary values of the results it reads: ``needs['table2']['zeta_calibrated']`` [-].
    row : int, optional
        Table 2 row to simulate instead of Table 1 (with the Table 1 friction).

    Returns
    -------
    Setup
        Parameters, apparatus, number of periods and the period 2T [s].

    Raises
    ------
    ParameterError
        If ``periods`` is below 2.
    """
    from dataclasses import replace

    from replicate.damaren2000.params import load
    from replicate.params import ParameterError

    periods = int(options.get("periods", 5))
    if periods < 2:  # the steady-state figures are taken after the first period (steady_peak)
        raise ParameterError(f"option periods = {periods}: the tracking results measure after the first period, "
                             "so they need at least 2")
    P = load(data_dir)
    zeta = needs["table2"]["zeta_calibrated"]
    base = P.apparatus if row is None else replace(P.table2[row], b1=P.apparatus.b1, b3=P.apparatus.b3)
    return Setup(params=P, apparatus=replace(base, zeta=zeta), periods=periods, period=2 * P.trajectory.T)


def series(name: str, run: Run, law: str, mu: float, Ts: float) -> Series:
    ch = {
        "/trajectory": {"rho_d": run.rho_d},
        "/plant": {"theta1": run.theta[:, 0], "theta2": run.theta[:, 1], "theta3": run.theta[:, 2]},
        "/measured": {"rho_mu": run.rho_mu},
        "/errors": {"tip_error": run.tip_error, "rho_mu_error": run.rho_mu_error},
        "/control": {"f": run.f},
    }
    units = {"rho_d": "rad", "theta1": "rad", "theta2": "rad", "theta3": "rad", "rho_mu": "rad",
             "tip_error": "rad", "rho_mu_error": "rad", "f": "N m"}
    if law.startswith("adaptive"):
        ch["/estimates"] = {"M_t_hat": run.a_hat[:, 0]}
        units["M_t_hat"] = "kg m^2"
        if run.a_hat.shape[1] > 1:
            ch["/estimates"]["D_t_hat"] = run.a_hat[:, 1]
            units["D_t_hat"] = "N m s/rad"
    return Series(name, run.t, ch, units, solver={
        "method": "exact ZOH discretization (matrix exponential) between samples", "Ts": Ts,
        "law": law, "mu": mu, "rate": "simple differencing", "quantization": "encoder counts"})
