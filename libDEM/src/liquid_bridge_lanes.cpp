// The force of the liquid bridges of one batch of the particle-particle loop (forces.cpp), lane by
// lane: capillary force (the bridge's cached force at contact, the Willett et al. 2000 closed form
// eq. (12)-(13) beyond it, other models through capillary_force_within_range) and the viscous
// forces of the paper's eqs. (5)-(6) (bridge/viscous.hpp), zero at or beyond the rupture distance
// s_c. Every operation is the one of AdhesionLiquidBridge::apply -> wet_slot_force and of the
// pair loop's force assembly, in the same order (no contraction, -ffp-contract=off), so each
// bridge gets the bits of the one-pair path; branches become selects. Compiled with
// -fno-trapping-math (CMakeLists.txt) so that GCC if-converts them: both sides of a select are
// computed in every lane, so every division and square root must have a valid operand in every
// lane - a bridge's volume is > 0, radii are > 0, h_eff >= h_min > 0 whenever a viscous term is
// on (WetConfig check); the logarithm (bridge::lubrication_log, the slot path's too) in a
// separate vectorised loop, 0 where it is not used.
#include "dem/bridge/wet_contact.hpp"
#include "pair_batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

namespace {
// bridge::effective_radius of two spheres, as the lanes compute it
inline double laneEffectiveRadius(double ri, double rj) { return 2.0 * ri * rj / (ri + rj); }
}  // namespace

bool touchingBridgesKept(const PairBatch& b, const DryLanes& L, const BridgeLanes& B, int n, double hMin,
                         const bridge::ContactViscous& cv) {
    const double cvR = cv.Rstar;
    int off = 0;
#pragma omp simd reduction(+ : off)
    for (int m = 0; m < n; ++m) {
        const double R = laneEffectiveRadius(L.ri[m], L.rj[m]);
        const double gap = -b.delta[m];
        const bool kept = gap <= 0.0 && B.fc0[m] > 0.0 && gap <= hMin && 0.5 * R == cvR;  // notCached, notKnown
        off += !(b.delta[m] > 0.0) || (B.vol[m] > 0.0 && !kept);
    }
    return off == 0;
}

