// Liquid bridges in the contact loop (adhesion "liquidBridge"): force equals the kernels',
// Newton's third law, rupture exactly at s_c with the liquid returned, liquid conservation
// (films + bridges + left) over 10,000 particles through formations, ruptures and outlet
// removal, 1 vs 2 threads, checkpoint/restart, and the wet slot switched off (a wet law without
// liquid, or films without the wet law) giving the dry bits.
#include "scene_util.hpp"

#include "dem/bridge/capillary.hpp"
#include "dem/walls/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <utility>

using namespace dem;

namespace {

const double R = 0.5e-3;

System twoSpheres(const std::string& capillary, double gap, bool viscous, double skin = 0.0) {
    SystemConfig cfg;
    cfg.skin = skin;
    cfg.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
    cfg.gravity = Vec3::Zero();
    cfg.log = [](const std::string&) {};
    cfg.wet.capillary = capillary;
    cfg.wet.surfaceTension = 0.06;
    cfg.wet.contactAngle = 0.2;
    cfg.wet.viscousNormal = cfg.wet.viscousTangential = viscous;
    cfg.wet.waterContent = 0.1;
    System sys(cfg);
    sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    sys.addParticle(Vec3(0, 0, 0), R, 0);
    sys.addParticle(Vec3(2 * R + gap, 0, 0), R, 0);
    return sys;
}

// Scene: a box with a floor, poured wet particles; outlets are added by the tests.
System wetScene(int threads, long count, double w, const std::string& capillary = "willett",
                const std::string& split = "asContributed", double skin = 0.0, bool candidates = true,
                bool dryPassWithoutLiquid = true) {
    using namespace dem;
    SystemConfig cfg;
    cfg.dryPassWithoutLiquid = dryPassWithoutLiquid;
    cfg.skin = skin;
    cfg.contactCandidates = candidates;
    cfg.threads = threads;
    cfg.minParticlesPerThread = 0;
    cfg.model = {"hertz", "hertzMindlin", "epsd", "liquidBridge"};
    cfg.log = [](const std::string&) {};
    cfg.wet.capillary = capillary;
    cfg.wet.surfaceTension = 0.06;
    cfg.wet.contactAngle = 0.1;
    cfg.wet.ruptureSplit = split;
    cfg.wet.waterContent = w;
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    const int wallMat = sys.materials().add({"wall", 2.7e6, 0.3, 7800});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.5;
    pp.rollingFriction = 0.05;
    sys.materials().setDefaultPair(pp);
    const double L = 0.012;
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), wallMat, "floor");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitX(), wallMat, "x0");
    sys.walls().addPlane(Vec3(L, 0, 0), -Vec3::UnitX(), wallMat, "x1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitY(), wallMat, "y0");
    sys.walls().addPlane(Vec3(0, L, 0), -Vec3::UnitY(), wallMat, "y1");
    InsertionSpec ins;
    ins.region = Region::box(Vec3(0, 0, 0), Vec3(L, L, 0.04));
    ins.diameter = SizeDistribution::uniform(0.8e-3, 1.2e-3);
    ins.material = steel;
    ins.count = count;
    ins.velocity = Vec3(0, 0, -0.3);
    ins.seed = 11;
    sys.addInserter(ins);
    return sys;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// The small triangulated hopper of the hopper tests (radius 15 mm, 30 deg cone, 5 mm orifice),
// its closed gate (returned in gate) and an outlet below it.
HopperGeometry addSmallHopper(System& sys, int wallMat, int& gate) {
    HopperGeometry hg;
    hg.cylinderRadius = 0.015;
    hg.halfAngle = 30.0 * pi / 180.0;
    hg.orificeRadius = 0.005;
    hg.cylinderHeight = 0.03;
    hg.segments = 24;
    hg.maxStripHeight = 0.005;
    const TriangleMesh mesh = makeConicalHopperMesh(hg);
    sys.walls().addTriangleMesh(mesh.vertices, mesh.triangles, wallMat, "hopper");
    gate = sys.walls().addDisc(Vec3(0, 0, 0), Vec3::UnitZ(), 0.0, 0.008, wallMat, "gate");
    sys.addOutlet(Region::box(Vec3(-1, -1, -1), Vec3(1, 1, -0.02)), "below");
    return hg;
}

}  // namespace

TEST(WetContact, UnknownAdhesionAndCapillaryNamesListTheValidOnes) {
    SystemConfig cfg;
    cfg.model.adhesion = "glue";
    cfg.log = [](const std::string&) {};
    System a(cfg);
    a.materials().add({"steel", 2.7e6, 0.3, 7400});
    a.addParticle(Vec3::Zero(), R, 0);
    try {
        a.setup();
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("liquidBridge"), std::string::npos) << e.what();
    }
    System b = twoSpheres("fisher", 0.0, false);
    try {
        b.setup();
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("toroidal"), std::string::npos) << e.what();
    }
    System c = twoSpheres("willett", 0.0, false);
    EXPECT_THROW(c.setWaterContent(0.5), InputError);  // beyond the pendular regime: says why
}

