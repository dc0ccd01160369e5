// Capillary force kernels; formulas and sources are in capillary.hpp and
// libDEM/doc/liquid_bridges.md.
#include "dem/bridge/capillary.hpp"
#include "dem/bridge/toroidal_table.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/types.hpp"

namespace dem::bridge {


double reduced_radius(double R1, double R2) { return 0.5 * effective_radius(R1, R2); }

double rupture_distance(double volume, double theta)
{
    // Lian et al. (1993), eq. for the critical separation: s_c = (1 + theta/2) V^(1/3).
    return (1.0 + 0.5 * theta) * std::cbrt(volume);
}

ToroidalShape toroidal_shape(double R, double gap, double phi, double theta)
{
    const double h = gap > 0.0 ? gap : 0.0;
    // Paper eq. (4), second and third lines (Fisher 1926 toroidal geometry).
    const double rho1 = (R * (1.0 - std::cos(phi)) + 0.5 * h) / std::cos(phi + theta);
    const double rho2 = R * std::sin(phi) - (1.0 - std::sin(phi + theta)) * rho1;
    return {rho1, rho2};
}

double toroidal_force_at_phi(double R, double gap, double phi, double theta, double sigma)
{
    const ToroidalShape g = toroidal_shape(R, gap, phi, theta);
    if (!(g.rho2 > 0.0) || !(g.rho1 > 0.0)) return 0.0;
    // Paper eq. (4), first line, final form: F = pi sigma rho2 (1 + rho2/rho1).
    return pi * sigma * g.rho2 * (1.0 + g.rho2 / g.rho1);
}

namespace {

// Volume in units of R^3 for a bridge between unit spheres (hbar = h/R). Keeping the
// solver in normalised variables makes the tolerances independent of particle size.
inline double volume_unit(double hbar, double phi, double theta, double& rho2_out)
{
    const double c = std::cos(phi);
    const double pt = phi + theta;
    const double cpt = std::cos(pt);
    const double spt = std::sin(pt);
    const double rho1 = ((1.0 - c) + 0.5 * hbar) / cpt;
    const double rho2 = std::sin(phi) - (1.0 - spt) * rho1;
    rho2_out = rho2;
    const double r0 = rho1 + rho2;
    const double zc = rho1 * cpt;  // = (1 - cos phi) + h/2, the half height of the meniscus
    const double H = 1.0 - c;      // cap height
    // VALIDATION.md section 2 (closed form of the revolved toroidal meniscus minus caps).
    return 2.0 * pi *
               ((r0 * r0 + rho1 * rho1) * zc - zc * zc * zc / 3.0 -
                r0 * (zc * rho1 * spt + rho1 * rho1 * (0.5 * pi - pt))) -
           (2.0 * pi / 3.0) * H * H * (3.0 - H);
}

}  // namespace

double toroidal_volume(double R, double gap, double phi, double theta)
{
    double rho2 = 0.0;
    const double hbar = (gap > 0.0 ? gap : 0.0) / R;
    return volume_unit(hbar, phi, theta, rho2) * R * R * R;
}

PhiSolution toroidal_solve_phi(double R, double gap, double volume, double theta, double tol)
{
    PhiSolution sol;
    if (!(volume > 0.0) || !(R > 0.0)) return sol;
    const double hbar = (gap > 0.0 ? gap : 0.0) / R;
    const double v = volume / (R * R * R);
    const double lnv = std::log(v);

    // Admissible phi: rho2 > 0 (a neck exists) and phi + theta < pi/2 (rho1 finite, concave
    // meniscus). On it V grows monotonically with phi (checked in the tests).
    double lo = 0.0;
    double hi = 0.5 * pi - theta - 1e-9;
    if (!(hi > 0.0)) return sol;
    double rho2 = 0.0;
    {
        const double vhi = volume_unit(hbar, hi, theta, rho2);
        if (!(vhi >= v)) return sol;  // larger than any pendular toroid: not a pendular bridge
    }
    // Initial guess from the contact limit: V -> (pi/2) R^3 phi^4 as phi -> 0 for h = 0,
    // theta = 0 (small-phi limit of the closed form), clipped into the bracket.
    double phi = std::pow(2.0 * v / pi, 0.25);
    if (!(phi < hi)) phi = 0.5 * hi;

    for (int it = 1; it <= 200; ++it) {
        sol.iterations = it;
        const double vphi = volume_unit(hbar, phi, theta, rho2);
        const bool valid = rho2 > 0.0 && vphi > 0.0;
        double f = 0.0;
        if (valid) {
            f = std::log(vphi) - lnv;
            if (std::fabs(f) < tol) {
                sol.phi = phi;
                sol.ok = true;
                return sol;
            }
        }
        // Shrink the bracket: invalid shapes (no neck) lie below the solution.
        if (!valid || f < 0.0)
            lo = phi;
        else
            hi = phi;
        double next = 0.5 * (lo + hi);  // bisection fallback
        if (valid) {
            // Newton on ln V with a central-difference slope (V is smooth in phi).
            const double d = 1e-7 * phi;
            double r2a = 0.0, r2b = 0.0;
            const double va = volume_unit(hbar, phi + d, theta, r2a);
            const double vb = volume_unit(hbar, phi - d, theta, r2b);
            if (va > 0.0 && vb > 0.0 && r2b > 0.0) {
                const double slope = (std::log(va) - std::log(vb)) / (2.0 * d);
                if (slope > 0.0) {
                    const double trial = phi - f / slope;
                    if (trial > lo && trial < hi) next = trial;
                }
            }
        }
        if (std::fabs(next - phi) < tol * (phi > 1.0 ? phi : 1.0) || hi - lo < tol * 1e-3) {
            sol.phi = next;
            sol.ok = true;
            return sol;
        }
        phi = next;
    }
    sol.phi = phi;
    sol.ok = true;  // bracket collapsed to within 2^-200: converged for any practical purpose
    return sol;
}

double toroidal_force(double R, double gap, double volume, double theta, double sigma)
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    if (s >= rupture_distance(volume, theta)) return 0.0;
    const PhiSolution sol = toroidal_solve_phi(R, s, volume, theta);
    if (!sol.ok) return 0.0;
    return toroidal_force_at_phi(R, s, sol.phi, theta, sigma);
}

