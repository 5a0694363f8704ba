"""Load-displacement curves in the manner of the paper's Fig. 34 (matplotlib)."""

from __future__ import annotations


def plot_curves(results, path, *, title=None, reference=None):
    """Draw each UltimateResult's load-displacement curve with its first-yield point "a" and
    ultimate point "b" (the legend says how the run ended, and ">=" for a lower bound; a
    deformation limit that set "b" is a dotted vertical line), and
    save to `path` (.png or .svg by the suffix). `reference`: optional
    {label: load} drawn as dashed horizontal lines (the paper's capacities, say). Returns the
    path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 4.8), dpi=120)
    for r in results:
        bound = ">= " if getattr(r, "lower_bound", False) else ""
        ended = r.stopped_by.replace("_", " ")
        if r.stopped_by == "deformation_limit":
            ended = f"at the deformation limit {r.deformation_limit:.3g} m"
        (line,) = ax.plot(r.displacement, r.load, marker=".", markersize=3, linewidth=1.4,
                          label=f"{r.label}: ultimate {bound}{r.ultimate_load:.2f} "
                                f"{r.load_unit} ({ended})")
        c = line.get_color()
        if r.first_yield_load is not None:
            ax.plot([r.first_yield_displacement], [r.first_yield_load], "o", color=c,
                    markerfacecolor="white")
            ax.annotate("a", (r.first_yield_displacement, r.first_yield_load),
                        textcoords="offset points", xytext=(-10, 4), color=c)
        ax.plot([r.ultimate_displacement], [r.ultimate_load], "s", color=c)
        ax.annotate("b", (r.ultimate_displacement, r.ultimate_load),
                    textcoords="offset points", xytext=(4, 4), color=c)
    limits = {r.deformation_limit for r in results
              if getattr(r, "stopped_by", "") == "deformation_limit"}
    for x in limits:
        ax.axvline(x, linestyle=":", linewidth=0.8, color="grey")
    for label, value in (reference or {}).items():
        ax.axhline(value, linestyle="--", linewidth=0.8, color="grey")
        ax.annotate(label, (0, value), textcoords="offset points", xytext=(2, 2),
                    color="grey", fontsize=8)
    unit = results[0].load_unit if results else "kN/m2"
    ax.set_xlabel("largest vertical displacement of all nodes (m)")
    ax.set_ylabel(f"load ({unit.replace('m2', 'm$^2$')})")
    ax.set_title(title or "Load-displacement (GMNAI): a = first yield, b = ultimate")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
