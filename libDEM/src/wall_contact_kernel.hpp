// The particle-wall part of the force pass, one template per contact law (instantiated with the
// force loop's laws in forces.cpp, called by forcesKernel inside its parallel region after the
// pair loop). The wall is body j of infinite radius and mass; a near particle (neighbour.cpp,
// buildWallLists) queries only its near-wall cache, and carries its wall contacts' histories from
// feature to feature.
#pragma once

#include "dem/contact/model_list.hpp"
#include "state.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace dem {

constexpr Index kPrefetchWall = 12;  // near-wall particles ahead

// Liquid bridges: the largest reach of the near particle q's own wall bridges (0: none); a wall
// bridge keeps the particle queried
template <class Law, int H>
DEM_INLINE double wallBridgeReach(const System::State& s, Index q) {
    using A = typename Law::Adhesion;
    constexpr int MW = System::State::maxWall;
    constexpr int HA = Law::historyT + Law::historyR;  // adhesion part of the history
    double reach = 0.0;
    for (int m = 0; m < s.wallCount[q]; ++m) {
        const double* hb = &s.wallHist[(static_cast<std::size_t>(q) * MW + m) * H + HA];
        if (hb[0] > 0.0) reach = std::max(reach, A::liveReach(hb));
    }
    return reach;
}

// The old wall contact whose history the contact with point pt takes: the same feature, else an
// adjacent one of the same wall (rolled onto a neighbouring facet/edge/vertex); oldCount if none.
// Wet: a history holding a bridge (liquid) is never copied to two contacts (used), and is handed
// over to an adjacent feature only if its own is not reported (reserved); one without a bridge is
// handed over as by the dry law, so a wet law without liquid gives the dry bits
template <class Law, int H>
DEM_INLINE int oldWallContactFor(const System::State& s, const WallContactPoint& pt, const WallKey* keys,
                                 const double* wh, int oldCount, [[maybe_unused]] bool* used,
                                 [[maybe_unused]] const bool* reserved) {
    using A = typename Law::Adhesion;
    int m = 0;
    if constexpr (A::enabled) {
        constexpr int HA = Law::historyT + Law::historyR;
        while (m < oldCount && (used[m] || !(keys[m].wall == pt.wall && keys[m].feature == pt.feature))) ++m;
        if (m == oldCount) {
            m = 0;
            while (m < oldCount && (used[m] || reserved[m] ||
                                    !(keys[m].wall == pt.wall &&
                                      s.walls.featuresAdjacent(pt.wall, keys[m].feature, pt.feature))))
                ++m;
        }
        if (m < oldCount && wh[m * H + HA] > 0.0) used[m] = true;
    } else {
        while (m < oldCount && !(keys[m].wall == pt.wall && keys[m].feature == pt.feature)) ++m;
        if (m == oldCount) {
            m = 0;
            while (m < oldCount &&
                   !(keys[m].wall == pt.wall && s.walls.featuresAdjacent(pt.wall, keys[m].feature, pt.feature)))
                ++m;
        }
    }
    return m;
}

// The contact geometry and relative motion of particle i with wall point pt (the wall: body j of
// infinite radius and mass); returns the lever arm from the centre to the contact point
DEM_INLINE double setWallKinematics(ContactGeometry& g, const WallContactPoint& pt, Index i, double Ri, double delta,
                                    const Vec3& vi, const Vec3& wi, double invMi, double invIi, int mi, double dt) {
    g.n = pt.normal;
    g.delta = delta;
    g.Reff = Ri;
    g.invMi = invMi;
    g.invMj = 0.0;
    g.meff = 1.0 / g.invMi;
    g.a = delta > 0.0 ? std::sqrt(Ri * delta) : 0.0;
    const double ci = Ri - 0.5 * delta;
    g.vrel = vi - ci * wi.cross(g.n) - pt.wallVelocity;
    g.vn = g.vrel.dot(g.n);
    g.vt = g.vrel - g.vn * g.n;
    g.wrel = wi;
    g.Ri = Ri;
    g.Rj = 0.0;
    g.invIi = invIi;
    g.invIj = 0.0;
    g.dt = dt;
    g.i = i;
    g.wall = pt.wall;
    g.mi = mi;
    g.mj = pt.material;
    return ci;
}

