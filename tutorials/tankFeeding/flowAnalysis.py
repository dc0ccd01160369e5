"""Analyses of a tankFeeding run (the paper's Section 3, Figs. 3-4, 7), used
by ./validate (and so by Allstudy's runs):

  dynamic arches   short stalls of the outflow in the steady stage, from the
                   individual leaving times (postProcessing/dem/0/discharged.dat):
                   a gap between two leaving particles longer than archFactor
                   times the mean interval, and shorter than the blockage window
  force network    at every arch event seen by the solver at the hole's
                   entrance (demProperties contactNetwork): the statistics of
                   the contact network above the hole
                   (postProcessing/contactNetwork/0/archEvents.dat) against
                   those of the flowing bed at the write times of the steady
                   stage (networkStatistics.dat)
  flow pattern     from a particle frame in the middle of the steady stage:
                   the downward speed v of each particle in the bed against the
                   speed v_c of the particles above the hole (r < hole radius):
                   fast v > 0.5 v_c, slow 0.05 v_c < v <= 0.5 v_c, stagnant
                   v <= 0.05 v_c (the paper's fast, slow and stagnant zones);
                   mass flow when the stagnant share is below 5 % and the wall
                   moves at more than half the centre's speed, funnel flow else
  tracer layers    particles tagged 1..n at the gate's opening (demProperties
                   output/tracerLayers): each layer's height against r^2 fitted
                   by z = a + b r^2 (b > 0: the paper's parabolic layers)
  plots            velocityField.png (v_z on the mid-plane), tracerLayers.png
"""
import math
import os

import numpy as np

from foamFields import read_pvd, read_table, read_vtp_array


def arch_events(case, t_from, t_to, m_p_mean, w_mean, factor=10.0, window=0.1):
    """Gaps in the outflow between t_from and t_to: (count, per second,
    longest gap [s], share of the time stalled)."""
    path = os.path.join(case, "postProcessing", "dem", "0", "discharged.dat")
    if not os.path.isfile(path) or not w_mean > 0:
        return None
    tl = read_table(path)
    if tl.size == 0:
        return None
    tl = np.atleast_2d(tl)
    times = np.sort(tl[:, 0][(tl[:, 0] >= t_from) & (tl[:, 0] <= t_to)])
    if len(times) < 3:
        return None
    gaps = np.diff(times)
    mean_gap = m_p_mean / w_mean
    ev = gaps[(gaps > factor * mean_gap) & (gaps < window)]
    span = times[-1] - times[0]
    return dict(count=len(ev), rate=len(ev) / span if span > 0 else 0.0,
                longest=float(ev.max()) if len(ev) else 0.0,
                stalled=float(ev.sum() / span) if span > 0 else 0.0,
                threshold=factor * mean_gap)


# columns of archEvents.dat after (event, time, last crossing, threshold) and
# of networkStatistics.dat after time (archMonitor.C)
NETWORK_COLUMNS = ("contacts", "wall_contacts", "bridges", "mean_normal", "max_normal", "strong_share",
                   "strong_fraction", "bridge_share", "particles")


def _network_rows(path, skip):
    rows = []
    if not os.path.isfile(path):
        return rows
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        vals = [float(x) for x in f[skip:skip + len(NETWORK_COLUMNS)]]
        r = dict(zip(("time",) + NETWORK_COLUMNS, [float(f[1] if skip == 4 else f[0])] + vals))
        r.update(file=f[-1] if skip == 4 else None, gap_start=float(f[2]) if skip == 4 else None,
                 crossings=float(f[1 + len(NETWORK_COLUMNS)]) if skip == 1 and len(f) > 1 + len(NETWORK_COLUMNS)
                 else None)
        rows.append(r)
    return rows


def arch_network(case, t_from, t_to):
    """The solver's arch events and the network statistics: events (all and
    between t_from and t_to), their mean statistics, and the flowing bed's at
    the write times between t_from and t_to; None without contactNetwork."""
    d = os.path.join(case, "postProcessing", "contactNetwork", "0")
    path = os.path.join(d, "archEvents.dat")
    if not os.path.isfile(path):
        return None
    ev = _network_rows(path, 4)
    rows = _network_rows(os.path.join(d, "networkStatistics.dat"), 1)
    flow = [r for r in rows if t_from <= r["time"] <= t_to and r["contacts"] > 0]
    steady = [r for r in ev if t_from <= r["time"] <= t_to]

    def mean(rows):
        return {k: float(np.mean([r[k] for r in rows])) for k in NETWORK_COLUMNS} if rows else None
    return dict(events=len(ev), steady_events=len(steady), files=sum(1 for r in ev if r["file"] != "-"),
                rate=len(steady) / (t_to - t_from) if t_to > t_from else 0.0,
                at_events=mean(steady), flowing=mean(flow), flowing_samples=len(flow),
                first=ev[0]["time"] if ev else None,
                crossings=[(r["time"], r["crossings"]) for r in rows if r["crossings"] is not None])


