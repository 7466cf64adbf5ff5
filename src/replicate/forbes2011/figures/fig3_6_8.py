"""Tip position and rate from [rho(0), rho'(0)] = [pi/4, 1] (Figs. 3, 6, 8 of Forbes &
Damaren 2011), one column per design, nominal and tip mass x1.5."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log, topic_name

__all__ = ["plot"]

RUNS = (("table2/responses_optimized.mcap", ("n1_", "n3_", "n5_"), "Ritz n = 1, 3, 5"),
        ("third_order/responses.mcap", ("",), "third order (Sec. 5.1)"),
        ("full_order/responses.mcap", ("",), "full order (Sec. 5.3)"),
        ("h2_optimal/responses.mcap", ("",), "unconstrained H2"))


def plot(results, png, pdf):
    plt = pyplot()
    fig, axes = plt.subplots(2, len(RUNS), figsize=(13, 5), sharex=True, sharey="row")
    for col, (path, prefixes, title) in enumerate(RUNS):
        f = results / path
        axes[0, col].set_title(title, fontsize=9)
        if not f.is_file():
            continue
        log = read_log(f, metadata=False)
        for j, prefix in enumerate(prefixes):
            for tag, ls in (("nominal", "-"), ("tip_mass_x1.5", "--")):
                ch = log.channels.get(topic_name(f"{prefix}{tag}"))
                if ch is None:
                    continue
                t = ch["log_time"] * 1e-9
                lab = (prefix.rstrip("_") + " " if prefix else "") + ("nominal" if tag == "nominal" else "tip mass x1.5")
                axes[0, col].plot(t, ch["rho"], ls, color=f"C{j}", lw=1, label=lab)
                axes[1, col].plot(t, ch["rhodot"], ls, color=f"C{j}", lw=1)
        axes[0, col].legend(fontsize=6)
        axes[1, col].set_xlabel("time [s]")
    axes[0, 0].set_ylabel("tip position [m]")
    axes[1, 0].set_ylabel("tip rate [m/s]")
    save(fig, png, pdf)
