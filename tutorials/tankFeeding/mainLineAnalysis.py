"""The geometry mainLine's flow split and pressure difference (called by
validate): reads the function objects that mainLineFunctions put in the
controlDict and compares the pressure difference across the tank with the
orifice equation that the quick form applies as its boundary condition.

  flow split: Q_in (main-line inlet) = Q_b (balance pipe, into the lid and
    out through the feeding hole into the mixer) + Q_o (through the orifice);
  pressure difference across the tank: the piezometric pressure
    p* = rho (p + g z) (p kinematic, hydrostatic part included) just below
    the lid less that in the mixer (the cross-section at the orifice's
    height), where the hole ends: what the quick form imposes between its lid
    and its outlet; p* at the hole's bottom is reported too (the mixer's
    flow reaches into the hole);
  orifice equation: dp = rho/2 (Q/(Cd A))^2, A = pi d_o^2/4 (the thin-plate
    orifice, e.g. ISO 5167-2; the velocity-of-approach factor 1/(1 - beta^4),
    1.02 at this duct, left out as the quick form does), for Q_o and for the
    whole main-line flow Q_in (the quick form's value).
"""
import math
import os

import numpy as np

G, RHO = 9.81, 1000.0


def _series(case, name):
    path = os.path.join(case, "postProcessing", name, "0", "surfaceFieldValue.dat")
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    a = np.array(rows, dtype=float)
    return a[:, 0], a[:, 1]


def analyse(case, info, chk, t_open, steady, tol):
    """steady: (t0, t1) of the steady discharge stage or None; tol: the
    relative tolerance of the pressure difference across the still bed (the
    0.1 s before the gate opens) against the orifice equation at Q_o.
    Returns the summary figures."""
    z_top, z_hole = float(info["mainLine_cutTankTopZ"]), float(info["mainLine_cutHoleZ"])
    cd, d_o = float(info["orificeCd"]), float(info["orificeDiameter"])
    area = math.pi / 4 * d_o**2
    t, q_in = _series(case, "inletFlow")
    q_in = -q_in                                    # phi < 0 where the water enters
    _, q_b = _series(case, "balancePipeFlow")
    _, p_top = _series(case, "tankTopPressure")
    _, p_hole = _series(case, "holeExitPressure")
    _, p_mix = _series(case, "mixerPressure")
    _, p_up = _series(case, "orificeUpstreamPressure")
    n = min(len(t), len(q_b), len(p_top), len(p_hole), len(p_mix), len(p_up))
    t, q_in, q_b, p_top, p_hole, p_mix, p_up = (x[:n] for x in (t, q_in, q_b, p_top, p_hole, p_mix, p_up))
    z_mix, z_or = float(info["mainLine_cutMixerZ"]), float(info["mainLine_orificeCentreZ"])
    dp_tank = RHO * ((p_top + G * z_top) - (p_mix + G * z_mix))
    dp_hole = RHO * ((p_top + G * z_top) - (p_hole + G * z_hole))
    dp_orifice = RHO * ((p_up + G * z_or) - (p_mix + G * z_mix))
    q_o = q_in - q_b

    def eq(q):      # signed: a reversed flow through the orifice reverses its drop
        return RHO / 2 * q * np.abs(q) / (cd * area)**2

    out = {}
    windows = [("settled bed, gate closed", t_open - 0.1, t_open)]
    if steady:
        windows.append(("steady discharge", steady[0], steady[1]))
    for label, t0, t1 in windows:
        sel = (t >= t0) & (t <= t1)
        if sel.sum() < 3:
            continue
        m = {k: float(np.mean(v[sel])) for k, v in (("q_in", q_in), ("q_b", q_b), ("q_o", q_o),
                                                     ("dp_tank", dp_tank), ("dp_hole", dp_hole),
                                                     ("dp_orifice", dp_orifice))}
        cd_mesh = abs(m["q_o"]) / (area * math.sqrt(2 * max(abs(m["dp_orifice"]), 1e-30) / RHO))
        print("tankFeeding: mainLine, %s (%.3f-%.3f s): main line %.4g m3/s = balance pipe %.4g (%.1f %%) "
              "+ orifice %.4g (%.1f %%)"
              % (label, t0, t1, m["q_in"], m["q_b"], 100 * m["q_b"] / m["q_in"], m["q_o"],
                 100 * m["q_o"] / m["q_in"]))
        print("tankFeeding: mainLine, %s: pressure difference across the tank %.1f Pa (std %.1f); "
              "orifice equation %.1f Pa at Q_o, %.1f Pa at Q_in (the quick form's); the orifice's own drop "
              "%.1f Pa (tee side to mixer), its discharge coefficient on this mesh %.3f (the equation's %.2f); "
              "lid to the hole's bottom %.1f Pa" % (label, m["dp_tank"], float(np.std(dp_tank[sel])), eq(m["q_o"]),
                                                   eq(m["q_in"]), m["dp_orifice"], cd_mesh, cd, m["dp_hole"]))
        key = "gate" if t1 <= t_open else "steady"
        out.update({"%s_%s" % (key, k): v for k, v in m.items()})
        out["%s_cd_mesh" % key] = cd_mesh
        if key == "gate":
            chk.rel("pressure difference across the still bed against the orifice equation at Q_o [Pa]",
                    m["dp_tank"], eq(m["q_o"]), tol)
        else:
            # the particles' volume changes in the hole's and the mixer's cells
            # make pressure pulses of about 1 kPa: the mean is reported, not checked
            print("tankFeeding: mainLine, steady discharge: the pressure difference's mean %.0f +- %.0f Pa "
                  "(standard error of %d samples; pulses from the particles' volume changes): not checked"
                  % (m["dp_tank"], float(np.std(dp_tank[sel])) / math.sqrt(sel.sum()), sel.sum()))
    # where the particles left in the domain are at the end: the orifice's
    # reversed flow carries some into the main line
    import flowAnalysis
    fr = flowAnalysis.frame_at(case, t[-1])
    if fr:
        x = flowAnalysis.read_vtp_array(fr[1], "Points").reshape(-1, 3)
        a = float(info["mainLine_mixerHalfWidth"])
        in_line = x[:, 0] < -a
        past = x[:, 0] < float(info["mainLine_orificeUpstreamX"])
        print("tankFeeding: mainLine, at t = %.3f s: %d particles left in the domain, %d of them in the main line "
              "(%d upstream of the orifice)" % (fr[0], len(x), in_line.sum(), past.sum()))
        out.update(left_in_main_line=int(in_line.sum()), left_upstream_of_orifice=int(past.sum()))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
        ax1.plot(t, 1e6 * q_b, label="balance pipe")
        ax1.plot(t, 1e6 * q_o, label="orifice")
        ax1.set_ylabel("flow rate [ml/s]")
        ax1.legend()
        ax2.plot(t, dp_tank, label="across the tank")
        ax2.plot(t, eq(q_o), "--", label="orifice equation at Q_o")
        ax2.plot(t, dp_orifice, ":", label="orifice (tee side to mixer)")
        ax2.set_ylabel("pressure difference [Pa]")
        ax2.set_xlabel("time [s]")
        ax2.legend()
        for ax in (ax1, ax2):
            ax.axvline(t_open, color="grey", lw=0.8)
        fig.tight_layout()
        fig.savefig(os.path.join(case, "mainLine.png"), dpi=90)
    except ImportError:
        pass
    return out
