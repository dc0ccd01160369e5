"""The steady discharge rate of the hopper benchmark, defined as the
benchmark's analyse_log.py defines it for LIGGGHTS (so that both codes are
measured alike): the least-squares slope of the number of particles in the
box against time, over the samples from t_skip = 0.3 s after the plug opens
while at least 15 % of the particles present at the opening remain; times
the particle mass. Beverloo et al. (1961): W = C rho_b sqrt(g) (D - k d)^2.5,
with the benchmark's C 0.58, k 1.5, rho_b = 0.6 rho_p."""
import math

import numpy as np

D_P, RHO_P, D_HOLE, G = 0.002, 7400.0, 0.016, 9.81
MASS = RHO_P * math.pi / 6 * D_P**3
BEVERLOO = 0.58 * 0.6 * RHO_P * math.sqrt(G) * (D_HOLE - 1.5 * D_P) ** 2.5
T_SKIP, MIN_FRACTION = 0.3, 0.15


def steady_rate(t, n, t_open):
    """(rate [kg/s], its standard error, window (t0, t1) after the opening,
    particles at the opening) from samples t [s], n (particles in the box)."""
    t, n = np.asarray(t, float), np.asarray(n, float)
    before = t <= t_open + 1e-9
    n0 = n[before][-1] if before.any() else n[0]
    sel = (t - t_open >= T_SKIP - 1e-9) & (n >= MIN_FRACTION * n0)
    if sel.sum() < 3:
        return float("nan"), float("nan"), (float("nan"), float("nan")), n0
    ts, ns = t[sel], n[sel]
    slope, icpt = np.polyfit(ts, ns, 1)
    res = ns - (icpt + slope * ts)
    se = math.sqrt(np.sum(res**2) / (len(ts) - 2) / np.sum((ts - ts.mean()) ** 2))
    return -slope * MASS, se * MASS, (ts[0] - t_open, ts[-1] - t_open), n0
