// Benchmark: dry 2 mm steel-like spheres in a conical hopper (cylinder radius 40 mm, cone
// half-angle 30 deg, orifice 16 mm, triangulated walls), Hertz + tangential history,
// e 0.5, mu 0.3, time step 0.2 of Rayleigh. Packed (random insertion), settled on a closed
// gate, then discharged. Prints particle-steps per second for the static bed and for the
// discharge, the mass flow rate (and Beverloo's), and peak memory per particle.
//
//   bench_hopper [-n 20000] [-E 2.7e6] [-threads 1] [-settle 0.6] [-discharge 0.5] [-stl hopper.stl]
//                [-vtk dir] [-static steps] [-skin m] [-save settled.chk] [-load settled.chk] [-final end.chk]
//                [-settleSpeed m/s] [-rebuild relative|absolute] [-candidates on|off]
#include "dem/system.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "hopper_scene.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>

using namespace dem;

namespace {
double peakRssMB() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0;
}
double currentRssMB() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0;
}
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
// CPU time of the process (all threads): on a shared, loaded machine the rate per CPU second is
// steadier than the wall-clock rate (for one thread).
double cpuNow() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
    long n = 20000;
    double E = 2.7e6, settle = 0.6, discharge = 0.5, skin = 0.4e-3;
    // settled: after -settle, settle on until the particles' rms speed is below this (0: off;
    // at most 4 times -settle more): a taller bed (larger N) takes longer to come to rest
    double settleSpeed = 0;
    int threads = 1;
    std::string stl, vtk, save, load, final;
    long staticSteps = 2000;
    bool relative = true;
    bool candidates = true;
    for (int a = 1; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        if (k == "-n") n = std::atol(argv[a + 1]);
        else if (k == "-E") E = std::atof(argv[a + 1]);
        else if (k == "-threads") threads = std::atoi(argv[a + 1]);
        else if (k == "-settle") settle = std::atof(argv[a + 1]);
        else if (k == "-discharge") discharge = std::atof(argv[a + 1]);
        else if (k == "-stl") stl = argv[a + 1];
        else if (k == "-skin") skin = std::atof(argv[a + 1]);
        else if (k == "-vtk") vtk = argv[a + 1];
        else if (k == "-save") save = argv[a + 1];  // checkpoint after settling
        else if (k == "-load") load = argv[a + 1];  // start from a settled checkpoint
        else if (k == "-final") final = argv[a + 1];  // checkpoint at the end (bitwise comparisons of builds)
        else if (k == "-static") staticSteps = std::atol(argv[a + 1]);
        else if (k == "-settleSpeed") settleSpeed = std::atof(argv[a + 1]);
        else if (k == "-rebuild") relative = std::string(argv[a + 1]) != "absolute";  // relative | absolute
        else if (k == "-candidates") candidates = std::string(argv[a + 1]) != "off";  // on | off (A/B of the same binary)
        else {
            std::fprintf(stderr, "unknown option %s; valid: -n -E -threads -settle -discharge -static -stl -vtk -skin -save -load -final -rebuild -candidates -settleSpeed\n", k.c_str());
            return 2;
        }
    }
    const double baseRss = currentRssMB();
    SystemConfig cfg;
    cfg.threads = threads;
    cfg.skin = skin;
    cfg.relativeRebuild = relative;
    cfg.contactCandidates = candidates;
    cfg.timeStepFraction = 0.2;
    cfg.dt = bench::hopperTimeStep(E);
    System sys(cfg);
    const bench::Hopper hop = bench::addHopper(sys, n, E);
    const TriangleMesh& mesh = hop.mesh;
    if (!stl.empty()) writeSTL(mesh, stl, true, "hopper");
    const int gate = hop.gate;
    const double coneTop = hop.coneTop, columnHeight = hop.columnHeight, d = hop.diameter;
    const InsertionSpec& ins = hop.insertion;
    std::printf("GEOMETRY ztop=%.5f zins0=%.5f zins1=%.5f dt=%.6e\n", coneTop + hop.cylinderHeight + 0.005, coneTop,
                coneTop + columnHeight, bench::hopperTimeStep(E));
    if (std::getenv("BENCH_GEOMETRY_ONLY")) return 0;
    double t0 = now();
    if (load.empty()) sys.addInserter(ins);
    const double tInsert = now() - t0;
    sys.setup();
    const TimeStepInfo ts = sys.timeStepInfo();
    std::printf("bench_hopper: N = %zu (asked %ld), E = %.3g, dt = %.4g s (%.2f of Rayleigh %.4g s), law %s, %d thread(s), insert %.2f s\n",
                sys.size(), n, E, ts.dt, ts.fraction, ts.rayleigh, sys.lawName().c_str(), threads, tInsert);

    // settle on the closed gate
    const long settleSteps = load.empty() ? static_cast<long>(settle / sys.dt()) : 0;
    if (!load.empty()) sys.readCheckpoint(load);
    t0 = now();
    long stepsDone = 0;
    while (stepsDone < settleSteps) {
        sys.step(500);
        stepsDone += 500;
    }
    if (settleSpeed > 0) {
        // rms speed from the translational kinetic energy (one size, one material)
        const double mp = 7400 * M_PI / 6 * d * d * d;
        const auto rms = [&] { return std::sqrt(2 * sys.diagnostics().kineticTranslational / (mp * double(sys.size()))); };
        const long most = stepsDone + 4 * static_cast<long>(settle / sys.dt());
        while (rms() > settleSpeed && stepsDone < most) {
            sys.step(500);
            stepsDone += 500;
        }
        std::printf("settle: rms speed %.3e m/s (asked below %.3e m/s)\n", rms(), settleSpeed);
    }
    const double tSettle = now() - t0;
    Diagnostics dg = sys.diagnostics();
    std::printf("settle: %ld steps in %.2f s = %.3e particle-steps/s (KE %.3e J, coordination %.2f, max overlap %.4f)\n",
                stepsDone, tSettle, sys.size() * double(stepsDone) / tSettle, dg.kineticTranslational, dg.coordination,
                dg.maxOverlapRatio);
    if (!save.empty()) sys.writeCheckpoint(save);
    // static bed: the settled pack, timed alone
    const long buildsBefore = sys.neighbourBuilds();
    t0 = now();
    double c0 = cpuNow();
    sys.step(staticSteps);
    const double tStatic = now() - t0;
    const double cpuStatic = cpuNow() - c0;
    const double rateStatic = sys.size() * double(staticSteps) / tStatic;
    std::printf("static bed: %ld steps, %.3e particle-steps/s, %ld contacts, %ld wall contacts, %zu list pairs, %ld builds\n",
                staticSteps, rateStatic, sys.diagnostics().contacts, sys.diagnostics().wallContacts, sys.neighbourPairs(),
                sys.neighbourBuilds() - buildsBefore);
    const long buildsDis = sys.neighbourBuilds();
    const long avoidedDis = sys.neighbourBuildsAvoided();
    if (!vtk.empty()) sys.writeVTP(vtk + "/settled.vtp");

    // discharge
    sys.setWallActive(gate, false);
    const double tOpen = sys.time();
    const long dischargeSteps = static_cast<long>(discharge / sys.dt());
    double particleSteps = 0;
    t0 = now();
    c0 = cpuNow();
    for (long k = 0; k < dischargeSteps; k += 100) {
        particleSteps += double(sys.size()) * 100;
        sys.step(100);
    }
    const double tDis = now() - t0;
    const double cpuDis = cpuNow() - c0;
    const double rateDis = particleSteps / tDis;
    // mass flow rate over the second half of the discharge window (past the start-up)
    double m = 0;
    const double tA = tOpen + 0.5 * discharge, tB = tOpen + discharge;
    for (const OutletRecord& r : sys.outletLog())
        if (r.time > tA && r.time <= tB) m += r.mass;
    const double W = m / (tB - tA);
    // Beverloo: W = C rho_b sqrt(g) (D - k d)^2.5, C 0.58, k 1.5, rho_b = 0.6 rho
    const double Wb = 0.58 * 0.6 * 7400 * std::sqrt(9.81) * std::pow(0.016 - 1.5 * d, 2.5);
    std::printf("discharge: %ld steps, %.3e particle-steps/s, %ld builds (%ld steps past skin/2 without one), %zu particles "
                "left, %zu out; mass flow %.4f kg/s (Beverloo C=0.58 k=1.5 rho_b=0.6 rho: %.4f kg/s)\n",
                dischargeSteps, rateDis, sys.neighbourBuilds() - buildsDis, sys.neighbourBuildsAvoided() - avoidedDis,
                sys.size(), sys.outletLog().size(), W, Wb);
    if (!final.empty()) sys.writeCheckpoint(final);
    const double peak = peakRssMB();
    std::printf("memory: peak RSS %.1f MB, %.0f bytes per particle (peak - baseline %.1f MB)\n", peak,
                (peak - baseRss) * 1024 * 1024 / double(n), baseRss);
    std::printf("RESULT libdem N=%ld threads=%d static=%.4e discharge=%.4e flow=%.5f bytes_per_particle=%.0f "
                "static_cpu=%.4e discharge_cpu=%.4e\n",
                n, threads, rateStatic, rateDis, W, (peak - baseRss) * 1024 * 1024 / double(n),
                double(sys.size()) * double(staticSteps) / std::max(cpuStatic, 1e-300),
                particleSteps / std::max(cpuDis, 1e-300));
    return 0;
}
