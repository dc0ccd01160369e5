// Coarse graining (Material::coarseGraining = l): a pair of parcels in the geometrically similar
// state of a pair of particles - positions, radii, gaps x l, the same velocities, spins / l, the
// time step x l - feels l^2 times the particles' contact force and l^3 times their torque, every
// step of a collision with sliding, rolling and (wet) a liquid bridge that forms at contact and
// ruptures; its bridge holds l^3 times the liquid. Stress similarity: Bierwisch et al. (2009),
// Radl et al. (2011); the capillary force's l^2: Thakur, Ooi & Ahmadian (2016), Chan & Washino
// (2018). l = 1 is the fine model (the same code, factors of 1).
#include <gtest/gtest.h>

#include "dem/system.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dem;

namespace {

struct Law {
    std::string normal, tangential, rolling, adhesion, capillary;
    // the constant rolling torque is a sign function of the relative spin: where that spin reaches
    // zero the law chatters and amplifies round-off, so its scene keeps the spin away from zero
    double spin = 1.0, rollingFriction = 0.1;
};

// Two spheres of radius R l approaching head-on with an offset (so they slide and roll) and
// spinning; with a liquid bridge law they carry films and form a bridge at contact. wall: the
// first sphere meets a plane wall instead.
System pair(const Law& law, double l, bool wall) {
    SystemConfig cfg;
    cfg.model = {law.normal, law.tangential, law.rolling, law.adhesion};
    cfg.gravity = Vec3::Zero();
    cfg.threads = 1;
    cfg.log = [](const std::string&) {};
    cfg.dt = 2e-6 * l;  // similar time: the contact time scales with l
    cfg.skin = 0.2e-3 * l;
    cfg.wet.capillary = law.capillary.empty() ? "willett" : law.capillary;
    cfg.wet.surfaceTension = 0.06;
    cfg.wet.contactAngle = 0.2;
    cfg.wet.viscosity = 0.002;
    cfg.wet.minGap = 1e-6;
    cfg.wet.waterContent = law.adhesion == "liquidBridge" ? 0.05 : 0.0;
    System sys(cfg);
    Material steel{"steel", 2.7e6, 0.3, 7400};
    steel.coarseGraining = l;
    const int m = sys.materials().add(steel);
    const int w = sys.materials().add({"wall", 2.7e6, 0.3, 7800});
    PairProperties p;
    p.friction = 0.3;
    p.restitution = 0.5;
    p.rollingFriction = law.rollingFriction;
    p.linearKn = 2e3;  // the particles' springs [N/m]: x l for the parcels
    sys.materials().setDefaultPair(p);
    const double R = 0.5e-3 * l;
    if (wall) {
        sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), w, "floor");
        sys.addParticle(Vec3(0, 0, R + 0.02e-3 * l), R, m, Vec3(0.05, 0.02, -0.3), law.spin * Vec3(0, 40, 10) / l);
    } else {
        sys.addParticle(Vec3(0, 0, 0), R, m, Vec3(0.3, 0, 0), law.spin * Vec3(0, 0, 30) / l);
        sys.addParticle(Vec3(2 * R + 0.02e-3 * l, 0.4 * R, 0), R, m, Vec3(-0.3, 0.05, 0), law.spin * Vec3(20, 0, -30) / l);
    }
    return sys;
}

// Runs the particle pair and the parcel pair side by side and returns the largest deviation of the
// parcels' force (torque) from l^2 (l^3) times the particles', relative to the largest particle
// force (torque) of the run; also how many steps had a contact force and a bridge.
struct Similarity {
    double force = 0, torque = 0, liquid = 0;
    int touching = 0, bridged = 0;
};
Similarity compare(const Law& law, double l, bool wall, int steps) {
    System a = pair(law, 1.0, wall), b = pair(law, l, wall);
    Similarity s;
    double fmax = 0, tmax = 0, fdev = 0, tdev = 0;
    const double liquid0 = a.liquidBalance().total();
    for (int k = 0; k < steps; ++k) {
        a.step(1);
        b.step(1);
        for (std::size_t i = 0; i < a.particles().size(); ++i) {
            const Vec3 fa = a.particles().f[i], ta = a.particles().torque[i];
            fmax = std::max(fmax, fa.norm());
            tmax = std::max(tmax, ta.norm());
            fdev = std::max(fdev, (b.particles().f[i] - l * l * fa).norm() / (l * l));
            tdev = std::max(tdev, (b.particles().torque[i] - l * l * l * ta).norm() / (l * l * l));
        }
        s.touching += a.diagnostics().contacts + a.diagnostics().wallContacts > 0;
        if (law.adhesion == "liquidBridge") {
            const WetDiagnostics w = a.wetDiagnostics();
            s.bridged += w.bridges + w.wallBridges > 0;
            const double la = a.liquidBalance().bridge, lb = b.liquidBalance().bridge;
            s.liquid = std::max(s.liquid, std::abs(lb - l * l * l * la) / (l * l * l * liquid0));
        }
    }
    s.force = fdev / fmax;
    s.torque = tmax > 0 ? tdev / tmax : 0;
    return s;
}

