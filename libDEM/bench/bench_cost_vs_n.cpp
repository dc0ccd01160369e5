// Cost per particle-step against N in one process (issue 3's flatness target: within 20 % from
// 10,000 to 160,000 particles). The settled beds of bench/cost_vs_n.sh (DIR/settled_E2.7e6_N.chk)
// are loaded side by side and stepped in interleaved chunks of about the same work (-chunk
// particle-steps each), the scene with the least CPU time in the phase going next, so that every
// size sees the same phases of a shared machine whose speed swings by tens of percent within
// seconds - separate runs one after the other do not (cost_vs_n.sh's per-round ratios spread over
// 0.9-1.7). Each scene runs the static bed (-static steps on the closed gate), then the gate opens
// and it discharges for -discharge seconds; CPU time is counted per scene.
//
// Equal CPU shares: a smaller scene finishes a phase long before the largest one (10,000
// particles 16 times sooner than 160,000), so it repeats the phase from a checkpoint of the
// phase's start (the same steps, bitwise, each time: restart equality) until the largest scene
// is through; its cost is that of all its passes, spread over the whole phase. (Stepping the
// sizes pass for pass instead sampled the small scene's cost in a few short windows: 10,000's
// static cost moved by 25 % between runs.) Every pass starts from a load, so the first, too; the
// loads are not timed, the first step's list build is.
//
//   bench_cost_vs_n DIR N1 N2 ... [-static 1500] [-discharge 0.2] [-chunk 2e6]
//   e.g. build/libDEM/bench_cost_vs_n /tmp/dem_beds 10000 160000
//
// One thread. The scenes' caches are cold at the start of each chunk (the other scenes ran in
// between): with chunks of 2e6 particle-steps (200 steps of 10,000 particles) that is one step in
// a couple of hundred. The phases' start checkpoints go to $TMPDIR (or /tmp) and are removed.
#include "dem/system.hpp"
#include "hopper_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>
#include <vector>

using namespace dem;