TEST(WetContact, StaticPairForceEqualsTheKernelAndNewtonsThirdLaw) {
    for (const std::string model : {"toroidal", "willett", "rabinovich"}) {
        System sys = twoSpheres(model, -1e-7, false);  // just touching: a bridge forms
        sys.step(1);
        ASSERT_EQ(sys.wetDiagnostics().bridges, 1) << model;
        Particles& p = sys.particles();
        const double gap = 0.05 * R;
        p.x[1] = Vec3(2 * R + gap, 0, 0);
        p.v[0].setZero();
        p.v[1].setZero();
        sys.invalidateNeighbours();
        sys.step(1);  // forces at the new positions (velocities ~0: only the capillary force)
        const auto cs = sys.contacts();
        ASSERT_EQ(cs.size(), 1u);
        const double V = cs[0].history[3];  // after 3 tangential doubles (rolling none)
        const double s = (p.x[1] - p.x[0]).norm() - 2 * R;
        bridge::CapillaryParams cp;
        cp.model = bridge::parse_capillary_model(model);
        cp.surface_tension = 0.06;
        cp.contact_angle = 0.2;
        const double F = bridge::capillary_force(cp, R, s, V);
        ASSERT_GT(F, 0.0);
        EXPECT_LT(rel(p.f[0].x(), F), model == "toroidal" ? 1e-5 : 1e-12) << model;  // table vs exact solve
        EXPECT_EQ(p.f[0].x(), -p.f[1].x()) << model;
        EXPECT_EQ(p.f[0].y(), -p.f[1].y());
        std::printf("%s: V = %.4e m^3, gap %.3e m, loop force %.6e N, kernel %.6e N\n", model.c_str(), V, s,
                    p.f[0].x(), F);
    }
}

TEST(WetContact, PulledApartPairRupturesExactlyAtScAndReturnsItsLiquid) {
    System sys = twoSpheres("willett", -1e-7, true);
    sys.setup();
    Particles& p = sys.particles();
    const double film0 = p.liquid[0], film1 = p.liquid[1];
    const double total0 = sys.liquidBalance().total();
    sys.step(1);
    ASSERT_EQ(sys.wetDiagnostics().bridges, 1);
    EXPECT_LT(p.liquid[0], film0);
    const double sc = sys.contacts()[0].history[6];
    // pull apart at a constant speed (reset each step so that the bridge force cannot stop it)
    bool ruptured = false;
    for (int it = 0; it < 200000 && !ruptured; ++it) {
        p.v[0] = Vec3(-0.05, 0, 0);
        p.v[1] = Vec3(0.05, 0, 0);
        sys.step(1);
        const double gap = (p.x[1] - p.x[0]).norm() - 2 * R;
        const long nb = sys.wetDiagnostics().bridges;
        ASSERT_EQ(nb, gap < sc ? 1 : 0) << "gap " << gap << " s_c " << sc;  // exactly at s_c
        ASSERT_LT(rel(sys.liquidBalance().total(), total0), 1e-15);
        ruptured = nb == 0;
    }
    ASSERT_TRUE(ruptured);
    EXPECT_LT(rel(p.liquid[0], film0), 1e-15);  // as contributed: each film gets back its share
    EXPECT_LT(rel(p.liquid[1], film1), 1e-15);
}

// The list build takes the dry reach (contact + skin) and appends the pairs that held a bridge in
// the old list. With a skin of 0.02 mm the bridge (s_c = 0.21 mm) is stretched across ten skins and
// the list is rebuilt every few steps: the pair must stay listed, with the force of the kernel
// (Willett et al. 2000, eq. 12-13, evaluated independently) at every step up to s_c, and a restart
// from a checkpoint written while the bridge spans beyond the dry reach must repeat the run bitwise.
TEST(WetContact, BridgeStretchedBeyondTheDryListReachKeepsItsKernelForceAndRestartsBitwise) {
    const double skin = 0.02e-3;
    auto make = [&] {
        System s = twoSpheres("willett", -1e-7, false, skin);
        s.setup();
        s.step(1);  // touching: the bridge forms
        return s;
    };
    auto pull = [](System& s) {
        s.particles().v[0] = Vec3(-0.05, 0, 0);
        s.particles().v[1] = Vec3(0.05, 0, 0);
        s.step(1);
    };
    System sys = make();
    ASSERT_EQ(sys.wetDiagnostics().bridges, 1);
    const double V = sys.contacts()[0].history[3], sc = sys.contacts()[0].history[6];
    ASSERT_GT(sc, 5 * skin);
    bridge::CapillaryParams cp;
    cp.model = bridge::CapillaryModel::Willett;
    cp.surface_tension = 0.06;
    cp.contact_angle = 0.2;
    Particles& p = sys.particles();
    const long builds0 = sys.neighbourBuilds();
    const std::string ck = ::testing::TempDir() + "libdem_wet_stretched.ck";
    long beyond = 0, written = -1;
    for (long it = 0; it < 100000; ++it) {
        pull(sys);
        const double gap = (p.x[1] - p.x[0]).norm() - 2 * R;
        const long nb = sys.wetDiagnostics().bridges;
        ASSERT_EQ(nb, gap < sc ? 1 : 0) << "gap " << gap << " s_c " << sc;
        if (nb == 0) break;
        const double F = bridge::capillary_force(cp, R, gap, V);
        ASSERT_LT(rel(p.f[0].x(), F), 1e-12) << "gap " << gap;
        ASSERT_EQ(p.f[0].x(), -p.f[1].x());
        beyond += gap > skin;
        if (written < 0 && gap > 0.5 * sc) {
            sys.writeCheckpoint(ck);
            written = it;
        }
    }
    const long builds = sys.neighbourBuilds() - builds0;
    std::printf("stretched bridge: s_c %.3e m = %.1f skins, %ld steps beyond contact + skin, %ld list builds\n", sc,
                sc / skin, beyond, builds);
    EXPECT_GT(beyond, 20);
    EXPECT_GT(builds, 5);
    ASSERT_GE(written, 0);
    // restart at half s_c and pull on: the same bits as the uninterrupted run, step by step
    System a = make(), b = make();
    for (long it = 0; it <= written; ++it) pull(a);
    b.readCheckpoint(ck);
    for (int it = 0; it < 400; ++it) {
        pull(a);
        pull(b);
        ASSERT_EQ(std::memcmp(a.particles().x[1].data(), b.particles().x[1].data(), 24), 0) << it;
        ASSERT_EQ(std::memcmp(a.particles().f[0].data(), b.particles().f[0].data(), 24), 0) << it;
        ASSERT_EQ(a.wetDiagnostics().bridges, b.wetDiagnostics().bridges) << it;
    }
    EXPECT_EQ(a.particles().liquid[0], b.particles().liquid[0]);
    EXPECT_EQ(a.wetDiagnostics().bridges, 0);  // ruptured meanwhile
    std::remove(ck.c_str());
}

