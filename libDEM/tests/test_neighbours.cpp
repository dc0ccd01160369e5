// Neighbour search (linked cells + Verlet half list with skin) against brute force on random
// polydisperse configurations: the set of touching pairs is identical at every step, through
// rebuilds and spatial sorts. And contact history survives rebuilds and sorts: a run rebuilt every
// step (sorting each time) equals a run that rebuilds rarely, to round-off.
#include "scene_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cstring>
#include <random>
#include <map>
#include <set>

using namespace dem;

namespace {
std::set<std::pair<GlobalId, GlobalId>> bruteForce(const Particles& p) {
    std::set<std::pair<GlobalId, GlobalId>> s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            if ((p.x[i] - p.x[j]).squaredNorm() < (p.radius[i] + p.radius[j]) * (p.radius[i] + p.radius[j]))
                s.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    return s;
}
}  // namespace

TEST(Neighbours, IdenticalToBruteForcePolydisperse) {
    for (int seed : {1, 2, 3}) {
        for (int threads : {1, 2}) {
            if (threads == 2 && seed > 1) continue;  // one 2-thread configuration suffices
            SystemConfig cfg;
            cfg.dt = 2e-6;
            cfg.gravity = Vec3::Zero();
            cfg.threads = threads;
            cfg.minParticlesPerThread = 0;
            cfg.skin = 0.05e-3;
            cfg.sortEvery = 3;
            cfg.maxOverlapRatio = 100;
            cfg.log = [](const std::string&) {};
            System sys(cfg);
            const int m = sys.materials().add({"m", 1e5, 0.3, 1000});
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(0, 1);
            // radii from 0.1 to 1 mm (ratio 10), random positions in a 1 cm box (many overlaps)
            for (int i = 0; i < 600; ++i)
                sys.addParticle(0.01 * Vec3(u(rng), u(rng), u(rng)), 1e-4 + 9e-4 * std::pow(u(rng), 3), m,
                                0.3 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
            long checked = 0;
            for (int k = 0; k < 40; ++k) {
                sys.step(5);
                std::set<std::pair<GlobalId, GlobalId>> got;
                for (const ContactRecord& c : sys.contacts()) got.insert({c.id1, c.id2});
                const auto ref = bruteForce(sys.particles());
                ASSERT_EQ(got, ref) << "seed " << seed << " step " << sys.stepCount();
                checked += ref.size();
            }
            EXPECT_GT(sys.neighbourBuilds(), 5);
            if (threads == 1)
                std::printf("neighbours seed %d: %ld contact pairs checked over 40 steps, %ld list builds\n", seed,
                            checked, sys.neighbourBuilds());
        }
    }
}

// Two identical settled beds; B is forced to rebuild (and spatially sort) its list before every
// step for 300 steps, A keeps its list. If history were lost or mismatched on a rebuild the
// tangential/rolling springs of B would reset and the runs would part by the size of the springs
// (~1e-6 m); kept by global id they agree to round-off.
TEST(Neighbours, HistorySurvivesRebuildsAndSorts) {
    demtest::BedOptions o;
    o.count = 200;
    o.sortEvery = 1;
    o.skin = 0.3e-3;
    System a = demtest::settlingBed(o), b = demtest::settlingBed(o);
    a.step(8000);
    b.step(8000);
    const long buildsBefore = b.neighbourBuilds();
    for (int k = 0; k < 300; ++k) {
        b.invalidateNeighbours();
        a.step(1);
        b.step(1);
    }
    EXPECT_GE(b.neighbourBuilds() - buildsBefore, 300);
    std::map<std::pair<GlobalId, GlobalId>, std::vector<double>> ha;
    double hmax = 0;
    for (const ContactRecord& c : a.contacts()) {
        ha[{c.id1, c.id2}] = c.history;
        for (double h : c.history) hmax = std::max(hmax, std::abs(h));
    }
    double worstH = 0;
    long matched = 0;
    for (const ContactRecord& c : b.contacts()) {
        auto it = ha.find({c.id1, c.id2});
        ASSERT_NE(it, ha.end());
        for (std::size_t k = 0; k < c.history.size(); ++k) worstH = std::max(worstH, std::abs(c.history[k] - it->second[k]));
        ++matched;
    }
    double worstX = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Index j = b.indexOf(a.particles().id[i]);
        worstX = std::max(worstX, (a.particles().x[i] - b.particles().x[j]).norm());
    }
    std::printf("history: %ld contacts matched, largest history entry %.3e, worst difference %.3e (history) %.3e m (position)\n",
                matched, hmax, worstH, worstX);
    EXPECT_EQ(static_cast<std::size_t>(matched), ha.size());
    EXPECT_GT(matched, 100);
    EXPECT_LT(worstH, 1e-9 * hmax);
    EXPECT_LT(worstX, 1e-12);
}

