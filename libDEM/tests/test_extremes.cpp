// Stability at the extremes (issue 8), DEM only: each scene either runs with physical
// results inside the stated bounds or stops with a StabilityError/InputError naming the
// cause. The coupled extremes are in tests/extremes.sh of the project.
#include "dem/bridge/viscous.hpp"
#include "dem/system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace dem;

namespace {

const double R = 0.5e-3;

SystemConfig quiet() {
    SystemConfig c;
    c.log = [](const std::string&) {};
    c.threads = 1;
    return c;
}

PairProperties pair(double e) {
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = e;
    return pp;
}

// A 6 mm box of plane walls with 200 particles (d 0.8-1.2 mm) poured at 0.2 m/s.
System box(SystemConfig cfg, double E) {
    System sys(cfg);
    const int steel = sys.materials().add({"steel", E, 0.3, 7400});
    sys.materials().setDefaultPair(pair(0.5));
    const double L = 0.006;
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), steel, "floor");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitX(), steel, "x0");
    sys.walls().addPlane(Vec3(L, 0, 0), -Vec3::UnitX(), steel, "x1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitY(), steel, "y0");
    sys.walls().addPlane(Vec3(0, L, 0), -Vec3::UnitY(), steel, "y1");
    sys.walls().addPlane(Vec3(0, 0, 0.03), -Vec3::UnitZ(), steel, "lid");
    InsertionSpec ins;
    ins.region = Region::box(Vec3(0, 0, 0), Vec3(L, L, 0.03));
    ins.diameter = SizeDistribution::uniform(0.8e-3, 1.2e-3);
    ins.material = steel;
    ins.count = 200;
    ins.velocity = Vec3(0, 0, -0.2);
    ins.seed = 3;
    sys.addInserter(ins);
    return sys;
}

// every particle centre at least 0.5 R_i inside the box (none through a wall)
void expectInsideBox(const System& sys, double L, double H) {
    const Particles& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double h = 0.5 * p.radius[i];
        ASSERT_TRUE(p.x[i].allFinite() && p.v[i].allFinite()) << "particle " << p.id[i];
        EXPECT_TRUE(p.x[i].x() > h && p.x[i].x() < L - h && p.x[i].y() > h && p.x[i].y() < L - h &&
                    p.x[i].z() > h && p.x[i].z() < H - h)
            << "particle " << p.id[i] << " at " << p.x[i].transpose();
    }
}

// restitution of a sphere hitting a plane at v (g = 0)
double restitution(SystemConfig cfg, double E, double v) {
    cfg.gravity = Vec3::Zero();
    System sys(cfg);
    const int m = sys.materials().add({"steel", E, 0.3, 7400});
    sys.materials().setDefaultPair(pair(0.5));
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), m, "floor");
    sys.addParticle(Vec3(0, 0, 1.01 * R), R, m, Vec3(0, 0, -v));
    sys.setup();
    for (int k = 0; k < 100000 && !(sys.particles().v[0].z() > 0 && sys.particles().x[0].z() > 1.01 * R); ++k)
        sys.step();
    return sys.particles().v[0].z() / v;
}

}  // namespace

// Real steel (E 2e11): the soft particles' step (1e-5 s, 19 x the Rayleigh time) is refused
// naming both times; at the default 0.2 x Rayleigh time the restitution is the target 0.5.
TEST(Extremes, SteelStiffnessTooLargeStepIsRefusedDefaultStepIsRight) {
    SystemConfig c = quiet();
    c.dt = 1e-5;
    System sys = box(c, 2e11);
    try {
        sys.setup();
        FAIL() << "expected StabilityError";
    } catch (const StabilityError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("exceeds the hard limit"), std::string::npos) << m;
        EXPECT_NE(m.find("Rayleigh time 4.21"), std::string::npos) << m;  // 0.4 mm steel: 4.215e-7 s
    }
    EXPECT_NEAR(restitution(quiet(), 2e11, 1.0), 0.5, 0.01);
}