void expectSimilar(const Law& law, bool wall, int steps, bool bridge) {
    for (double l : {2.0, 3.0}) {
        const Similarity s = compare(law, l, wall, steps);
        SCOPED_TRACE(law.normal + "/" + law.tangential + "/" + law.rolling + "/" + law.adhesion + " " + law.capillary +
                     (wall ? " wall" : " pair") + " l = " + std::to_string(l));
        EXPECT_GT(s.touching, 20);
        if (bridge) EXPECT_GT(s.bridged, s.touching);  // the bridge outlives the contact
        EXPECT_LT(s.force, 1e-12);
        EXPECT_LT(s.torque, 1e-12);
        EXPECT_LT(s.liquid, 1e-12);
    }
}

}  // namespace

TEST(CoarseGraining, HertzMindlinWithRollingIsSimilarByItself) {
    expectSimilar({"hertz", "hertzMindlin", "epsd", "none", ""}, false, 800, false);
    expectSimilar({"hertz", "hertzMindlin", "epsd", "none", ""}, true, 800, false);
    expectSimilar({"hertz", "mindlinDeresiewicz", "constantTorque", "none", "", 10.0, 0.01}, false, 800, false);
}

TEST(CoarseGraining, LinearSpringsScaleWithTheRatio) {
    expectSimilar({"linear", "hertzMindlin", "none", "none", ""}, false, 800, false);
    expectSimilar({"linear", "hertzMindlin", "none", "none", ""}, true, 800, false);
}

TEST(CoarseGraining, LiquidBridgesGetTheSquareOfTheRatio) {
    for (const char* cap : {"willett", "toroidal", "rabinovich"}) {
        expectSimilar({"hertz", "hertzMindlin", "none", "liquidBridge", cap}, false, 1500, true);
        expectSimilar({"hertz", "hertzMindlin", "none", "liquidBridge", cap}, true, 1500, true);
    }
}

TEST(CoarseGraining, RatioBelowOneIsRefused) {
    SystemConfig cfg;
    cfg.log = [](const std::string&) {};
    System sys(cfg);
    Material m{"steel", 2.7e6, 0.3, 7400};
    m.coarseGraining = 0.5;
    EXPECT_THROW(sys.materials().add(m), InputError);
}

TEST(CoarseGraining, DistributionsScaleWithTheRatio) {
    const SizeDistribution u = SizeDistribution::uniform(1e-3, 2e-3).scaled(2.0);
    EXPECT_DOUBLE_EQ(u.smallest(), 2e-3);
    EXPECT_DOUBLE_EQ(u.largest(), 4e-3);
    const SizeDistribution ln = SizeDistribution::logNormal(std::log(1.5e-3), 0.1, 1e-3, 2e-3).scaled(3.0);
    EXPECT_NEAR(std::exp(ln.p1), 4.5e-3, 1e-15);
    EXPECT_DOUBLE_EQ(ln.p2, 0.1);
    const SizeDistribution d = SizeDistribution::discrete({1e-3, 2e-3}, {1, 1}).scaled(2.0);
    EXPECT_DOUBLE_EQ(d.values[1], 4e-3);
    std::mt19937_64 r1(7), r2(7);
    const SizeDistribution n = SizeDistribution::normal(1.5e-3, 0.2e-3, 1e-3, 2e-3);
    for (int k = 0; k < 100; ++k) EXPECT_NEAR(n.scaled(2.0).sample(r2), 2.0 * n.sample(r1), 1e-18);
}
