#!/usr/bin/env python3
"""Run libDEM's bench_hopper and LIGGGHTS 3.8 (in.hopper) on the same scene, side by side.

Same scene in both: dry 2 mm spheres (rho 7400, nu 0.3, e 0.5, mu 0.3), Hertz + tangential
history, conical hopper from the same STL (cylinder radius 40 mm, cone half-angle 30 deg,
orifice 16 mm), time step 0.2 of Rayleigh, same skin; random pack, settle on a closed gate, a
timed static phase, then discharge. Prints particle-steps per second of each code per phase,
their ratio, peak memory per particle (/usr/bin/time; with MPI the sum of the ranks' peaks) and the discharge mass flow of both
against Beverloo. Medians over --repeat runs, the two codes alternating.

usage: compare_liggghts.py --bench build/libDEM/bench_hopper [--bench-also OTHER/bench_hopper]
                           [--n 20000 80000] [--E 2.7e6 5e6]
                           [--threads 1 2] [--repeat 3] [--settle 0.4] [--static 2000] [--discharge 0.4]
                           [--libdem-only]
--libdem-only runs libDEM alone (the scaling of its cost per particle-step with N, e.g.
--n 10000 20000 40000 80000 160000) and prints each N's cost relative to the first N's;
with --settle-speed 2e-3 every N's bed settles to the same rms speed before the static phase
(0.3 s settles 20,000 to 2e-3 m/s, but leaves 80,000 at 0.05 m/s: 171 builds in its 2000 steps).
"""
import argparse, math, os, re, statistics, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, cwd, env=None, ranks=0):
    """Runs cmd under /usr/bin/time -v; returns its output and its peak resident memory [B].
    ranks > 0: cmd is "mpirun ... -np ranks" followed by the program, and each rank runs under its
    own /usr/bin/time (the rusage of mpirun holds only the largest child's peak, not the sum);
    the memory returned is the sum of the ranks' peaks."""
    if ranks > 0:
        at = cmd.index(str(ranks)) + 1
        full = cmd[:at] + ["/usr/bin/time", "-v"] + cmd[at:]
    else:
        full = ["/usr/bin/time", "-v"] + cmd
    p = subprocess.run(full, cwd=cwd, env=env, capture_output=True, text=True)
    out = p.stdout + p.stderr
    if p.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), out[-3000:]))
    peaks = [float(k) * 1024 for k in re.findall(r"Maximum resident set size \(kbytes\): (\d+)", out)]
    if ranks > 0 and len(peaks) != ranks:
        sys.exit("expected %d ranks' /usr/bin/time reports, found %d: %s" % (ranks, len(peaks), " ".join(cmd)))
    return out, sum(peaks)


def libdem(a, n, E, threads, work, bench=None):
    cmd = [bench or a.bench, "-n", str(n), "-E", str(E), "-threads", str(threads), "-settle", str(a.settle),
           "-static", str(a.static), "-discharge", str(a.discharge), "-skin", str(a.skin)]
    if a.settle_speed > 0:
        cmd += ["-settleSpeed", str(a.settle_speed)]
    out, rss = run(cmd, work)
    m = re.search(r"RESULT libdem .* static=(\S+) discharge=(\S+) flow=(\S+)", out)
    c = re.search(r"static_cpu=(\S+) discharge_cpu=(\S+)", out)
    return dict(static=float(m.group(1)), discharge=float(m.group(2)), flow=float(m.group(3)), rss=rss / n,
                static_cpu=float(c.group(1)), discharge_cpu=float(c.group(2)))