// The time step at 0.9 and 1.1 of the hard bound. With the default bound (1.0 x Rayleigh time
// of the smallest particle) 1.1 is refused; at 0.9 a bed poured from 3 cm (impacts up to
// 0.8 m/s, a Hertz contact of only ~2.5 steps) overshoots: the guard stops at the first step
// beyond maxOverlapRatio, naming the particle, the wall and the time step as the likely cause.
// With the tutorials' bound 0.5, at 0.9 of it (0.45 x Rayleigh time) the same bed settles
// inside the box with overlaps below 20 % of a radius (Hertz at 0.8 m/s: 17 %) and the kinetic
// energy falls below 1e-6 of the potential energy released; a wall impact at 0.3 m/s keeps its
// restitution 0.5 within 0.05.
TEST(Extremes, TimeStepAtPoint9And1Point1OfTheHardBound) {
    const double tR = System::rayleighTime(0.4e-3, 7400, 2.7e6, 0.3);
    {
        SystemConfig c = quiet();
        c.dt = 1.1 * tR;
        System sys = box(c, 2.7e6);
        EXPECT_THROW(sys.setup(), StabilityError);
    }
    {
        SystemConfig c = quiet();
        c.dt = 0.9 * tR;
        System sys = box(c, 2.7e6);
        try {
            sys.step(static_cast<long>(0.4 / c.dt));
            FAIL() << "expected the guard to stop the run";
        } catch (const StabilityError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("overlap beyond the bound"), std::string::npos) << m;
            EXPECT_NE(m.find(" id "), std::string::npos) << m;
            EXPECT_NE(m.find("Likely cause: time step too large"), std::string::npos) << m;
        }
    }
    SystemConfig c = quiet();
    c.timeStepHardLimit = 0.5;
    c.dt = 0.9 * 0.5 * tR;
    int warnings = 0;
    c.log = [&](const std::string& m) { warnings += m.find("warning") != std::string::npos; };
    System sys = box(c, 2.7e6);
    sys.setup();
    EXPECT_EQ(warnings, 1);  // above the safety fraction 0.2
    sys.step(1);
    const double pe0 = sys.diagnostics().potential;
    double maxOverlap = 0;
    const long steps = static_cast<long>(0.4 / c.dt);
    for (long k = 0; k < steps; k += 100) {
        sys.step(100);
        maxOverlap = std::max(maxOverlap, sys.diagnostics().maxOverlapRatio);
    }
    const Diagnostics d = sys.diagnostics();
    EXPECT_EQ(d.particles, 200u);
    expectInsideBox(sys, 0.006, 0.03);
    EXPECT_LT(maxOverlap, 0.2);
    EXPECT_LT(d.kineticTranslational + d.kineticRotational, 1e-6 * (pe0 - d.potential));
    std::printf("0.45 x Rayleigh time: max overlap ratio %.4f, kinetic/released %.3e\n", maxOverlap,
                (d.kineticTranslational + d.kineticRotational) / (pe0 - d.potential));
    SystemConfig ci = quiet();
    ci.timeStepHardLimit = 0.5;
    ci.dt = 0.45 * System::rayleighTime(R, 7400, 2.7e6, 0.3);
    const double e = restitution(ci, 2.7e6, 0.3);
    std::printf("0.45 x Rayleigh time: restitution %.4f (target 0.5)\n", e);
    EXPECT_NEAR(e, 0.5, 0.05);
}

