// The batches of the particle-particle loop (forces.cpp): the pairs of one batch as arrays, and
// the lanes of the vectorised pass 3 of the common dry law (dry_contact_lanes.cpp).
#pragma once

#include "dem/material.hpp"
#include "dem/types.hpp"

namespace dem {

constexpr int kBatch = 64;

struct PairBatch {
    alignas(64) double dx[kBatch], dy[kBatch], dz[kBatch], d2[kBatch], rs[kBatch], ms[kBatch], rr[kBatch];
    alignas(64) double nx[kBatch], ny[kBatch], nz[kBatch], delta[kBatch], reff[kBatch], meff[kBatch], a[kBatch],
        ds[kBatch];
    Index i[kBatch], j[kBatch], k[kBatch];
    int n = 0;
};

// Pass 3 of a vectorised law, per lane: what it reads (gathered) and what it writes.
struct DryLanes {
    alignas(64) double vx[kBatch], vy[kBatch], vz[kBatch];        // v_i - v_j
    alignas(64) double wix[kBatch], wiy[kBatch], wiz[kBatch], wjx[kBatch], wjy[kBatch], wjz[kBatch];
    alignas(64) double ri[kBatch], rj[kBatch];
    alignas(64) double h0[kBatch], h1[kBatch], h2[kBatch];        // tangential history in, then out
    alignas(64) double kn[kBatch], kt[kBatch], mu[kBatch], cn[kBatch], cnS[kBatch], ct[kBatch], ctS[kBatch], clip[kBatch];
    alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];        // force on i
    alignas(64) double tix[kBatch], tiy[kBatch], tiz[kBatch];     // torque on i
    alignas(64) double tjx[kBatch], tjy[kBatch], tjz[kBatch];     // subtracted from the torque on j
};

// The pair coefficients lane m reads: k_n is 4/3 E* (Hertz) or the linear k_n, k_t is 8 G* (Hertz,
// times a in the lane) or the linear k_t.
template <NormalKind K>
inline void setLaneCoefficients(DryLanes& L, int m, const PairCoeffs& c) {
    if constexpr (K == NormalKind::Hertz) {
        L.kn[m] = c.kHertz;
        L.kt[m] = 8.0 * c.Gstar;
    } else {
        L.kn[m] = c.kn;
        L.kt[m] = c.kt;
    }
    L.mu[m] = c.mu;
    L.cn[m] = c.cn;
    L.cnS[m] = c.cnScale;
    L.ct[m] = c.ct;
    L.ctS[m] = c.ctScale;
    L.clip[m] = c.clipNormal ? 1.0 : 0.0;
}

// Pass 3 of the dry Hertz/linear + Hertz-Mindlin law for lanes 0..n-1 (dry_contact_lanes.cpp).
template <NormalKind K>
void dryContactLanes(const PairBatch& b, DryLanes& L, int n, double dt);

}  // namespace dem
