// The wet (liquid-bridge) adhesion slot in one place: parameters of all wet sub-models
// and the force of one bridge. The dry core calls, per pair with an active bridge,
//   bridge_force_on_i(params, state, R_i, R_j, gap, n, u_rel)
// and adds +f to i and -f to j (n from i to j, u_rel = v_j - v_i at the contact point,
// gap = |x_j - x_i| - R_i - R_j, negative when overlapping). Formation/rupture are the
// pure functions of liquid.hpp; the slot's interaction range is BridgeState::rupture_gap.
#pragma once

#include <limits>

#include "dem/bridge/capillary.hpp"
#include "dem/bridge/liquid.hpp"
#include "dem/bridge/viscous.hpp"
#include "dem/types.hpp"

namespace dem::bridge {

struct WetContactParams {
    CapillaryParams capillary;
    ViscousParams viscous;
    FormationParams formation;
    RuptureSplit rupture_split = RuptureSplit::AsContributed;
    LubricationParams lubrication;
};

struct WetForce {
    Vec3 on_i = Vec3::Zero();  // total bridge force on particle i [N]; j gets -on_i
    double capillary = 0.0;    // magnitude of the capillary attraction [N]
};

// R_j = infinity for a wall. Returns zero force for an inactive bridge or at/after s_c.
inline WetForce bridge_force_on_i(const WetContactParams& p, const BridgeState& b, double R_i,
                                  double R_j, double gap, const Vec3& n, const Vec3& u_rel)
{
    WetForce f;
    if (!b.active || gap >= b.rupture_gap) return f;
    const double R = effective_radius(R_i, R_j);
    f.capillary = capillary_force_within_range(p.capillary, R, gap, b.volume);
    f.on_i = f.capillary * n;  // attraction: i is pulled towards j
    if (p.viscous.viscosity > 0.0 && (p.viscous.normal || p.viscous.tangential))
        f.on_i += viscous_force_on_i(p.viscous, 0.5 * R, gap, n, u_rel);
    return f;
}

// Same force in the dry core's slot conventions (dem/contact/geometry.hpp): n from j to i,
// vn = vrel.n with vrel = v_i - v_j at the contact point (< 0 approaching), vt the tangential
// part of vrel, gap = -delta, Rj = 0 marks a wall. Returns the normal force along n
// (> 0 repulsive, so capillary attraction is negative) and the tangential force on i.
struct WetSlotForce {
    double fn = 0.0;
    Vec3 ft = Vec3::Zero();
    double capillary = 0.0;
};

// cos_theta: cos(p.capillary.contact_angle) if the caller keeps it (the contact loop does, per
// material pair); NaN: computed here.
inline WetSlotForce wet_slot_force(const WetContactParams& p, const BridgeState& b, double Ri, double Rj,
                                   double gap, double vn, const Vec3& vt,
                                   double cos_theta = std::numeric_limits<double>::quiet_NaN())
{
    WetSlotForce f;
    if (!b.active || gap >= b.rupture_gap) return f;
    const double Rjj = Rj > 0.0 ? Rj : std::numeric_limits<double>::infinity();
    const double R = effective_radius(Ri, Rjj);
    f.capillary = cos_theta == cos_theta
                      ? capillary_force_within_range(p.capillary, cos_theta, R, gap, b.volume, b.rupture_gap)
                      : capillary_force_within_range(p.capillary, R, gap, b.volume);
    f.fn = -f.capillary;
    if (p.viscous.viscosity > 0.0) {
        const double Rs = 0.5 * R;
        if (p.viscous.normal)
            f.fn -= viscous_normal_coefficient(Rs, gap, p.viscous.viscosity, p.viscous.min_gap) * vn;
        if (p.viscous.tangential)
            f.ft = -viscous_tangential_coefficient(Rs, gap, p.viscous.viscosity, p.viscous.min_gap) * vt;
    }
    return f;
}

// BridgeState as per-contact history doubles (the dry core keeps historySize doubles per pair,
// zero-initialised, which is an inactive bridge).
inline constexpr int bridge_history_size = 4;
inline void pack(const BridgeState& b, double* h)
{
    h[0] = b.active ? b.volume : 0.0;
    h[1] = b.from_i;
    h[2] = b.from_j;
    h[3] = b.rupture_gap;
}
inline BridgeState unpack(const double* h)
{
    BridgeState b;
    b.volume = h[0];
    b.from_i = h[1];
    b.from_j = h[2];
    b.rupture_gap = h[3];
    b.active = h[0] > 0.0;
    return b;
}

}  // namespace dem::bridge
