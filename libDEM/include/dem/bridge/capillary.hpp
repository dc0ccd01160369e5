// Capillary force of a pendular liquid bridge: stateless kernels.
//
// All functions are pure, SI units (m, m^3, N/m, N, rad). Forces are returned as
// a non-negative magnitude of attraction: the force on particle i is +F n, on j
// it is -F n, with n the unit vector from i to j (Newton's third law by
// construction). A "gap" is the surface-to-surface separation s (= h in the
// paper); an overlap (gap < 0) is evaluated as gap 0 (the bridge at contact).
//
// Models and sources (see libDEM/doc/liquid_bridges.md for validity ranges):
//  - Toroidal (Fisher 1926) approximation, as written in the paper's eq. (4)
//    (Zhao et al., the wetDEMFoam seed paper); bridge volume in closed form
//    (toroidal meniscus revolved about the axis minus two spherical caps,
//    VALIDATION.md section 2), phi solved from V by a bracketed solver.
//  - Willett et al. (2000), Langmuir 16, 9396: simple closed form eq. (12)-(13)
//    and the more accurate fit of their Appendix (ln F* = f1 - f2 exp(f3 ln S + f4 ln^2 S)).
//  - Rabinovich et al. (2005), Langmuir 21, 10992: eq. (19)-(20) with the
//    immersion height d_sp, Derjaguin effective radius.
//  - Rupture distance: Lian, Thornton & Adams (1993), J. Colloid Interface Sci.
//    161, 138: s_c = (1 + theta/2) V^(1/3).
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

#include "dem/types.hpp"
#include "dem/bridge/toroidal_table.hpp"