// The tangential spring (Mindlin-Deresiewicz 1953: the elastic tangential compliance of a contact
// area) exists only while the surfaces touch. A bridged pair or a particle with a wall bridge that
// separates keeps its contact history for the bridge, but the tangential (and rolling) part must
// restart at zero: a contact that re-forms after a separation is a new contact. Protocol, for a
// pair and for a sphere on a floor: (1) touching, sliding slowly in y (sticking, the spring loads),
// (2) separated by 1 um (< s_c: the bridge holds) for one step, (3) touching again at rest: the
// tangential force of (3) is the fresh spring's, k_t v_t dt = 0 (v_t = 0), not the loaded one's.
TEST(WetContact, ContactThatReformsAfterSeparatingWithinABridgeStartsAFreshTangentialSpring) {
    const double overlap = 1e-5, u = 1e-3;
    for (const bool wall : {false, true}) {
        SystemConfig cfg;
        cfg.skin = 0.1e-3;
        cfg.model = {"hertz", "hertzMindlin", "epsd", "liquidBridge"};
        cfg.gravity = Vec3::Zero();
        cfg.log = [](const std::string&) {};
        cfg.wet.capillary = "willett";
        cfg.wet.surfaceTension = 0.06;
        cfg.wet.viscousNormal = cfg.wet.viscousTangential = false;
        cfg.wet.waterContent = 0.1;
        System sys(cfg);
        sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        PairProperties pp;
        pp.friction = 0.3;
        pp.rollingFriction = 0.05;
        sys.materials().setDefaultPair(pp);
        if (wall) sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), 0, "floor");
        else sys.addParticle(Vec3::Zero(), R, 0);
        const Vec3 touching = wall ? Vec3(0, 0, R - overlap) : Vec3(2 * R - overlap, 0, 0);
        const Vec3 apart = wall ? Vec3(0, 0, R + 1e-6) : Vec3(2 * R + 1e-6, 0, 0);
        sys.addParticle(touching, R, 0);
        sys.setup();
        Particles& p = sys.particles();
        const std::size_t m = p.size() - 1;  // the moving sphere
        auto place = [&](const Vec3& x, const Vec3& v) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                p.x[i] = i == m ? x : Vec3::Zero();
                p.v[i] = i == m ? v : Vec3::Zero();
                p.omega[i].setZero();
                p.f[i].setZero();  // no first half kick from the last step's forces: exactly at rest
                p.torque[i].setZero();
            }
            sys.step(1);
        };
        for (int it = 0; it < 20; ++it) place(touching, Vec3(0, u, 0));  // (1)
        const auto bridges = [&] { return wall ? sys.wetDiagnostics().wallBridges : sys.wetDiagnostics().bridges; };
        ASSERT_EQ(bridges(), 1) << "wall " << wall;
        place(touching, Vec3::Zero());  // still loaded, at rest: the spring's force alone
        const double loaded = std::abs(p.f[m].y());
        ASSERT_GT(loaded, 1e-6) << "wall " << wall;  // the spring holds k_t xi ~ 1e-5 N
        place(apart, Vec3::Zero());  // (2)
        ASSERT_EQ(bridges(), 1) << "wall " << wall;
        if (!wall) {
            const auto cs = sys.contacts();
            ASSERT_EQ(cs.size(), 1u);
            for (int c = 0; c < 6; ++c) EXPECT_EQ(cs[0].history[c], 0.0) << "tangential/rolling history " << c;
        }
        place(touching, Vec3::Zero());  // (3)
        std::printf("%s: tangential force loaded %.3e N, after re-forming %.3e N\n", wall ? "wall" : "pair", loaded,
                    std::abs(p.f[m].y()));
        EXPECT_LT(std::abs(p.f[m].y()), 1e-9 * loaded) << "wall " << wall;
        EXPECT_GT(std::abs(wall ? p.f[m].z() : p.f[m].x()), 0.0);  // touching: the normal force acts
    }
}

