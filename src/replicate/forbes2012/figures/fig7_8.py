"""Figs. 7-8 of Forbes 2012: tip position and rate, and their errors, for the hybrid and
H2 controllers on the simulated test bed, where the H2 run diverges (a vertical line marks
where it is stopped), and with the ideal rate (plant g1*, no derivative filter, no sensor
noise), where both are stable: another experiment than the paper's, labelled so. Both are
illustrations (published.yaml Table I rows), not the paper's measurements."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    v = read_summary(results / "tracking" / "summary.json")["values"]
    fig, axs = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for run, style in (("testbed_hybrid", "-"), ("testbed_h2", "-"), ("ideal_hybrid", "--"), ("ideal_h2", "--")):
        log = read_log(results / "tracking" / f"{run}.mcap", metadata=False)
        tip, err = log.channels.get("/tip"), log.channels.get("/error")
        if tip is None:
            continue
        t = tip["log_time"] * 1e-9
        name = run.split("_", 1)[1]
        kind = run.split("_", 1)[0]
        div = v[f"diverged_{name}" + ("" if kind == "testbed" else f"_{kind}")]
        label = (f"test bed {name} (diverged, stopped at {t[-1]:.2f} s)" if div else f"test bed {name}") \
            if kind == "testbed" else f"ideal rate {name} (g1*: not the paper's experiment)"
        axs[0, 0].plot(t, tip["rho"], style, label=label)
        if div:
            for a in axs.flat:
                a.axvline(t[-1], color="r", lw=0.8, ls=":")
            axs[1, 1].annotate(f"{name} diverges ({t[-1]:.2f} s)", (t[-1], 0.08), fontsize=7, color="r",
                               xytext=(3, 0), textcoords="offset points")
        axs[1, 0].plot(t, tip["rho_dot"], style, label=run)
        axs[0, 1].plot(err["log_time"] * 1e-9, err["e"], style, label=run)
        axs[1, 1].plot(err["log_time"] * 1e-9, err["e_dot"], style, label=run)
        if run == "ideal_hybrid":
            axs[0, 0].plot(t, tip["rho_d"], "k:", lw=0.8, label="rho_d")
            axs[1, 0].plot(t, tip["rho_d_dot"], "k:", lw=0.8, label="rho_d'")
    axs[0, 0].set_ylabel("rho [m]")
    axs[1, 0].set_ylabel("rho' [m/s]")
    axs[0, 1].set_ylabel("e [m]")
    axs[1, 1].set_ylabel("e' [m/s]")
    for a in axs[1]:
        a.set_xlabel("time [s]")
    axs[0, 0].set_ylim(-0.25, 0.25)
    axs[1, 0].set_ylim(-0.4, 0.4)
    axs[0, 1].set_ylim(-0.02, 0.02)
    axs[1, 1].set_ylim(-0.1, 0.1)
    axs[0, 0].legend(fontsize=7)
    div = "diverged" if v["diverged_h2"] else "stable"
    axs[0, 1].set_title(f"simulated test bed: hybrid e_rms {v['rms_e_hybrid']:.2e} m; H2 {div}", fontsize=8)
    axs[1, 1].set_title("dashed: ideal rate (another experiment)", fontsize=8)
    save(fig, png, pdf)
