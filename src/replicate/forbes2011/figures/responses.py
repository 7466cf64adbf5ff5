"""Tip position and rate from [rho(0), rho'(0)] = [pi/4, 1] for the re-optimized n = 5
Ritz, third-order, full-order and H2 controllers, nominal and tip mass x1.5 (Figs. 3, 6, 8)."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    runs = [("table2/responses_optimized.mcap", "n5", "Ritz n=5"), ("third_order/responses.mcap", "", "third order"),
            ("full_order/responses.mcap", "", "full order"), ("h2_optimal/responses.mcap", "", "H2 (not SPR)")]
    for k, (path, prefix, label) in enumerate(runs):
        f = results / path
        if not f.is_file():
            continue
        log = read_log(f, metadata=False)
        for tag, ls in (("nominal", "-"), ("tip_mass_x1.5", "--")):
            topic = f"{prefix}_{tag}" if prefix else tag
            if topic not in log.channels:
                continue
            ch = log.channels[topic]
            t = ch["log_time"] * 1e-9
            lab = f"{label}" + ("" if tag == "nominal" else " (tip mass x1.5)")
            a1.plot(t, ch["rho"], ls, color=f"C{k}", label=lab, lw=1)
            a2.plot(t, ch["rhodot"], ls, color=f"C{k}", lw=1)
    a1.set_ylabel("tip position [m]")
    a2.set_ylabel("tip rate [m/s]")
    a2.set_xlabel("time [s]")
    a1.legend(fontsize=7, ncol=2)
    save(fig, png, pdf)