// Two spheres placed overlapping by 20 % of the radius, and one 20 % into the floor (g = 0,
// restitution 0.5): they push apart without a stop (the guard's bound is 50 %), the total
// momentum of the pair stays zero, the kinetic energy released is below the Hertz energy
// stored, 8/15 E* sqrt(R*) delta^2.5 (Johnson 1985), and nothing crosses the floor.
// At 60 % (beyond the bound) the first step stops naming both particles.
TEST(Extremes, InitialOverlapOf20PercentRelaxesWithBoundedEnergy) {
    for (const double E : {2.7e6, 2e11}) {
        SystemConfig c = quiet();
        c.gravity = Vec3::Zero();
        System sys(c);
        const int m = sys.materials().add({"steel", E, 0.3, 7400});
        sys.materials().setDefaultPair(pair(0.5));
        sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), m, "floor");
        const double delta = 0.2 * R;
        sys.addParticle(Vec3(0, 0, 0.01), R, m);
        sys.addParticle(Vec3(2 * R - delta, 0, 0.01), R, m);
        sys.addParticle(Vec3(0.005, 0, R - delta), R, m);
        sys.step(20000);
        const Particles& p = sys.particles();
        const double Estar = E / (2 * (1 - 0.09));
        const double mass = 7400 * 4.0 / 3.0 * pi * R * R * R;
        const double Upair = 8.0 / 15.0 * Estar * std::sqrt(0.5 * R) * std::pow(delta, 2.5);
        const double Uwall = 8.0 / 15.0 * (2 * Estar) * std::sqrt(R) * std::pow(delta, 2.5);
        const Index a = sys.indexOf(0), b = sys.indexOf(1), w = sys.indexOf(2);
        const double kePair = 0.5 * mass * (p.v[a].squaredNorm() + p.v[b].squaredNorm());
        const double keWall = 0.5 * mass * p.v[w].squaredNorm();
        EXPECT_GT((p.x[a] - p.x[b]).norm(), 2 * R) << "E " << E;
        EXPECT_LT((p.v[a] + p.v[b]).norm() * mass, 1e-12 * mass * p.v[a].norm() + 1e-300) << "E " << E;
        EXPECT_GT(kePair, 0.01 * Upair);
        EXPECT_LT(kePair, Upair) << "E " << E;
        EXPECT_LT(keWall, Uwall) << "E " << E;
        EXPECT_GT(p.x[w].z(), R) << "E " << E;
        EXPECT_GT(p.v[w].z(), 0) << "E " << E;
    }
    SystemConfig c = quiet();
    c.gravity = Vec3::Zero();
    System sys(c);
    const int m = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    sys.materials().setDefaultPair(pair(0.5));
    sys.addParticle(Vec3(0, 0, 0), R, m);
    sys.addParticle(Vec3(2 * R - 0.6 * R, 0, 0), R, m);
    try {
        sys.step(1);
        FAIL() << "expected StabilityError";
    } catch (const StabilityError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("particle id 0"), std::string::npos) << msg;
        EXPECT_NE(msg.find("id 1"), std::string::npos) << msg;
    }
}

// A single particle: in zero gravity it moves uniformly, x = x0 + v t; under gravity velocity
// Verlet is exact for constant acceleration but for its start: the forces are first computed
// in step 1, after its first half kick, so the velocity lags by g dt/2 for good:
// v = g (t - dt/2), z = z0 + 1/2 g t (t - dt) (to round-off, 1e-12 m).
TEST(Extremes, SingleParticleZeroGravityAndFreeFallAreExact) {
    for (const double g : {0.0, -9.81}) {
        SystemConfig c = quiet();
        c.gravity = Vec3(0, 0, g);
        c.dt = 1e-5;
        System sys(c);
        const int m = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        sys.addParticle(Vec3(0, 0, 0), R, m, Vec3(0.1, 0, 0));
        sys.step(10000);
        const double t = sys.time();
        const Vec3 x = sys.particles().x[0];
        EXPECT_NEAR(x.x(), 0.1 * t, 1e-12);
        EXPECT_NEAR(x.z(), 0.5 * g * t * (t - c.dt), 1e-12);
        EXPECT_NEAR(sys.particles().v[0].z(), g * (t - 0.5 * c.dt), 1e-12);
    }
}