def liggghts(a, n, E, procs, work, geo):
    dt = float(geo["dt"])
    settle = int(a.settle / dt) // 500 * 500 + 500
    dis = int(a.discharge / dt) // 100 * 100
    var = dict(N=n, E=E, DT=geo["dt"], ZTOP=geo["ztop"], ZINS0=geo["zins0"], ZINS1=geo["zins1"],
               STL="hopper.stl", SETTLE=settle, STATIC=a.static, DISCHARGE=dis, SKIN=a.skin)
    cmd = (["mpirun", "--allow-run-as-root", "-np", str(procs)] if procs > 1 else []) + \
          ["liggghts", "-in", os.path.join(HERE, "liggghts", "in.hopper"), "-log", "log.lammps"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    out, rss = run(cmd, work, ranks=procs if procs > 1 else 0)
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", out)
    # loops: [insert(1 step), settle, static, discharge]
    t_static, s_static, n_static = float(loops[2][0]), int(loops[2][1]), int(loops[2][2])
    t_dis = float(loops[3][0])
    # discharge: integrate atoms over the thermo lines (every 100 steps)
    dis_part = out.split("PHASE discharge")[-1]
    rows = [(int(s), int(na)) for s, na in re.findall(r"^\s+(\d+)\s+(\d+)\s+\S+\s+\S+\s*$", dis_part, re.M)]
    psteps = sum(0.5 * (rows[k][1] + rows[k + 1][1]) * (rows[k + 1][0] - rows[k][0]) for k in range(len(rows) - 1))
    half = rows[len(rows) // 2]
    mp = 7400 * math.pi / 6 * 0.002 ** 3
    flow = (half[1] - rows[-1][1]) * mp / ((rows[-1][0] - half[0]) * dt)
    return dict(static=n_static * s_static / t_static, discharge=psteps / t_dis, flow=flow, rss=rss / n)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--bench-also", help="a second libDEM build's bench_hopper (for example one for "
                    "x86-64-v3, the CPUs without AVX-512), run in turn with the first and LIGGGHTS; "
                    "a line for each build")
    ap.add_argument("--n", type=int, nargs="+", default=[20000])
    ap.add_argument("--E", type=float, nargs="+", default=[2.7e6])
    ap.add_argument("--threads", type=int, nargs="+", default=[1])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--settle", type=float, default=0.4)
    ap.add_argument("--static", type=int, default=2000)
    ap.add_argument("--discharge", type=float, default=0.4)
    ap.add_argument("--skin", type=float, default=0.4e-3)
    ap.add_argument("--libdem-only", action="store_true", help="run libDEM alone (scaling with N)")
    ap.add_argument("--settle-speed", type=float, default=0.0,
                    help="--libdem-only: after --settle, settle on until the rms speed is below this [m/s] "
                         "(a taller bed takes longer: the static phase is then a settled bed at every N)")
    a = ap.parse_args()
    a.bench = os.path.abspath(a.bench)
    builds = [a.bench] + ([os.path.abspath(a.bench_also)] if a.bench_also else [])
    if a.settle_speed > 0 and not a.libdem_only:
        sys.exit("--settle-speed is for --libdem-only (LIGGGHTS' input settles a fixed number of steps)")
    beverloo = 0.58 * 0.6 * 7400 * math.sqrt(9.81) * (0.016 - 1.5 * 0.002) ** 2.5
    print("%7s %8s %3s | %-22s | %-22s | %-13s | %-17s | %s" % ("N", "E", "thr", "static (libDEM/LIG)", "discharge (libDEM/LIG)",
          "ratio st/dis", "bytes/particle", "flow kg/s libDEM LIG (Beverloo %.3f)" % beverloo))
    if a.libdem_only:
        print("%7s %8s %3s | %-11s %-11s | %-22s | %-22s | %s" % ("N", "E", "thr", "static", "discharge",
              "ns/particle-step st/dis", "CPU ns/p-step st/dis", "CPU cost vs first N st/dis"))
        first = {}
        for n in a.n:
            for E in a.E:
                for th in a.threads:
                    with tempfile.TemporaryDirectory() as work:
                        L = [libdem(a, n, E, th, work) for _ in range(a.repeat)]
                    st = statistics.median(r["static"] for r in L)
                    di = statistics.median(r["discharge"] for r in L)
                    sc = statistics.median(r["static_cpu"] for r in L)
                    dc = statistics.median(r["discharge_cpu"] for r in L)
                    f = first.setdefault((E, th), (sc, dc))
                    print("%7d %8.3g %3d | %.3e %.3e | %8.1f / %8.1f | %8.1f / %8.1f | %5.2f / %5.2f" % (
                        n, E, th, st, di, 1e9 / st, 1e9 / di, 1e9 / sc, 1e9 / dc, f[0] / sc, f[1] / dc), flush=True)
        return
    for n in a.n:
        for E in a.E:
            with tempfile.TemporaryDirectory() as work:
                env = dict(os.environ, BENCH_GEOMETRY_ONLY="1")
                out = subprocess.run([a.bench, "-n", str(n), "-E", str(E), "-stl", os.path.join(work, "hopper.stl")],
                                     capture_output=True, text=True, env=env).stdout
                geo = dict(re.findall(r"(\w+)=(\S+)", re.search(r"GEOMETRY (.*)", out).group(1)))
                for th in a.threads:
                    # alternate the codes, so that a change of the machine's load hits all
                    L, G = {b: [] for b in builds}, []
                    for _ in range(a.repeat):
                        for b in builds:
                            L[b].append(libdem(a, n, E, th, work, b))
                        G.append(liggghts(a, n, E, th, work, geo))
                    med = lambda R, k: statistics.median(r[k] for r in R)
                    for b in builds:
                        R = L[b]
                        print("%7d %8.3g %3d | %.3e / %.3e | %.3e / %.3e | %5.2f / %5.2f | %6.0f / %6.0f | %.4f %.4f%s" % (
                            n, E, th, med(R, "static"), med(G, "static"), med(R, "discharge"), med(G, "discharge"),
                            med(R, "static") / med(G, "static"), med(R, "discharge") / med(G, "discharge"),
                            med(R, "rss"), med(G, "rss"), med(R, "flow"), med(G, "flow"),
                            "  (%s)" % os.path.relpath(b) if len(builds) > 1 else ""), flush=True)


if __name__ == "__main__":
    main()
