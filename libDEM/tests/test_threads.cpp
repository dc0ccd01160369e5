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