namespace dem::bridge {

// ---------------------------------------------------------------------------
// Geometry helpers
// ---------------------------------------------------------------------------

// Effective radius used by all capillary models for unequal spheres
// (Derjaguin approximation; Willett et al. 2000, Rabinovich et al. 2005):
//   R = 2 R1 R2 / (R1 + R2).
// Equal spheres give R; a wall (R2 -> infinity) gives 2 R1, so that the force at
// contact 2 pi R sigma cos(theta) becomes the sphere-plane value 4 pi R1 sigma cos(theta).
// Pass R2 = std::numeric_limits<double>::infinity() (or <= 0) for a wall.
// (Inline: the contact loop calls it per bridge and step.)
inline double effective_radius(double R1, double R2)
{
    if (!(R2 > 0.0) || R2 == std::numeric_limits<double>::infinity()) return 2.0 * R1;  // wall: limit R2 -> infinity
    return 2.0 * R1 * R2 / (R1 + R2);
}

// Reduced radius R* = R1 R2 / (R1 + R2) used by the viscous (Reynolds) forces:
// R/2 for equal spheres (the paper's eq. 5-6), R1 for a wall. Equals effective_radius()/2.
double reduced_radius(double R1, double R2);

// Rupture distance, Lian et al. (1993): s_c = (1 + theta/2) V^(1/3), theta in rad.
double rupture_distance(double volume, double theta);

// ---------------------------------------------------------------------------
// Toroidal (Fisher) bridge between two equal spheres of radius R
// ---------------------------------------------------------------------------

struct ToroidalShape {
    double rho1;  // meridional (meniscus) radius [m], the paper's rho_1
    double rho2;  // neck radius [m], the paper's rho_2
};

// Paper eq. (4): rho1 = [R(1 - cos phi) + h/2] / cos(phi + theta),
//                rho2 = R sin phi - [1 - sin(phi + theta)] rho1.
ToroidalShape toroidal_shape(double R, double gap, double phi, double theta);

// Paper eq. (4), final form: F = pi sigma rho2 (1 + rho2/rho1) (gorge method).
// Equivalent to 2 pi rho2 sigma + pi rho2^2 dp with the suction
// dp = p_gas - p_liquid = sigma (1/rho1 - 1/rho2) (see doc: sign convention).
double toroidal_force_at_phi(double R, double gap, double phi, double theta, double sigma);

// Closed-form bridge volume (VALIDATION.md section 2): with z_c = rho1 cos(phi+theta),
// r0 = rho1 + rho2, H = R(1 - cos phi):
//   V = 2 pi [ (r0^2 + rho1^2) z_c - z_c^3/3 - r0 (z_c rho1 sin(phi+theta) + rho1^2 (pi/2 - phi - theta)) ]
//       - (2 pi / 3) H^2 (3R - H)
// i.e. the volume of revolution of the circular meridian r(z) = r0 - sqrt(rho1^2 - z^2),
// |z| <= z_c, minus the two spherical caps inside the liquid.
double toroidal_volume(double R, double gap, double phi, double theta);

struct PhiSolution {
    double phi = 0.0;     // half-filling angle [rad]
    int iterations = 0;   // solver iterations used
    bool ok = false;      // false: no toroidal bridge of this volume exists at this gap
};

// Solve toroidal_volume(R, gap, phi, theta) = volume for phi. V is monotonic in phi
// on the admissible interval (rho2 > 0, phi + theta < pi/2), so a safeguarded
// Newton iteration on ln V inside a shrinking bracket always converges.
// tol: on |delta phi| and on |ln(V/V_target)|.
PhiSolution toroidal_solve_phi(double R, double gap, double volume, double theta,
                               double tol = 1e-13);

// Toroidal capillary force from the bridge volume (exact solve). 0 at or beyond
// s_c, and 0 if the toroidal shape has no solution (reported by toroidal_solve_phi).
double toroidal_force(double R, double gap, double volume, double theta, double sigma);

// ---------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------

// Willett et al. (2000), eq. (12)-(13): F = 2 pi R sigma cos(theta) / (1 + 2.1 S + 10 S^2),
// S = (s/2) / sqrt(V/R). 0 at or beyond s_c (Lian).
double willett_force(double R, double gap, double volume, double theta, double sigma);

// Willett et al. (2000), Appendix: the more accurate fit
//   F / (2 pi R sigma) = exp(f1 - f2 exp(f3 ln S + f4 ln^2 S)),
// f_k polynomials in ln(V/R^3) and theta; fitted for V/R^3 roughly 1e-5..0.1 and
// theta up to ~50 deg. 0 at or beyond s_c (Lian).
double willett_accurate_force(double R, double gap, double volume, double theta, double sigma);

// Rabinovich et al. (2005), eq. (19)-(20):
//   d_sp = (s/2) [ -1 + sqrt(1 + 2V/(pi R s^2)) ]            (immersion height, eq. 20)
//   F    = 2 pi R sigma cos(theta) / (1 + s/(2 d_sp))
//        + 2 pi R sigma sin(alpha) sin(theta + alpha)          (surface-tension term, eq. 19)
// with alpha the half-filling angle, alpha^2 ~ 2 d_sp / R (their eq. A3, small angles).
// d_sp is evaluated as (sqrt(s^2 + 2V/(pi R)) - s)/2, which is the same expression without
// the 0/0 at s = 0. with_tension_term = false drops the second term (the form Lambert et al.
// 2008 retain). 0 at or beyond s_c (Lian).
double rabinovich_force(double R, double gap, double volume, double theta, double sigma,
                        bool with_tension_term = true);

// ---------------------------------------------------------------------------
// Model selection (run time; the hot loop switches once per pass, not per pair)
// ---------------------------------------------------------------------------

enum class CapillaryModel { None, Toroidal, Willett, WillettAccurate, Rabinovich };

// Keyword <-> model. parse throws std::invalid_argument listing the valid keywords.
CapillaryModel parse_capillary_model(std::string_view keyword);
std::string_view to_string(CapillaryModel model);
std::string_view capillary_model_keywords();  // "none toroidal willett willettAccurate rabinovich"

class ToroidalTable;  // fast path, toroidal_table.hpp

struct CapillaryParams {
    CapillaryModel model = CapillaryModel::None;
    double surface_tension = 0.0;     // sigma [N/m]
    double contact_angle = 0.0;       // theta [rad]
    bool rabinovich_tension_term = true;
    const ToroidalTable* table = nullptr;  // if set (and model Toroidal), use the fast path
};

// Dispatch by model. R is the effective radius (effective_radius()).
double capillary_force(const CapillaryParams& p, double R, double gap, double volume);

// The same for a bridge the caller already knows to be alive (gap < s_c, e.g. tested
// against BridgeState::rupture_gap): skips the cube root of the rupture test. Used by the
// adhesion slot; for gap >= s_c its result is undefined (not zero).
double capillary_force_within_range(const CapillaryParams& p, double R, double gap, double volume);

// Willett et al. (2000) eq. (12)-(13) for a live bridge at gap s >= 0 (no rupture test):
//   F = 2 pi R sigma cos(theta) / (1 + 2.1 S + 10 S^2),  S = (s/2) / sqrt(V/R).
// Inline and branch-free: the contact loop evaluates it lane by lane (liquid_bridge_lanes.cpp).
inline double willett_closed_form(double R, double s, double volume, double sigma, double cos_theta)
{
    const double S = 0.5 * s / std::sqrt(volume / R);
    return 2.0 * pi * R * sigma * cos_theta / (1.0 + 2.1 * S + 10.0 * S * S);
}

// capillary_force_within_range with cos(theta) supplied by the caller (the contact loop keeps it
// per material pair instead of calling cos per bridge and step); the same expressions, so the
// same bits. Inline for the closed forms; other models go through capillary_force.
// rupture_gap: the bridge's s_c [m] if the caller keeps it (BridgeState::rupture_gap), 0: not
// known; the toroidal table then takes its gap coordinate s/s_c from it (no cube root).
inline double capillary_force_within_range(const CapillaryParams& p, double cos_theta, double R, double gap,
                                           double volume, double rupture_gap = 0.0)
{
    const double s = gap > 0.0 ? gap : 0.0;
    switch (p.model) {
        case CapillaryModel::Toroidal:
            if (p.table && rupture_gap > 0.0) return p.table->force_within_range(R, gap, volume, p.surface_tension, rupture_gap);
            return capillary_force_within_range(p, R, gap, volume);
        case CapillaryModel::Willett:
            // at contact (s = 0: S = 0, denominator exactly 1) the same bits without the square
            // root and the divisions
            if (s == 0.0) return 2.0 * pi * R * p.surface_tension * cos_theta;
            return willett_closed_form(R, s, volume, p.surface_tension, cos_theta);
        case CapillaryModel::Rabinovich: {
            // Rabinovich et al. (2005) eq. (19)-(20), as rabinovich_force
            const double dsp = 0.5 * (std::sqrt(s * s + 2.0 * volume / (pi * R)) - s);
            double F = 2.0 * pi * R * p.surface_tension * cos_theta / (1.0 + 0.5 * s / dsp);
            if (p.rabinovich_tension_term) {
                const double alpha = std::sqrt(2.0 * dsp / R);
                F += 2.0 * pi * R * p.surface_tension * std::sin(alpha) * std::sin(p.contact_angle + alpha);
            }
            return F;
        }
        default: return capillary_force_within_range(p, R, gap, volume);  // the out-of-line dispatch
    }
}

}  // namespace dem::bridge
