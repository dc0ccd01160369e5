// Benchmark: the hopper of bench_hopper (2 mm spheres, conical triangulated hopper, gate),
// dry and wet (adhesion liquidBridge, films from a water content on the volume basis), for each
// capillary model. Every case is built, packed and settled on the closed gate first; then the
// static bed is timed in chunks of -static steps, the cases taking turns (round r times chunk r
// of every case), -repeats rounds; the gates open and the discharge is timed the same way
// (-repeats chunks of -discharge/-repeats s each). Alternating the cases in one run exposes them
// to the same load of a shared machine. Prints particle-steps/s per case (median of the rounds)
// and the ratio dry/case, i.e. the cost of the case per particle-step relative to dry.
//
//   bench_wet_hopper [-n 4000] [-threads 1] [-settle 0.25] [-static 600] [-discharge 0.09]
//                    [-repeats 3] [-models dry,wetOff,willett,toroidal,rabinovich] [-w 0.1,0.3]
//                    [-save PREFIX] [-rebuild relative|absolute]
//
// Models: dry (adhesion none), wetOff (the liquid-bridge law with no liquid: the wet slot
// compiled in and switched off; its results equal dry's bitwise, test
// WetContact.WetSlotSwitchedOffGivesTheDryBitsInAHopper), willett, willettAccurate, toroidal,
// rabinovich. -save PREFIX writes each case's final state to PREFIX_<model>_<w>.ck (a bitwise
// check of an optimisation: cmp the files of two builds).
//
// w = 0.3 by volume is beyond the default pendular limit (saturation 0.45 > 0.3 at porosity
// 0.4, doc/liquid_bridges.md section 6); this benchmark raises the limit to 0.5 explicitly.
#include "dem/system.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "hopper_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cfenv>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace dem;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
// CPU time of the process [s]: on a shared machine the wall time of a chunk includes the time the
// scheduler gave to other jobs; the CPU time does not (cache and memory contention remain).
double cpuNow() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string t;
    while (std::getline(ss, t, ',')) out.push_back(t);
    return out;
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Case {
    std::string model;
    double w = 0.0;
    std::unique_ptr<System> sys;
    int gate = -1;
    double total0 = 0.0;
    std::vector<double> staticRates, dischargeRates;        // particle-steps per wall second
    std::vector<double> staticCpuRates, dischargeCpuRates;  // ... per CPU second
    long bridges = 0, wallBridges = 0;
    long buildsStatic = 0, buildsDischarge = 0;  // neighbour-list builds in the timed phases
};

// Builds the scene, packs and settles it on the closed gate.
bool relativeRebuild = true;  // -rebuild absolute: SystemConfig::relativeRebuild off

void build(Case& c, long n, int threads, double settle) {
    const double E = 2.7e6;
    SystemConfig cfg;
    cfg.threads = threads;
    cfg.skin = 0.4e-3;
    cfg.relativeRebuild = relativeRebuild;
    cfg.dt = bench::hopperTimeStep(E);
    cfg.log = [](const std::string&) {};
    if (c.model != "dry") {
        cfg.model.adhesion = "liquidBridge";
        cfg.wet.capillary = c.model == "wetOff" ? "willett" : c.model;
        cfg.wet.surfaceTension = 0.06;
        cfg.wet.waterContent = c.w;
        if (std::getenv("BENCH_NO_WALL_BRIDGES")) cfg.wet.wallBridges = false;
        cfg.wet.pendular.max_saturation = 0.5;  // w = 0.3 is funicular by the default limit (see header)
    }
    c.sys = std::make_unique<System>(cfg);
    System& sys = *c.sys;
    const bench::Hopper hop = bench::addHopper(sys, n, E);  // the dry benchmark's hopper
    c.gate = hop.gate;
    sys.addInserter(hop.insertion);
    sys.setup();
    c.total0 = sys.liquidBalance().total();
    sys.step(static_cast<long>(settle / sys.dt()));
}

// Steps a chunk; appends its particle-steps per wall second and per CPU second.
void timedChunk(System& sys, long steps, std::vector<double>& wall, std::vector<double>& cpu) {
    const double ps = double(sys.size()) * double(steps);
    const double t0 = now(), c0 = cpuNow();
    sys.step(steps);
    const double c1 = cpuNow(), t1 = now();
    wall.push_back(ps / (t1 - t0));
    cpu.push_back(ps / (c1 - c0));
}
}  // namespace