// 10,000 wet particles as a granular gas in a closed box (no gravity, random velocities up to
// 0.3 m/s per component, solid fraction 0.24): every collision can form a bridge, and the pairs
// that fly apart rupture theirs; the box walls hold wall bridges, and an outlet slab along one
// wall takes particles (with their films) out. 400 steps.
TEST(WetContact, LiquidIsConservedOver10000ParticlesWithThousandsOfFormationsAndRuptures) {
    const int nx = 22, ny = 22, nz = 21;  // 10,164 particles on a jittered lattice
    const double spacing = 1.3e-3, L = nx * spacing + 0.5e-3;  // 0.5 mm more room towards x = L
    SystemConfig cfg;
    cfg.threads = 1;
    cfg.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
    cfg.gravity = Vec3::Zero();
    cfg.log = [](const std::string&) {};
    cfg.wet.capillary = "willett";
    cfg.wet.surfaceTension = 0.06;
    cfg.wet.contactAngle = 0.1;
    cfg.wet.waterContent = 0.05;
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    const int wallMat = sys.materials().add({"wall", 2.7e6, 0.3, 7800});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.5;
    sys.materials().setDefaultPair(pp);
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitX(), wallMat, "x0");
    sys.walls().addPlane(Vec3(L, 0, 0), -Vec3::UnitX(), wallMat, "x1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitY(), wallMat, "y0");
    sys.walls().addPlane(Vec3(0, ny * spacing, 0), -Vec3::UnitY(), wallMat, "y1");
    sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), wallMat, "z0");
    sys.walls().addPlane(Vec3(0, 0, nz * spacing), -Vec3::UnitZ(), wallMat, "z1");
    // outlet: the centres within 0.7 mm of the wall x = L (a particle enters it as it comes
    // within 0.15-0.25 mm of that wall); the lattice starts 1.1 mm or more away
    sys.addOutlet(Region::box(Vec3(L - 0.7e-3, -1, -1), Vec3(1, 1, 1)), "side");
    std::mt19937_64 rng(2026);
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1), portable
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b)
            for (int c = 0; c < nz; ++c) {
                const double r = 0.5e-3 * (0.9 + 0.2 * u());
                const Vec3 x = spacing * Vec3(a + 0.5, b + 0.5, c + 0.5) + 0.1e-3 * Vec3(u() - 0.5, u() - 0.5, u() - 0.5);
                sys.addParticle(x, r, steel, 0.6 * Vec3(u() - 0.5, u() - 0.5, u() - 0.5));
            }
    const std::size_t n0 = sys.size();
    ASSERT_GE(n0, 10000u);
    sys.setup();
    const double total0 = sys.liquidBalance().total();
    ASSERT_GT(total0, 0.0);
    double worst = 0.0;
    for (int k = 0; k < 8; ++k) {
        sys.step(50);
        worst = std::max(worst, rel(sys.liquidBalance().total(), total0));
    }
    const WetDiagnostics d = sys.wetDiagnostics();
    double leftRecorded = 0.0;
    for (const OutletRecord& r : sys.outletLog()) leftRecorded += r.liquid;
    std::printf("conservation (10k gas): %zu particles remain of %zu after %ld steps, %ld formations, %ld ruptures, "
                "%ld bridges, %ld wall bridges, film %.6e bridge %.6e left %.6e m^3 (of %.6e), worst relative "
                "balance error %.2e\n",
                sys.size(), n0, sys.stepCount(), d.formations, d.ruptures, d.bridges, d.wallBridges, d.liquid.film,
                d.liquid.bridge, d.liquid.left, total0, worst);
    EXPECT_LE(worst, 1e-12);
    EXPECT_GE(d.formations, 1000);
    EXPECT_GE(d.ruptures, 1000);
    EXPECT_GT(d.wallBridges, 0);
    EXPECT_GT(sys.outletLog().size(), 10u);
    EXPECT_GT(d.liquid.left, 0.0);
    EXPECT_LT(rel(leftRecorded, d.liquid.left), 1e-12);
}

TEST(WetContact, OneAndTwoThreadsAgree) {
    System a = wetScene(1, 300, 0.1, "toroidal"), b = wetScene(2, 300, 0.1, "toroidal");
    a.step(3000);
    b.step(3000);
    ASSERT_EQ(a.size(), b.size());
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, (a.particles().x[i] - b.particles().x[b.indexOf(a.particles().id[i])]).norm());
    const WetDiagnostics da = a.wetDiagnostics(), db = b.wetDiagnostics();
    std::printf("threads: 1 vs 2, worst position difference %.3e m, formations %ld / %ld, bridges %ld / %ld\n", d,
                da.formations, db.formations, da.bridges, db.bridges);
    EXPECT_LT(d, 1e-10);
    EXPECT_EQ(da.formations, db.formations);
    EXPECT_EQ(da.bridges, db.bridges);
    EXPECT_GT(da.formations, 0);
    EXPECT_LT(rel(a.liquidBalance().film, b.liquidBalance().film), 1e-12);
}

