// OpenMP determinism: the same run twice gives the same bits (with 2 threads), and 1 vs 2
// threads agree to round-off (forces are summed per thread and reduced in thread order). Dense
// granular flow amplifies round-off exponentially, so the comparison is made early in the
// settling (3200 steps, first few dozen contacts), with a 1e-9 m bound (the springs are ~1e-7 m).
#include "scene_util.hpp"

#include <gtest/gtest.h>

#include <cstring>

using namespace dem;

namespace {
double maxDiff(const System& a, const System& b) {
    double w = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Index j = b.indexOf(a.particles().id[i]);
        w = std::max(w, (a.particles().x[i] - b.particles().x[j]).norm());
    }
    return w;
}
}  // namespace

TEST(Threads, SameRunTwiceIsBitwiseEqual) {
    demtest::BedOptions o;
    o.threads = 2;
    o.count = 150;
    System a = demtest::settlingBed(o), b = demtest::settlingBed(o);
    a.step(3200);
    b.step(3200);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(std::memcmp(a.particles().x[i].data(), b.particles().x[i].data(), 24), 0);
        EXPECT_EQ(std::memcmp(a.particles().v[i].data(), b.particles().v[i].data(), 24), 0);
    }
}

TEST(Threads, OneAndTwoThreadsAgreeToRoundOff) {
    demtest::BedOptions o;
    o.count = 150;
    System a = demtest::settlingBed(o);
    o.threads = 2;
    System b = demtest::settlingBed(o);
    a.step(3200);
    b.step(3200);
    ASSERT_EQ(a.size(), b.size());
    const double d = maxDiff(a, b);
    std::printf("threads: 1 vs 2 threads, worst position difference %.3e m after 3200 steps, %ld contacts\n", d,
                a.diagnostics().contacts);
    EXPECT_LT(d, 1e-9);  // measured 2e-12 - 2e-11 depending on build details (chaotic growth)
    EXPECT_GT(a.diagnostics().contacts, 30);
}

// step(n) defers each step's second half kick into the next step's kick-and-drift loop (the same
// operations in the same order); n calls of step(1) do not. Both give the same bits, on 1 and 2
// threads, for a settling bed with contacts and list builds.
TEST(Threads, StepNEqualsNSingleStepsBitwise) {
    for (const int threads : {1, 2}) {
        demtest::BedOptions o;
        o.threads = threads;
        o.count = 150;
        System a = demtest::settlingBed(o), b = demtest::settlingBed(o);
        a.step(3200);
        for (int k = 0; k < 3200; ++k) b.step(1);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_GT(a.diagnostics().contacts, 30);
        EXPECT_EQ(a.time(), b.time());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(std::memcmp(a.particles().x[i].data(), b.particles().x[i].data(), 24), 0) << threads;
            EXPECT_EQ(std::memcmp(a.particles().v[i].data(), b.particles().v[i].data(), 24), 0) << threads;
            EXPECT_EQ(std::memcmp(a.particles().omega[i].data(), b.particles().omega[i].data(), 24), 0) << threads;
        }
    }
}

// From 65,536 particles the drift writes the force pass's packed gather array with non-temporal
// stores (streamHot, src/state.hpp), fenced per thread. A scene of 7,056 identical rows of 10
// overlapping, moving and spinning spheres (rows 5 mm apart: no contact between rows; no gravity)
// must give every row the motion of the same row alone (fillHot's path), on 1 and 2 threads, to
// round-off (the rows' pairs may be summed in another order): a stale or misplaced entry of the
// array would change a row's contact forces at once.
TEST(Threads, LargeSceneStreamsItsGatherArrayAndGivesEachRowTheMotionOfTheRowAlone) {
    const int perRow = 10, side = 84;  // 84 x 84 rows x 10 = 70,560 particles
    const double R = 1e-3, pitch = 1.99e-3, rowGap = 5e-3;
    auto make = [&](int rows, int threads) {
        SystemConfig cfg;
        cfg.threads = threads;
        cfg.minParticlesPerThread = 0;
        cfg.gravity = Vec3::Zero();
        cfg.log = [](const std::string&) {};
        System sys(cfg);
        sys.materials().add({"steel", 2.7e6, 0.3, 7400});
        PairProperties pp;
        pp.friction = 0.3;
        pp.restitution = 0.5;
        sys.materials().setDefaultPair(pp);
        for (int r = 0; r < rows; ++r)
            for (int k = 0; k < perRow; ++k) {
                const Vec3 x(k * pitch, (r % side) * rowGap, (r / side) * rowGap);
                // pressed towards the row's middle (it stays in contact), with some shear and spin
                const Vec3 v(-0.05 * (k - 4.5) / 4.5, 0.002 * (k % 2), -0.003 * (k % 4 == 1));
                const Vec3 w(0.0, 5.0 * (k % 2) - 2.0, 3.0 * (k % 3 == 2));
                sys.addParticle(x, R, 0, v, w);
            }
        sys.step(8);  // within one contact time (9.3 steps at 1 m/s): the row is still pressed together
        return sys;
    };
    const System alone = make(1, 1);
    ASSERT_GE(alone.diagnostics().contacts, perRow - 1);
    for (const int threads : {1, 2}) {
        const System big = make(side * side, threads);
        ASSERT_EQ(big.size(), static_cast<std::size_t>(side * side * perRow));
        double worst = 0.0;
        for (GlobalId id = 0; id < static_cast<GlobalId>(big.size()); ++id) {
            const int r = static_cast<int>(id / perRow), k = static_cast<int>(id % perRow);
            const Vec3 offset(0.0, (r % side) * rowGap, (r / side) * rowGap);
            const Index i = big.indexOf(id), a = alone.indexOf(k);
            ASSERT_GE(i, 0);
            const Vec3 dx = (big.particles().x[i] - offset) - alone.particles().x[a];
            worst = std::max(worst, dx.norm());
            ASSERT_LT((big.particles().omega[i] - alone.particles().omega[a]).norm(), 1e-9) << id;
        }
        std::printf("%d thread(s): %zu particles, worst position difference against the row alone %.3e m\n",
                    threads, big.size(), worst);
        EXPECT_LT(worst, 1e-12);  // the rows move by ~1e-5 m; round-off of the offsets ~1e-18 m
    }
}
