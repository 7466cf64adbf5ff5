"""Mode shapes of the torsional apparatus and the rigid step of the mu* loop, both of the
undamped model (no modal damping, no friction), as the titles say."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "model" / "summary.json")["values"]
    log = read_log(results / "model" / "rigid_step.mcap", metadata=False)
    Q = np.array(s["mode_shapes"])
    # disk angles theta = T q
    T = np.array([[1, 0, 0], [1, 1, 0], [1, 1, 1]], dtype=float)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(8, 3))
    for k in range(Q.shape[1]):
        th = T @ Q[:, k]
        ax1.plot([1, 2, 3], th / np.max(np.abs(th)), "o-",
                 label=f"mode {k + 1}: {s['natural_frequencies_hz'][k]:.1f} Hz")
    ax1.set_xticks([1, 2, 3], ["disk 1", "disk 2", "disk 3"])
    ax1.set_ylabel("normalized angle")
    ax1.legend()
    ax1.set_title("Flexible modes (eq. 40, Table 1), undamped", fontsize=9)
    t = log.channels["/outputs"]["log_time"] * 1e-9
    for k in ("rho_mu", "rho_nc", "rho_co"):
        ax2.plot(t, log.channels["/outputs"][k], label=k)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("angle [rad]")
    ax2.set_title(f"PD step at mu = mu* = {s['mu_star']:.3f}, undamped, no friction", fontsize=9)
    ax2.legend()
    save(fig, png, pdf)