// The contact candidates (contact_candidates.cpp) keep every active pair, so a bridge stretched
// beyond contact stays in pass 1: a wet bed settling with bridges forming and rupturing gives the
// bits of the run without candidates (positions, films, bridge counts).
TEST(WetContact, ContactCandidatesGiveTheWholeListsBits) {
    if (!contactCandidatesSupported())  // they feed the AVX-512 pass 1 only: never built without it
        GTEST_SKIP() << "libDEM built without AVX-512 (LIBDEM_MARCH): the contact candidates are not used";
    System a = wetScene(1, 300, 0.1, "willett", "asContributed", 0.6e-3), b = wetScene(1, 300, 0.1, "willett", "asContributed", 0.6e-3, false);
    for (int chunk = 0; chunk < 12; ++chunk) {
        a.step(1000);
        b.step(1000);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(std::memcmp(a.particles().x[i].data(), b.particles().x[i].data(), 24), 0)
                << "step " << a.stepCount() << " particle " << i;
            ASSERT_EQ(a.particles().liquid[i], b.particles().liquid[i]);
        }
    }
    const WetDiagnostics da = a.wetDiagnostics(), db = b.wetDiagnostics();
    std::printf("candidates: %ld builds; formations %ld / %ld, ruptures %ld / %ld, bridges %ld / %ld\n",
                a.contactCandidateBuilds(), da.formations, db.formations, da.ruptures, db.ruptures, da.bridges,
                db.bridges);
    EXPECT_GT(a.contactCandidateBuilds(), 10);
    EXPECT_EQ(b.contactCandidateBuilds(), 0);
    EXPECT_GT(da.ruptures, 0);
    EXPECT_EQ(da.formations, db.formations);
    EXPECT_EQ(da.ruptures, db.ruptures);
    EXPECT_EQ(da.bridges, db.bridges);
}

// Runs make() for `before` steps, checkpoints, runs `after` more; restores a fresh make() from the
// checkpoint and runs `after` steps; expects bitwise the same positions and films. Returns the
// diagnostics of the uninterrupted and the restarted run.
template <class Make>
std::pair<WetDiagnostics, WetDiagnostics> restartAndCompare(Make make, long before, long after, const char* file) {
    System full = make();
    full.step(before);
    const std::string ck = ::testing::TempDir() + file;
    full.writeCheckpoint(ck);
    full.step(after);
    System re = make();
    re.readCheckpoint(ck);
    re.step(after);
    std::remove(ck.c_str());
    EXPECT_EQ(full.size(), re.size());
    for (std::size_t i = 0; i < std::min(full.size(), re.size()); ++i) {
        EXPECT_EQ(std::memcmp(full.particles().x[i].data(), re.particles().x[i].data(), 24), 0);
        EXPECT_EQ(full.particles().liquid[i], re.particles().liquid[i]);
    }
    return {full.wetDiagnostics(), re.wetDiagnostics()};
}

TEST(WetContact, RestartReproducesTheUninterruptedRun) {
    auto make = [] {
        System s = wetScene(1, 300, 0.1, "toroidal");
        s.addOutlet(Region::box(Vec3(0, 0, -1), Vec3(0.004, 0.004, 0.0012)), "corner");
        return s;
    };
    const auto [a, b] = restartAndCompare(make, 3000, 3000, "libdem_wet_restart.ck");
    EXPECT_EQ(a.bridges, b.bridges);
    EXPECT_EQ(a.formations, b.formations);
    EXPECT_EQ(a.liquid.left, b.liquid.left);
    EXPECT_EQ(a.liquid.bridge, b.liquid.bridge);
    EXPECT_GT(a.bridges, 0);
}

// The same with a skin of 0.02 mm (the bridges reach ~10 skins beyond contact): at the checkpoint
// hundreds of bridged pairs lie beyond the dry list reach, appended to their rows (several to a
// row) in the order the restore must repeat.
TEST(WetContact, RestartWithManyBridgesBeyondTheDryReachReproducesTheRun) {
    auto make = [] { return wetScene(1, 300, 0.1, "willett", "asContributed", 0.02e-3); };
    const auto [a, b] = restartAndCompare(make, 2500, 1500, "libdem_wet_restart_skin.ck");
    EXPECT_EQ(a.formations, b.formations);
    EXPECT_EQ(a.liquid.bridge, b.liquid.bridge);
    EXPECT_GT(a.bridges, 100);
}

