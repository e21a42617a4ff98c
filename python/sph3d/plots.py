"""The figures' two ends, for every plot of the package and of bench/: matplotlib
without a display (Agg), imported only when a plot is drawn, and a figure
written as PNG and closed."""


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, path, dpi=100):
    """Lay the figure out, write it to path and close it."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
