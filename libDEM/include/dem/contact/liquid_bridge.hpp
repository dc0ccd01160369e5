// The liquid-bridge adhesion slot ("liquidBridge"): capillary + viscous force of a pendular
// bridge (dem::bridge kernels, doc/liquid_bridges.md), wired into the contact loop.
//
// Division of work (the pair loop is parallel and must not write per-particle arrays):
//  * apply() (parallel): adds the force of an existing bridge (wet_slot_force) and keeps the
//    pair alive while a bridge exists, also beyond s_c, so that no liquid is dropped;
//  * pending() (parallel): tells the force loop that this contact needs the serial pass -
//    a touching pair without a bridge whose films can form one, or a bridge at gap >= s_c;
//  * the serial pass after the force pass (src/wet.cpp, in list order) forms bridges
//    (form_bridge / form_wall_bridge: volume drawn from the films) and ruptures them
//    (rupture_bridge / rupture_wall_bridge: liquid back to the films), so 1 and T threads
//    take the same decisions from the same state and liquid is conserved to round-off.
//
// History: the 5 doubles of bridge::pack (volume, from_i, from_j, rupture_gap, contact_force); all zero = no
// bridge. Range: PairCoeffs::adhesion[0] is the pair reach and adhesion[1] the wall reach [m],
// both written by System from the largest possible rupture distance (and raised when a larger
// bridge forms); the liquidBridge slot owns these two entries, its parameters are in
// SystemConfig::wet (WetConfig). The parameter tables reach the slot as ContactGeometry::user.
#pragma once

#include "dem/bridge/capillary.hpp"
#include "dem/bridge/liquid.hpp"
#include "dem/bridge/toroidal_table.hpp"
#include "dem/bridge/wet_contact.hpp"
#include "dem/contact/geometry.hpp"
#include "dem/material.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace dem {

// What the slot reads (built by System at setup from WetConfig; `liquid` refreshed before
// every force pass).
struct WetRuntime {
    int nMat = 0;
    std::vector<bridge::WetContactParams> pair;  // nMat x nMat (material pair; walls use their material)
    std::vector<double> cosTheta;                // nMat x nMat: cos of pair[].capillary.contact_angle
    std::vector<std::unique_ptr<bridge::ToroidalTable>> tables;  // one per distinct contact angle
    // nMat x nMat: the viscous coefficients of a touching bridge for the R* of the pair's first
    // bridge (set in the serial pass, src/wet.cpp; read by the parallel force pass)
    std::vector<bridge::ContactViscous> contactViscous;
    const double* liquid = nullptr;  // Particles::liquid
    double minFilmVolume = 0.0, minFilmThickness = 0.0;
    bool wallBridges = true;
    bool lubrication = false;

    const bridge::WetContactParams& at(int a, int b) const { return pair[a * nMat + b]; }
    // film_ok of bridge/liquid.cpp (the thresholds are global), inlined for the hot loop
    bool formable(double film, double R) const {
        return film > 0.0 && film >= minFilmVolume && film >= minFilmThickness * 4.0 * pi * R * R;
    }
};

struct AdhesionLiquidBridge {
    static constexpr const char* name = "liquidBridge";
    static constexpr bool enabled = true;
    static constexpr int historySize = bridge::bridge_history_size;

    DEM_INLINE static double range(const PairCoeffs& c, double, double Rj) {
        return Rj > 0.0 ? c.adhesion[0] : c.adhesion[1];
    }

    // The reaches beyond contact are this margin times the rupture distance s_c they must cover.
    static constexpr double reachMargin = 1.1;

    // The reach beyond contact a live bridge (history h, h[0] > 0) needs: its wall feature is
    // reported up to gap reachMargin x s_c, so the gap >= s_c of its rupture is seen (the force
    // loop queries a particle's walls with the largest reach of its own bridges, not the global
    // range(); beyond that, a point without a bridge adds nothing).
    DEM_INLINE static double liveReach(const double* h) { return reachMargin * h[3]; }

    DEM_INLINE static bool apply(const ContactGeometry& g, const PairCoeffs&, double* h, ContactForce& f) {
        if (!(h[0] > 0.0)) return false;  // no bridge (a touching pair is kept by the law anyway)
        const double gap = -g.delta;
        if (gap >= h[3]) return true;     // beyond s_c: force 0, the serial pass ruptures it
        const WetRuntime& W = *static_cast<const WetRuntime*>(g.user);
        const bridge::BridgeState b = bridge::unpack(h);
        const int pm = g.mi * W.nMat + g.mj;
        const bridge::WetSlotForce w = bridge::wet_slot_force(W.pair[pm], b, g.Ri, g.Rj, gap, g.vn, g.vt, W.cosTheta[pm],
                                                                &W.contactViscous[pm]);
        f.fn += w.fn;
        f.ft += w.ft;
        return true;
    }

    // Needs the serial pass: formation (touching, no bridge, both films suffice) or rupture.
    DEM_INLINE static bool pending(const ContactGeometry& g, const double* h) {
        if (h[0] > 0.0) return -g.delta >= h[3];
        if (g.delta <= 0.0) return false;
        const WetRuntime& W = *static_cast<const WetRuntime*>(g.user);
        if (!W.formable(W.liquid[g.i], g.Ri)) return false;
        if (g.j < 0) return W.wallBridges;
        return W.formable(W.liquid[g.j], g.Rj);
    }

    // Sliding friction for the tangential slot (the explicit lubrication model, liquid.hpp).
    DEM_INLINE static double friction(const ContactGeometry& g, const PairCoeffs& c, const double* h) {
        const WetRuntime& W = *static_cast<const WetRuntime*>(g.user);
        if (!W.lubrication) return c.mu;
        return bridge::sliding_friction(W.at(g.mi, g.mj).lubrication, c.mu, W.liquid[g.i],
                                        g.j >= 0 ? W.liquid[g.j] : -1.0, h[0] > 0.0);
    }
};

}  // namespace dem
