// The contact network (System::contactNetwork, writeContactNetworkVTP, networkStatistics) on a
// static configuration whose forces are known: a vertical column of n equal spheres resting on a
// plane under gravity. At rest each sphere is in equilibrium, so the contact below sphere k
// (counted from the top, k = 1..n) carries the weight of the k spheres above it, N_k = k m g,
// and the floor carries n m g; no tangential force (the column is exactly vertical). Wet: the
// liquid bridges pull the spheres together, and the contact then carries the weight plus the
// bridge's pull, N_k + F_bridge,k = k m g with F_bridge < 0.
#include "dem/contact_network.hpp"
#include "dem/system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace dem;

namespace {

const double R = 1.0e-3;
const int nColumn = 6;
// at rest (net force on every sphere below 1e-10 m g) the damping force is gone
const double kTolerance = 1e-8;

System column(bool wet) {
    SystemConfig cfg;
    cfg.log = [](const std::string&) {};
    if (wet) {
        cfg.model = {"hertz", "hertzMindlin", "none", "liquidBridge"};
        cfg.wet.capillary = "willett";
        cfg.wet.surfaceTension = 0.06;
        cfg.wet.viscosity = 1e-3;
        cfg.wet.waterContent = 0.01;
    }
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    const int floorMat = sys.materials().add({"floor", 2.7e6, 0.3, 7800});
    PairProperties pp;
    pp.friction = 0.3;
    pp.restitution = 0.3;
    sys.materials().setDefaultPair(pp);
    sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), floorMat, "floor");
    // touching, without overlap: the column compresses under its weight and comes to rest
    for (int k = 0; k < nColumn; ++k) sys.addParticle(Vec3(0, 0, R + 2 * R * k), R, steel);
    return sys;
}

// Steps until the net force on every sphere is below 1e-10 of its weight (static equilibrium;
// the kinetic energy alone vanishes at every turning point of an oscillation). The wet column
// takes about 0.6 s, the dry one 0.1 s.
void settle(System& sys) {
    const double mg = sys.particles().mass[0] * 9.81;
    sys.step(1);
    const long chunk = std::lround(0.01 / sys.dt());
    for (int c = 0; c < 300; ++c) {
        sys.step(chunk);
        double fmax = 0;
        for (const Vec3& f : sys.particles().f) fmax = std::max(fmax, f.norm());
        if (fmax < 1e-10 * mg) return;
    }
    FAIL() << "the column did not come to rest by t = " << sys.time();
}

// The height of sphere id (from the bottom, 0-based) is its id: ids are handed out in order.
int spheresAbove(GlobalId id) { return nColumn - 1 - static_cast<int>(id); }

// The Float64 cell array `name` of an ASCII .vtp.
std::vector<double> readCellArray(const std::string& path, const std::string& name) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string s = ss.str();
    const std::size_t a = s.find("Name=\"" + name + "\"");
    if (a == std::string::npos) return {};
    const std::size_t b = s.find('>', a) + 1, e = s.find("</DataArray>", b);
    std::istringstream in(s.substr(b, e - b));
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

}  // namespace

