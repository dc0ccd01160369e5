// Pass 3 of the particle-particle loop for the common dry law, vectorised over the contacts of a
// batch. This file is compiled with -fno-trapping-math (CMakeLists.txt): with GCC's default
// -ftrapping-math a select between a product and its operand is not if-converted (the product
// could raise an exception the branch would not) and the loop stays scalar. Without trapping math
// every lane computes both sides of each select, so every division and square root gets an
// operand that cannot raise FE_DIVBYZERO or FE_INVALID (OpenFOAM traps both): see kTiny.
#include "pair_batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

// Added to the operand of a division or square root whose result a select may drop, so that the
// operand is > 0 in every lane: y + kTiny is y (the same bits) for every y >= 2^53 DBL_MIN ~ 2e-292,
// i.e. for tangential displacements and forces above ~1e-146 (m, N); below that a lane may differ
// from the slot path in the last bits. Written as a select instead (c ? y : 1), GCC splits the
// division into one per branch, and without trapping math computes x / 0 in the lanes where y = 0.
constexpr double kTiny = std::numeric_limits<double>::min();

// The slot path (Law::evaluateTouching with NormalHertz/NormalLinear, TangentialHertzMindlin,
// RollingNone, then addPairForce) written lane-wise without branches: every operation is the one
// the slot functions perform, in the same order (Eigen's 3-vector dot and squared norm sum left to
// right, (a0 b0 + a1 b1) + a2 b2; no contraction, -ffp-contract=off), so each lane gets the slot
// path's bits (see kTiny for the one exception). Branches become selects; a division or square
// root whose result a select drops gets an operand > 0, so no lane raises FE_DIVBYZERO or
// FE_INVALID (OpenFOAM traps both; tests/test_contact_lanes.cpp checks the flags).
//
// Coef gives lane m's coefficients: PerLane reads the gathered arrays, Uniform one pair's.
namespace {

struct PerLane {
    const DryLanes& L;
    double kn(int m) const { return L.kn[m]; }
    double kt(int m) const { return L.kt[m]; }
    double mu(int m) const { return L.mu[m]; }
    double cn(int m) const { return L.cn[m]; }
    double cnS(int m) const { return L.cnS[m]; }
    double ct(int m) const { return L.ct[m]; }
    double ctS(int m) const { return L.ctS[m]; }
    bool clip(int m) const { return L.clip[m] != 0.0; }
};

// every lane the same pair's coefficients
template <NormalKind K>
struct Uniform {
    LaneCoefficients<K> q;
    double kn(int) const { return q.kn; }
    double kt(int) const { return q.kt; }
    double mu(int) const { return q.mu; }
    double cn(int) const { return q.cn; }
    double cnS(int) const { return q.cnS; }
    double ct(int) const { return q.ct; }
    double ctS(int) const { return q.ctS; }
    bool clip(int) const { return q.clip; }
};

// no bridges: the dry law
struct NoBridges {
    static constexpr bool enabled = false;
};
struct WithBridges {
    static constexpr bool enabled = true;
    TouchingBridges t;
};

template <NormalKind K, class Coef, class Bridges = NoBridges>
inline void lanes(const PairBatch& b, DryLanes& L, int n, double dt, const Coef& C, const Bridges& W = Bridges{}) {
    // the bridges' inputs in locals (through the reference GCC did not vectorise the loop: the
    // lanes' stores might alias them)
    [[maybe_unused]] const double *bVol = nullptr, *bSc = nullptr, *bFc0 = nullptr;
    [[maybe_unused]] double bCn = 0.0, bCt = 0.0;
    if constexpr (Bridges::enabled) {
        bVol = W.t.B->vol;
        bSc = W.t.B->sc;
        bFc0 = W.t.B->fc0;
        bCn = W.t.cn;
        bCt = W.t.ct;
    }
    // The tangential history into the current tangent plane (detail::rotateIntoPlane), in a loop
    // of its own: its division and square root are a chain that the main loop's two others wait
    // on, and in a short loop the core overlaps the chains of several iterations (a 4-wide build,
    // AVX2, was bound by their latency in one loop).
#pragma omp simd
    for (int m = 0; m < n; ++m) {
        const double nx = b.nx[m], ny = b.ny[m], nz = b.nz[m];
        const double x0 = L.h0[m], y0 = L.h1[m], z0 = L.h2[m];
        const double l2 = (x0 * x0 + y0 * y0) + z0 * z0;
        const double sd = (x0 * nx + y0 * ny) + z0 * nz;
        double px = x0 - sd * nx, py = y0 - sd * ny, pz = z0 - sd * nz;
        const double p2 = (px * px + py * py) + pz * pz;
        const double sc = std::sqrt(l2 / (p2 + kTiny));
        px = p2 > 0.0 ? px * sc : px;
        py = p2 > 0.0 ? py * sc : py;
        pz = p2 > 0.0 ? pz * sc : pz;
        const bool keep = l2 == 0.0;
        L.h0[m] = keep ? x0 : px;
        L.h1[m] = keep ? y0 : py;
        L.h2[m] = keep ? z0 : pz;
    }
#pragma omp simd
    for (int m = 0; m < n; ++m) {
        const double nx = b.nx[m], ny = b.ny[m], nz = b.nz[m];
        const double delta = b.delta[m], a = b.a[m], ds = b.ds[m];
        const double ci = L.ri[m] - 0.5 * delta, cj = L.rj[m] - 0.5 * delta;
        // vrel = v_i - v_j - (c_i w_i + c_j w_j) x n
        const double ux = ci * L.wix[m] + cj * L.wjx[m], uy = ci * L.wiy[m] + cj * L.wjy[m],
                     uz = ci * L.wiz[m] + cj * L.wjz[m];
        const double vrx = L.vx[m] - (uy * nz - uz * ny);
        const double vry = L.vy[m] - (uz * nx - ux * nz);
        const double vrz = L.vz[m] - (ux * ny - uy * nx);
        const double vn = (vrx * nx + vry * ny) + vrz * nz;
        const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
        // normal force (NormalHertz/NormalLinear::force)
        double fe;
        if constexpr (K == NormalKind::Hertz) fe = C.kn(m) * a * delta;
        else fe = C.kn(m) * delta;
        const double cnv = C.cn(m) + C.cnS(m) * ds;
        double fn = fe - cnv * vn;
        fn = (C.clip(m) & (fn < 0.0)) ? 0.0 : fn;
        // TangentialHertzMindlin::force, from the history rotated above
        double xx = L.h0[m] + vtx * dt, xy = L.h1[m] + vty * dt, xz = L.h2[m] + vtz * dt;
        double kt;
        if constexpr (K == NormalKind::Hertz) kt = C.kt(m) * a;  // 8 G* a, with 8 G* gathered
        else kt = C.kt(m);
        const double fc = C.mu(m) * (fn > 0.0 ? fn : 0.0);
        const double sx = -kt * xx, sy = -kt * xy, sz = -kt * xz;
        const double fs2 = (sx * sx + sy * sy) + sz * sz;
        const bool slide = fs2 > fc * fc;
        const double ctv = C.ct(m) + C.ctS(m) * ds;
        double tx = sx - ctv * vtx, ty = sy - ctv * vty, tz = sz - ctv * vtz;
        const double f2 = (tx * tx + ty * ty) + tz * tz;
        const bool cap = f2 > fc * fc;
        // Sliding scales the spring force to the Coulomb limit (r = fc / |s|), else a capped
        // force is scaled (rc = fc / |t|): a lane uses one of the two, so one square root and
        // one division serve both (the slot path's values where each is used).
        const double r = fc / std::sqrt((slide ? fs2 : f2) + kTiny);
        tx = cap ? tx * r : tx;
        ty = cap ? ty * r : ty;
        tz = cap ? tz * r : tz;
        tx = slide ? sx * r : tx;
        ty = slide ? sy * r : ty;
        tz = slide ? sz * r : tz;
        xx = slide ? xx * r : xx;
        xy = slide ? xy * r : xy;
        xz = slide ? xz * r : xz;
        L.h0[m] = xx;
        L.h1[m] = xy;
        L.h2[m] = xz;
        // addPairForce: f = fn n + ft, (n x ft), torques 0 - c_i (n x ft) and 0 + c_j (n x ft)
        const double fx = fn * nx + tx, fy = fn * ny + ty, fz = fn * nz + tz;
        const double qx = ny * tz - nz * ty, qy = nz * tx - nx * tz, qz = nx * ty - ny * tx;
        const double tix = 0.0 - ci * qx, tiy = 0.0 - ci * qy, tiz = 0.0 - ci * qz;
        const double tjx = 0.0 + cj * qx, tjy = 0.0 + cj * qy, tjz = 0.0 + cj * qz;
        if constexpr (Bridges::enabled) {
            // the touching bridge (liquidBridgeLanes with the kept values: capillary force at
            // contact, h_eff = h_min coefficients; the same operations): fn n + ft, c_i (n x ft),
            // c_j (n x ft), added as the accumulation added the two lane passes' results
            const double gap = -delta;
            double bn = -bFc0[m];
            bn -= bCn * vn;  // both viscous forces on (touchingBridgesKept's callers check)
            const double ct = -bCt;
            double bx = ct * vtx, by = ct * vty, bz = ct * vtz;
            const bool bridged = bVol[m] > 0.0;
            const bool alive = bridged && gap < bSc[m];
            bn = alive ? 0.0 + bn : 0.0;
            bx = alive ? 0.0 + bx : 0.0;
            by = alive ? 0.0 + by : 0.0;
            bz = alive ? 0.0 + bz : 0.0;
            const double Bfx = bn * nx + bx, Bfy = bn * ny + by, Bfz = bn * nz + bz;
            const double bqx = ny * bz - nz * by, bqy = nz * bx - nx * bz, bqz = nx * by - ny * bx;
            L.fx[m] = bridged ? fx + Bfx : fx;
            L.fy[m] = bridged ? fy + Bfy : fy;
            L.fz[m] = bridged ? fz + Bfz : fz;
            L.tix[m] = bridged ? tix - ci * bqx : tix;
            L.tiy[m] = bridged ? tiy - ci * bqy : tiy;
            L.tiz[m] = bridged ? tiz - ci * bqz : tiz;
            L.tjx[m] = bridged ? tjx + cj * bqx : tjx;
            L.tjy[m] = bridged ? tjy + cj * bqy : tjy;
            L.tjz[m] = bridged ? tjz + cj * bqz : tjz;
        } else {
            L.fx[m] = fx;
            L.fy[m] = fy;
            L.fz[m] = fz;
            L.tix[m] = tix;
            L.tiy[m] = tiy;
            L.tiz[m] = tiz;
            L.tjx[m] = tjx;
            L.tjy[m] = tjy;
            L.tjz[m] = tjz;
        }
    }
}

}  // namespace

