// The batches of the particle-particle loop (forces.cpp): the pairs of one batch as arrays, and
// the lanes of the vectorised pass 3 of the common dry law (dry_contact_lanes.cpp).
#pragma once

#include "dem/material.hpp"
#include "dem/types.hpp"

#include <algorithm>

namespace dem {

constexpr int kBatch = 64;

struct PairBatch {
    alignas(64) double dx[kBatch], dy[kBatch], dz[kBatch], d2[kBatch], rs[kBatch], ms[kBatch], rr[kBatch];
    alignas(64) double nx[kBatch], ny[kBatch], nz[kBatch], delta[kBatch], reff[kBatch], meff[kBatch], a[kBatch],
        ds[kBatch];
    Index i[kBatch], j[kBatch], k[kBatch];
    int n = 0;
};

// The largest overlap ratio delta / min(R_i, R_j) so far with one more contact's: the division
// only where the ratio may exceed it. delta <= M rmin (1 - 2^-50), with the products rounded,
// implies delta / rmin < M exactly, so the skipped division could not have raised the maximum:
// the same value as max(M, delta / rmin) for every contact, at a multiplication for most.
inline double largerOverlapRatio(double M, double delta, double rmin) {
    return delta > M * rmin * (1.0 - 0x1p-50) ? std::max(M, delta / rmin) : M;
}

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

// The liquid bridges of a batch's lanes (adhesion history: volume > 0, else no bridge), touching
// or beyond contact: liquidBridgeLanes (liquid_bridge_lanes.cpp) gives each its bridge's force
// and torque arms.
struct BridgeLanes {
    alignas(64) double vol[kBatch], sc[kBatch], fc0[kBatch];  // history: volume, s_c, capillary force at contact
    alignas(64) double R[kBatch], cap[kBatch], lg[kBatch];    // effective radius, capillary force, ln(R*/h_eff)
    // out: the bridge's force on i (fn n + ft) and c_i (n x ft), c_j (n x ft); 0 without a bridge
    alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];
    alignas(64) double qix[kBatch], qiy[kBatch], qiz[kBatch], qjx[kBatch], qjy[kBatch], qjz[kBatch];
};

// The pair coefficients a lane reads: k_n is 4/3 E* (Hertz) or the linear k_n, k_t is 8 G* (Hertz,
// times a in the lane) or the linear k_t.
template <NormalKind K>
struct LaneCoefficients {
    double kn, kt, mu, cn, cnS, ct, ctS;
    bool clip;
    explicit LaneCoefficients(const PairCoeffs& c)
        : kn(K == NormalKind::Hertz ? c.kHertz : c.kn), kt(K == NormalKind::Hertz ? 8.0 * c.Gstar : c.kt), mu(c.mu),
          cn(c.cn), cnS(c.cnScale), ct(c.ct), ctS(c.ctScale), clip(c.clipNormal) {}
};

// Lane m's coefficients, gathered (a batch with more than one pair of materials).
template <NormalKind K>
inline void setLaneCoefficients(DryLanes& L, int m, const PairCoeffs& c) {
    const LaneCoefficients<K> q(c);
    L.kn[m] = q.kn;
    L.kt[m] = q.kt;
    L.mu[m] = q.mu;
    L.cn[m] = q.cn;
    L.cnS[m] = q.cnS;
    L.ct[m] = q.ct;
    L.ctS[m] = q.ctS;
    L.clip[m] = q.clip ? 1.0 : 0.0;
}

// Pass 3 of the dry Hertz/linear + Hertz-Mindlin law for lanes 0..n-1 (dry_contact_lanes.cpp),
// with the coefficients of each lane set by setLaneCoefficients.
template <NormalKind K>
void dryContactLanes(const PairBatch& b, DryLanes& L, int n, double dt);

// The same for a batch whose lanes all have one pair of materials (the common single-material
// scene): the coefficients are c's, not gathered per lane; the same bits as dryContactLanes.
template <NormalKind K>
void dryContactLanesUniform(const PairBatch& b, DryLanes& L, int n, double dt, const PairCoeffs& c);

// The liquid bridges of a batch of touching pairs that all take the values kept for contact (the
// capillary force at contact, the viscous coefficients of h_eff = h_min; touchingBridgesKept),
// with both viscous forces on (the paper's model; GCC does not vectorise a select on a switch):
// dryContactLanesUniformWithBridges adds each lane's bridge force to its dry force in the same
// loop, with liquidBridgeLanes' expressions (the same bits), instead of a second lane pass.
struct TouchingBridges {
    const BridgeLanes* B = nullptr;  // vol, sc, fc0 per lane
    double cn = 0.0, ct = 0.0;       // the kept viscous coefficients (bridge::ContactViscous)
};

// dryContactLanesUniform, then lane m's force and torques with its bridge's (volume > 0): the
// accumulation adds L's force alone
template <NormalKind K>
void dryContactLanesUniformWithBridges(const PairBatch& b, DryLanes& L, int n, double dt, const PairCoeffs& c,
                                       const TouchingBridges& t);

namespace bridge {
struct WetContactParams;
struct ContactViscous;
}  // namespace bridge

// Whether every lane of the batch touches (delta > 0) and every lane with a bridge takes the values
// kept for contact: its capillary force at contact (> 0) and, gap <= h_min, the viscous coefficients
// kept for its R* (liquidBridgeLanes' tests, liquid_bridge_lanes.cpp).
bool touchingBridgesKept(const PairBatch& b, const DryLanes& L, const BridgeLanes& B, int n, double hMin,
                         const bridge::ContactViscous& cv);

// The force of the bridges in lanes 0..n-1 of batch b (pass 2 done, the dry lanes' velocities and
// radii gathered), every lane of one pair of materials: wet_slot_force's expressions lane by lane
// (liquid_bridge_lanes.cpp), the same bits.
void liquidBridgeLanes(const PairBatch& b, const DryLanes& L, BridgeLanes& B, int n, const bridge::WetContactParams& p,
                       double cosTheta, const bridge::ContactViscous& cv);

}  // namespace dem