// (the wet pass itself: dryPassWithoutLiquid off; the dry law's pass that the default takes here
// is compared with it in SceneWithoutLiquidTakesTheDryPassAndTheWetOneOnceWetted)
TEST(WetContact, WetLawWithoutLiquidGivesTheDryBits) {
    auto run = [](const std::string& adhesion) {
        SystemConfig cfg;
        cfg.dryPassWithoutLiquid = false;
        cfg.model = {"hertz", "hertzMindlin", "epsd", adhesion};
        cfg.log = [](const std::string&) {};
        System sys(cfg);
        sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        PairProperties pp;
        pp.rollingFriction = 0.05;
        sys.materials().setDefaultPair(pp);
        sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), 0, "floor");
        InsertionSpec ins;
        ins.region = Region::box(Vec3(0, 0, 0), Vec3(0.008, 0.008, 0.02));
        ins.diameter = SizeDistribution::uniform(0.8e-3, 1.2e-3);
        ins.count = 200;
        sys.addInserter(ins);
        sys.step(3000);
        return sys;
    };
    System dry = run("none"), wet = run("liquidBridge");
    ASSERT_EQ(dry.size(), wet.size());
    for (std::size_t i = 0; i < dry.size(); ++i) {
        ASSERT_EQ(std::memcmp(dry.particles().x[i].data(), wet.particles().x[i].data(), 24), 0);
        ASSERT_EQ(std::memcmp(dry.particles().v[i].data(), wet.particles().v[i].data(), 24), 0);
    }
    EXPECT_GT(dry.diagnostics().contacts, 15);
}

// The wet slot compiled in but switched off changes nothing in a dry scene: the hopper of
// bench_wet_hopper, smaller (triangle-mesh walls with facet/edge hand-over of wall histories, a
// gate switched off mid-run, an outlet), on 1 thread, run (a) with the dry law, (b) with the
// liquid-bridge law and no liquid, (c) with the dry law and a wet configuration (films given,
// adhesion none). Positions, velocities and spins must agree bitwise.
// (the wet law's runs take the wet pass: dryPassWithoutLiquid off, else the scene without liquid
// would run the dry law's pass and the test would compare it with itself; rolling epsd (the slot
// path) and none (the lanes))
TEST(WetContact, WetSlotSwitchedOffGivesTheDryBitsInAHopper) {
  for (const std::string rolling : {"epsd", "none"}) {
    auto run = [&rolling](const std::string& adhesion, double water, bool dryPass = false) {
        const double E = 2.7e6, d = 2e-3;
        SystemConfig cfg;
        cfg.threads = 1;
        cfg.dryPassWithoutLiquid = dryPass;
        cfg.model = {"hertz", "hertzMindlin", rolling, adhesion};
        cfg.skin = 0.4e-3;
        cfg.dt = 0.2 * System::rayleighTime(1e-3, 7400, E, 0.3);
        cfg.log = [](const std::string&) {};
        cfg.wet.capillary = "willett";
        cfg.wet.waterContent = water;
        System sys(cfg);
        const int steel = sys.materials().add({"steel", E, 0.3, 7400});
        const int wallMat = sys.materials().add({"wall", E, 0.3, 7400});
        PairProperties pp;
        pp.friction = 0.3;
        pp.restitution = 0.5;
        pp.rollingFriction = 0.05;
        sys.materials().setDefaultPair(pp);
        int gate = -1;
        const HopperGeometry hg = addSmallHopper(sys, wallMat, gate);
        InsertionSpec ins;
        ins.region = Region::cylinder(Vec3(0, 0, hg.coneHeight()), Vec3::UnitZ(), hg.cylinderRadius - 0.5e-3, 0.025);
        ins.diameter = SizeDistribution::uniform(0.9 * d, 1.1 * d);
        ins.material = steel;
        ins.count = 500;
        ins.seed = 5;
        sys.addInserter(ins);
        sys.step(1800);
        sys.setWallActive(gate, false);
        sys.step(1200);
        return sys;
    };
    System dry = run("none", 0.0), off = run("liquidBridge", 0.0), films = run("none", 0.1),
           offDryPass = run("liquidBridge", 0.0, true);
    EXPECT_GT(dry.outletLog().size(), 5u);  // the scene discharges
    EXPECT_GT(dry.diagnostics().contacts, 100);
    EXPECT_GT(films.particles().liquid[0], 0.0);  // (c) carries films, inert
    for (const System* o : {&off, &films, &offDryPass}) {
        ASSERT_EQ(dry.size(), o->size());
        EXPECT_EQ(dry.outletLog().size(), o->outletLog().size());
        EXPECT_EQ(dry.diagnostics().contacts, o->diagnostics().contacts);
        for (std::size_t i = 0; i < dry.size(); ++i) {
            ASSERT_EQ(dry.particles().id[i], o->particles().id[i]);
            ASSERT_EQ(std::memcmp(dry.particles().x[i].data(), o->particles().x[i].data(), 24), 0) << i;
            ASSERT_EQ(std::memcmp(dry.particles().v[i].data(), o->particles().v[i].data(), 24), 0) << i;
            ASSERT_EQ(std::memcmp(dry.particles().omega[i].data(), o->particles().omega[i].data(), 24), 0) << i;
        }
    }
    std::printf("wet slot off (rolling %s): %zu particles left in the hopper, %zu out, %ld contacts: bitwise equal "
                "to dry\n",
                rolling.c_str(), dry.size(), dry.outletLog().size(), dry.diagnostics().contacts);
  }
}

