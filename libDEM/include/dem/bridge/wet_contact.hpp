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

// The viscous coefficients of eqs. (5)-(6) at gaps up to h_min (h_eff = h_min: a touching
// bridge) for one reduced radius R*, kept by the caller (the contact loop keeps one per material
// pair, src/wet.cpp); R* < 0: none.
struct ContactViscous {
    double Rstar = -1.0;
    double cn = 0.0;  // viscous_normal_coefficient(R*, 0, eta, h_min)
    double ct = 0.0;  // viscous_tangential_coefficient(R*, 0, eta, h_min)
};
inline ContactViscous contact_viscous(const ViscousParams& p, double Rstar)
{
    return {Rstar, viscous_normal_coefficient(Rstar, 0.0, p.viscosity, p.min_gap),
            viscous_tangential_coefficient(Rstar, 0.0, p.viscosity, p.min_gap)};
}

// cos_theta: cos(p.capillary.contact_angle) if the caller keeps it (the contact loop does, per
// material pair); NaN: computed here. cv: the coefficients at gap <= h_min for one R*, used
// when the pair's R* is that one (the same expressions, so the same bits); nullptr: computed.
inline WetSlotForce wet_slot_force(const WetContactParams& p, const BridgeState& b, double Ri, double Rj,
                                   double gap, double vn, const Vec3& vt,
                                   double cos_theta = std::numeric_limits<double>::quiet_NaN(),
                                   const ContactViscous* cv = nullptr)
{
    WetSlotForce f;
    if (!b.active || gap >= b.rupture_gap) return f;
    const double Rjj = Rj > 0.0 ? Rj : std::numeric_limits<double>::infinity();
    const double R = effective_radius(Ri, Rjj);
    // at contact the bridge's cached force (bridge_contact_force at formation: the same bits)
    f.capillary = gap <= 0.0 && b.contact_force > 0.0 ? b.contact_force
                  : cos_theta == cos_theta
                      ? capillary_force_within_range(p.capillary, cos_theta, R, gap, b.volume, b.rupture_gap)
                      : capillary_force_within_range(p.capillary, R, gap, b.volume);
    f.fn = -f.capillary;
    if (p.viscous.viscosity > 0.0) {
        const double Rs = 0.5 * R;
        const bool known = cv && gap <= p.viscous.min_gap && Rs == cv->Rstar;  // h_eff = h_min
        if (p.viscous.normal)
            f.fn -= (known ? cv->cn : viscous_normal_coefficient(Rs, gap, p.viscous.viscosity, p.viscous.min_gap)) * vn;
        if (p.viscous.tangential)
            f.ft = -(known ? cv->ct : viscous_tangential_coefficient(Rs, gap, p.viscous.viscosity, p.viscous.min_gap)) * vt;
    }
    return f;
}

// The capillary force of bridge b at contact (gap 0; every model evaluates an overlap as gap 0),
// by the expression wet_slot_force uses, so the cached value has its bits. Rj <= 0: a wall.
inline double bridge_contact_force(const WetContactParams& p, const BridgeState& b, double Ri, double Rj,
                                   double cos_theta)
{
    if (!b.active) return 0.0;
    const double R = effective_radius(Ri, Rj > 0.0 ? Rj : std::numeric_limits<double>::infinity());
    return capillary_force_within_range(p.capillary, cos_theta, R, 0.0, b.volume, b.rupture_gap);
}

// BridgeState as per-contact history doubles (the dry core keeps historySize doubles per pair,
// zero-initialised, which is an inactive bridge).
inline constexpr int bridge_history_size = 5;
inline void pack(const BridgeState& b, double* h)
{
    h[0] = b.active ? b.volume : 0.0;
    h[1] = b.from_i;
    h[2] = b.from_j;
    h[3] = b.rupture_gap;
    h[4] = b.contact_force;
}
inline BridgeState unpack(const double* h)
{
    BridgeState b;
    b.volume = h[0];
    b.from_i = h[1];
    b.from_j = h[2];
    b.rupture_gap = h[3];
    b.contact_force = h[4];
    b.active = h[0] > 0.0;
    return b;
}

}  // namespace dem::bridge