double willett_force(double R, double gap, double volume, double theta, double sigma)
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    if (s >= rupture_distance(volume, theta)) return 0.0;
    // Willett et al. (2000) eq. (12)-(13); S is the half-separation scaled by sqrt(V/R).
    const double S = 0.5 * s / std::sqrt(volume / R);
    return 2.0 * pi * R * sigma * std::cos(theta) / (1.0 + 2.1 * S + 10.0 * S * S);
}

double willett_accurate_force(double R, double gap, double volume, double theta, double sigma)
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    if (s >= rupture_distance(volume, theta)) return 0.0;
    // Willett et al. (2000), Appendix: coefficients of the fit of the numerical
    // Laplace-Young solutions, in ln V* (V* = V/R^3) and theta (rad).
    const double L = std::log(volume / (R * R * R));
    const double L2 = L * L, L3 = L2 * L;
    const double t = theta, t2 = theta * theta;
    const double f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) +
                      (-0.1119 - 0.000411 * t - 0.1490 * t2) * L +
                      (-0.012101 - 0.0036456 * t - 0.01255 * t2) * L2 +
                      (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * L3;
    const double f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) +
                      (-0.0668 - 0.1201 * t - 0.22574 * t2) * L +
                      (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * L2;
    const double f3 = (1.268 - 0.01396 * t - 0.23566 * t2) +
                      (0.198 + 0.092 * t - 0.06418 * t2) * L +
                      (0.02232 + 0.02238 * t - 0.009853 * t2) * L2 +
                      (0.0008585 + 0.001318 * t - 0.00053 * t2) * L3;
    const double f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) +
                      (0.03345 + 0.04543 * t - 0.09056 * t2) * L +
                      (0.0018574 + 0.004456 * t - 0.006257 * t2) * L2;
    double lnF = f1;
    if (s > 0.0) {
        const double lnS = std::log(0.5 * s / std::sqrt(volume / R));
        lnF = f1 - f2 * std::exp(f3 * lnS + f4 * lnS * lnS);
    }
    // The fit is in F* = F / (2 pi R sigma); theta enters through the f_k (no cos factor).
    return 2.0 * pi * R * sigma * std::exp(lnF);
}