// The lane paths of the liquid-bridge law without rolling resistance (forces.cpp: the bridge lanes,
// the touching bridges in the dry lanes, the beyond-contact batch) against the slot path: the same
// wet hopper with one material, and with two materials of identical properties assigned in turn,
// whose batches mix pairs of materials and so take the slot path for their bridges
// (wetContactAtLane, bridgedBeyondContact). Every path computes the same operations, so both runs
// must stay bitwise equal through settling, formations, discharge and ruptures.
TEST(WetContact, BridgeLanesGiveTheSlotPathsBitsInAHopper) {
    auto run = [](bool twoMaterials) {
        const double E = 2.7e6, r = 1e-3;
        SystemConfig cfg;
        cfg.threads = 1;
        cfg.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
        cfg.skin = 0.4e-3;
        cfg.dt = 0.2 * System::rayleighTime(r, 7400, E, 0.3);
        cfg.log = [](const std::string&) {};
        cfg.wet.capillary = "willett";
        cfg.wet.waterContent = 0.1;
        System sys(cfg);
        const int a = sys.materials().add({"steel", E, 0.3, 7400});
        const int b = sys.materials().add({"steelToo", E, 0.3, 7400});
        const int wallMat = sys.materials().add({"wall", E, 0.3, 7400});
        PairProperties pp;
        pp.friction = 0.3;
        pp.restitution = 0.5;
        sys.materials().setDefaultPair(pp);
        int gate = -1;
        const HopperGeometry hg = addSmallHopper(sys, wallMat, gate);
        // equal spheres on a jittered lattice in the cylinder (the same in both runs)
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> jit(-0.2e-3, 0.2e-3);
        int n = 0;
        for (int k = 0; k < 12 && n < 480; ++k)
            for (int i = -6; i <= 6; ++i)
                for (int j = -6; j <= 6; ++j) {
                    const Vec3 x(i * 2.3e-3 + jit(rng), j * 2.3e-3 + jit(rng), hg.coneHeight() + 2e-3 + k * 2.3e-3);
                    if (x.head<2>().norm() > hg.cylinderRadius - 1.5e-3 || n >= 480) continue;
                    sys.addParticle(x, r, twoMaterials && n % 2 ? b : a);
                    ++n;
                }
        sys.step(2000);
        sys.setWallActive(gate, false);
        sys.step(1500);
        return sys;
    };
    System one = run(false), two = run(true);
    const WetDiagnostics d1 = one.wetDiagnostics(), d2 = two.wetDiagnostics();
    std::printf("bridge lanes vs slot path: %zu particles left, %zu out; formations %ld / %ld, ruptures %ld / %ld, "
                "bridges %ld / %ld\n",
                one.size(), one.outletLog().size(), d1.formations, d2.formations, d1.ruptures, d2.ruptures,
                d1.bridges, d2.bridges);
    EXPECT_GT(one.outletLog().size(), 5u);  // the scene discharges
    EXPECT_GT(d1.bridges, 500);             // touching bridges
    EXPECT_GT(d1.ruptures, 20);             // stretched beyond contact until they rupture
    EXPECT_EQ(d1.formations, d2.formations);
    EXPECT_EQ(d1.ruptures, d2.ruptures);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one.particles().id[i], two.particles().id[i]);
        ASSERT_EQ(std::memcmp(one.particles().x[i].data(), two.particles().x[i].data(), 24), 0) << i;
        ASSERT_EQ(std::memcmp(one.particles().v[i].data(), two.particles().v[i].data(), 24), 0) << i;
        ASSERT_EQ(std::memcmp(one.particles().omega[i].data(), two.particles().omega[i].data(), 24), 0) << i;
        ASSERT_EQ(one.particles().liquid[i], two.particles().liquid[i]) << i;
    }
}

// A wet law in a scene without liquid runs its dry law's force pass (SystemConfig::
// dryPassWithoutLiquid): poured dry, then wetted (setWaterContent), the scene gives the bits of the
// run that takes the wet pass throughout - before the water (no bridge can form), and after it,
// when the wet pass takes over. The live-bridge count the switch reads (formations - ruptures)
// equals the bridges present, pair and wall, through outlet removals.
TEST(WetContact, SceneWithoutLiquidTakesTheDryPassAndTheWetOneOnceWetted) {
    System a = wetScene(1, 300, 0.0), b = wetScene(1, 300, 0.0, "willett", "asContributed", 0.0, true, false);
    // a drain in one corner of the floor: particles (and their liquid) leave through it
    for (System* s : {&a, &b}) s->addOutlet(Region::box(Vec3(-1, -1, -1), Vec3(0.003, 0.003, 0.0015)), "drain");
    auto same = [&](const char* when) {
        ASSERT_EQ(a.size(), b.size()) << when;
        for (std::size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(std::memcmp(a.particles().x[i].data(), b.particles().x[i].data(), 24), 0) << when << " " << i;
            ASSERT_EQ(std::memcmp(a.particles().omega[i].data(), b.particles().omega[i].data(), 24), 0) << when;
            ASSERT_EQ(a.particles().liquid[i], b.particles().liquid[i]) << when;
        }
    };
    a.step(2500);
    b.step(2500);
    same("dry");
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    EXPECT_EQ(a.wetDiagnostics().formations, 0);
    EXPECT_GT(a.diagnostics().contacts, 50);
    for (System* s : {&a, &b}) s->setWaterContent(0.1);
    for (int chunk = 0; chunk < 4; ++chunk) {
        a.step(1000);
        b.step(1000);
        same("wet");
        ASSERT_FALSE(::testing::Test::HasFatalFailure());
        const WetDiagnostics d = a.wetDiagnostics();
        EXPECT_EQ(d.formations - d.ruptures, d.bridges + d.wallBridges) << "chunk " << chunk;
    }
    const WetDiagnostics da = a.wetDiagnostics(), db = b.wetDiagnostics();
    std::printf("dry pass without liquid: %zu particles (%zu out), then wetted: formations %ld / %ld, ruptures %ld, "
                "bridges %ld + %ld at the walls\n",
                a.size(), a.outletLog().size(), da.formations, db.formations, da.ruptures, da.bridges, da.wallBridges);
    EXPECT_GT(da.formations, 100);
    EXPECT_GT(da.ruptures, 10);
    EXPECT_GT(da.wallBridges, 0);
    EXPECT_EQ(da.formations, db.formations);
    EXPECT_EQ(da.ruptures, db.ruptures);
}