// No particles: dt 0 (a fraction of no particle's Rayleigh time) is an InputError naming the
// cause; with dt given the empty scene steps, and a particle added later falls correctly.
TEST(Extremes, NoParticles) {
    {
        SystemConfig c = quiet();
        System sys(c);
        sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        try {
            sys.setup();
            FAIL() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("no particles or inserters"), std::string::npos) << e.what();
        }
    }
    SystemConfig c = quiet();
    c.dt = 1e-5;
    System sys(c);
    const int m = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    sys.materials().setDefaultPair(pair(0.5));
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), m, "floor");
    sys.step(1000);
    EXPECT_NEAR(sys.time(), 1e-2, 1e-12);
    EXPECT_EQ(sys.diagnostics().particles, 0u);
    sys.addParticle(Vec3(0, 0, 0.01), R, m);
    sys.step(1000);
    EXPECT_NEAR(sys.particles().x[0].z(), 0.01 - 0.5 * 9.81 * 1e-2 * (1e-2 - 1e-5), 1e-12);  // see above
}

// Gaps tending to zero under lubrication: two wet spheres (bridge liquid 1 and 100 x water)
// driven together at 0.2 m/s through h -> 0 into contact. The step is lowered to half the
// viscous time for the viscous one (logged); nothing stops, no NaN, momentum of the pair
// stays zero, overlaps stay below 5 % of R, the viscous force never exceeds
// c_n(h_min) |v_n| (eq. 5 at the roughness gap), and no energy is created.
TEST(Extremes, LubricationGapToZero) {
    for (const double eta : {1e-3, 0.1}) {
        SystemConfig c = quiet();
        c.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
        c.gravity = Vec3::Zero();
        c.wet.capillary = "willett";
        c.wet.surfaceTension = 0.06;
        c.wet.viscosity = eta;
        c.wet.waterContent = 0.05;
        std::string log;
        c.log = [&](const std::string& m) { log += m + "\n"; };
        System sys(c);
        const int m = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        sys.materials().setDefaultPair(pair(0.5));
        const double v = 0.1;
        sys.addParticle(Vec3(0, 0, 0), R, m, Vec3(v, 0, 0));
        sys.addParticle(Vec3(2 * R + 20e-6, 0, 0), R, m, Vec3(-v, 0, 0));
        sys.setup();
        const double mass = 7400 * 4.0 / 3.0 * pi * R * R * R;
        const double ke0 = mass * v * v;
        const double cn = bridge::viscous_normal_coefficient(0.5 * R, 0.0, eta, c.wet.minGap);
        double maxOverlap = 0, maxKe = 0, maxP = 0, minGap = 1;
        const Particles& p = sys.particles();
        for (int k = 0; k < 20000; ++k) {
            sys.step();
            const double gap = (p.x[1] - p.x[0]).norm() - 2 * R;
            minGap = std::min(minGap, gap);
            maxOverlap = std::max(maxOverlap, -gap / R);
            maxKe = std::max(maxKe, 0.5 * mass * (p.v[0].squaredNorm() + p.v[1].squaredNorm()));
            maxP = std::max(maxP, (p.v[0] + p.v[1]).norm() * mass);
            // the viscous force on particle 0 (external forces 0, no bridge loss of liquid)
            ASSERT_TRUE(p.f[0].allFinite());
            if (gap > 0) {
                EXPECT_LE(std::abs(p.f[0].x()), 1.0001 * cn * 2 * v + 2 * pi * R * 0.06)
                    << "eta " << eta << " gap " << gap;
            }
        }
        EXPECT_LT(minGap, 0.0) << "eta " << eta;  // they reached contact
        EXPECT_LT(maxOverlap, 0.05) << "eta " << eta;
        EXPECT_LT(maxP, 1e-12 * mass * v) << "eta " << eta;
        EXPECT_LT(maxKe, ke0 * (1 + 1e-9) + 2 * pi * R * 0.06 * 20e-6) << "eta " << eta;
        if (eta > 0.01) EXPECT_NE(log.find("lowered to 0.5 x the viscous time"), std::string::npos) << log;
    }
}
