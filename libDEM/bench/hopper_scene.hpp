// The benchmark hopper of issue 3, shared by bench_hopper, bench_cost_vs_n and bench_wet_hopper:
// 2 mm spheres (rho 7400, E given, nu 0.3) in a conical hopper (cylinder radius 40 mm, cone
// half-angle 30 deg, orifice 16 mm, triangulated walls) on a gate disc, e 0.5 and mu 0.3 for every
// pair, an outlet 30 mm below the orifice. The cylinder is sized for n spheres at 25 % solid
// fraction (random sequential insertion reaches ~30 %).
#pragma once

#include "dem/system.hpp"
#include "dem/walls/triangle_mesh.hpp"

namespace bench {

struct Hopper {
    dem::TriangleMesh mesh;
    int gate = -1;              // the wall index of the gate (setWallActive(gate, false) opens it)
    dem::InsertionSpec insertion;  // n spheres in the column (not added: a loaded bed needs none)
    double coneTop = 0.0, columnHeight = 0.0, cylinderHeight = 0.0;
    double diameter = 2e-3;
};

// the benchmarks' time step: 0.2 of the Rayleigh time of the 2 mm spheres
inline double hopperTimeStep(double E) { return 0.2 * dem::System::rayleighTime(1e-3, 7400, E, 0.3); }

// materials, walls and outlet of the hopper into sys (before sys.setup())
inline Hopper addHopper(dem::System& sys, long n, double E) {
    using namespace dem;
    Hopper h;
    const int steel = sys.materials().add({"steel", E, 0.3, 7400});
    const int wallMat = sys.materials().add({"wall", E, 0.3, 7400});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.5;
    sys.materials().setDefaultPair(pp);
    HopperGeometry hg;
    hg.cylinderRadius = 0.040;
    hg.halfAngle = 30.0 * pi / 180.0;
    hg.orificeRadius = 0.008;
    const double d = h.diameter;
    const double solidVolume = double(n) * pi / 6 * d * d * d;
    h.columnHeight = solidVolume / 0.25 / (pi * hg.cylinderRadius * hg.cylinderRadius);
    hg.cylinderHeight = h.columnHeight + 0.02;
    hg.zOrifice = 0.0;
    h.cylinderHeight = hg.cylinderHeight;
    h.mesh = makeConicalHopperMesh(hg);
    sys.walls().addTriangleMesh(h.mesh.vertices, h.mesh.triangles, wallMat, "hopper");
    h.gate = sys.walls().addDisc(Vec3(0, 0, 0), Vec3::UnitZ(), 0.0, 0.012, wallMat, "gate");
    h.coneTop = hg.coneHeight();
    sys.addOutlet(Region::box(Vec3(-1, -1, -1), Vec3(1, 1, -0.03)), "below");
    h.insertion.region = Region::cylinder(Vec3(0, 0, h.coneTop), Vec3::UnitZ(), hg.cylinderRadius - 0.5e-3, h.columnHeight);
    h.insertion.diameter = SizeDistribution::constant(d);
    h.insertion.material = steel;
    h.insertion.count = n;
    h.insertion.maxAttempts = 2000;
    return h;
}

}  // namespace bench
