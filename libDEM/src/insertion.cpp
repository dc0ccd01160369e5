#include "dem/insertion.hpp"

#include "dem/errors.hpp"
#include "dem/system.hpp"
#include "state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace dem {

// ---------------------------------------------------------------- Region
Region Region::box(const Vec3& lo, const Vec3& hi) {
    Region r;
    r.kind = Kind::Box;
    r.lo = lo.cwiseMin(hi);
    r.hi = lo.cwiseMax(hi);
    return r;
}
Region Region::cylinder(const Vec3& base, const Vec3& axis, double radius, double length) {
    return cone(base, axis, radius, radius, length);
}
Region Region::cone(const Vec3& base, const Vec3& axis, double r0, double r1, double length) {
    if (!(length > 0) || r0 < 0 || r1 < 0 || axis.norm() == 0.0)
        throw InputError("region: cylinder/cone needs length > 0, radii >= 0 and a non-zero axis");
    Region r;
    r.kind = r0 == r1 ? Kind::Cylinder : Kind::Cone;
    r.base = base;
    r.axis = axis.normalized();
    r.r0 = r0;
    r.r1 = r1;
    r.length = length;
    return r;
}

bool Region::contains(const Vec3& c, double rad) const {
    if (kind == Kind::Box) return ((c.array() - rad) >= lo.array()).all() && ((c.array() + rad) <= hi.array()).all();
    const Vec3 d = c - base;
    const double s = d.dot(axis);
    if (s < rad || s > length - rad) return false;
    const double rr = (d - s * axis).norm();
    // conservative for a cone: the wall's radius at the sphere's extreme axial points
    const double slope = (r1 - r0) / length;
    const double rw = std::min(r0 + slope * (s - rad), r0 + slope * (s + rad));
    return rr + rad * std::sqrt(1.0 + slope * slope) <= rw;
}

void Region::bounds(Vec3& blo, Vec3& bhi) const {
    if (kind == Kind::Box) {
        blo = lo;
        bhi = hi;
        return;
    }
    // exact box of the two end discs: a disc of radius r about unit axis a
    // extends r sqrt(1 - a_i^2) along coordinate i
    const Vec3 top = base + length * axis;
    const Vec3 e = (Vec3::Ones() - axis.cwiseProduct(axis)).cwiseMax(0.0).cwiseSqrt();
    blo = (base - r0 * e).cwiseMin(top - r1 * e);
    bhi = (base + r0 * e).cwiseMax(top + r1 * e);
}

double Region::volume() const {
    if (kind == Kind::Box) return (hi - lo).prod();
    return pi * length / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
}

bool Region::sample(std::mt19937_64& rng, double r, Vec3& out) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vec3 blo, bhi;
    bounds(blo, bhi);
    for (int t = 0; t < 1000; ++t) {
        const Vec3 c(blo.x() + u(rng) * (bhi.x() - blo.x()), blo.y() + u(rng) * (bhi.y() - blo.y()),
                     blo.z() + u(rng) * (bhi.z() - blo.z()));
        if (contains(c, r)) {
            out = c;
            return true;
        }
    }
    return false;
}

// ---------------------------------------------------------------- sizes
SizeDistribution SizeDistribution::constant(double d) {
    SizeDistribution s;
    s.kind = Kind::Constant;
    s.p1 = s.dmin = s.dmax = d;
    return s;
}
SizeDistribution SizeDistribution::uniform(double a, double b) {
    SizeDistribution s;
    s.kind = Kind::Uniform;
    s.p1 = s.dmin = std::min(a, b);
    s.p2 = s.dmax = std::max(a, b);
    return s;
}
SizeDistribution SizeDistribution::normal(double mean, double sd, double a, double b) {
    SizeDistribution s;
    s.kind = Kind::Normal;
    s.p1 = mean;
    s.p2 = sd;
    s.dmin = a;
    s.dmax = b;
    return s;
}
SizeDistribution SizeDistribution::logNormal(double mu, double sigma, double a, double b) {
    SizeDistribution s;
    s.kind = Kind::LogNormal;
    s.p1 = mu;
    s.p2 = sigma;
    s.dmin = a;
    s.dmax = b;
    return s;
}
SizeDistribution SizeDistribution::discrete(const std::vector<double>& d, const std::vector<double>& w) {
    SizeDistribution s;
    s.kind = Kind::Discrete;
    s.values = d;
    s.weights = w;
    if (!d.empty()) {
        s.dmin = *std::min_element(d.begin(), d.end());
        s.dmax = *std::max_element(d.begin(), d.end());
    }
    return s;
}

SizeDistribution SizeDistribution::scaled(double l) const {
    SizeDistribution s = *this;
    if (l == 1.0) return s;
    switch (kind) {
        case Kind::Constant:
        case Kind::Uniform:
        case Kind::Normal:  // mean and standard deviation
            s.p1 = p1 * l;
            s.p2 = p2 * l;
            break;
        case Kind::LogNormal:  // the mean of ln d moves by ln l; sigma unchanged
            s.p1 = p1 + std::log(l);
            break;
        case Kind::Discrete:
            for (double& d : s.values) d *= l;
            break;
    }
    s.dmin = dmin * l;
    s.dmax = dmax * l;
    return s;
}

