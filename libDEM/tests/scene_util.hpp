// A small settling bed used by several tests (restart, threads, history).
#pragma once

#include "dem/system.hpp"

namespace demtest {

struct BedOptions {
    int threads = 1;
    double skin = 0.0;
    int sortEvery = 10;
    std::string rolling = "epsd";
    std::string tangential = "hertzMindlin";
    long count = 300;
    bool contactCandidates = true;
    double density = 7400;  // of the particles' material
};

inline dem::System settlingBed(const BedOptions& o) {
    using namespace dem;
    SystemConfig cfg;
    cfg.threads = o.threads;
    cfg.minParticlesPerThread = 0;  // tests exercise threads on small scenes
    cfg.skin = o.skin;
    cfg.sortEvery = o.sortEvery;
    cfg.model.rolling = o.rolling;
    cfg.model.tangential = o.tangential;
    cfg.contactCandidates = o.contactCandidates;
    cfg.log = [](const std::string&) {};
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, o.density});
    const int wallMat = sys.materials().add({"wall", 2.7e6, 0.3, 7800});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.5;
    pp.rollingFriction = 0.05;
    sys.materials().setDefaultPair(pp);
    PairProperties pw = pp;
    pw.friction = 0.4;  // the wall's friction differs
    sys.materials().setPair(steel, wallMat, pw);
    const double L = 0.012;
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), wallMat, "floor");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitX(), wallMat, "x0");
    sys.walls().addPlane(Vec3(L, 0, 0), -Vec3::UnitX(), wallMat, "x1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitY(), wallMat, "y0");
    sys.walls().addPlane(Vec3(0, L, 0), -Vec3::UnitY(), wallMat, "y1");
    InsertionSpec ins;
    ins.region = Region::box(Vec3(0, 0, 0), Vec3(L, L, 0.03));
    ins.diameter = SizeDistribution::uniform(0.8e-3, 1.2e-3);
    ins.material = steel;
    ins.count = o.count;
    ins.velocity = Vec3(0, 0, -0.2);
    ins.seed = 7;
    sys.addInserter(ins);
    return sys;
}

}  // namespace demtest