// A falling, colliding bed: rebuilt and sorted at every step vs rebuilt rarely and never sorted;
// over 3000 steps the runs agree to round-off growth (1e-9 m; the springs are ~1e-7 m).
TEST(Neighbours, SortEveryStepVersusNever) {
    demtest::BedOptions a;
    a.skin = 1e-6;
    a.sortEvery = 1;
    a.count = 200;
    demtest::BedOptions b = a;
    b.skin = 0.4e-3;
    b.sortEvery = 0;
    System sa = demtest::settlingBed(a), sb = demtest::settlingBed(b);
    sa.step(3000);
    sb.step(3000);
    ASSERT_EQ(sa.size(), sb.size());
    double worst = 0;
    bool permuted = false;
    for (std::size_t i = 0; i < sa.size(); ++i) {
        const Index j = sb.indexOf(sa.particles().id[i]);
        permuted |= j != static_cast<Index>(i);
        worst = std::max(worst, (sa.particles().x[i] - sb.particles().x[j]).norm());
    }
    std::printf("sort every step: %ld vs %ld builds, worst position difference %.3e m, %ld contacts\n",
                sa.neighbourBuilds(), sb.neighbourBuilds(), worst, sa.diagnostics().contacts);
    EXPECT_TRUE(permuted);
    EXPECT_GT(sa.neighbourBuilds(), 10 * sb.neighbourBuilds());
    EXPECT_GT(sa.diagnostics().contacts, 30);
    EXPECT_LT(worst, 1e-9);
}

// The contact candidates (contact_candidates.cpp) are a sub-list of the neighbour list that pass 1
// of the force pass scans instead of the whole list; no result may depend on them. A bed poured
// at 0.2 m/s settles (its particles become slow, the candidates come into use and expire and are
// rebuilt many times), on one and two threads: positions, velocities and contact histories equal
// those of the same run without candidates, bitwise.
TEST(Neighbours, ContactCandidatesGiveTheWholeListsBits) {
    if (!contactCandidatesSupported())  // they feed the AVX-512 pass 1 only: never built without it
        GTEST_SKIP() << "libDEM built without AVX-512 (LIBDEM_MARCH): the contact candidates are not used";
    for (int threads : {1, 2}) {
        demtest::BedOptions a;
        a.threads = threads;
        demtest::BedOptions b = a;
        b.contactCandidates = false;
        System sa = demtest::settlingBed(a), sb = demtest::settlingBed(b);
        long compared = 0;
        for (int chunk = 0; chunk < 16; ++chunk) {
            sa.step(500);
            sb.step(500);
            ASSERT_EQ(sa.size(), sb.size());
            for (std::size_t i = 0; i < sa.size(); ++i) {
                ASSERT_EQ(sa.particles().id[i], sb.particles().id[i]);
                ASSERT_EQ(std::memcmp(sa.particles().x[i].data(), sb.particles().x[i].data(), 24), 0)
                    << "threads " << threads << " step " << sa.stepCount() << " particle " << i;
                ASSERT_EQ(std::memcmp(sa.particles().omega[i].data(), sb.particles().omega[i].data(), 24), 0);
            }
            const std::vector<ContactRecord> ca = sa.contacts(), cb = sb.contacts();
            ASSERT_EQ(ca.size(), cb.size());
            for (std::size_t c = 0; c < ca.size(); ++c) {
                ASSERT_EQ(ca[c].id1, cb[c].id1);
                ASSERT_EQ(ca[c].id2, cb[c].id2);
                ASSERT_EQ(ca[c].history, cb[c].history);
            }
            compared += static_cast<long>(ca.size());
        }
        std::printf("threads %d: %ld candidate builds over %ld list builds, %ld contacts compared, %ld in contact now\n",
                    threads, sa.contactCandidateBuilds(), sa.neighbourBuilds(), compared, sa.diagnostics().contacts);
        EXPECT_EQ(sb.contactCandidateBuilds(), 0);
        EXPECT_GT(sa.contactCandidateBuilds(), 20);  // in use, and rebuilt on expiry
        EXPECT_GT(sa.diagnostics().contacts, 300);
    }
}

