// Tabulated toroidal bridge (fast path); see toroidal_table.hpp.
#include "dem/bridge/toroidal_table.hpp"

#include <cmath>
#include <stdexcept>

#include "dem/bridge/capillary.hpp"
#include "dem/types.hpp"

namespace dem::bridge {

namespace {

// The unit-sphere bridge (R = 1) at half-filling angle phi, given cos and sin of phi:
// the closed-form volume v (VALIDATION.md section 2), its derivative dv/dphi, rho1 and rho2
// (paper eq. 4); cos/sin(phi + theta) from the addition theorem, so no trigonometric call here.
struct UnitBridge {
    double v, dv, rho1, rho2;
};

inline UnitBridge unit_bridge(double hbar, double phi, double c, double s, double ct, double st, double theta)
{
    const double cpt = c * ct - s * st;
    const double spt = s * ct + c * st;
    const double H = 1.0 - c;
    const double zc = H + 0.5 * hbar;
    const double rho1 = zc / cpt;
    const double rho2 = s - (1.0 - spt) * rho1;
    const double r0 = rho1 + rho2;
    const double a = 0.5 * pi - phi - theta;
    const double A = zc * rho1 * spt + rho1 * rho1 * a;
    const double v = 2.0 * pi * ((r0 * r0 + rho1 * rho1) * zc - zc * zc * zc / 3.0 - r0 * A) -
                     (2.0 * pi / 3.0) * H * H * (3.0 - H);
    // d/dphi, term by term (zc' = H' = sin phi, cos(phi+theta)' = -sin(phi+theta)):
    //   rho1' = (sin phi + rho1 sin(phi+theta)) / cos(phi+theta),
    //   rho2' = cos phi + rho1 cos(phi+theta) - (1 - sin(phi+theta)) rho1',
    //   caps' = 2 pi H (2 - H) sin phi
    const double d1 = (s + rho1 * spt) / cpt;
    const double d2 = c + cpt * rho1 - (1.0 - spt) * d1;
    const double dr0 = d1 + d2;
    const double dA = s * rho1 * spt + zc * d1 * spt + zc * rho1 * cpt + 2.0 * rho1 * d1 * a - rho1 * rho1;
    const double dI = 2.0 * (r0 * dr0 + rho1 * d1) * zc + (r0 * r0 + rho1 * rho1 - zc * zc) * s - dr0 * A - r0 * dA;
    const double dv = 2.0 * pi * dI - 2.0 * pi * H * (2.0 - H) * s;
    return {v, dv, rho1, rho2};
}

// cos and sin of phi - d from those of phi: for |d| < 1e-3 by the Taylor series of cos d and
// sin d (truncation below d^6/720 < 2e-21), else by the library.
inline void rotate_back(double d, double& c, double& s)
{
    double cd, sd;
    if (std::fabs(d) < 1e-3) {
        const double d2 = d * d;
        cd = 1.0 - 0.5 * d2 * (1.0 - d2 / 12.0);
        sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0));
    } else {
        cd = std::cos(d);
        sd = std::sin(d);
    }
    const double c1 = c * cd + s * sd;
    s = s * cd - c * sd;
    c = c1;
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
    const double sc = rupture_distance(volume / (R * R * R), theta_);  // in units of R
    double c, sn;
    return phi_cos_sin(R, s, volume, s / R / sc, c, sn);
}

double ToroidalTable::phi_cos_sin(double R, double s, double volume, double x, double& c, double& sn) const
{
    const double v = volume / (R * R * R);
    const double hbar = s / R;
    const double lnv = std::log(v);
    const double fy = (lnv - y0_) * dy_inv_;
    const double fx = x * dx_inv_;
    double p = -1.0;
    if (fy >= 0.0 && fy <= opt_.n_volume - 1 && fx <= opt_.n_gap - 1) {
        int i = static_cast<int>(fy);
        int j = static_cast<int>(fx);
        if (i > opt_.n_volume - 2) i = opt_.n_volume - 2;
        if (j > opt_.n_gap - 2) j = opt_.n_gap - 2;
        const double a = fy - i, b = fx - j;
        const double* r0 = &phi_[static_cast<std::size_t>(i) * opt_.n_gap + j];
        const double* r1 = r0 + opt_.n_gap;
        p = (1.0 - a) * ((1.0 - b) * r0[0] + b * r0[1]) + a * ((1.0 - b) * r1[0] + b * r1[1]);
    }
    if (!(p == p) || p < 0.0) {  // outside the table (or a node without a bridge): exact solve
        const PhiSolution sol = toroidal_solve_phi(R, s, volume, theta_);
        p = sol.ok ? sol.phi : -1.0;
        c = std::cos(p);
        sn = std::sin(p);
        return p;
    }
    c = std::cos(p);
    sn = std::sin(p);
    for (int k = 0; k < opt_.newton_steps; ++k) {
        // Newton on ln V(phi) = ln V with the analytic slope V'/V
        const UnitBridge b = unit_bridge(hbar, p, c, sn, cos_theta_, sin_theta_, theta_);
        if (!(b.v > 0.0 && b.rho2 > 0.0 && b.dv > 0.0)) break;
        const double d = (std::log(b.v) - lnv) * b.v / b.dv;
        p -= d;
        rotate_back(d, c, sn);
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
    if (!(volume > 0.0) || !(R > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    return force_at(R, s, volume, sigma, s / R / rupture_distance(volume / (R * R * R), theta_));
}

double ToroidalTable::force_within_range(double R, double gap, double volume, double sigma, double rupture_gap) const
{
    if (!(volume > 0.0) || !(R > 0.0) || !(rupture_gap > 0.0)) return 0.0;
    const double s = gap > 0.0 ? gap : 0.0;
    return force_at(R, s, volume, sigma, s / rupture_gap);
}

double ToroidalTable::force_at(double R, double s, double volume, double sigma, double x) const
{
    double c, sn;
    const double p = phi_cos_sin(R, s, volume, x, c, sn);
    if (!(p > 0.0)) return 0.0;
    const UnitBridge b = unit_bridge(s / R, p, c, sn, cos_theta_, sin_theta_, theta_);
    if (!(b.rho2 > 0.0) || !(b.rho1 > 0.0)) return 0.0;
    // Paper eq. (4) in unit-sphere variables: F = pi sigma R rho2 (1 + rho2/rho1).
    return pi * sigma * R * b.rho2 * (1.0 + b.rho2 / b.rho1);
}

}  // namespace dem::bridge