double rabinovich_force(double R, double gap, double volume, double theta, double sigma,
                        bool with_tension_term)
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    if (s >= rupture_distance(volume, theta)) return 0.0;
    // Rabinovich et al. (2005) eq. (20), rearranged: d_sp = (sqrt(s^2 + 2V/(pi R)) - s)/2.
    const double dsp = 0.5 * (std::sqrt(s * s + 2.0 * volume / (pi * R)) - s);
    // eq. (19): s/(2 d_sp) -> 0 at contact, F -> 2 pi R sigma cos(theta) (+ tension term).
    double F = 2.0 * pi * R * sigma * std::cos(theta) / (1.0 + 0.5 * s / dsp);
    if (with_tension_term) {
        const double alpha = std::sqrt(2.0 * dsp / R);  // eq. (A3), small-angle immersion geometry
        F += 2.0 * pi * R * sigma * std::sin(alpha) * std::sin(theta + alpha);
    }
    return F;
}

std::string_view capillary_model_keywords() { return "none toroidal willett willettAccurate rabinovich"; }

std::string_view to_string(CapillaryModel model)
{
    switch (model) {
        case CapillaryModel::None: return "none";
        case CapillaryModel::Toroidal: return "toroidal";
        case CapillaryModel::Willett: return "willett";
        case CapillaryModel::WillettAccurate: return "willettAccurate";
        case CapillaryModel::Rabinovich: return "rabinovich";
    }
    return "unknown";
}

CapillaryModel parse_capillary_model(std::string_view keyword)
{
    for (CapillaryModel m : {CapillaryModel::None, CapillaryModel::Toroidal, CapillaryModel::Willett,
                             CapillaryModel::WillettAccurate, CapillaryModel::Rabinovich})
        if (keyword == to_string(m)) return m;
    throw std::invalid_argument("unknown capillary model '" + std::string(keyword) +
                                "'; valid models: " + std::string(capillary_model_keywords()));
}

double capillary_force(const CapillaryParams& p, double R, double gap, double volume)
{
    switch (p.model) {
        case CapillaryModel::None: return 0.0;
        case CapillaryModel::Toroidal:
            if (p.table) return p.table->force(R, gap, volume, p.surface_tension);
            return toroidal_force(R, gap, volume, p.contact_angle, p.surface_tension);
        case CapillaryModel::Willett:
            return willett_force(R, gap, volume, p.contact_angle, p.surface_tension);
        case CapillaryModel::WillettAccurate:
            return willett_accurate_force(R, gap, volume, p.contact_angle, p.surface_tension);
        case CapillaryModel::Rabinovich:
            return rabinovich_force(R, gap, volume, p.contact_angle, p.surface_tension,
                                    p.rabinovich_tension_term);
    }
    return 0.0;
}

double capillary_force_within_range(const CapillaryParams& p, double R, double gap, double volume)
{
    if (p.model == CapillaryModel::Willett || p.model == CapillaryModel::Rabinovich)
        return capillary_force_within_range(p, std::cos(p.contact_angle), R, gap, volume);
    if (p.model == CapillaryModel::Toroidal && p.table) return p.table->force_within_range(R, gap, volume, p.surface_tension);
    return capillary_force(p, R, gap, volume);
}

}  // namespace dem::bridge
