"""Fig. 5 of Damaren 2000: the estimate a_hat(t) / M_t with W = v_r' (eq. 41) and with
the two-parameter regressor W = [v_r', v_r]."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "fig5" / "summary.json")["values"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for name, label in (("adaptive", r"$W = \dot v_r$"), ("adaptive2", r"$W = [\dot v_r, v_r]$")):
        e = read_log(results / "fig5" / f"{name}.mcap", metadata=False).channels["/estimates"]
        ax.plot(e["log_time"] * 1e-9, e["M_t_hat"] / s["M_t"], label=label)
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="true $M_t$")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(r"$\hat M_t / M_t$")
    ax.set_title(f"Parameter estimates; time constant {s['adaptation_time_constant']:.2f} s "
                 f"(fit {s['adaptation_time_constant_fit']:.2f} s; paper 0.63 s)")
    b = s["friction_sensitivity"]["chosen"]["b"]
    ax.legend(loc="lower right", title=f"friction b1 = b3 = {b:.1e} N m s/rad", title_fontsize=7)
    save(fig, png, pdf)