void liquidBridgeLanes(const PairBatch& b, const DryLanes& L, BridgeLanes& B, int n, const bridge::WetContactParams& p,
                       double cosTheta, const bridge::ContactViscous& cv) {
    const bool willett = p.capillary.model == bridge::CapillaryModel::Willett;
    const double sigma = p.capillary.surface_tension;
    const bridge::ViscousParams& vp = p.viscous;
    const double hMin = vp.min_gap;
    const double cvR = cv.Rstar, cvN = cv.cn, cvT = cv.ct;  // (locals: B's stores cannot alias them)
    // effective radius (bridge::effective_radius of two spheres); whether every lane with a bridge
    // takes the values kept for contact - its capillary force at contact, the viscous coefficients
    // of h_eff = h_min - as the lanes of a batch of touching equal spheres all do: then the closed
    // form and the logarithm are not computed (the lanes computed them and selected the kept
    // values: the same bits). A lane without a bridge: its force is dropped.
    int notCached = 0, notKnown = 0;
#pragma omp simd reduction(+ : notCached, notKnown)
    for (int m = 0; m < n; ++m) {
        const double ri = L.ri[m], rj = L.rj[m];
        const double R = laneEffectiveRadius(ri, rj);
        B.R[m] = R;
        const double gap = -b.delta[m];
        const bool bridged = B.vol[m] > 0.0;
        notCached += bridged && !(gap <= 0.0 && B.fc0[m] > 0.0);
        notKnown += bridged && !(gap <= hMin && 0.5 * R == cvR);
    }
    if (notCached == 0) {
        for (int m = 0; m < n; ++m) B.cap[m] = B.fc0[m];
    } else {
        // the capillary force
#pragma omp simd
        for (int m = 0; m < n; ++m) {
            const double gap = -b.delta[m];
            const double s = gap > 0.0 ? gap : 0.0;
            // Willett at s = 0 gives 2 pi R sigma cos(theta) / 1, the bits of the model's s = 0
            // branch; a lane without a bridge (volume 0) divides by sqrt(DBL_MIN) instead of 0
            // (result dropped), every volume >= DBL_MIN is kept as it is
            const double vol = std::max(B.vol[m], std::numeric_limits<double>::min());
            const double fw = bridge::willett_closed_form(B.R[m], s, vol, sigma, cosTheta);
            B.cap[m] = gap <= 0.0 && B.fc0[m] > 0.0 ? B.fc0[m] : fw;
        }
    }
    if (!willett && notCached > 0) {
        for (int m = 0; m < n; ++m) {
            const double gap = -b.delta[m];
            if (!(B.vol[m] > 0.0) || gap >= B.sc[m] || (gap <= 0.0 && B.fc0[m] > 0.0)) continue;
            B.cap[m] = bridge::capillary_force_within_range(p.capillary, cosTheta, B.R[m], gap, B.vol[m], B.sc[m]);
        }
    }
    const bool allKnown = notKnown == 0;
    const bool viscous = vp.viscosity > 0.0;
    const bool vNormal = viscous && vp.normal, vTangential = viscous && vp.tangential;
    const double eta = vp.viscosity;
    // ln(R*/h_eff) where the tangential coefficient is not the touching bridge's kept one (a lane
    // whose logarithm is not used gets 0: no NaN reaches the max of the bracket)
    if (vTangential && !allKnown) {
#pragma omp simd
        for (int m = 0; m < n; ++m) {
            const double gap = -b.delta[m];
            const double Rs = 0.5 * B.R[m];
            const bool skip = !(B.vol[m] > 0.0) || gap >= B.sc[m] || (gap <= hMin && Rs == cvR);
            B.lg[m] = skip ? 0.0 : bridge::lubrication_log(Rs / std::max(gap, hMin));
        }
    }
    // (all known: every lane's logarithm is unused, its coefficient the kept one)
#pragma omp simd
    for (int m = 0; m < n; ++m) {
        const double nx = b.nx[m], ny = b.ny[m], nz = b.nz[m];
        const double delta = b.delta[m];
        const double gap = -delta;
        const double ci = L.ri[m] - 0.5 * delta, cj = L.rj[m] - 0.5 * delta;
        // vrel = v_i - v_j - (c_i w_i + c_j w_j) x n (setPairKinematics), vn, vt
        const double ux = ci * L.wix[m] + cj * L.wjx[m], uy = ci * L.wiy[m] + cj * L.wjy[m],
                     uz = ci * L.wiz[m] + cj * L.wjz[m];
        const double vrx = L.vx[m] - (uy * nz - uz * ny);
        const double vry = L.vy[m] - (uz * nx - ux * nz);
        const double vrz = L.vz[m] - (ux * ny - uy * nx);
        const double vn = (vrx * nx + vry * ny) + vrz * nz;
        const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
        // wet_slot_force
        const double Rs = 0.5 * B.R[m];
        const bool known = allKnown || (gap <= hMin && Rs == cvR);  // h_eff = h_min: the kept coefficients
        double fn = -B.cap[m];
        if (vNormal) fn -= (known ? cvN : bridge::viscous_normal_coefficient(Rs, gap, eta, hMin)) * vn;
        double tx = 0.0, ty = 0.0, tz = 0.0;
        if (vTangential) {
            const double ct = -(known ? cvT : bridge::viscous_tangential_coefficient_of_log(Rs, B.lg[m], eta));
            tx = ct * vtx;
            ty = ct * vty;
            tz = ct * vtz;
        }
        // apply(): added to a zero ContactForce while alive; at or beyond s_c, or without a bridge,
        // no force
        const bool alive = B.vol[m] > 0.0 && gap < B.sc[m];
        fn = alive ? 0.0 + fn : 0.0;
        tx = alive ? 0.0 + tx : 0.0;
        ty = alive ? 0.0 + ty : 0.0;
        tz = alive ? 0.0 + tz : 0.0;
        // the assembly: fn n + ft, and c_i (n x ft), c_j (n x ft)
        B.fx[m] = fn * nx + tx;
        B.fy[m] = fn * ny + ty;
        B.fz[m] = fn * nz + tz;
        const double qx = ny * tz - nz * ty, qy = nz * tx - nx * tz, qz = nx * ty - ny * tx;
        B.qix[m] = ci * qx;
        B.qiy[m] = ci * qy;
        B.qiz[m] = ci * qz;
        B.qjx[m] = cj * qx;
        B.qjy[m] = cj * qy;
        B.qjz[m] = cj * qz;
    }
}

}  // namespace dem
