// A bitwise witness for refactorings of the force loop and the step: the hopper of bench_hopper,
// small, run through filling, settling on the closed gate and a short discharge, with one contact
// law; writes the final checkpoint (positions, velocities, angular velocities, forces, torques,
// liquid, particle and wall contact histories, wet bookkeeping), whose md5sum is the digest.
// Two builds of the same flags that give the same files took the same arithmetic path.
// bitwise_digest.sh runs every scene with 1 and 2 threads and prints the sums.
//
//   bitwise_digest -scene dry|wet|linear -out FILE [-n 3000] [-threads 1] [-settle 0.15] [-discharge 0.08]
//
// dry: Hertz + Hertz-Mindlin; wet: the same with liquid bridges (toroidal, particle and wall
// bridges, w = 0.1); linear: linear spring + Hertz-Mindlin + EPSD rolling resistance.
// minParticlesPerThread is 0 so that -threads 2 really runs two threads on this small scene.
#include "dem/system.hpp"
#include "hopper_scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace dem;

int main(int argc, char** argv) {
    long n = 3000;
    int threads = 1;
    double settle = 0.15, discharge = 0.08;
    std::string scene = "dry", out;
    for (int a = 1; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        if (k == "-n") n = std::atol(argv[a + 1]);
        else if (k == "-threads") threads = std::atoi(argv[a + 1]);
        else if (k == "-settle") settle = std::atof(argv[a + 1]);
        else if (k == "-discharge") discharge = std::atof(argv[a + 1]);
        else if (k == "-scene") scene = argv[a + 1];
        else if (k == "-out") out = argv[a + 1];
        else {
            std::fprintf(stderr, "unknown option %s; valid: -scene -out -n -threads -settle -discharge\n", k.c_str());
            return 2;
        }
    }
    if (out.empty() || (scene != "dry" && scene != "wet" && scene != "linear")) {
        std::fprintf(stderr, "usage: bitwise_digest -scene dry|wet|linear -out FILE [-n N] [-threads T]\n");
        return 2;
    }
    const double E = 2.7e6;
    SystemConfig cfg;
    cfg.threads = threads;
    cfg.minParticlesPerThread = 0;
    cfg.skin = 0.4e-3;
    cfg.dt = bench::hopperTimeStep(E);
    cfg.log = [](const std::string&) {};
    if (scene == "wet") {
        cfg.model.adhesion = "liquidBridge";
        cfg.wet.capillary = "toroidal";
        cfg.wet.surfaceTension = 0.06;
        cfg.wet.waterContent = 0.1;
    }
    if (scene == "linear") {
        cfg.model.normal = "linear";
        cfg.model.rolling = "epsd";
    }
    System sys(cfg);
    const bench::Hopper hop = bench::addHopper(sys, n, E);
    if (scene == "linear") {
        PairProperties pp = sys.materials().pair(0, 0);
        pp.linearKn = 2000.0;  // contact time ~ 5 steps of the Hertz scene's dt
        pp.rollingFriction = 0.1;
        sys.materials().setDefaultPair(pp);
    }
    sys.addInserter(hop.insertion);
    sys.setup();
    sys.step(static_cast<long>(settle / sys.dt()));
    sys.setWallActive(hop.gate, false);
    sys.step(static_cast<long>(discharge / sys.dt()));
    sys.writeCheckpoint(out);
    const Diagnostics dg = sys.diagnostics();
    std::printf("%s threads=%d N=%zu steps=%ld contacts=%ld wallContacts=%ld builds=%ld\n", scene.c_str(), threads,
                sys.size(), static_cast<long>(sys.stepCount()), dg.contacts, dg.wallContacts,
                static_cast<long>(sys.neighbourBuilds()));
    return 0;
}
