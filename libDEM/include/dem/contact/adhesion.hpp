// Adhesion slot of the contact law (liquid bridges and other cohesion).
//
// This is the hook for models that act beyond contact. An adhesion slot is a
// struct with:
//
//   static constexpr const char* name;      // keyword used in ContactModel::adhesion
//   static constexpr bool enabled;          // false only for AdhesionNone
//   static constexpr int historySize;       // doubles of per-contact history (0 allowed)
//   // Largest surface gap [m] at which this pair may still interact (e.g. the
//   // rupture distance of the largest possible bridge). The neighbour search
//   // adds it to the cut-off of the pair, and wall queries use it as `range`.
//   static double range(const PairCoeffs& c, double Ri, double Rj);  // Rj = 0: wall
//   // With per-contact state (the liquid bridge): the reach beyond contact one live contact with
//   // history h needs; a particle's wall query takes the largest of its own wall contacts.
//   static double liveReach(const double* h);
//   // Evaluate for a pair that is touching (g.delta > 0, called after the
//   // normal/tangential/rolling slots; f already holds their forces) or within
//   // range (g.delta <= 0, g.a = 0, f zero). Add the slot's normal force to f.fn
//   // (> 0 repulsive, < 0 attractive) and its tangential force to f.ft; h is the
//   // slot's history (zero-initialised when the pair first appears). Return true
//   // while the interaction is alive (bridge exists): its history is kept even
//   // when the surfaces have separated; when false and not touching, the
//   // history of all slots is reset to zero.
//   static bool apply(const ContactGeometry& g, const PairCoeffs& c, double* h, ContactForce& f);
//
// Per-pair parameters come from PairProperties::adhesion[8] (copied to
// PairCoeffs::adhesion). A new slot is added to the run-time choice by listing
// it in AdhesionModels (contact/model_list.hpp); nothing else changes.
#pragma once

#include "dem/contact/geometry.hpp"
#include "dem/material.hpp"

namespace dem {

struct AdhesionNone {
    static constexpr const char* name = "none";
    static constexpr bool enabled = false;
    static constexpr int historySize = 0;
    DEM_INLINE static double range(const PairCoeffs&, double, double) { return 0.0; }
    DEM_INLINE static bool apply(const ContactGeometry&, const PairCoeffs&, double*, ContactForce&) { return false; }
};

}  // namespace dem
