// Fast path for the toroidal (Fisher) capillary force: a table of the half-filling
// angle phi in normalised variables, built once per contact angle.
//
// Variables: y = ln(V/R^3) on [ln v_min, ln v_max] and x = s/s_c on [0, 1], with
// s_c = (1 + theta/2) V^(1/3) the Lian et al. (1993) rupture distance, so the table
// covers every gap a live bridge can have. phi(y, x) is interpolated bilinearly and then,
// optionally, polished by Newton steps on ln V(phi) = ln V (the closed-form volume of
// capillary.hpp). Outside the table range the exact bracketed solve is used.
// Accuracy against the exact solve and the cost per call are measured in
// tests/test_bridge_capillary.cpp and bench/bench_bridge.cpp.
#pragma once

#include <vector>

namespace dem::bridge {

class ToroidalTable {
public:
    struct Options {
        double v_min = 1e-6;   // smallest V/R^3 tabulated
        double v_max = 0.1;    // largest V/R^3 tabulated (upper end of the pendular regime)
        int n_volume = 64;     // nodes in ln(V/R^3)
        int n_gap = 64;        // nodes in s/s_c
        int newton_steps = 1;  // polish steps after interpolation (0: pure table look-up)
    };

    ToroidalTable(double theta, Options options);
    explicit ToroidalTable(double theta);

    double contact_angle() const { return theta_; }
    const Options& options() const { return opt_; }

    // Half-filling angle for effective radius R, gap s (< 0 treated as 0), volume V.
    // Returns a negative value if no toroidal bridge exists (or V, R not positive).
    double phi(double R, double gap, double volume) const;

    // Capillary force [N] (paper eq. 4), 0 at or beyond s_c, like toroidal_force().
    double force(double R, double gap, double volume, double sigma) const;
    // The same for a bridge known to be alive (gap < s_c): without the rupture test's cube root.
    double force_within_range(double R, double gap, double volume, double sigma) const;
    // The same with the bridge's rupture distance s_c [m] (BridgeState::rupture_gap, Lian et al.
    // 1993 for this contact angle) supplied by the caller: the table's gap coordinate s/s_c
    // without the cube root. The polished result agrees with the other form to round-off.
    double force_within_range(double R, double gap, double volume, double sigma, double rupture_gap) const;

private:
    // phi for gap s >= 0 and table coordinate x = s/s_c, with cos and sin of the returned phi
    // (the polish keeps them without further calls); R, volume > 0
    double phi_cos_sin(double R, double s, double volume, double x, double& c, double& sn) const;
    double force_at(double R, double s, double volume, double sigma, double x) const;
    double theta_;
    double cos_theta_, sin_theta_;
    Options opt_;
    double y0_, dy_inv_, dx_inv_;
    std::vector<double> phi_;  // n_volume x n_gap, row-major in volume
};

}  // namespace dem::bridge
