"""The Sobol indices of a Saltelli design (/sensitivities/sobol_*): per
output (the corridor widths at theta = -45 and -90 degree, forward J1's t_f
and largest altitude loss), the first-order and total index of every sampled
parameter as bars, their 95 % bootstrap intervals as error bars, and how many
base rows the estimate used (designs without the output are left out)."""
import numpy as np

from .common import Skip, figure, save
import tailsweep_io

FIRST, TOTAL = "tab:blue", "tab:orange"
LABELS = {"corridor_width_m45": "corridor width at θ = -45° (m/s)",
          "corridor_width_m90": "corridor width at θ = -90° (m/s)",
          "forward_J1_t_final": "forward J1: t_f (s)",
          "forward_J1_dh_max_loss": "forward J1: largest altitude loss (m)"}
READS = {"sensitivities": ("sobol_output", "sobol_parameter", "sobol_first", "sobol_total", "sobol_first_ci",
                           "sobol_total_ci", "sobol_rows_used", "sobol_failed_designs")}


def error_bars(index, interval):
    """(2, n) distances below and above `index` of its intervals (0 where NaN)."""
    below, above = index - interval[:, 0], interval[:, 1] - index
    return np.nan_to_num(np.clip(np.vstack([below, above]), 0, None))


def sobol(sweep, out, name):
    sweep.need("sensitivities")
    sens = sweep.group("sensitivities")
    outputs = [tailsweep_io.text(o) for o in sens["sobol_output"].values]
    if not outputs:
        raise Skip("needs Sobol indices (a spec with sampling.method \"saltelli\"), which this file does not have")
    symbols = [tailsweep_io.text(s) for s in sens["sobol_parameter"].values]
    x = np.arange(len(symbols))
    fig = figure(figsize=(max(4.0, 0.9 * len(symbols) + 2) * min(len(outputs), 2), 3.6 * ((len(outputs) + 1) // 2)))
    axes = np.atleast_1d(fig.subplots((len(outputs) + 1) // 2, min(len(outputs), 2), squeeze=False)).ravel()
    for o, (ax, output) in enumerate(zip(axes, outputs)):
        for index, colour, shift in (("first", FIRST, -0.2), ("total", TOTAL, 0.2)):
            values = sens[f"sobol_{index}"].values[o]
            ax.bar(x + shift, np.nan_to_num(values), 0.4, color=colour, label=f"{index}-order" if index == "first"
                   else "total", yerr=error_bars(values, sens[f"sobol_{index}_ci"].values[o]), capsize=3)
        used, failed = int(sens["sobol_rows_used"].values[o]), int(sens["sobol_failed_designs"].values[o])
        if np.all(np.isnan(sens["sobol_first"].values[o])):
            ax.text(0.5, 0.5, "indices undefined: the output does not vary\nor fewer than two base rows have it",
                    transform=ax.transAxes, ha="center", va="center", color="tab:red", fontsize=8)
        ax.set_xticks(x, symbols)
        ax.axhline(0, color="k", lw=0.8)
        ax.set(title=f"{LABELS.get(output, output)}\n{used} base rows used, {failed} design(s) without it",
               ylabel="Sobol index")
        ax.title.set_fontsize(9)
        ax.legend(fontsize=7)
    for ax in axes[len(outputs):]:
        ax.axis("off")
    fig.suptitle("Sobol indices (Jansen's estimators on a Saltelli design), 95 % bootstrap intervals")
    return save(fig, out, name)