void SizeDistribution::check() const {
    if (!(dmin > 0.0) || dmax < dmin)
        throw InputError("size distribution: need 0 < dmin <= dmax (got dmin " + std::to_string(dmin) + ", dmax " +
                         std::to_string(dmax) + ")");
    if (kind == Kind::Discrete) {
        if (values.empty() || values.size() != weights.size())
            throw InputError("size distribution 'discrete': values and weights must be non-empty and of equal length");
        for (double w : weights)
            if (w < 0) throw InputError("size distribution 'discrete': weights must be >= 0");
        if (std::accumulate(weights.begin(), weights.end(), 0.0) <= 0)
            throw InputError("size distribution 'discrete': weights sum to zero");
    }
    if ((kind == Kind::Normal || kind == Kind::LogNormal) && !(p2 >= 0.0))
        throw InputError("size distribution: standard deviation must be >= 0");
}

double SizeDistribution::sample(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    switch (kind) {
        case Kind::Constant: return p1;
        case Kind::Uniform: return p1 + (p2 - p1) * u(rng);
        case Kind::Normal:
        case Kind::LogNormal: {
            // truncated by rejection; Box-Muller written out so results do not depend on the library
            for (int t = 0; t < 10000; ++t) {
                const double u1 = 1.0 - u(rng), u2 = u(rng);
                const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
                const double d = kind == Kind::Normal ? p1 + p2 * z : std::exp(p1 + p2 * z);
                if (d >= dmin && d <= dmax) return d;
            }
            return std::clamp(kind == Kind::Normal ? p1 : std::exp(p1), dmin, dmax);
        }
        case Kind::Discrete: {
            const double tot = std::accumulate(weights.begin(), weights.end(), 0.0);
            double r = u(rng) * tot;
            for (std::size_t k = 0; k < values.size(); ++k) {
                if (r < weights[k]) return values[k];
                r -= weights[k];
            }
            return values.back();
        }
    }
    return p1;
}

// ---------------------------------------------------------------- insertion
// Places up to n particles at random in the inserter's region, none
// overlapping another (existing or new) particle; a hash grid of the
// particles near the region keeps each trial O(1).
long insertBatch(System& sys, InserterState& ins, long n) {
    if (n <= 0) return 0;
    const InsertionSpec& sp = ins.spec;
    Particles& p = sys.particles();
    Vec3 blo, bhi;
    sp.region.bounds(blo, bhi);
    double rmax = 0.5 * sp.diameter.largest();
    for (double r : p.radius) rmax = std::max(rmax, r);
    const double cs = 2.0 * rmax;
    blo.array() -= cs;
    bhi.array() += cs;
    auto key = [&](const Vec3& x) {
        const long ix = static_cast<long>(std::floor((x.x() - blo.x()) / cs));
        const long iy = static_cast<long>(std::floor((x.y() - blo.y()) / cs));
        const long iz = static_cast<long>(std::floor((x.z() - blo.z()) / cs));
        return (iz * 1000003L + iy) * 1000003L + ix;
    };
    std::unordered_map<long, std::vector<std::pair<Vec3, double>>> grid;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (((p.x[i].array() >= blo.array()) && (p.x[i].array() <= bhi.array())).all())
            grid[key(p.x[i])].push_back({p.x[i], p.radius[i]});
    long placed = 0;
    for (long k = 0; k < n; ++k) {
        const double r = 0.5 * sp.diameter.sample(ins.rng);
        bool ok = false;
        Vec3 c;
        for (int a = 0; a < sp.maxAttempts && !ok; ++a) {
            if (!sp.region.sample(ins.rng, r, c)) break;
            ok = true;
            const long ix = static_cast<long>(std::floor((c.x() - blo.x()) / cs));
            const long iy = static_cast<long>(std::floor((c.y() - blo.y()) / cs));
            const long iz = static_cast<long>(std::floor((c.z() - blo.z()) / cs));
            for (long dz = -1; dz <= 1 && ok; ++dz)
                for (long dy = -1; dy <= 1 && ok; ++dy)
                    for (long dx = -1; dx <= 1 && ok; ++dx) {
                        auto it = grid.find(((iz + dz) * 1000003L + iy + dy) * 1000003L + ix + dx);
                        if (it == grid.end()) continue;
                        for (const auto& q : it->second)
                            if ((q.first - c).squaredNorm() < (q.second + r) * (q.second + r)) {
                                ok = false;
                                break;
                            }
                    }
        }
        if (!ok) continue;
        sys.addParticle(c, r, sp.material, sp.velocity, Vec3::Zero(), sp.tag);
        grid[key(c)].push_back({c, r});
        ++placed;
    }
    return placed;
}

}  // namespace dem