// The relative rebuild test (list_validity.cpp): a cloud that moves as one (2 m/s, spread 1 %)
// falls onto a bed at rest on a floor. While it falls alone its particles move far more than half
// the skin but not relative to each other, so builds are skipped; when it reaches the bed the
// spread of the displacements there is large and the list is rebuilt. At every step the touching
// pairs equal brute force, and so do the floor contacts, with the relative test on and off. Without
// the floor the spread of displacements alone decides (with a floor, the wall slack of the falling
// particles, one skin, binds first).
TEST(Neighbours, RelativeRebuildExactForACloudFallingOntoABed) {
    for (int scene = 0; scene < 3; ++scene) {
        const bool relative = scene < 2, floor = scene != 1;
        SystemConfig cfg;
        cfg.dt = 2e-6;
        cfg.gravity = Vec3::Zero();
        cfg.skin = 0.05e-3;
        cfg.sortEvery = 2;
        cfg.maxOverlapRatio = 100;
        cfg.relativeRebuild = relative;
        cfg.log = [](const std::string&) {};
        System sys(cfg);
        const int m = sys.materials().add({"m", 1e5, 0.3, 1000});
        if (floor) sys.walls().addPlane(Vec3(0, 0, 0), Vec3::UnitZ(), m, "floor");
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(-1, 1);
        const double R = 0.5e-3;
        // bed: a 8 x 8 x 3 lattice at rest, spacing 2.2 R, its lowest layer 0.02 R above the floor
        for (int iz = 0; iz < 3; ++iz)
            for (int iy = 0; iy < 8; ++iy)
                for (int ix = 0; ix < 8; ++ix)
                    sys.addParticle(Vec3(2.2 * R * ix, 2.2 * R * iy, 1.02 * R + 2.2 * R * iz), R * (1 + 0.05 * u(rng)), m);
        // cloud: 8 x 8 x 3 above it (gap 4 mm), falling at 2 m/s with a 1 % spread, offset sideways
        for (int iz = 0; iz < 3; ++iz)
            for (int iy = 0; iy < 8; ++iy)
                for (int ix = 0; ix < 8; ++ix)
                    sys.addParticle(Vec3(2.2 * R * ix + 0.7 * R, 2.2 * R * iy + 0.4 * R, 0.0105 + 2.3 * R * iz),
                                    R * (1 + 0.05 * u(rng)), m, Vec3(0.02 * u(rng), 0.02 * u(rng), -2.0 + 0.02 * u(rng)));
        long checked = 0, wallChecked = 0;
        for (int k = 0; k < 2200; ++k) {
            sys.step(1);
            const Particles& p = sys.particles();
            std::set<std::pair<GlobalId, GlobalId>> got;
            for (const ContactRecord& c : sys.contacts()) got.insert({c.id1, c.id2});
            const auto ref = bruteForce(p);
            ASSERT_EQ(got, ref) << (relative ? "relative" : "absolute") << " step " << sys.stepCount();
            long floorRef = 0;
            for (std::size_t i = 0; i < p.size(); ++i) floorRef += floor && p.x[i].z() < p.radius[i];
            ASSERT_EQ(sys.diagnostics().wallContacts, floorRef) << "step " << sys.stepCount();
            checked += static_cast<long>(ref.size());
            wallChecked += floorRef;
        }
        std::printf("%s rebuild%s: %ld builds, %ld steps past skin/2 without one, %ld contact pairs and %ld floor "
                    "contacts checked\n",
                    relative ? "relative" : "absolute", floor ? "" : " (no floor)", sys.neighbourBuilds(),
                    sys.neighbourBuildsAvoided(), checked, wallChecked);
        EXPECT_GT(checked, 2000);                 // the cloud hit the bed
        if (floor) EXPECT_GT(wallChecked, 100);   // and the floor
        if (relative) EXPECT_GT(sys.neighbourBuildsAvoided(), 500);
        else EXPECT_EQ(sys.neighbourBuildsAvoided(), 0);
    }
}

// A scene whose build grid is flat or a single cell (one particle; two on a line): the relative
// rebuild test bins moving particles into it with OpenFOAM's floating-point traps on (a
// float-to-int overflow there raised FE_INVALID in the settlingSphere tutorial).
TEST(Neighbours, RelativeRebuildOnADegenerateGridRaisesNoTrap) {
    for (int n : {1, 2}) {
        SystemConfig cfg;
        cfg.dt = 1e-5;
        cfg.gravity = Vec3(0, 0, -9.81);
        cfg.skin = 0.05e-3;
        cfg.log = [](const std::string&) {};
        System sys(cfg);
        const int m = sys.materials().add({"m", 1e7, 0.3, 7800});
        sys.walls().addPlane(Vec3(0, 0, -1.0), Vec3::UnitZ(), m, "far floor");
        for (int i = 0; i < n; ++i) sys.addParticle(Vec3(0.01 * i, 0, 0), 0.5e-3, m, Vec3(0, 0, -1.0));
        feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
        sys.step(2000);  // 2 cm down: far beyond the skin, far from the floor
        fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
        EXPECT_GT(sys.neighbourBuildsAvoided(), 100) << n << " particle(s)";
        EXPECT_LT(sys.particles().x[0].z(), -0.02);
    }
}
