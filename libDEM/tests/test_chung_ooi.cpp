// Chung & Ooi (2011), "Benchmark tests for verifying discrete element modelling
// codes at particle impact level", Granular Matter 13:643-656, tests 1, 2, 3, 4
// and 7, with the reference numbers of ../shared/VALIDATION.md section 1.
// Hertz theory (Johnson 1985, sec. 11.4):
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = 4/3 E* sqrt(R*) delta_max^1.5,
//   t_c = 2.9416 delta_max / v  (v: relative normal speed).
#include "chung_ooi_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dem;
using demtest::quietConfig;
using demtest::runImpact;

namespace {

struct Hertz {
    double dmax, fmax, tc;
};
Hertz hertzTheory(double Estar, double Reff, double meff, double v) {
    Hertz h;
    h.dmax = std::pow(15.0 * meff * v * v / (16.0 * Estar * std::sqrt(Reff)), 0.4);
    h.fmax = 4.0 / 3.0 * Estar * std::sqrt(Reff) * std::pow(h.dmax, 1.5);
    h.tc = 2.9416 * h.dmax / v;
    return h;
}

}  // namespace

// Test 1: two identical glass spheres, E 4.8e10, nu 0.20, rho 2800, R 10 mm, +-10 m/s, e = 1.
// Reference: delta_max 274.1 um (total approach), F_max 10.70 kN, t_c 40.3 us; within 1 %.
TEST(ChungOoi, Test1_NormalImpactOfTwoSpheres) {
    System sys(quietConfig(2e-8));
    const int glass = sys.materials().add({"glass", 4.8e10, 0.20, 2800});
    PairProperties pp;
    pp.restitution = 1.0;
    pp.friction = 0.0;
    sys.materials().setDefaultPair(pp);
    const double R = 0.01;
    sys.addParticle(Vec3(-R - 1e-6, 0, 0), R, glass, Vec3(10, 0, 0));
    sys.addParticle(Vec3(R + 1e-6, 0, 0), R, glass, Vec3(-10, 0, 0));
    const auto r = runImpact(sys, 0, 100000);
    std::printf("test 1: delta_max %.2f um (ref 274.1), F_max %.4f kN (ref 10.70), t_c %.2f us (ref 40.3)\n",
                r.deltaMax * 1e6, r.forceMax * 1e-3, r.contactTime * 1e6);
    std::printf("Chung & Ooi test 1: max overlap %.5g um (274.1), max force %.5g kN (10.70), contact time "
                "%.5g us (40.3), rebound %.6g / %.6g m/s (-10 / +10)\n",
                r.deltaMax * 1e6, r.forceMax * 1e-3, r.contactTime * 1e6, r.v1.x(), r.v2.x());
    EXPECT_NEAR(r.deltaMax, 274.1e-6, 0.01 * 274.1e-6);
    EXPECT_NEAR(r.forceMax, 10.70e3, 0.01 * 10.70e3);
    EXPECT_NEAR(r.contactTime, 40.3e-6, 0.01 * 40.3e-6);
    // elastic: speeds come back
    EXPECT_NEAR(r.v1.x(), -10.0, 1e-3);
    EXPECT_NEAR(r.v2.x(), 10.0, 1e-3);
}

// Test 2: aluminium alloy sphere (E 7.0e10, nu 0.30, rho 2699), R 0.1 m, 0.2 m/s onto a rigid plane, e = 1.
// Reference: delta_max 49.7 um, F_max 11.37 kN, t_c 731 us; within 1 %.
TEST(ChungOoi, Test2_NormalImpactOnRigidPlane) {
    System sys(quietConfig(2e-7));
    const int al = sys.materials().add({"Al", 7.0e10, 0.30, 2699});
    const int wall = sys.materials().add({"rigid", 0, 0.3, 0, true});
    PairProperties pp;
    pp.restitution = 1.0;
    pp.friction = 0.0;
    sys.materials().setDefaultPair(pp);
    sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), wall);
    const double R = 0.1;
    sys.addParticle(Vec3(0, 0, R + 1e-7), R, al, Vec3(0, 0, -0.2));
    const auto r = runImpact(sys, 0.0, 100000);
    std::printf("test 2: delta_max %.3f um (ref 49.7), F_max %.4f kN (ref 11.37), t_c %.1f us (ref 731)\n",
                r.deltaMax * 1e6, r.forceMax * 1e-3, r.contactTime * 1e6);
    std::printf("Chung & Ooi test 2: max overlap %.5g um (49.7), max force %.5g kN (11.37), contact time "
                "%.5g us (731)\n",
                r.deltaMax * 1e6, r.forceMax * 1e-3, r.contactTime * 1e6);
    EXPECT_NEAR(r.deltaMax, 49.7e-6, 0.01 * 49.7e-6);
    EXPECT_NEAR(r.forceMax, 11.37e3, 0.01 * 11.37e3);
    EXPECT_NEAR(r.contactTime, 731e-6, 0.01 * 731e-6);
    EXPECT_NEAR(r.v1.z(), 0.2, 1e-4);
}

