"""Shared output of the speed-against-accuracy studies (issue 8): the table
(CSV), the report (a markdown table under a short preamble) and the Pareto
plot (error against cost, one line per knob). Used by
tutorials/tankFeeding/accuracyReport.py and bin/accuracyStudy's reports.

    import accuracyTable as at
    at.write_csv(path, rows, cols)               # rows: dicts; floats as %.5g
    at.write_report(path, title, preamble, header, lines)
    at.pareto(path, rows, x, y, title, xlabel, ylabel, group="knob", label="setting")

Errors are plotted in per cent on a log axis; an error of exactly 0 (the
reference itself) is drawn at `floor` per cent and the axis label says so.
"""
import math
import os


def fmt(v, spec="%.5g"):
    """A table cell: floats with spec (nan as 'nan'), everything else as str."""
    if isinstance(v, float):
        return "nan" if math.isnan(v) else spec % v
    return str(v)


def write_csv(path, rows, cols):
    with open(path, "w") as f:
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(",".join(fmt(r.get(c, float("nan"))) for c in cols) + "\n")


def write_report(path, title, preamble, header, lines):
    """header: the column names; lines: lists of already formatted cells."""
    out = ["# " + title, ""] + list(preamble) + ["",
           "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in cells) + " |" for cells in lines]
    open(path, "w").write("\n".join(out) + "\n")
    print("\n".join(out))


def pareto(path, rows, x, y, title, xlabel, ylabel, group="knob", label="setting", floor=1e-3, ylog=True,
           groups=None):
    """Error (rows[y], a fraction, plotted in %) against cost (rows[x]), one
    line per value of rows[group] (in the order of `groups` if given), each
    point annotated with rows[label]. Does nothing without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("accuracyTable: matplotlib missing, no plot " + path)
        return
    if groups is None:
        groups = []
        for r in rows:
            if r[group] not in groups:
                groups.append(r[group])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for g in groups:
        pts = [r for r in rows if r[group] == g and not math.isnan(r[x]) and not math.isnan(r[y])]
        if not pts:
            continue
        xs = [r[x] for r in pts]
        ys = [100 * max(abs(r[y]), floor) if ylog else 100 * r[y] for r in pts]
        ax.plot(xs, ys, "o-", label=g)
        for r, xx, yy in zip(pts, xs, ys):
            ax.annotate(r[label], (xx, yy), fontsize=6)
    ax.set_xscale("log")
    if ylog:
        ax.set_yscale("log")
        ylabel += " (0 plotted as %g)" % floor
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=80)
    plt.close(fig)