template <NormalKind K>
void dryContactLanes(const PairBatch& b, DryLanes& L, int n, double dt) {
    lanes<K>(b, L, n, dt, PerLane{L});
}

template <NormalKind K>
void dryContactLanesUniform(const PairBatch& b, DryLanes& L, int n, double dt, const PairCoeffs& c) {
    lanes<K>(b, L, n, dt, Uniform<K>{LaneCoefficients<K>(c)});
}

template <NormalKind K>
void dryContactLanesUniformWithBridges(const PairBatch& b, DryLanes& L, int n, double dt, const PairCoeffs& c,
                                       const TouchingBridges& t) {
    lanes<K>(b, L, n, dt, Uniform<K>{LaneCoefficients<K>(c)}, WithBridges{t});
}

template void dryContactLanes<NormalKind::Hertz>(const PairBatch&, DryLanes&, int, double);
template void dryContactLanes<NormalKind::Linear>(const PairBatch&, DryLanes&, int, double);
template void dryContactLanesUniform<NormalKind::Hertz>(const PairBatch&, DryLanes&, int, double, const PairCoeffs&);
template void dryContactLanesUniform<NormalKind::Linear>(const PairBatch&, DryLanes&, int, double, const PairCoeffs&);

template void dryContactLanesUniformWithBridges<NormalKind::Hertz>(const PairBatch&, DryLanes&, int, double,
                                                                   const PairCoeffs&, const TouchingBridges&);
template void dryContactLanesUniformWithBridges<NormalKind::Linear>(const PairBatch&, DryLanes&, int, double,
                                                                    const PairCoeffs&, const TouchingBridges&);

}  // namespace dem
