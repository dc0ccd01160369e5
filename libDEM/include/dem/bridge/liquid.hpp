// Liquid bookkeeping for pendular bridges: water content, films, bridge formation and
// rupture, and the film-lubrication friction switch. All functions are pure: they take
// the two films and a bridge state and return the new ones, so that liquid is moved,
// never created or lost (total = films + bridges is an invariant checked in the tests).
//
// Definitions (SI; libDEM/doc/liquid_bridges.md explains the choices and sources):
//  - water content, two accepted bases, both dimensionless fractions (0.1 = 10 %):
//      volumePerSolidVolume  w_v = V_liquid / V_solid
//      massPerSolidMass      w_m = m_liquid / m_solid = w_v rho_liquid / rho_solid
//  - pore saturation of a packing of porosity eps: S = w_v (1 - eps) / eps.
//    The pendular regime (liquid only as two-particle bridges) ends near S ~ 0.25-0.3
//    (Newitt & Conway-Jones 1958; Mitarai & Nori 2006, Adv. Phys. 55, 1, Sect. 2).
//  - film volume of particle i from w_v: V_film = w_v * (4/3) pi R_i^3.
//  - film thickness (thin-film estimate): delta = V_film / (4 pi R^2).
#pragma once

#include <limits>
#include <string_view>

namespace dem::bridge {

// ---------------------------------------------------------------------------
// Water content
// ---------------------------------------------------------------------------

enum class WaterContentBasis { VolumePerSolidVolume, MassPerSolidMass };

struct WaterContent {
    double value = 0.0;  // fraction (0.1 = 10 %), on the basis below
    WaterContentBasis basis = WaterContentBasis::VolumePerSolidVolume;
};

// "volumePerSolidVolume" | "massPerSolidMass"; throws std::invalid_argument naming both.
WaterContentBasis parse_water_content_basis(std::string_view keyword);
std::string_view to_string(WaterContentBasis basis);

// V_liquid / V_solid for w on either basis.
double liquid_solid_volume_ratio(const WaterContent& w, double rho_solid, double rho_liquid);
// m_liquid / m_solid for w on either basis.
double liquid_solid_mass_ratio(const WaterContent& w, double rho_solid, double rho_liquid);

// S = w_v (1 - eps) / eps.
double pore_saturation(double volume_ratio, double porosity);

struct PendularLimit {
    double porosity = 0.4;        // packing porosity used to turn w into a saturation
    double max_saturation = 0.3;  // upper end of the pendular regime (see header comment)
};

// Throws std::invalid_argument with the computed saturation and the reason if w is
// negative, not finite, or beyond the pendular regime; returns w_v otherwise.
double check_pendular(const WaterContent& w, double rho_solid, double rho_liquid,
                      const PendularLimit& limit = {});

// Film volume [m^3] of a sphere of radius R at liquid/solid volume ratio w_v.
double film_volume(double radius, double volume_ratio);
// Film thickness estimate [m]: V_film / (4 pi R^2).
double film_thickness(double radius, double film_volume);

// ---------------------------------------------------------------------------
// Bridge state and life cycle
// ---------------------------------------------------------------------------

// Per-contact history of the adhesion slot. Plain data, packable into a flat buffer.
struct BridgeState {
    double volume = 0.0;      // liquid in the bridge [m^3] (= from_i + from_j)
    double from_i = 0.0;      // liquid drawn from particle i's film at formation [m^3]
    double from_j = 0.0;      // ... from particle j's film (0 for a wall)
    double rupture_gap = 0.0; // s_c = (1 + theta/2) V^(1/3) (Lian 1993), cached at formation [m]
    // capillary force of the bridge at contact (gap <= 0, where every model evaluates gap 0) [N],
    // cached at formation by the contact loop's serial pass (src/wet.cpp); 0: not cached, computed
    double contact_force = 0.0;
    bool active = false;
};

enum class FilmTransfer {
    // Shi & McCarthy (2008)-type geometric split: particle i gives the part of its film
    // that lies in the spherical cap seen from its centre inside the cone tangent to the
    // partner, f_i = (1 - cos a_i)/2 with sin a_i = R_j/(R_i + R_j)
    // (equal spheres: f = 0.067; a wall, R_j -> infinity: f = 1/2).
    CapFraction,
    // A fixed fraction of each film (parameter `fraction`).
    ConstantFraction,
};

struct FormationParams {
    FilmTransfer transfer = FilmTransfer::CapFraction;
    double fraction = 0.05;            // ConstantFraction only, in (0, 1]
    double min_film_volume = 0.0;      // [m^3] each film must hold at least this (lubrication model)
    double min_film_thickness = 0.0;   // [m] each film thickness must be at least this
    double max_bridge_volume = std::numeric_limits<double>::infinity();  // optional cap [m^3]
    double contact_angle = 0.0;        // theta [rad], for the cached rupture distance
};

enum class RuptureSplit {
    Equal,          // half to each particle (the symmetric split for equal spheres)
    AsContributed,  // each particle gets back what it gave (from_i, from_j)
};

struct LiquidTransfer {
    double film_i;
    double film_j;
    BridgeState bridge;
};

// Fraction of particle i's film drawn into a new bridge with partner j (R_j = inf: wall).
double film_fraction(const FormationParams& p, double R_i, double R_j);

// True if both films are above the thresholds (j ignored for a wall: R_j = inf).
bool can_form(const FormationParams& p, double R_i, double R_j, double film_i, double film_j);

// Particle-particle formation at contact. If a bridge is already active or the films are
// below the thresholds, returns the inputs unchanged.
LiquidTransfer form_bridge(const FormationParams& p, double R_i, double R_j, double film_i,
                           double film_j, const BridgeState& b);
// Particle-wall formation: the wall holds no film; the bridge draws from particle i only.
LiquidTransfer form_wall_bridge(const FormationParams& p, double R_i, double film_i,
                                const BridgeState& b);

// Rupture: the bridge liquid returns to the films and the state is reset.
LiquidTransfer rupture_bridge(RuptureSplit split, double film_i, double film_j, const BridgeState& b);
// Particle-wall rupture: everything returns to particle i.
LiquidTransfer rupture_wall_bridge(double film_i, const BridgeState& b);

// Rupture test used by the contact loop: gap >= s_c (all capillary models give 0 there).
inline bool should_rupture(const BridgeState& b, double gap) { return b.active && gap >= b.rupture_gap; }

// ---------------------------------------------------------------------------
// Film lubrication (paper Section 3.2): wet sliding friction
// ---------------------------------------------------------------------------

enum class LubricationModel {
    None,          // friction coefficient always the dry one
    WetFriction,   // mu_wet while both surfaces carry film and (by default) no bridge exists
};

struct LubricationParams {
    LubricationModel model = LubricationModel::None;
    double mu_wet = 0.0;            // sliding friction of film-covered surfaces
    double min_film_volume = 0.0;   // a film counts as present above this volume [m^3]
    bool with_bridge = false;       // also use mu_wet when a bridge is active
};

LubricationModel parse_lubrication_model(std::string_view keyword);  // "none" | "wetFriction"

// Sliding friction coefficient for a contact. film_j < 0 means "wall" (only film_i counts).
double sliding_friction(const LubricationParams& p, double mu_dry, double film_i, double film_j,
                        bool bridge_active);

}  // namespace dem::bridge