// The distribution of capillary force over the lighter particle's weight (WetDiagnostics): one
// bridge gives min = quantiles = max = F / W with F the model's force at the pair's gap and volume;
// a settled wet bed gives ordered quantiles and a histogram that counts every bridge.
TEST(WetContact, BridgeForceOverWeightDistribution) {
    SystemConfig cfg;
    cfg.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
    cfg.log = [](const std::string&) {};
    cfg.wet.capillary = "willett";
    cfg.wet.surfaceTension = 0.06;
    cfg.wet.contactAngle = 0.2;
    cfg.wet.waterContent = 0.1;
    System sys(cfg);
    sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    sys.addParticle(Vec3(0, 0, 0), R, 0);
    sys.addParticle(Vec3(2 * R - 1e-7, 0, 0), R, 0);
    sys.step(1);  // touching: a bridge forms (both fall freely; the gap is measured after the step)
    sys.particles().x[1] = Vec3(2 * R + 0.05 * R, 0, 0);
    sys.invalidateNeighbours();
    sys.step(1);
    const WetDiagnostics d = sys.wetDiagnostics();
    ASSERT_EQ(d.bridges, 1);
    const auto cs = sys.contacts();
    ASSERT_EQ(cs.size(), 1u);
    bridge::CapillaryParams cp;
    cp.model = bridge::CapillaryModel::Willett;
    cp.surface_tension = 0.06;
    cp.contact_angle = 0.2;
    const Particles& p = sys.particles();
    const double gap = (p.x[1] - p.x[0]).norm() - 2 * R;
    ASSERT_GT(gap, 0.04 * R);
    const double F = bridge::capillary_force(cp, bridge::effective_radius(R, R), gap, cs[0].history[3]);
    const double ratio = F / (sys.particles().mass[0] * 9.81);
    std::printf("one bridge: F / W = %.4f (min %.4f, median %.4f, max %.4f)\n", ratio, d.minBridgeToWeight,
                d.medianBridgeToWeight, d.maxBridgeToWeight);
    for (double v : {d.minBridgeToWeight, d.p10BridgeToWeight, d.medianBridgeToWeight, d.p90BridgeToWeight,
                     d.maxBridgeToWeight, d.meanBridgeToWeight})
        EXPECT_LT(rel(v, ratio), 1e-12);
    ASSERT_GT(ratio, 1.0);  // 1 mm steel: the bridge outweighs the particle (decade [1, 10))
    ASSERT_LT(ratio, 10.0);
    EXPECT_EQ(d.bridgeToWeightDecades[3], 1);

    System bed = wetScene(1, 300, 0.1);
    bed.step(3000);
    const WetDiagnostics b = bed.wetDiagnostics();
    long counted = 0;
    for (long c : b.bridgeToWeightDecades) counted += c;
    std::printf("bed: %ld bridges, F / W min %.3f, p10 %.3f, median %.3f, p90 %.3f, max %.3f, mean %.3f; per decade "
                "%ld %ld %ld %ld %ld %ld\n",
                b.bridges, b.minBridgeToWeight, b.p10BridgeToWeight, b.medianBridgeToWeight, b.p90BridgeToWeight,
                b.maxBridgeToWeight, b.meanBridgeToWeight, b.bridgeToWeightDecades[0], b.bridgeToWeightDecades[1],
                b.bridgeToWeightDecades[2], b.bridgeToWeightDecades[3], b.bridgeToWeightDecades[4],
                b.bridgeToWeightDecades[5]);
    EXPECT_GT(b.bridges, 100);
    EXPECT_EQ(counted, b.bridges);
    EXPECT_LE(b.minBridgeToWeight, b.p10BridgeToWeight);
    EXPECT_LE(b.p10BridgeToWeight, b.medianBridgeToWeight);
    EXPECT_LE(b.medianBridgeToWeight, b.p90BridgeToWeight);
    EXPECT_LE(b.p90BridgeToWeight, b.maxBridgeToWeight);
    EXPECT_GE(b.meanBridgeToWeight, b.minBridgeToWeight);
    EXPECT_LE(b.meanBridgeToWeight, b.maxBridgeToWeight);
}
