// Viscous (lubrication) force of a liquid bridge: stateless kernels.
//
// The paper's eqs. (5)-(6), after Washino et al. (2017) (Chem. Eng. Sci. 174, 365, and
// J. Colloid Interface Sci. 494, 255), are the Reynolds lubrication forms with the
// reduced radius R* = R1 R2/(R1 + R2) (= R/2 for equal spheres, as the paper writes them):
//   F_n = 6 pi eta R*^2 v_n / h                              (eq. 5: 6 pi eta v_n R0^2 / (4h))
//   F_t = 6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t           (eq. 6: (24/15 ln(R0/2h) + 2.8764) pi eta R0 v_t)
// (the tangential form is the O'Neill & Stewartson / Goldman-Cox-Brenner near-contact
// asymptote of a sphere translating parallel to a plane).
//
// Regularisation: h_eff = max(h, h_min), h_min a surface-roughness scale, so that the
// 1/h and ln(1/h) terms stay finite at and inside contact. The tangential bracket
// 8/15 ln(R*/h) + 0.9588 would become negative for h > R* exp(0.9588*15/8) = 6.04 R*, far
// outside the near-contact range of the asymptote (and beyond any rupture distance of a
// pendular bridge); it is clipped at zero there as a guard.
//
// Sign convention: n is the unit vector from i to j, u = v_j - v_i is the velocity of j
// relative to i at the contact point. The force on i is c_n (u.n) n + c_t (u - (u.n) n);
// the force on j is its negative. Approach (u.n < 0) pushes the particles apart,
// separation pulls them together: the force always opposes the relative motion.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dem/types.hpp"

namespace dem::bridge {

struct ViscousParams {
    double viscosity = 0.0;   // eta [Pa s]
    double min_gap = 0.0;     // h_min [m] (roughness); must be > 0 when a term is on
    bool normal = true;       // eq. (5) on/off
    bool tangential = true;   // eq. (6) on/off
};

// c_n = 6 pi eta R*^2 / h_eff  [N s/m]
inline double viscous_normal_coefficient(double Rstar, double gap, double eta, double h_min)
{
    const double h = std::max(gap, h_min);
    return 6.0 * pi * eta * Rstar * Rstar / h;
}

// ln x for a normal x > 0, written without library calls so that the contact loop's lanes take the
// lubrication logarithm ln(R*/h_eff) of eq. (6) in one vectorised loop (std::log is a scalar call,
// ~4 % of a wet discharge): x = 2^e m with m in [sqrt(1/2), sqrt(2)), ln x = e ln 2 + 2 atanh(z),
// z = (m - 1)/(m + 1), |z| <= 0.1716, the atanh series to z^23 (the next term is below 1e-19 of
// the sum); ln 2 in two parts (hi: 32 significant bits, so e ln2_hi is exact). Within 1 ulp of
// std::log (test LubricationLogMatchesStdLog). Not for 0, subnormals, inf, NaN.
inline double lubrication_log(double x)
{
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    // the biased exponent as a double: placed in the mantissa of 2^52 (exact), 2^52 + 1023 removed
    const std::uint64_t eb = (b >> 52) | 0x4330000000000000ULL;
    double e;
    std::memcpy(&e, &eb, sizeof e);
    e = (e - 4503599627370496.0) - 1023.0;
    const std::uint64_t mb = (b & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;  // m in [1, 2)
    double m;
    std::memcpy(&m, &mb, sizeof m);
    const bool up = m > 1.4142135623730951;
    m = up ? 0.5 * m : m;
    e = up ? e + 1.0 : e;
    // ln m = ln(1 + f) = f - (f^2/2 - z (f^2/2 + R)), z = f/(2 + f), R = 2 z^2/3 + 2 z^4/5 + ... (the
    // atanh series rearranged so that the exact f carries the result: below 1 ulp for m near 1)
    const double f = m - 1.0, z = f / (2.0 + f), z2 = z * z, hfsq = 0.5 * f * f;
    double r = 2.0 / 23.0;
    r = r * z2 + 2.0 / 21.0;
    r = r * z2 + 2.0 / 19.0;
    r = r * z2 + 2.0 / 17.0;
    r = r * z2 + 2.0 / 15.0;
    r = r * z2 + 2.0 / 13.0;
    r = r * z2 + 2.0 / 11.0;
    r = r * z2 + 2.0 / 9.0;
    r = r * z2 + 2.0 / 7.0;
    r = r * z2 + 2.0 / 5.0;
    r = r * z2 + 2.0 / 3.0;
    r *= z2;
    constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    return e * ln2_hi + (f - (hfsq - (z * (hfsq + r) + e * ln2_lo)));
}

// c_t = 6 pi eta R* max(0, 8/15 ln(R*/h_eff) + 0.9588)  [N s/m], from ln(R*/h_eff) (the contact
// loop takes the logarithms of a batch first, then the rest lane by lane)
inline double viscous_tangential_coefficient_of_log(double Rstar, double log_ratio, double eta)
{
    const double bracket = (8.0 / 15.0) * log_ratio + 0.9588;
    return 6.0 * pi * eta * Rstar * std::max(0.0, bracket);
}
inline double viscous_tangential_coefficient(double Rstar, double gap, double eta, double h_min)
{
    const double h = std::max(gap, h_min);
    return viscous_tangential_coefficient_of_log(Rstar, lubrication_log(Rstar / h), eta);
}

// Viscous force on particle i (see the sign convention above).
inline Vec3 viscous_force_on_i(const ViscousParams& p, double Rstar, double gap, const Vec3& n,
                               const Vec3& u_rel)
{
    const double un = u_rel.dot(n);
    Vec3 f = Vec3::Zero();
    if (p.normal) f += viscous_normal_coefficient(Rstar, gap, p.viscosity, p.min_gap) * un * n;
    if (p.tangential)
        f += viscous_tangential_coefficient(Rstar, gap, p.viscosity, p.min_gap) * (u_rel - un * n);
    return f;
}

// Throws std::invalid_argument if eta < 0 or a term is on with h_min <= 0.
void validate(const ViscousParams& p);

}  // namespace dem::bridge
