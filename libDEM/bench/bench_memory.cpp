// Peak memory of a dense DEM bed: N particles (d 1 mm, the paper's soft steel) packed in a
// box of plane walls under gravity, then 20 steps (neighbour lists and contacts built).
// Measure with /usr/bin/time -v (maximum resident set size), e.g. for N = 1e5 and 2e5:
//   /usr/bin/time -v build/libDEM/bench_memory 100000 2>&1 | grep Maximum
// and extrapolate linearly; README.md "Stability at the extremes" quotes the figures.
#include "dem/system.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    using namespace dem;
    const long n = argc > 1 ? std::atol(argv[1]) : 100000;
    SystemConfig cfg;
    cfg.threads = 1;
    cfg.log = [](const std::string&) {};
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.5;
    sys.materials().setDefaultPair(pp);
    // a square column holding the particles at a solid fraction of ~0.35
    const double d = 1e-3, L = std::cbrt(n * pi / 6 * d * d * d / 0.35 / 2.0), H = 2.0 * L;
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), steel, "floor");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitX(), steel, "x0");
    sys.walls().addPlane(Vec3(L, 0, 0), -Vec3::UnitX(), steel, "x1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitY(), steel, "y0");
    sys.walls().addPlane(Vec3(0, L, 0), -Vec3::UnitY(), steel, "y1");
    InsertionSpec ins;
    ins.region = Region::box(Vec3(0, 0, 0), Vec3(L, L, H));
    ins.diameter = SizeDistribution::constant(d);
    ins.material = steel;
    ins.count = n;
    sys.addInserter(ins);
    sys.step(20);
    std::printf("particles %zu, neighbour pairs %zu, box %.4f x %.4f x %.4f m\n", sys.particleCount(),
                sys.neighbourPairs(), L, L, H);
    return 0;
}
