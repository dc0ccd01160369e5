// Normal-force slot of the contact law: stateless kernels.
//
// Hertz (Hertz 1882; the paper's eq. 1):  f_e = 4/3 E* sqrt(R*) delta^1.5
// Linear spring (Cundall & Strack 1979):   f_e = k_n delta
// Viscous damping (the paper's eq. 2, normal part): f_d = -c_n v_n, with
//   c_n given, or c_n = d sqrt(m* S_n), S_n = 2 E* sqrt(R* delta) (Hertz) or k_n
//   (linear), d = -2 sqrt(5/6) beta (Hertz, Tsuji et al. 1992) or -2 beta (linear),
//   beta = ln e / sqrt(ln^2 e + pi^2). Total f_n = f_e + f_d; attractive values
//   near separation are kept unless PairCoeffs::clipNormal (then d is
//   re-calibrated, see material.hpp) - either way the measured e is the target.
// Units: N, m, s. Validity: small overlaps (delta/R* << 1), elastic spheres.
#pragma once

#include "dem/contact/geometry.hpp"
#include "dem/material.hpp"

#include <cmath>

namespace dem {

struct NormalHertz {
    static constexpr const char* name = "hertz";
    static constexpr NormalKind kind = NormalKind::Hertz;

    // Elastic force; sqrt(R*) delta^1.5 = a delta with a = sqrt(R* delta).
    DEM_INLINE static double elastic(const ContactGeometry& g, const PairCoeffs& c) { return c.kHertz * g.a * g.delta; }
    // Normal tangent stiffness d f_e / d delta, used by the damping.
    DEM_INLINE static double stiffness(const ContactGeometry& g, const PairCoeffs& c) { return 2.0 * c.Estar * g.a; }
    // Mindlin (1949) no-slip tangential stiffness 8 G* a.
    DEM_INLINE static double tangentialStiffness(const ContactGeometry& g, const PairCoeffs& c) { return 8.0 * c.Gstar * g.a; }
    // Stored elastic energy 2/5 f_e delta.
    DEM_INLINE static double energy(double fe, double delta) { return 0.4 * fe * delta; }
    // sqrt(m* a): one square root serves normal and tangential damping.
    DEM_INLINE static double dampingScale(const ContactGeometry& g) { return dampingScaleOf(g.meff, g.a); }
    DEM_INLINE static double dampingScaleOf(double meff, double a) { return std::sqrt(meff * a); }

    // Total normal force (elastic + damping) along n; fe returns the elastic part.
    DEM_INLINE static double force(const ContactGeometry& g, const PairCoeffs& c, double& fe) {
        fe = elastic(g, c);
        const double cn = c.cn + c.cnScale * g.dampScale;  // = cn + dampN sqrt(m* S_n)
        double f = fe - cn * g.vn;
        if (c.clipNormal && f < 0.0) f = 0.0;
        return f;
    }
};

struct NormalLinear {
    static constexpr const char* name = "linear";
    static constexpr NormalKind kind = NormalKind::Linear;

    DEM_INLINE static double elastic(const ContactGeometry& g, const PairCoeffs& c) { return c.kn * g.delta; }
    DEM_INLINE static double stiffness(const ContactGeometry&, const PairCoeffs& c) { return c.kn; }
    DEM_INLINE static double tangentialStiffness(const ContactGeometry&, const PairCoeffs& c) { return c.kt; }
    DEM_INLINE static double energy(double fe, double delta) { return 0.5 * fe * delta; }
    DEM_INLINE static double dampingScale(const ContactGeometry& g) { return dampingScaleOf(g.meff, g.a); }
    DEM_INLINE static double dampingScaleOf(double meff, double) { return std::sqrt(meff); }

    DEM_INLINE static double force(const ContactGeometry& g, const PairCoeffs& c, double& fe) {
        fe = elastic(g, c);
        const double cn = c.cn + c.cnScale * g.dampScale;
        double f = fe - cn * g.vn;
        if (c.clipNormal && f < 0.0) f = 0.0;
        return f;
    }
};

}  // namespace dem