// The particle-wall pass over the near particles, inside the force pass's parallel region
// (a work-sharing loop): each queries its near-wall cache unless it cannot touch yet, takes the
// histories of its old wall contacts over and adds the forces to F, T (this thread's sums)
template <class Law, int Stride>
void wallLoop(System::State& s, Vec3* F, Vec3* T, long& nw, double& maxRatio, int& badWallMaterial,
              int& wallOverflow, [[maybe_unused]] const void* user, [[maybe_unused]] std::vector<WallEvent>* wallEv) {
    using A = typename Law::Adhesion;
    constexpr int H = Stride;
    constexpr int MW = System::State::maxWall;
    [[maybe_unused]] constexpr int HA = Law::historyT + Law::historyR;  // adhesion part of the history
    const Particles& p = s.p;
    const double dt = s.dt;
    const int nMat = s.nMat;
    const PairCoeffs* C = s.coeffs.data();
    const Vec3* X = p.x.data();
    const Vec3* V = p.v.data();
    const Vec3* W = p.omega.data();
    const double* R = p.radius.data();
    const double* IM = p.invMass.data();
    const double* II = p.invInertia.data();
    const int* MAT = p.material.data();
    const Index nNear = static_cast<Index>(s.wallNear.size());
    // a near particle is not queried while its clearance at the build exceeds its own travel since
    // (the list may outlive a travel of half the skin elsewhere: listStillValid)
    const Vec3* X0 = s.x0.size() == p.size() ? s.x0.data() : nullptr;
    const double wallDisp = s.wallDisp;
    std::vector<WallContactPoint>& buf = s.qBuf[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (Index q = 0; q < nNear; ++q) {
        const Index i = s.wallNear[q];
        // the near particles are a sparse subset spread over the arrays (every layer of a
        // tall bed has its wall): fetch the lines the skip test and the contact read a few
        // particles ahead (the hardware prefetchers do not follow this stride)
        if (q + kPrefetchWall < nNear) {
            const Index ip = s.wallNear[q + kPrefetchWall];
            __builtin_prefetch(&X[ip]);
            if (X0) __builtin_prefetch(&X0[ip]);
            __builtin_prefetch(&V[ip]);
            __builtin_prefetch(&W[ip]);
            __builtin_prefetch(&F[ip], 1);
            __builtin_prefetch(&T[ip], 1);
            __builtin_prefetch(&R[ip]);
        }
        const double Ri = R[i];
        double bridgeReach = 0.0;
        if constexpr (A::enabled) bridgeReach = wallBridgeReach<Law, H>(s, q);
        const bool bridged = bridgeReach > 0.0;
        const double room = s.wallClear[q] - wallDisp;  // what the particle may still travel
        const double moved2 = X0 ? (X[i] - X0[i]).squaredNorm() : 0.0;
        if (X0 && room > 0.0 && moved2 < room * room && !bridged) {
            s.wallCount[q] = 0;  // cannot touch yet: no query
            continue;
        }
        // how far the particle and the walls may have moved since its wall cache was gathered:
        // the queries skip the cached triangles that cannot be within their reach
        const double travel = X0 ? std::sqrt(moved2) + wallDisp : std::numeric_limits<double>::infinity();
        buf.clear();
        // the reach beyond contact is needed for a particle's wall bridges only: without one, a
        // point beyond contact neither forms a bridge (that needs contact) nor keeps a history
        // (a query within R finds every contact; the cost of a query grows with its reach).
        // With bridges, their own largest reach (not the global wallRange): a point beyond it
        // holds no bridge of this particle, so it would add nothing
        const Index it0 = s.wallItemStart[q];
        const int nItems = static_cast<int>(s.wallItemStart[q + 1] - it0);
        WallKey* keys = &s.wallKeys[static_cast<std::size_t>(q) * MW];
        double* wh = H > 0 ? &s.wallHist[static_cast<std::size_t>(q) * MW * H] : nullptr;
        const int oldCount = s.wallCount[q];
        s.walls.queryNear(X[i], Ri, 0.0, s.wallItems.data() + it0, nItems, buf, travel);
        if constexpr (A::enabled) {
            // Most bridged particles touch the features of all their bridges (96 % of these
            // queries in the wet hopper): then the query within R (the dry one, a quarter of the
            // candidates) gives the same contacts as the one with the bridges' reach - the
            // points beyond contact that the wide query adds hold no bridge (every bridge's
            // feature is matched exactly, which takes precedence below), so they add nothing.
            // Otherwise the wide query.
            bool all = true;
            for (int m = 0; bridged && m < oldCount && all; ++m) {
                if (!(wh[m * H + HA] > 0.0)) continue;
                bool found = false;
                for (const WallContactPoint& pt : buf)
                    found |= keys[m].wall == pt.wall && keys[m].feature == pt.feature && pt.material >= 0 &&
                             pt.material < nMat;
                all = found;
            }
            if (!all) {
                buf.clear();
                s.walls.queryNear(X[i], Ri, std::min(bridgeReach, s.wallRange[MAT[i]]), s.wallItems.data() + it0,
                                  nItems, buf, travel);
            }
        }
        WallKey newKeys[MW];
        double newHist[MW * H + 1];
        int nn = 0;
        [[maybe_unused]] bool used[MW] = {};  // wet: an old history is handed to one new contact only
        // wet: the old history holding a bridge whose feature is reported again stays with it (an
        // adjacent feature sorted first does not take it over); reserved before the hand-overs
        [[maybe_unused]] bool reserved[MW] = {};
        if constexpr (A::enabled && H > 0) {
            for (const WallContactPoint& pt : buf) {
                if (pt.material < 0 || pt.material >= nMat) continue;
                for (int m = 0; m < oldCount; ++m)
                    if (keys[m].wall == pt.wall && keys[m].feature == pt.feature) {
                        reserved[m] = wh[m * H + HA] > 0.0;
                        break;
                    }
            }
        }
        for (const WallContactPoint& pt : buf) {
            const double delta = Ri - pt.distance;
            if (!A::enabled && delta <= 0.0) continue;
            if (pt.material < 0 || pt.material >= nMat) {
                ++badWallMaterial;
                continue;
            }
            if (nn == MW) {
                ++wallOverflow;
                continue;
            }
            double* h = newHist + nn * H;
            if constexpr (H > 0) {
                const int m = oldWallContactFor<Law, H>(s, pt, keys, wh, oldCount, used, reserved);
                if (m < oldCount) std::copy(wh + m * H, wh + m * H + H, h);
                else std::fill(h, h + H, 0.0);
            }
            ContactGeometry g;
            const double ci = setWallKinematics(g, pt, i, Ri, delta, V[i], W[i], IM[i], II[i], MAT[i], dt);
            g.user = user;
            const PairCoeffs& c = C[MAT[i] * nMat + pt.material];
            ContactForce cf;
            double fe;
            if (!Law::evaluate(g, c, h, cf, fe)) continue;
            if constexpr (A::enabled) {
                if (wallEv && A::pending(g, h + HA)) wallEv->push_back(WallEvent{q, nn, 0.0, pt.material});
            }
            newKeys[nn++] = WallKey{pt.wall, pt.feature};
            F[i] += cf.fn * g.n + cf.ft;
            T[i] += cf.mroll - ci * g.n.cross(cf.ft);
            if (delta > 0.0) {
                ++nw;
                maxRatio = std::max(maxRatio, delta / Ri);
            }
        }
        if constexpr (A::enabled) {
            // a bridge whose wall feature is no longer reported (wall switched off, or more
            // features than slots): its liquid goes back to the particle in the serial pass
            for (int m = 0; m < oldCount; ++m)
                if (!used[m] && wh[m * H + HA] > 0.0 && wallEv) wallEv->push_back(WallEvent{q, -1, wh[m * H + HA], -1});
        }
        s.wallCount[q] = nn;
        std::copy(newKeys, newKeys + nn, keys);
        if constexpr (H > 0) std::copy(newHist, newHist + nn * H, wh);
    }
}

}  // namespace dem