// Test 3: restitution of alumina (E 3.8e11, nu 0.23, rho 4000) and cast iron (E 1.0e11, nu 0.25,
// rho 7000), R 2.5 mm, 3.9 m/s onto a rigid plane: measured e = -v'/v equals the target within 1 %.
// Both damping variants: attractive force allowed (the Tsuji et al. 1992 beta is then exact) and
// clipped at zero (damping re-calibrated numerically).
TEST(ChungOoi, Test3_CoefficientOfRestitution) {
    struct M {
        const char* name;
        double E, nu, rho;
    };
    for (const M m : {M{"alumina", 3.8e11, 0.23, 4000}, M{"castIron", 1.0e11, 0.25, 7000}}) {
        for (bool attractive : {true, false}) {
            for (double e = 0.1; e < 1.05; e += 0.1) {
                System sys(quietConfig(1e-8));
                const int mat = sys.materials().add({m.name, m.E, m.nu, m.rho});
                const int wall = sys.materials().add({"rigid", 0, 0.3, 0, true});
                PairProperties pp;
                pp.restitution = std::min(e, 1.0);
                pp.friction = 0.0;
                pp.allowAttractiveDamping = attractive;
                sys.materials().setDefaultPair(pp);
                sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), wall);
                const double R = 2.5e-3;
                sys.addParticle(Vec3(0, 0, R + 1e-9), R, mat, Vec3(0, 0, -3.9));
                const auto r = runImpact(sys, 0.0, 1000000);
                const double measured = r.v1.z() / 3.9;
                std::printf("test 3: %-8s %s target e %.2f measured %.5f (err %+.3f %%)\n", m.name,
                            attractive ? "attractive" : "clipped   ", pp.restitution, measured,
                            100 * (measured / pp.restitution - 1));
                EXPECT_NEAR(measured, pp.restitution, 0.01 * pp.restitution) << m.name << " e=" << e;
            }
        }
    }
}

// Test 7: two identical aluminium alloy spheres (E 7.0e10, nu 0.33, rho 2700), R 0.1 m, +-0.2 m/s head-on,
// spinning with omega and -omega about the same axis normal to the impact line: the contact points have
// zero relative tangential velocity, so the spins stay unchanged and no tangential velocity appears.
TEST(ChungOoi, Test7_SpinningSpheresHeadOn) {
    for (const char* tang : {"hertzMindlin", "mindlinDeresiewicz"}) {
        System sys(quietConfig(2e-7, tang));
        const int al = sys.materials().add({"Al", 7.0e10, 0.33, 2700});
        PairProperties pp;
        pp.restitution = 0.5;
        pp.friction = 0.4;
        sys.materials().setDefaultPair(pp);
        const double R = 0.1, w = 5.0;
        sys.addParticle(Vec3(-R - 1e-7, 0, 0), R, al, Vec3(0.2, 0, 0), Vec3(0, 0, w));
        sys.addParticle(Vec3(R + 1e-7, 0, 0), R, al, Vec3(-0.2, 0, 0), Vec3(0, 0, -w));
        const auto r = runImpact(sys, 0, 100000);
        EXPECT_NEAR(r.w1.z(), w, 1e-12 * w) << tang;
        EXPECT_NEAR(r.w2.z(), -w, 1e-12 * w) << tang;
        EXPECT_LT(std::abs(r.v1.y()) + std::abs(r.v1.z()) + std::abs(r.v2.y()) + std::abs(r.v2.z()), 1e-14) << tang;
        EXPECT_LT(r.v1.x(), 0.0);  // it did bounce
    }
}

