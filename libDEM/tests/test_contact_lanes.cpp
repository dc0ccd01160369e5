// The vectorised pass 3 of the dry law (src/dry_contact_lanes.cpp) against the slot path it
// replaces (ContactLaw::evaluateTouching and the force/torque assembly of the pair loop): the
// same bits in every lane, over random contacts that cover sticking, sliding, the Coulomb cap of
// the damped force, a zero history, a history along the normal, and clipped normal forces; and
// no division-by-zero or invalid-operation flag raised (OpenFOAM traps both).
#include "../src/pair_batch.hpp"
#include "dem/contact/model_list.hpp"
#include "dem/material.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstring>
#include <random>

using namespace dem;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

PairCoeffs pairOf(NormalKind k, double mu, bool clip) {
    MaterialTable t;
    t.add({"steel", 2.7e6, 0.3, 7400});
    PairProperties p;
    p.friction = mu;
    p.restitution = 0.5;
    p.linearKn = 1e3;
    t.setDefaultPair(p);
    PairCoeffs c = t.derive(k)[0];
    c.clipNormal = clip;
    return c;
}

template <class N>
void compareLanes(NormalKind kind, unsigned seed, bool clip) {
    using Law = ContactLaw<N, TangentialHertzMindlin, RollingNone, AdhesionNone>;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const PairCoeffs c = pairOf(kind, 0.3, clip);
    const double dt = 1e-6;
    PairBatch b;
    DryLanes L;
    const int n = kBatch;
    struct Ref {
        Vec3 f, ti, tj, h;
    } ref[kBatch];
    for (int m = 0; m < n; ++m) {
        const Vec3 nrm = Vec3(u(rng), u(rng), u(rng)).normalized();
        const double Ri = 1e-3 * (1.0 + 0.5 * u(rng)), Rj = 1e-3 * (1.0 + 0.5 * u(rng));
        const double delta = 1e-5 * (1.0 + u(rng));  // up to 2e-5 m
        const double meff = 1e-5;
        const double reff = Ri * Rj / (Ri + Rj);
        const double a = std::sqrt(reff * std::max(delta, 0.0));
        const Vec3 vi(u(rng), u(rng), u(rng)), vj(u(rng), u(rng), u(rng));
        const Vec3 wi = 100.0 * Vec3(u(rng), u(rng), u(rng)), wj = 100.0 * Vec3(u(rng), u(rng), u(rng));
        // histories: random sizes (from far below to far beyond the Coulomb limit), some zero,
        // some along the normal (their projection is zero)
        Vec3 h = std::pow(10.0, -9.0 + 5.0 * (0.5 + 0.5 * u(rng))) * Vec3(u(rng), u(rng), u(rng));
        if (m % 7 == 0) h.setZero();
        if (m % 11 == 3) h = 1e-6 * nrm;
        if (m % 5 == 1) h = 1e-3 * h;  // small: sticking
        b.nx[m] = nrm.x();
        b.ny[m] = nrm.y();
        b.nz[m] = nrm.z();
        b.delta[m] = delta;
        b.a[m] = a;
        b.ds[m] = N::dampingScaleOf(meff, a);
        L.vx[m] = vi.x() - vj.x();
        L.vy[m] = vi.y() - vj.y();
        L.vz[m] = vi.z() - vj.z();
        L.wix[m] = wi.x();
        L.wiy[m] = wi.y();
        L.wiz[m] = wi.z();
        L.wjx[m] = wj.x();
        L.wjy[m] = wj.y();
        L.wjz[m] = wj.z();
        L.ri[m] = Ri;
        L.rj[m] = Rj;
        L.h0[m] = h.x();
        L.h1[m] = h.y();
        L.h2[m] = h.z();
        if (kind == NormalKind::Hertz) setLaneCoefficients<NormalKind::Hertz>(L, m, c);
        else setLaneCoefficients<NormalKind::Linear>(L, m, c);

        // the slot path, as the pair loop of forces.cpp runs it
        ContactGeometry g;
        g.n = nrm;
        g.delta = delta;
        g.Reff = reff;
        g.meff = meff;
        g.a = a;
        g.dampScale = b.ds[m];
        const double ci = Ri - 0.5 * delta, cj = Rj - 0.5 * delta;
        g.vrel = vi - vj - (ci * wi + cj * wj).cross(g.n);
        g.vn = g.vrel.dot(g.n);
        g.vt = g.vrel - g.vn * g.n;
        g.wrel = wi - wj;
        g.Ri = Ri;
        g.Rj = Rj;
        g.dt = dt;
        double hist[3] = {h.x(), h.y(), h.z()};
        ContactForce cf;
        double fe;
        Law::evaluateTouching(g, c, hist, cf, fe);
        const Vec3 nxt = g.n.cross(cf.ft);
        ref[m].f = cf.fn * g.n + cf.ft;
        ref[m].ti = cf.mroll - ci * nxt;
        ref[m].tj = cf.mroll + cj * nxt;
        ref[m].h = Vec3(hist[0], hist[1], hist[2]);
    }
    // both variants: coefficients gathered per lane, and one pair's for the whole batch
    static DryLanes U;
    U = L;
    std::feclearexcept(FE_ALL_EXCEPT);
    if (kind == NormalKind::Hertz) dryContactLanes<NormalKind::Hertz>(b, L, n, dt);
    else dryContactLanes<NormalKind::Linear>(b, L, n, dt);
    if (kind == NormalKind::Hertz) dryContactLanesUniform<NormalKind::Hertz>(b, U, n, dt, c);
    else dryContactLanesUniform<NormalKind::Linear>(b, U, n, dt, c);
    EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO)) << "a lane divided by zero";
    EXPECT_FALSE(std::fetestexcept(FE_INVALID)) << "a lane raised an invalid operation";
    for (const DryLanes* V : {&L, &U})
        for (int m = 0; m < n; ++m) {
            const double lanes[12] = {V->fx[m], V->fy[m], V->fz[m], V->tix[m], V->tiy[m], V->tiz[m],
                                      V->tjx[m], V->tjy[m], V->tjz[m], V->h0[m], V->h1[m], V->h2[m]};
            const double slot[12] = {ref[m].f.x(), ref[m].f.y(), ref[m].f.z(), ref[m].ti.x(), ref[m].ti.y(), ref[m].ti.z(),
                                     ref[m].tj.x(), ref[m].tj.y(), ref[m].tj.z(), ref[m].h.x(), ref[m].h.y(), ref[m].h.z()};
            for (int q = 0; q < 12; ++q)
                EXPECT_TRUE(sameBits(lanes[q], slot[q]))
                    << (V == &L ? "per-lane" : "uniform") << " lane " << m << " value " << q << ": " << lanes[q] << " vs " << slot[q];
            // the overlap ratio, as the slot path's pair loop computes it
        }
    int sliding = 0;
    for (int m = 0; m < n; ++m) {
        // sliding lanes have |f_t| = mu f_n exactly at the spring: count them to show the branch is covered
        const Vec3 f(L.fx[m], L.fy[m], L.fz[m]);
        const double fn = f.dot(Vec3(b.nx[m], b.ny[m], b.nz[m]));
        sliding += (f - fn * Vec3(b.nx[m], b.ny[m], b.nz[m])).norm() > 0.999 * c.mu * std::max(fn, 0.0);
    }
    EXPECT_GT(sliding, 5);
    EXPECT_LT(sliding, n - 5);
}

}  // namespace