namespace {
double cpuNow() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Scene {
    long n = 0;
    std::unique_ptr<System> sys;
    int gate = -1;
    long done = 0;            // steps of the current pass
    int passes[2] = {0, 0};   // complete passes of each phase
    std::vector<double> passCost[2];  // CPU time per particle-step of each pass
    double passCpu = 0, passWork = 0;
    std::string start;        // checkpoint of the current phase's start
    double cpu[2] = {0, 0};   // static, discharge
    double work[2] = {0, 0};  // particle-steps
    double contactWork[2] = {0, 0};  // contact-steps (particle and wall contacts after each chunk, x its steps)
    long listBuilds[2] = {0, 0}, candidateBuilds[2] = {0, 0};  // per phase
};

std::unique_ptr<System> makeSystem() {
    const double E = 2.7e6;  // the beds' (cost_vs_n.sh)
    SystemConfig cfg;
    cfg.threads = 1;
    cfg.skin = 0.4e-3;
    cfg.timeStepFraction = 0.2;
    cfg.dt = bench::hopperTimeStep(E);
    cfg.log = [](const std::string&) {};
    return std::make_unique<System>(cfg);
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_cost_vs_n DIR N1 N2 ... [-static 1500] [-discharge 0.2] [-chunk 2e6]\n");
        return 2;
    }
    const std::string dir = argv[1];
    long staticSteps = 1500;
    double discharge = 0.2, chunk = 2e6;
    std::vector<long> sizes;
    for (int a = 2; a < argc; ++a) {
        const std::string k = argv[a];
        if (k[0] == '-') {
            if (a + 1 >= argc) {
                std::fprintf(stderr, "bench_cost_vs_n: %s needs a value\n", k.c_str());
                return 2;
            }
            const char* v = argv[++a];
            if (k == "-static") staticSteps = std::atol(v);
            else if (k == "-discharge") discharge = std::atof(v);
            else if (k == "-chunk") chunk = std::atof(v);
            else {
                std::fprintf(stderr, "bench_cost_vs_n: unknown option %s; valid: -static -discharge -chunk\n", k.c_str());
                return 2;
            }
        } else {
            const long n = std::atol(k.c_str());
            if (n <= 0) {
                std::fprintf(stderr, "bench_cost_vs_n: a size must be a positive integer, got '%s'\n", k.c_str());
                return 2;
            }
            sizes.push_back(n);
        }
    }
    if (sizes.size() < 2 || staticSteps < 1 || !(discharge >= 0.0) || !(chunk >= 1.0)) {
        std::fprintf(stderr, "bench_cost_vs_n: give two sizes or more, -static >= 1, -discharge >= 0, -chunk >= 1\n");
        return 2;
    }
    std::vector<Scene> scenes(sizes.size());
    for (std::size_t s = 0; s < sizes.size(); ++s) {
        Scene& sc = scenes[s];
        sc.n = sizes[s];
        const std::string path = dir + "/settled_E2.7e6_" + std::to_string(sc.n) + ".chk";
        struct stat st;
        if (stat(path.c_str(), &st) != 0) {
            std::fprintf(stderr,
                         "bench_cost_vs_n: no settled bed %s; make it with libDEM/bench/cost_vs_n.sh "
                         "(it settles each size once)\n",
                         path.c_str());
            return 1;
        }
        sc.sys = makeSystem();
        sc.gate = bench::addHopper(*sc.sys, sc.n, 2.7e6).gate;
        sc.sys->setup();
        sc.sys->readCheckpoint(path);
        std::printf("loaded %s: %zu particles\n", path.c_str(), sc.sys->size());
    }
    const long dischargeSteps = static_cast<long>(discharge / scenes[0].sys->dt());
    const char* tmp = std::getenv("TMPDIR");
    const std::string tmpDir = tmp && *tmp ? tmp : "/tmp";
    auto load = [&](Scene& sc, int phase) {
        sc.sys->readCheckpoint(sc.start);
        sc.sys->setWallActive(sc.gate, phase == 0);
        sc.done = 0;
        sc.passCpu = sc.passWork = 0;
    };
    for (int phase = 0; phase < 2; ++phase) {
        const long steps = phase == 0 ? staticSteps : dischargeSteps;
        if (steps == 0) break;
        for (Scene& sc : scenes) {
            char name[4096];
            std::snprintf(name, sizeof name, "%s/bench_cost_vs_n_%ld_XXXXXX", tmpDir.c_str(), sc.n);
            const int fd = mkstemp(name);
            if (fd < 0) {
                std::fprintf(stderr, "bench_cost_vs_n: cannot create a checkpoint in %s (set TMPDIR)\n", tmpDir.c_str());
                return 1;
            }
            close(fd);
            if (!sc.start.empty()) std::remove(sc.start.c_str());
            sc.start = name;
            sc.sys->writeCheckpoint(sc.start);
            load(sc, phase);
        }
        for (;;) {
            // a pass that is started is finished; a new one starts while some scene has none
            const bool firstPassesOpen =
                std::any_of(scenes.begin(), scenes.end(), [&](const Scene& sc) { return sc.passes[phase] == 0; });
            Scene* next = nullptr;  // the scene with the least CPU time in this phase
            for (Scene& sc : scenes) {
                const bool running = sc.done > 0 || firstPassesOpen;
                if (running && (!next || sc.cpu[phase] < next->cpu[phase])) next = &sc;
            }
            if (!next) break;
            if (next->done == 0 && next->passes[phase] > 0) load(*next, phase);  // a pass more
            const long k = std::min(steps - next->done,
                                    std::max(1L, std::lround(chunk / double(std::max<std::size_t>(next->sys->size(), 1)))));
            const double w = double(next->sys->size()) * double(k);
            const long lb = next->sys->neighbourBuilds(), cb = next->sys->contactCandidateBuilds();
            const double c0 = cpuNow();
            next->sys->step(k);
            const double c = cpuNow() - c0;
            next->cpu[phase] += c;
            next->work[phase] += w;
            next->passCpu += c;
            next->passWork += w;
            next->listBuilds[phase] += next->sys->neighbourBuilds() - lb;
            next->candidateBuilds[phase] += next->sys->contactCandidateBuilds() - cb;
            next->done += k;
            const Diagnostics d = next->sys->diagnostics();  // (not timed)
            next->contactWork[phase] += double(d.contacts + d.wallContacts) * double(k);
            if (next->done == steps) {
                ++next->passes[phase];
                next->passCost[phase].push_back(next->passCpu / next->passWork);
                next->done = 0;
            }
        }
    }
    for (Scene& sc : scenes)
        if (!sc.start.empty()) std::remove(sc.start.c_str());
    // A taller bed is a different bed: its particles have more contacts each (10k: 2.6 + 0.17 wall,
    // 160k: 3.05 + 0.07 after settling), so the cost per contact-step is printed beside the cost
    // per particle-step (the target's measure)
    // the cheapest and the dearest pass of a phase [ns per particle-step]
    auto spread = [](const Scene& sc, int ph) {
        const std::vector<double>& c = sc.passCost[ph];
        if (c.empty()) return std::pair<double, double>(0.0, 0.0);
        const auto mm = std::minmax_element(c.begin(), c.end());
        return std::pair<double, double>(1e9 * *mm.first, 1e9 * *mm.second);
    };
    for (const Scene& sc : scenes) {
        const auto s0 = spread(sc, 0), s1 = spread(sc, 1);
        std::printf("N %7ld static %6.1f ns discharge %6.1f ns per CPU particle-step; contacts per particle %.2f / %.2f, "
                    "%5.1f / %5.1f ns per contact-step (%zu particles left); passes %d / %d (per pass %.1f-%.1f / "
                    "%.1f-%.1f ns); list builds %ld / %ld, contact candidate builds %ld / %ld (all passes)\n",
                    sc.n, 1e9 * sc.cpu[0] / sc.work[0], 1e9 * sc.cpu[1] / std::max(sc.work[1], 1.0),
                    sc.contactWork[0] / sc.work[0], sc.contactWork[1] / std::max(sc.work[1], 1.0),
                    1e9 * sc.cpu[0] / std::max(sc.contactWork[0], 1.0), 1e9 * sc.cpu[1] / std::max(sc.contactWork[1], 1.0),
                    sc.sys->size(), sc.passes[0], sc.passes[1], s0.first, s0.second, s1.first, s1.second,
                    sc.listBuilds[0], sc.listBuilds[1], sc.candidateBuilds[0], sc.candidateBuilds[1]);
    }
    const Scene &first = scenes.front(), &last = scenes.back();
    auto perStep = [](const Scene& sc, int ph) { return sc.cpu[ph] / std::max(sc.work[ph], 1.0); };
    auto perContact = [](const Scene& sc, int ph) { return sc.cpu[ph] / std::max(sc.contactWork[ph], 1.0); };
    // -discharge 0: the static bed alone (its ratios printed as 0)
    auto ratio = [&](double a, double b) { return dischargeSteps > 0 || b > 0.0 ? a / b : 0.0; };
    std::printf("RESULT cost_vs_n_interleaved %ld -> %ld: static x %.3f, discharge x %.3f (target <= 1.20); "
                "per contact-step: static x %.3f, discharge x %.3f\n",
                first.n, last.n, perStep(last, 0) / perStep(first, 0), ratio(perStep(last, 1), perStep(first, 1)),
                perContact(last, 0) / perContact(first, 0), ratio(perContact(last, 1), perContact(first, 1)));
    return 0;
}