// Test 4: oblique impact of alumina (E 3.8e11, nu 0.23, rho 4000, R 2.5 mm) on a rigid plane at 3.9 m/s,
// mu = 0.092, e = 0.98, incidence angle theta from the normal swept 2..88 deg.
// Sliding branch (tan theta > 3.5 mu (1+e), theta > ~32.5 deg; Chung & Ooi 2011 eqs. for rigid-body
// impulse): e_t = v_t'/v_t = 1 - mu (1+e)/tan theta, omega' = 5 mu (1+e) v_n/(2R).
// Micro-slip branch (Maw et al. 1976; Thornton & Yin 1991; Chung & Ooi 2011 fig. 9-11): e_t has a minimum
// near 20 deg and the rebound angle of the contact point is negative (tangential reversal) for
// incidence angles of about 10-30 deg.
namespace {
struct Oblique {
    double et, omega, reboundAngleDeg, vtAfter;
};
Oblique oblique(double thetaDeg, const char* tang) {
    System sys(quietConfig(1e-8, tang));
    const int al = sys.materials().add({"alumina", 3.8e11, 0.23, 4000});
    const int wall = sys.materials().add({"rigid", 0, 0.3, 0, true});
    PairProperties pp;
    pp.restitution = 0.98;
    pp.friction = 0.092;
    pp.tangentialDamping = false;
    sys.materials().setDefaultPair(pp);
    sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), wall);
    const double R = 2.5e-3, v = 3.9, th = thetaDeg * pi / 180;
    const double vt = v * std::sin(th), vn = v * std::cos(th);
    sys.addParticle(Vec3(0, 0, R + 1e-9), R, al, Vec3(vt, 0, -vn));
    const auto r = runImpact(sys, 0.0, 1000000);
    Oblique o;
    o.et = r.v1.x() / vt;
    o.omega = r.w1.y();
    o.vtAfter = r.v1.x();
    o.reboundAngleDeg = std::atan2(r.v1.x() - R * r.w1.y(), r.v1.z()) * 180 / pi;
    return o;
}
}  // namespace

TEST(ChungOoi, Test4_ObliqueImpactSweep) {
    const double mu = 0.092, e = 0.98, v = 3.9, R = 2.5e-3;
    for (const char* tang : {"hertzMindlin", "mindlinDeresiewicz"}) {
        double minEt = 1e9, minAt = 0, minRebound = 0;
        bool negativeBetween10and30 = true;
        for (double th = 2; th <= 88.1; th += 2) {
            const Oblique o = oblique(th, tang);
            const double t = std::tan(th * pi / 180);
            const double vn = v * std::cos(th * pi / 180);
            const bool sliding = t > 3.5 * mu * (1 + e);
            const double etRef = 1 - mu * (1 + e) / t;
            const double wRef = 5 * mu * (1 + e) * vn / (2 * R);
            std::printf("test 4 %-18s theta %4.0f  e_t %8.5f (sliding ref %8.5f)  omega %9.3f (ref %9.3f)  rebound %7.2f deg\n",
                        tang, th, o.et, etRef, o.omega, wRef, o.reboundAngleDeg);
            if (sliding && th >= 36) {
                EXPECT_NEAR(o.et, etRef, 0.005 + 0.01 * std::abs(etRef)) << tang << " theta " << th;
                EXPECT_NEAR(o.omega, wRef, 0.01 * wRef) << tang << " theta " << th;
            }
            if (o.et < minEt) {
                minEt = o.et;
                minAt = th;
            }
            if (th >= 10 && th <= 30 && !(o.reboundAngleDeg < 0)) negativeBetween10and30 = false;
            minRebound = std::min(minRebound, o.reboundAngleDeg);
        }
        std::printf("test 4 %s: min e_t %.4f at %.0f deg, min rebound angle %.2f deg\n", tang, minEt, minAt, minRebound);
        EXPECT_GE(minAt, 14) << tang;
        EXPECT_LE(minAt, 26) << tang;
        EXPECT_TRUE(negativeBetween10and30) << tang;
    }
}

// With the force clipped at zero the calibration reaches restitutions down to a floor (its
// largest damping); a target below it is refused, not silently delivered as the floor.
TEST(ChungOoi, ClippedRestitutionBelowTheCalibratableFloorIsRefused) {
    const double floor = smallestClippedRestitution();
    EXPECT_GT(floor, 0.0);
    EXPECT_LT(floor, 1e-2);
    for (const double e : {0.5 * floor, 2.0 * floor}) {
        SystemConfig cfg;
        cfg.log = [](const std::string&) {};
        System sys(cfg);
        const int mat = sys.materials().add({"steel", 2.1e11, 0.3, 7800});
        PairProperties pp;
        pp.restitution = e;
        pp.allowAttractiveDamping = false;
        sys.materials().setDefaultPair(pp);
        sys.addParticle(Vec3::Zero(), 1e-3, mat);
        if (e < floor) EXPECT_THROW(sys.setup(), InputError) << "e " << e << " below the floor " << floor;
        else EXPECT_NO_THROW(sys.setup()) << "e " << e;
    }
}