TEST(ContactNetwork, ColumnCarriesTheWeightOfTheSpheresAbove) {
    System sys = column(false);
    settle(sys);
    const double mg = sys.particles().mass[0] * 9.81;
    const std::vector<NetworkContact> net = sys.contactNetwork();
    ASSERT_EQ(net.size(), static_cast<std::size_t>(nColumn));  // n - 1 pairs and the floor
    int walls = 0;
    for (const NetworkContact& c : net) {
        ASSERT_GT(c.overlap, 0.0);
        if (c.id2 < 0) {
            ++walls;
            EXPECT_EQ(c.wall, 0);
            EXPECT_NEAR(c.normalForce / (nColumn * mg), 1.0, kTolerance) << "floor";
            EXPECT_NEAR(c.x2.z(), 0.0, 1e-15);  // the line ends on the floor
        } else {
            // the pair's upper sphere and the ones above it
            const int k = spheresAbove(std::min(c.id1, c.id2));
            EXPECT_NEAR(c.normalForce / (k * mg), 1.0, kTolerance) << "below sphere " << k << " from the top";
            EXPECT_NEAR(std::abs(c.normal.z()), 1.0, 1e-15);
            // the contact point: the middle of the overlap, between the two centres
            EXPECT_NEAR(c.point.z(), 0.5 * (c.x1.z() + c.x2.z()), 1e-15);
        }
        EXPECT_LT(c.tangentialForce, 1e-12 * mg);
        EXPECT_EQ(c.bridgeForce, 0.0);
        EXPECT_FALSE(c.bridge);
    }
    EXPECT_EQ(walls, 1);

    // statistics: forces 1..n mg: mean (n + 1)/2, max n, strong = those above the mean
    const NetworkStatistics st = networkStatistics(net, mg);
    EXPECT_EQ(st.contacts, nColumn);
    EXPECT_EQ(st.wallContacts, 1);
    EXPECT_NEAR(st.meanNormal, 0.5 * (nColumn + 1), 1e-5);
    EXPECT_NEAR(st.maxNormal, nColumn, 1e-5);
    // n = 6: 4, 5, 6 of 21
    EXPECT_NEAR(st.strongShare, 15.0 / 21.0, 1e-6);
    EXPECT_NEAR(st.strongFraction, 0.5, 1e-12);
    EXPECT_EQ(st.bridgeShare, 0.0);
    EXPECT_THROW(networkStatistics(net, 0.0), InputError);

    // a region: a box around the upper three spheres' contact points (k = 1, 2)
    const Region top = Region::box(Vec3(-R, -R, 2 * R * (nColumn - 3) + R), Vec3(R, R, 2 * R * nColumn));
    const std::vector<NetworkContact> sel = sys.contactNetwork(&top);
    ASSERT_EQ(sel.size(), 2u);
    for (const NetworkContact& c : sel) EXPECT_TRUE(top.contains(c.point));

    // the exported file holds the same forces
    const std::string path = testing::TempDir() + "network_column.vtp";
    writeContactNetworkVTP(path, net, false);
    const std::vector<double> fn = readCellArray(path, "normalForce");
    ASSERT_EQ(fn.size(), net.size());
    for (std::size_t k = 0; k < fn.size(); ++k) EXPECT_NEAR(fn[k], net[k].normalForce, 1e-15 * nColumn * mg);
    const std::vector<double> pts = readCellArray(path, "Points");
    ASSERT_EQ(pts.size(), 6 * net.size());  // two ends per line
    EXPECT_EQ(pts[2], net[0].x1.z());
    EXPECT_EQ(pts[5], net[0].x2.z());
    // binary (the default): every array inline base64
    const std::string bin = testing::TempDir() + "network_column_b.vtp";
    writeContactNetworkVTP(bin, net);
    std::ifstream fb(bin);
    std::stringstream sb;
    sb << fb.rdbuf();
    EXPECT_EQ(sb.str().find("format=\"ascii\""), std::string::npos);
    EXPECT_NE(sb.str().find("NumberOfLines=\"" + std::to_string(nColumn) + "\""), std::string::npos);
    std::remove(path.c_str());
    std::remove(bin.c_str());
}

TEST(ContactNetwork, WetColumnContactCarriesTheWeightAndTheBridgesPull) {
    System sys = column(true);
    settle(sys);
    const double mg = sys.particles().mass[0] * 9.81;
    const std::vector<NetworkContact> net = sys.contactNetwork();
    ASSERT_EQ(net.size(), static_cast<std::size_t>(nColumn));
    double pull = 0;
    for (const NetworkContact& c : net) {
        ASSERT_GT(c.overlap, 0.0);
        ASSERT_TRUE(c.bridge);
        EXPECT_LT(c.bridgeForce, -0.1 * mg);  // the capillary pull, comparable to the weight
        const int k = c.id2 < 0 ? nColumn : spheresAbove(std::min(c.id1, c.id2));
        EXPECT_NEAR((c.normalForce + c.bridgeForce) / (k * mg), 1.0, kTolerance) << k << " spheres above";
        EXPECT_GT(c.normalForce, k * mg);
        if (c.id2 >= 0) pull = -c.bridgeForce;
    }
    // equal spheres, equal bridges: every pair's pull is the same
    for (const NetworkContact& c : net)
        if (c.id2 >= 0) EXPECT_NEAR(-c.bridgeForce / pull, 1.0, 1e-9);
    const NetworkStatistics st = networkStatistics(net, mg);
    EXPECT_EQ(st.bridges, nColumn);
    EXPECT_GT(st.bridgeShare, 0.0);
    EXPECT_LT(st.bridgeShare, 0.5);
    // bridge share: sum |F_b| / (sum |F_b| + sum N)
    double sb = 0, sn = 0;
    for (const NetworkContact& c : net) {
        sb += -c.bridgeForce;
        sn += c.normalForce;
    }
    EXPECT_NEAR(st.bridgeShare, sb / (sb + sn), 1e-12);
}

TEST(ContactNetwork, EmptyBeforeTheFirstStep) {
    System sys = column(false);
    EXPECT_TRUE(sys.contactNetwork().empty());
}