int main(int argc, char** argv) {
    long n = 4000, staticSteps = 600;
    int threads = 1, repeats = 3;
    double settle = 0.25, discharge = 0.09;
    std::string save;
    std::vector<std::string> models = {"dry", "wetOff", "willett", "toroidal", "rabinovich"};
    std::vector<double> ws = {0.1, 0.3};
    for (int a = 1; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        if (k == "-n") n = std::atol(argv[a + 1]);
        else if (k == "-threads") threads = std::atoi(argv[a + 1]);
        else if (k == "-settle") settle = std::atof(argv[a + 1]);
        else if (k == "-static") staticSteps = std::atol(argv[a + 1]);
        else if (k == "-discharge") discharge = std::atof(argv[a + 1]);
        else if (k == "-repeats") repeats = std::atoi(argv[a + 1]);
        else if (k == "-save") save = argv[a + 1];
        else if (k == "-rebuild") {
            const std::string v = argv[a + 1];
            if (v != "relative" && v != "absolute") {
                std::fprintf(stderr, "-rebuild %s: valid: relative absolute\n", v.c_str());
                return 1;
            }
            relativeRebuild = v == "relative";
        }
        else if (k == "-models") models = split(argv[a + 1]);
        else if (k == "-w") {
            ws.clear();
            for (const std::string& s : split(argv[a + 1])) ws.push_back(std::atof(s.c_str()));
        } else {
            std::fprintf(stderr,
                         "unknown option %s; valid: -n -threads -settle -static -discharge -repeats -models -w -save -rebuild\n",
                         k.c_str());
            return 2;
        }
    }
    if (repeats < 1) {
        std::fprintf(stderr, "-repeats must be >= 1\n");
        return 2;
    }
    // BENCH_FPE=1: trap invalid operations, division by zero and overflow, as OpenFOAM does
    // (FOAM_SIGFPE) when libDEM runs inside wetDEMFoam
    if (std::getenv("BENCH_FPE")) feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    std::vector<Case> cases;
    for (const std::string& m : models) {
        if (m == "dry" || m == "wetOff") {
            cases.push_back(Case{m, 0.0, nullptr});
            continue;
        }
        for (double w : ws) cases.push_back(Case{m, w, nullptr});
    }
    for (Case& c : cases) {
        build(c, n, threads, settle);
        std::printf("settled %s w=%.2f: %zu particles, %ld steps\n", c.model.c_str(), c.w, c.sys->size(), c.sys->stepCount());
        std::fflush(stdout);
    }
    for (Case& c : cases) c.buildsStatic = c.sys->neighbourBuilds();
    for (int r = 0; r < repeats; ++r)
        for (Case& c : cases) timedChunk(*c.sys, staticSteps, c.staticRates, c.staticCpuRates);
    for (Case& c : cases) {
        c.buildsStatic = c.sys->neighbourBuilds() - c.buildsStatic;
        c.buildsDischarge = c.sys->neighbourBuilds();
        const WetDiagnostics wd = c.sys->wetDiagnostics();
        c.bridges = wd.bridges;
        c.wallBridges = wd.wallBridges;
        c.sys->setWallActive(c.gate, false);
    }
    const long chunk = static_cast<long>(discharge / repeats / cases.front().sys->dt());
    // BENCH_PHASE_CLOCK=1: the monotonic clock at the start of the discharge on stderr, so that a
    // profile of the discharge alone can be cut out (perf record -k CLOCK_MONOTONIC, perf report --time)
    if (std::getenv("BENCH_PHASE_CLOCK")) {
        timespec t;
        clock_gettime(CLOCK_MONOTONIC, &t);
        std::fprintf(stderr, "discharge starts at %ld.%06ld\n", static_cast<long>(t.tv_sec), t.tv_nsec / 1000);
    }
    for (int r = 0; r < repeats; ++r)
        for (Case& c : cases) timedChunk(*c.sys, chunk, c.dischargeRates, c.dischargeCpuRates);
    for (Case& c : cases) c.buildsDischarge = c.sys->neighbourBuilds() - c.buildsDischarge;
    double dry[4] = {0, 0, 0, 0};
    const Case* dryCase = nullptr;
    for (const Case& c : cases)
        if (c.model == "dry") {
            dryCase = &c;
            dry[0] = median(c.staticRates);
            dry[1] = median(c.dischargeRates);
            dry[2] = median(c.staticCpuRates);
            dry[3] = median(c.dischargeCpuRates);
        }
    std::printf("# %d rounds of %ld static steps and %ld discharge steps per case, alternating; medians; "
                "rates in particle-steps per wall second and per CPU second, ratio dry/this\n",
                repeats, staticSteps, chunk);
    for (const Case& c : cases) {
        const double r[4] = {median(c.staticRates), median(c.dischargeRates), median(c.staticCpuRates),
                             median(c.dischargeCpuRates)};
        auto ratio = [&](int k) { return dry[k] > 0 ? dry[k] / r[k] : 0.0; };
        // the ratio within each round (the dry chunk and this case's, seconds apart: the host's
        // swings, which last longer, mostly cancel), median over the rounds; CPU rates
        auto roundRatio = [&](const std::vector<double> Case::*rates) {
            if (!dryCase) return 0.0;
            const std::vector<double>& a = dryCase->*rates;
            const std::vector<double>& b = c.*rates;
            std::vector<double> q;
            for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) q.push_back(a[k] / b[k]);
            return q.empty() ? 0.0 : median(q);
        };
        const double err = c.total0 > 0 ? std::abs(c.sys->liquidBalance().total() - c.total0) / c.total0 : 0.0;
        std::printf("RESULT wet_hopper N=%ld threads=%d model=%s w=%.2f static=%.4e (dry/this %.2f) discharge=%.4e "
                    "(dry/this %.2f) cpu: static=%.4e (dry/this %.2f) discharge=%.4e (dry/this %.2f) bridges=%ld "
                    "wall_bridges=%ld liquid_balance_err=%.1e builds: static=%ld discharge=%ld "
                    "round_ratio_cpu: static=%.2f discharge=%.2f\n",
                    n, threads, c.model.c_str(), c.w, r[0], ratio(0), r[1], ratio(1), r[2], ratio(2), r[3], ratio(3),
                    c.bridges, c.wallBridges, err, c.buildsStatic, c.buildsDischarge,
                    roundRatio(&Case::staticCpuRates), roundRatio(&Case::dischargeCpuRates));
        if (!save.empty()) {
            char name[64];
            std::snprintf(name, sizeof name, "_%s_%.2f.ck", c.model.c_str(), c.w);
            c.sys->writeCheckpoint(save + name);
        }
    }
    return 0;
}
