// Checkpoint/restart: a run restarted from a checkpoint reproduces the uninterrupted run
// bitwise on one thread (positions, velocities, spins, contact histories), including contact
// and wall histories, insertion progress and outlet records.
#include "scene_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <cstring>
#include <fstream>

using namespace dem;

namespace {
bool bitwiseEqual(const System& a, const System& b) {
    const Particles &p = a.particles(), &q = b.particles();
    if (p.size() != q.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] != q.id[i]) return false;
        if (std::memcmp(p.x[i].data(), q.x[i].data(), sizeof(double) * 3) != 0) return false;
        if (std::memcmp(p.v[i].data(), q.v[i].data(), sizeof(double) * 3) != 0) return false;
        if (std::memcmp(p.omega[i].data(), q.omega[i].data(), sizeof(double) * 3) != 0) return false;
    }
    return true;
}
}  // namespace

TEST(Restart, ReproducesTheUninterruptedRunBitwise) {
    demtest::BedOptions o;
    o.count = 250;
    System full = demtest::settlingBed(o);
    full.addOutlet(Region::box(Vec3(0, 0, -1), Vec3(0.003, 0.003, 0.0008)), "corner");  // removes a few
    full.step(3000);
    const std::string ck = ::testing::TempDir() + "libdem_restart.ck";
    full.writeCheckpoint(ck);
    const std::size_t contactsAtCheckpoint = full.contacts().size();
    full.step(3000);

    System restarted = demtest::settlingBed(o);
    restarted.addOutlet(Region::box(Vec3(0, 0, -1), Vec3(0.003, 0.003, 0.0008)), "corner");
    restarted.readCheckpoint(ck);
    EXPECT_EQ(restarted.stepCount(), 3000);
    EXPECT_EQ(restarted.contacts().size(), contactsAtCheckpoint);
    restarted.step(3000);
    std::printf("restart: %zu particles, %zu contacts at the checkpoint, %zu outlet records, time %.6f s\n",
                full.size(), contactsAtCheckpoint, full.outletLog().size(), full.time());
    EXPECT_EQ(full.time(), restarted.time());
    EXPECT_TRUE(bitwiseEqual(full, restarted));
    EXPECT_EQ(full.outletLog().size(), restarted.outletLog().size());
    const auto ca = full.contacts(), cb = restarted.contacts();
    ASSERT_EQ(ca.size(), cb.size());
    for (std::size_t k = 0; k < ca.size(); ++k) {
        EXPECT_EQ(ca[k].id1, cb[k].id1);
        EXPECT_EQ(ca[k].history, cb[k].history);
    }
    std::remove(ck.c_str());
}

TEST(Restart, RejectsAMismatchedScene) {
    demtest::BedOptions o;
    o.count = 20;
    System a = demtest::settlingBed(o);
    a.step(10);
    const std::string ck = ::testing::TempDir() + "libdem_restart2.ck";
    a.writeCheckpoint(ck);
    o.rolling = "none";
    System b = demtest::settlingBed(o);
    EXPECT_THROW(b.readCheckpoint(ck), InputError);
    {
        std::ofstream f(ck, std::ios::binary);
        f << "garbage";
    }
    EXPECT_THROW(a.readCheckpoint(ck), InputError);
    std::remove(ck.c_str());
}

TEST(Restart, RefusesOtherMaterialsAndKeepsTheNote) {
    demtest::BedOptions o;
    o.count = 20;
    System a = demtest::settlingBed(o);
    a.step(10);
    const std::string ck = ::testing::TempDir() + "libdem_restart3.ck";
    a.writeCheckpoint(ck, "materials (steel wall);");
    EXPECT_EQ(System::checkpointNote(ck), "materials (steel wall);");
    o.density = 7800;  // the particles' masses are in the state: another density cannot apply
    System b = demtest::settlingBed(o);
    try {
        b.readCheckpoint(ck);
        ADD_FAILURE() << "a checkpoint of density 7400 was restored into a scene of density 7800";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'steel' has density 7800, it was 7400"), std::string::npos) << e.what();
    }
    std::remove(ck.c_str());
}

TEST(Restart, RefusesANaNInTheRestoredState) {
    demtest::BedOptions o;
    o.count = 20;
    System a = demtest::settlingBed(o);
    a.step(10);
    const GlobalId victim = a.particles().id[7];
    a.particles().v[7].y() = std::nan("");
    const std::string ck = ::testing::TempDir() + "libdem_restart4.ck";
    a.writeCheckpoint(ck);
    System b = demtest::settlingBed(o);
    try {
        b.readCheckpoint(ck);
        ADD_FAILURE() << "a state with a NaN velocity was restored";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("particle id " + std::to_string(victim) + " "), std::string::npos) << m;
        EXPECT_NE(m.find("velocity"), std::string::npos) << m;
    }
    std::remove(ck.c_str());
}
