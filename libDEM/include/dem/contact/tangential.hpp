// Tangential-force slot of the contact law: stateless kernels acting on a
// per-contact history h[0..2] (the tangential displacement xi, a vector kept in
// the current tangent plane).
//
// Each step the history is first rotated into the tangent plane of the current
// normal, keeping its length (as LIGGGHTS does), then advanced by v_t dt.
//
// "hertzMindlin": incremental spring k_t = 8 G* sqrt(R* delta) (Mindlin 1949;
//   Di Renzo & Di Maio 2004, "no-slip" model), linear k_t for the linear normal
//   law; f_t = -k_t xi - c_t v_t, capped by Coulomb |f_t| <= mu f_n (then xi is
//   shrunk so that the spring alone carries mu f_n, damping off while sliding).
// "mindlinDeresiewicz": the paper's eq. (1), Mindlin & Deresiewicz (1953) for a
//   monotonic tangential displacement at constant normal load:
//   f_t = mu f_n [1 - (1 - |xi|/delta_max)^1.5], delta_max = mu delta_n E*/(4 G*),
//   which is mu delta_n (2-nu)/(2(1-nu)) for equal materials; |xi| <= delta_max
//   (full sliding beyond). Tangential damping -c_t v_t with c_t on S_t = 8 G* a,
//   total capped by Coulomb. No load-reversal memory (simplified MD).
// c_t = ct + dampT sqrt(m* S_t). Units: N, m, s.
#pragma once

#include "dem/contact/geometry.hpp"
#include "dem/material.hpp"

#include <cmath>

namespace dem {

namespace detail {
// Rotate xi into the plane normal to n, keeping its magnitude.
DEM_INLINE void rotateIntoPlane(double* h, const Vec3& n) {
    Vec3 xi(h[0], h[1], h[2]);
    const double l2 = xi.squaredNorm();
    if (l2 == 0.0) return;
    xi -= xi.dot(n) * n;
    const double p2 = xi.squaredNorm();
    if (p2 > 0.0) xi *= std::sqrt(l2 / p2);
    h[0] = xi.x(); h[1] = xi.y(); h[2] = xi.z();
}
}  // namespace detail

struct TangentialNone {
    static constexpr const char* name = "none";
    static constexpr int historySize = 0;
    template <class Normal>
    DEM_INLINE static Vec3 force(const ContactGeometry&, const PairCoeffs&, double, double*) { return Vec3::Zero(); }
    template <class Normal>
    DEM_INLINE static double energy(const ContactGeometry&, const PairCoeffs&, const double*) { return 0.0; }
};

struct TangentialHertzMindlin {
    static constexpr const char* name = "hertzMindlin";
    static constexpr int historySize = 3;

    template <class Normal>
    DEM_INLINE static Vec3 force(const ContactGeometry& g, const PairCoeffs& c, double fn, double* h) {
        detail::rotateIntoPlane(h, g.n);
        Vec3 xi(h[0] + g.vt.x() * g.dt, h[1] + g.vt.y() * g.dt, h[2] + g.vt.z() * g.dt);
        const double kt = Normal::tangentialStiffness(g, c);
        const double fc = c.mu * (fn > 0.0 ? fn : 0.0);
        Vec3 fs = -kt * xi;
        Vec3 ft;
        const double fs2 = fs.squaredNorm();
        if (fs2 > fc * fc) {
            // sliding: the spring carries exactly mu f_n
            const double r = fc / std::sqrt(fs2);
            xi *= r;
            ft = fs * r;
        } else {
            const double ct = c.ct + c.ctScale * g.dampScale;  // = ct + dampT sqrt(m* k_t)
            ft = fs - ct * g.vt;
            const double f2 = ft.squaredNorm();
            if (f2 > fc * fc) ft *= fc / std::sqrt(f2);
        }
        h[0] = xi.x(); h[1] = xi.y(); h[2] = xi.z();
        return ft;
    }
    template <class Normal>
    DEM_INLINE static double energy(const ContactGeometry& g, const PairCoeffs& c, const double* h) {
        return 0.5 * Normal::tangentialStiffness(g, c) * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    }
};

struct TangentialMindlinDeresiewicz {
    static constexpr const char* name = "mindlinDeresiewicz";
    static constexpr int historySize = 3;

    template <class Normal>
    DEM_INLINE static Vec3 force(const ContactGeometry& g, const PairCoeffs& c, double fn, double* h) {
        detail::rotateIntoPlane(h, g.n);
        Vec3 xi(h[0] + g.vt.x() * g.dt, h[1] + g.vt.y() * g.dt, h[2] + g.vt.z() * g.dt);
        const double fnp = fn > 0.0 ? fn : 0.0;
        const double fc = c.mu * fnp;
        const double dmax = c.mu * g.delta * c.mdRatio;
        Vec3 ft = Vec3::Zero();
        if (dmax > 0.0) {
            const double l2 = xi.squaredNorm();
            if (l2 > 0.0) {
                const double l = std::sqrt(l2);
                double mag;
                if (l >= dmax) {
                    mag = fc;
                    ft = (-mag / l) * xi;
                    xi *= dmax / l;  // full sliding: the displacement stays at delta_max
                } else {
                    const double u = 1.0 - l / dmax;
                    mag = fc * (1.0 - u * std::sqrt(u));
                    ft = (-mag / l) * xi;
                }
            }
            const double ct = c.ct + c.ctScale * g.dampScale;
            ft -= ct * g.vt;
            const double f2 = ft.squaredNorm();
            if (f2 > fc * fc) ft *= fc / std::sqrt(f2);
        } else {
            xi.setZero();
        }
        h[0] = xi.x(); h[1] = xi.y(); h[2] = xi.z();
        return ft;
    }
    template <class Normal>
    DEM_INLINE static double energy(const ContactGeometry&, const PairCoeffs&, const double*) { return 0.0; }
};

}  // namespace dem
