#!/usr/bin/python3
"""Table, Pareto plot and report of the tankFeeding speed-accuracy study
(Allaccuracy). usage: accuracyReport.py runDir outDir

Cost: wetDEMFoam's CPU time (OpenFOAM's ExecutionTime; the machine is shared,
so CPU time is steadier than wall time, which is listed too) per simulated
second, and per particle-step (the sum over fluid steps of DEM sub-steps x
particles in the domain, from the log's "DEM: t = ..., n steps, N particles").
Error: of the steady mass flow rate W and of its coefficient of variation,
against the reference (finest) setting of the same knob.
"""
import os
import re
import sys

# the project's bin/ (shared helpers), wherever the case was copied
sys.path.insert(0, os.path.join(os.environ.get("WETDEMFOAM_DIR") or sys.exit(
    "source etc/wetDEMFoam.env of your wetDEMFoam first: it sets WETDEMFOAM_DIR"), "bin"))
import accuracyTable as at  # noqa: E402

run_dir, out_dir = sys.argv[1:3]
KNOBS = [  # knob, reference run, [(run, setting)]
    ("E", "E2.7e8", [("base", "2.7e6 Pa"), ("E2.7e7", "2.7e7 Pa"), ("E2.7e8", "2.7e8 Pa")]),
    ("dt", "dt0.05", [("dt0.05", "0.05 t_R"), ("dt0.1", "0.1 t_R"), ("base", "0.2 t_R"), ("dt0.4", "0.4 t_R")]),
    ("coupling", "coupling1", [("coupling1", "1 step"), ("base", "~9 steps"), ("coupling30", "30 steps"),
                               ("coupling100", "100 steps")]),
    ("mesh", "cell4mm", [("cell4mm", "4 mm (2 d)"), ("cell6mm", "6 mm (3 d)"), ("base", "8 mm (4 d)")]),
    ("kernel", "base", [("base", "divided"), ("centre", "centre"), ("smoothed", "smoothed")]),
    ("normal", "base", [("base", "Hertz"), ("linear", "linear")]),
    ("tangential", "base", [("base", "incremental"), ("mindlinDeresiewicz", "Mindlin-Deresiewicz")]),
    ("viscous", "base", [("base", "on"), ("viscousOff", "off")]),
    ("coarseGraining", "base", [("base", "l = 1"), ("cg1.5", "l = 1.5"), ("cg2", "l = 2")]),
    ("capillary", "paperToroidal", [("paperToroidal", "toroidal (w 10 %)"), ("paperWillett", "Willett (w 10 %)")]),
]


def read_run(name):
    d = os.path.join(run_dir, name)
    summ = os.path.join(d, "postProcessing", "tankFeeding", "summary.dat")
    log = os.path.join(d, "log.wetDEMFoam")
    if not (os.path.isfile(summ) and os.path.isfile(log)):
        return None
    s = {}
    for line in open(summ):
        k, v = line.split(None, 1)
        try:
            s[k] = float(v)
        except ValueError:
            s[k] = v.strip()
    text = open(log).read()
    ex = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", text)
    steps = re.findall(r"DEM: t = [0-9.eE+-]+, (\d+) steps, (\d+) particles", text)
    end = re.findall(r"^Time = ([0-9.eE+-]+)", text, re.M)
    s["cpu"], s["clock"] = (float(ex[-1][0]), float(ex[-1][1])) if ex else (float("nan"),) * 2
    s["particle_steps"] = sum(int(n) * int(p) for n, p in steps)
    s["dem_steps"] = sum(int(n) for n, _ in steps)
    s["fluid_steps"] = len(steps)
    s["sim_time"] = float(end[-1]) if end else float("nan")
    return s


runs = {n: read_run(n) for n in os.listdir(run_dir)} if os.path.isdir(run_dir) else {}
runs = {n: r for n, r in runs.items() if r}
if not runs:
    sys.exit("accuracyReport: no finished runs in " + run_dir)
os.makedirs(out_dir, exist_ok=True)
base = runs.get("base")
rows = []
for knob, ref_name, settings in KNOBS:
    ref = runs.get(ref_name)
    for name, label in settings:
        r = runs.get(name)
        if not r or not ref:
            continue
        err = abs(r["steady_rate"] / ref["steady_rate"] - 1) if ref["steady_rate"] > 0 else float("nan")
        rows.append(dict(knob=knob, setting=label, run=name, reference=name == ref_name, W=r["steady_rate"],
                         cv=r.get("cv", float("nan")), err=err, cv_err=abs(r.get("cv", 0) - ref.get("cv", 0)),
                         cpu_per_s=r["cpu"] / r["sim_time"], clock_per_s=r["clock"] / r["sim_time"],
                         us_per_pstep=1e6 * r["cpu"] / r["particle_steps"] if r["particle_steps"] else float("nan"),
                         speedup=(ref["cpu"] / r["cpu"]) if r["cpu"] > 0 else float("nan"),
                         steps_per_fluid=r["dem_steps"] / max(r["fluid_steps"], 1),
                         blocked=r.get("blockage_time", -1) > 0))
cols = ["knob", "setting", "run", "reference", "W", "cv", "err", "cv_err", "cpu_per_s", "clock_per_s",
        "us_per_pstep", "speedup", "steps_per_fluid", "blocked"]
at.write_csv(os.path.join(out_dir, "table.csv"), rows, cols)
preamble = ["Scene: `Allrun -test` geometry, 6000 x 2 mm steel, variant submerged (capillary knob: variant paper, w 10 %),",
            "gate at 0.3 s, end 0.75 s; one knob at a time, the others at the base setting (E 2.7e6, 0.2 t_R, ~9 DEM",
            "steps per fluid step, 8 mm cells, divided kernel, Hertz + incremental tangential, lubrication on).",
            "Error: |W/W_ref - 1| of the steady mass flow rate against the knob's reference (marked *); cost: CPU s",
            "per simulated s (ExecutionTime; the machine was shared) and us per particle-step; speed-up: the",
            "reference's CPU time over this run's."]
header = ["knob", "setting", "W [kg/s]", "error", "CV", "CPU s / s", "wall s / s", "us / particle-step",
          "speed-up vs ref", "DEM steps / fluid step"]
at.write_report(os.path.join(out_dir, "report.md"), "tankFeeding: speed against accuracy", preamble, header,
                [[r["knob"], r["setting"] + (" *" if r["reference"] else ""), "%.4f" % r["W"], "%.1f %%" % (100 * r["err"]),
                  "%.3f" % r["cv"], "%.0f" % r["cpu_per_s"], "%.0f" % r["clock_per_s"], "%.2f" % r["us_per_pstep"],
                  "%.2f" % r["speedup"], "%.1f" % r["steps_per_fluid"]] for r in rows])
at.pareto(os.path.join(out_dir, "pareto.png"), rows, "cpu_per_s", "err",
          "tankFeeding: speed against accuracy (one knob at a time)", "cost: CPU seconds per simulated second",
          "error of the steady mass flow rate [%]", groups=[k for k, _, _ in KNOBS])
