// The near-wall cache (WallSet::gatherNear at a list build, queryNear in the force pass) against
// the full query: for centres that moved by up to the cache's margin since the gather, queryNear
// over the cache returns exactly the points query() returns (same walls, features, distances,
// normals, in the same order), for a triangulated hopper, a plane, a disc and a cylinder,
// including centres behind the one-sided plane and disc.
#include "dem/walls/mesh_wall.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "dem/walls/wall_set.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace dem;

namespace {

bool samePoint(const WallContactPoint& a, const WallContactPoint& b) {
    return a.wall == b.wall && a.feature == b.feature && a.material == b.material &&
           std::memcmp(&a.distance, &b.distance, sizeof(double)) == 0 && a.normal == b.normal &&
           a.point == b.point && a.wallVelocity == b.wallVelocity;
}

WallSet scene() {
    WallSet w;
    HopperGeometry g;
    g.cylinderHeight = 0.05;
    const TriangleMesh mesh = makeConicalHopperMesh(g);
    w.addTriangleMesh(mesh.vertices, mesh.triangles, 0, "hopper");
    w.addPlane(Vec3(0, 0, 0.02), Vec3(1, 0, 0).normalized(), 0, "plane");  // cuts the hopper at x = 0
    w.addDisc(Vec3(0, 0, 0), Vec3::UnitZ(), 0.0, 0.012, 0, "gate");
    w.addCylinder(Vec3(0, 0, 0.03), Vec3::UnitZ(), 0.02, 0.04, false, 0, "rod");  // outside of a rod
    return w;
}

}  // namespace

TEST(WallCache, QueryNearOverTheCacheEqualsTheFullQuery) {
    const WallSet w = scene();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double R = 1e-3, margin = 0.2e-3;
    long points = 0, behindPlane = 0, skippable = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        // centres near the walls: on a random wall point, pushed off by -R..+2R
        Vec3 c(0.045 * u(rng), 0.045 * u(rng), 0.05 + 0.06 * u(rng));
        std::vector<WallContactPoint> probe;
        w.query(c, 0.0, 0.01, probe);
        if (probe.empty()) continue;
        const WallContactPoint& q = probe[static_cast<std::size_t>(trial) % probe.size()];
        c = q.point + (0.5 * R + 1.5 * R * u(rng)) * q.normal;
        for (const double range : {0.0, 0.3e-3}) {
            std::vector<WallNearItem> cache;
            w.gatherNear(c, R + range + margin, cache);
            const Vec3 moved = c + margin * (1.0 - 1e-9) * Vec3(u(rng), u(rng), u(rng)).normalized() * std::abs(u(rng));
            std::vector<WallContactPoint> full, near, nearSkipping;
            w.query(moved, R, range, full);
            w.queryNear(moved, R, range, cache.data(), static_cast<int>(cache.size()), near);
            // the same with the travel since the gather known: triangles farther than the reach
            // plus the travel from the gathering centre are skipped without their test
            const double travel = (moved - c).norm();
            w.queryNear(moved, R, range, cache.data(), static_cast<int>(cache.size()), nearSkipping, travel);
            ASSERT_EQ(full.size(), near.size()) << "trial " << trial;
            ASSERT_EQ(full.size(), nearSkipping.size()) << "trial " << trial;
            for (std::size_t k = 0; k < full.size(); ++k) {
                EXPECT_TRUE(samePoint(full[k], near[k])) << "trial " << trial << " point " << k;
                EXPECT_TRUE(samePoint(full[k], nearSkipping[k])) << "trial " << trial << " point " << k;
                behindPlane += full[k].wall == 1 && full[k].distance < 0.0;
            }
            for (const WallNearItem& it : cache) skippable += it.tri >= 0 && it.distance >= R + range + travel;
            points += static_cast<long>(full.size());
        }
    }
    EXPECT_GT(points, 10000);
    EXPECT_GT(behindPlane, 10);  // centres behind the plane (overlap > R) are covered
    EXPECT_GT(skippable, 1000);  // the skip by distance is exercised (3025 items)
}

TEST(WallCache, AWallSwitchedOffIsNotGathered) {
    WallSet w = scene();
    w.setActive(2, false);
    std::vector<WallNearItem> cache;
    w.gatherNear(Vec3(0, 0, 0.0005), 2e-3, cache);
    for (const WallNearItem& it : cache) EXPECT_NE(it.wall, 2);
    w.setActive(2, true);
    cache.clear();
    w.gatherNear(Vec3(0, 0, 0.0005), 2e-3, cache);
    bool gate = false;
    for (const WallNearItem& it : cache) gate |= it.wall == 2;
    EXPECT_TRUE(gate);
}