TEST(ContactLanes, HertzMindlinLanesEqualTheSlotPathBitwise) {
    for (unsigned seed = 1; seed <= 20; ++seed) compareLanes<NormalHertz>(NormalKind::Hertz, seed, false);
}

TEST(ContactLanes, ClippedNormalForceLanesEqualTheSlotPathBitwise) {
    for (unsigned seed = 21; seed <= 40; ++seed) compareLanes<NormalHertz>(NormalKind::Hertz, seed, true);
}

TEST(ContactLanes, LinearLanesEqualTheSlotPathBitwise) {
    for (unsigned seed = 41; seed <= 60; ++seed) compareLanes<NormalLinear>(NormalKind::Linear, seed, false);
}

// largerOverlapRatio skips the division where it could not raise the maximum: bitwise the
// max(M, delta / rmin) it replaces, also at the ties where delta / rmin rounds to M.
TEST(ContactLanes, LargerOverlapRatioIsTheMaximumOfTheDivisions) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    long ties = 0;
    for (int t = 0; t < 200000; ++t) {
        const double rmin = 1e-4 + 1e-2 * u(rng);
        const double M = t % 7 == 0 ? 0.0 : 0.2 * u(rng);
        double delta = t % 3 == 0 ? 0.25 * rmin * u(rng) : M * rmin;  // a third near the tie
        for (int s = t % 5; s > 0; --s) delta = std::nextafter(delta, t % 2 ? 1.0 : 0.0);
        const double expected = std::max(M, delta / rmin);
        ties += delta / rmin == M;
        EXPECT_TRUE(sameBits(largerOverlapRatio(M, delta, rmin), expected)) << M << " " << delta << " " << rmin;
    }
    EXPECT_GT(ties, 1000);  // the ties were reached
}
