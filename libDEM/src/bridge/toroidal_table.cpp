// Tabulated toroidal bridge (fast path); see toroidal_table.hpp.
#include "dem/bridge/toroidal_table.hpp"

#include <cmath>
#include <stdexcept>

#include "dem/bridge/capillary.hpp"
#include "dem/types.hpp"

namespace dem::bridge {

namespace {

// ln of the unit-sphere closed-form volume (VALIDATION.md section 2) and rho1, rho2, with
// cos/sin(phi + theta) from the addition theorem so that only sin/cos of phi are evaluated.
struct UnitBridge {
    double v, rho1, rho2;
};

inline UnitBridge unit_bridge(double hbar, double phi, double ct, double st, double theta)
{
    const double c = std::cos(phi), s = std::sin(phi);
    const double cpt = c * ct - s * st;
    const double spt = s * ct + c * st;
    const double H = 1.0 - c;
    const double zc = H + 0.5 * hbar;
    const double rho1 = zc / cpt;
    const double rho2 = s - (1.0 - spt) * rho1;
    const double r0 = rho1 + rho2;
    const double v = 2.0 * pi *
                         ((r0 * r0 + rho1 * rho1) * zc - zc * zc * zc / 3.0 -
                          r0 * (zc * rho1 * spt + rho1 * rho1 * (0.5 * pi - phi - theta))) -
                     (2.0 * pi / 3.0) * H * H * (3.0 - H);
    return {v, rho1, rho2};
}

}  // namespace

ToroidalTable::ToroidalTable(double theta) : ToroidalTable(theta, Options{}) {}

ToroidalTable::ToroidalTable(double theta, Options options)
    : theta_(theta), cos_theta_(std::cos(theta)), sin_theta_(std::sin(theta)), opt_(options)
{
    if (!(opt_.v_min > 0.0) || !(opt_.v_max > opt_.v_min) || opt_.n_volume < 2 || opt_.n_gap < 2 ||
        opt_.newton_steps < 0)
        throw std::invalid_argument(
            "ToroidalTable: need 0 < v_min < v_max, n_volume >= 2, n_gap >= 2, newton_steps >= 0");
    y0_ = std::log(opt_.v_min);
    dy_inv_ = (opt_.n_volume - 1) / (std::log(opt_.v_max) - y0_);
    dx_inv_ = opt_.n_gap - 1;
    phi_.resize(static_cast<std::size_t>(opt_.n_volume) * opt_.n_gap);
    for (int i = 0; i < opt_.n_volume; ++i) {
        const double v = std::exp(y0_ + i / dy_inv_);
        const double sc = rupture_distance(v, theta_);  // R = 1
        for (int j = 0; j < opt_.n_gap; ++j) {
            const double x = j / dx_inv_;
            const PhiSolution sol = toroidal_solve_phi(1.0, x * sc, v, theta_);
            phi_[static_cast<std::size_t>(i) * opt_.n_gap + j] = sol.ok ? sol.phi : std::nan("");
        }
    }
}

double ToroidalTable::phi(double R, double gap, double volume) const
{
    if (!(volume > 0.0) || !(R > 0.0)) return -1.0;
    const double s = gap > 0.0 ? gap : 0.0;
    const double v = volume / (R * R * R);
    const double hbar = s / R;
    const double sc = rupture_distance(v, theta_);  // in units of R
    const double x = hbar / sc;
    const double fy = (std::log(v) - y0_) * dy_inv_;
    const double fx = x * dx_inv_;
    double p;
    if (fy >= 0.0 && fy <= opt_.n_volume - 1 && fx <= opt_.n_gap - 1) {
        int i = static_cast<int>(fy);
        int j = static_cast<int>(fx);
        if (i > opt_.n_volume - 2) i = opt_.n_volume - 2;
        if (j > opt_.n_gap - 2) j = opt_.n_gap - 2;
        const double a = fy - i, b = fx - j;
        const double* r0 = &phi_[static_cast<std::size_t>(i) * opt_.n_gap + j];
        const double* r1 = r0 + opt_.n_gap;
        p = (1.0 - a) * ((1.0 - b) * r0[0] + b * r0[1]) + a * ((1.0 - b) * r1[0] + b * r1[1]);
        if (std::isnan(p)) {
            const PhiSolution sol = toroidal_solve_phi(R, s, volume, theta_);
            return sol.ok ? sol.phi : -1.0;
        }
    } else {
        const PhiSolution sol = toroidal_solve_phi(R, s, volume, theta_);
        return sol.ok ? sol.phi : -1.0;
    }
    const double lnv = std::log(v);
    for (int k = 0; k < opt_.newton_steps; ++k) {
        // Newton on ln V(phi) with a central-difference slope.
        const double d = 1e-6 * p;
        const UnitBridge b0 = unit_bridge(hbar, p, cos_theta_, sin_theta_, theta_);
        const UnitBridge bp = unit_bridge(hbar, p + d, cos_theta_, sin_theta_, theta_);
        const UnitBridge bm = unit_bridge(hbar, p - d, cos_theta_, sin_theta_, theta_);
        if (!(b0.v > 0.0 && bm.v > 0.0 && b0.rho2 > 0.0)) break;
        const double slope = (std::log(bp.v) - std::log(bm.v)) / (2.0 * d);
        if (!(slope > 0.0)) break;
        p -= (std::log(b0.v) - lnv) / slope;
    }
    return p;
}

double ToroidalTable::force(double R, double gap, double volume, double sigma) const
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    if (s >= rupture_distance(volume, theta_)) return 0.0;
    return force_within_range(R, gap, volume, sigma);
}

double ToroidalTable::force_within_range(double R, double gap, double volume, double sigma) const
{
    if (!(volume > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    const double p = phi(R, s, volume);
    if (!(p > 0.0)) return 0.0;
    const UnitBridge b = unit_bridge(s / R, p, cos_theta_, sin_theta_, theta_);
    if (!(b.rho2 > 0.0) || !(b.rho1 > 0.0)) return 0.0;
    // Paper eq. (4) in unit-sphere variables: F = pi sigma R rho2 (1 + rho2/rho1).
    return pi * sigma * R * b.rho2 * (1.0 + b.rho2 / b.rho1);
}

}  // namespace dem::bridge
