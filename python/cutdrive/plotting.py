"""plot_trace: a run's trace with matplotlib (optional: Debian's python3-matplotlib)."""
from .errors import optional


def plot_trace(result, signals=None, path=None, title=None, figsize=None):
    """Plots signals of result's trace (default: every traced signal) against time, one panel
    per unit (signals of one unit share a panel), and saves the figure to path when given.
    Returns the matplotlib Figure."""
    plt = optional("matplotlib.pyplot", "plot_trace", "python3-matplotlib")
    trace = result.trace
    if trace is None:
        raise ValueError("this run has no trace: run(trace=[...]) or run(trace=True)")
    names = [n for n in trace.dtype.names if n != "t"] if signals is None else list(signals)
    for n in names:
        if n not in trace.dtype.names:
            raise KeyError(f"'{n}' is not in the trace (its columns: {', '.join(trace.dtype.names[1:])})")
    groups = {}
    for n in names:
        groups.setdefault(result.units.get(n, ""), []).append(n)
    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                             figsize=figsize or (8, 2.2 + 1.8 * len(groups)))
    for ax, (unit, group) in zip(axes[:, 0], groups.items()):
        for n in group:
            ax.plot(trace["t"], trace[n], label=n, linewidth=0.9)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(title or f"{result.case_path} ({result.status})")
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=110)
    return fig