def frame_at(case, t):
    path = os.path.join(case, "VTK", "particles.pvd")
    if not os.path.isfile(path):
        return None
    frames = read_pvd(path)
    if not frames:
        return None
    return min(frames, key=lambda f: abs(f[0] - t))


def flow_pattern(frame_file, r_hole, r_wall_of_z):
    x = read_vtp_array(frame_file, "Points")
    v = read_vtp_array(frame_file, "velocity")
    rad = read_vtp_array(frame_file, "radius")
    bed = x[:, 2] > 0.0  # above the feeding hole
    r = np.hypot(x[:, 0], x[:, 1])
    down = -v[:, 2]
    centre = bed & (r < r_hole)
    if not np.any(centre):
        return None
    vc = np.mean(down[centre])
    if not vc > 0:
        return None
    speed = np.maximum(down, 0.0)
    fast = bed & (speed > 0.5 * vc)
    stag = bed & (speed <= 0.05 * vc)
    slow = bed & ~fast & ~stag
    vol = 4.0 / 3.0 * math.pi * rad**3
    vb = vol[bed].sum()
    zt = np.percentile(x[bed, 2], 99)
    # wall against centre at mid-height of the bed
    band = bed & (x[:, 2] > 0.3 * zt) & (x[:, 2] < 0.7 * zt)
    rw = r_wall_of_z(x[:, 2])
    d = 2 * np.mean(rad)
    wall = band & (r > rw - 2 * d)
    mid = band & (r < 0.3 * rw)
    ratio = (np.mean(down[wall]) / np.mean(down[mid])
             if np.any(wall) and np.any(mid) and np.mean(down[mid]) > 0 else float("nan"))
    share = dict(fast=vol[fast].sum() / vb, slow=vol[slow].sum() / vb, stagnant=vol[stag].sum() / vb)
    pattern = "mass flow" if share["stagnant"] < 0.05 and ratio > 0.5 else "funnel flow"
    # bulk volume of the stagnant zone: solid volume over the packing fraction 0.6
    return dict(pattern=pattern, v_centre=vc, wall_ratio=ratio, stagnant_volume=vol[stag].sum() / 0.6,
                bed_height=zt, **share)


def tracer_layers(frame_file, n):
    x = read_vtp_array(frame_file, "Points")
    tag = read_vtp_array(frame_file, "tag")
    out = []
    for k in range(1, n + 1):
        sel = (tag == k) & (x[:, 2] > 0.0)
        if sel.sum() < 10:
            out.append(None)
            continue
        r2 = x[sel, 0]**2 + x[sel, 1]**2
        z = x[sel, 2]
        A = np.vstack([np.ones_like(r2), r2]).T
        (a, b), *_ = np.linalg.lstsq(A, z, rcond=None)
        res = z - (a + b * r2)
        r2fit = 1 - res.var() / z.var() if z.var() > 0 else 0.0
        out.append(dict(layer=k, particles=int(sel.sum()), z_axis=a, curvature=b, fit_r2=r2fit))
    return out


def plots(case, frame_open, frame_mid, n_layers, d):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    # vertical velocity on the mid-plane |y| < d
    x = read_vtp_array(frame_mid[1], "Points")
    v = read_vtp_array(frame_mid[1], "velocity")
    sl = np.abs(x[:, 1]) < d
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    sc = ax.scatter(x[sl, 0], x[sl, 2], c=v[sl, 2], s=6, cmap="viridis_r")
    fig.colorbar(sc, ax=ax, label="v_z [m/s]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("vertical velocity, mid-plane, t = %.2f s" % frame_mid[0])
    fig.tight_layout()
    fig.savefig(os.path.join(case, "velocityField.png"), dpi=90)
    plt.close(fig)
    if n_layers <= 0:
        return
    fig, axs = plt.subplots(1, 2, figsize=(7.5, 4), sharey=True)
    for ax, fr in zip(axs, (frame_open, frame_mid)):
        x = read_vtp_array(fr[1], "Points")
        tag = read_vtp_array(fr[1], "tag")
        sl = np.abs(x[:, 1]) < d
        ax.scatter(x[sl & (tag == 0), 0], x[sl & (tag == 0), 2], s=4, c="lightgrey")
        for k in range(1, n_layers + 1):
            s = sl & (tag == k)
            ax.scatter(x[s, 0], x[s, 2], s=6, label="layer %d" % k)
        ax.set_aspect("equal")
        ax.set_title("t = %.2f s" % fr[0])
        ax.set_xlabel("x [m]")
    axs[0].set_ylabel("z [m]")
    axs[1].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "tracerLayers.png"), dpi=90)
    plt.close(fig)
