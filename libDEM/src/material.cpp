#include "dem/material.hpp"

#include "dem/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem {

int MaterialTable::add(const Material& m) {
    if (!m.rigid && !(m.youngsModulus > 0.0))
        throw InputError("material '" + m.name + "': youngsModulus must be > 0 (or rigid = true)");
    if (!(m.poissonRatio >= 0.0 && m.poissonRatio < 0.5))
        throw InputError("material '" + m.name + "': poissonRatio must be in [0, 0.5)");
    if (m.density < 0.0) throw InputError("material '" + m.name + "': density must be >= 0");
    if (!(m.coarseGraining >= 1.0 && m.coarseGraining < 1e3))
        throw InputError("material '" + m.name + "': coarseGraining (the parcel's ratio l) must be in [1, 1000)");
    if (find(m.name) >= 0 && !m.name.empty())
        throw InputError("material '" + m.name + "' defined twice");
    const int n = size();
    std::vector<int> s((n + 1) * (n + 1), -1);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) s[a * (n + 1) + b] = set_[a * n + b];
    set_.swap(s);
    materials_.push_back(m);
    return n;
}

int MaterialTable::find(const std::string& name) const {
    for (int i = 0; i < size(); ++i)
        if (materials_[i].name == name) return i;
    return -1;
}

void MaterialTable::setPair(int a, int b, const PairProperties& p) {
    const int n = size();
    if (a < 0 || b < 0 || a >= n || b >= n)
        throw InputError("setPair: material index out of range (have " + std::to_string(n) + ")");
    pairs_.push_back(p);
    set_[a * n + b] = set_[b * n + a] = static_cast<int>(pairs_.size()) - 1;
}

double MaterialTable::pairCoarseGraining(int a, int b) const {
    return std::max(materials_.at(a).coarseGraining, materials_.at(b).coarseGraining);
}

const PairProperties& MaterialTable::pair(int a, int b) const {
    const int k = set_.at(a * size() + b);
    return k < 0 ? default_ : pairs_[k];
}

double restitutionBeta(double e) {
    if (e >= 1.0) return 0.0;
    const double l = std::log(e);
    return l / std::sqrt(l * l + pi * pi);
}

// Dimensionless Hertz impact (m = 1, k = 1, v0 = 1): x'' = -x^1.5 - d sqrt(1.5) x^(1/4) x'.
// S_n = 2 E* sqrt(R* x) = 1.5 k sqrt(x), hence c = d sqrt(m S_n) = d sqrt(1.5) x^(1/4).
double hertzRestitution(double d, bool clip) {
    const double c = d * std::sqrt(1.5);
    auto acc = [&](double x, double v) {
        if (x <= 0.0) return 0.0;
        double f = -x * std::sqrt(x) - c * std::sqrt(std::sqrt(x)) * v;
        if (clip && f > 0.0) f = 0.0;
        return f;
    };
    double x = 0.0, v = 1.0;
    const double h = 5e-4;
    for (int it = 0; it < 1000000; ++it) {
        const double k1x = v, k1v = acc(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
        const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (it > 10 && xn <= 0.0) {
            // linear interpolation of v at the crossing x = 0
            const double s = x / (x - xn);
            return -(v + s * (vn - v));
        }
        x = xn;
        v = vn;
    }
    return 0.0;
}

// The largest damping the calibration searches, and the smallest restitution it reaches with it.
constexpr double kMaxClippedDamping = 50.0;
double smallestClippedRestitution() {
    static const double e = hertzRestitution(kMaxClippedDamping, true);
    return e;
}

double calibratedHertzDamping(double e) {
    if (e >= 1.0) return 0.0;
    double lo = 0.0, hi = kMaxClippedDamping;  // e(d) decreases with d
    for (int it = 0; it < 48; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (hertzRestitution(mid, true) > e) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

std::vector<PairCoeffs> MaterialTable::derive(NormalKind normal) const {
    const int n = size();
    if (n == 0) throw InputError("no material defined: add at least one with materials().add(...)");
    std::vector<PairCoeffs> out(n * n);
    for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
            const Material& A = materials_[a];
            const Material& B = materials_[b];
            const PairProperties& p = pair(a, b);
            const std::string who = "material pair ('" + A.name + "', '" + B.name + "')";
            if (!(p.restitution > 0.0 && p.restitution <= 1.0))
                throw InputError(who + ": restitution must be in (0, 1], got " + std::to_string(p.restitution));
            if (p.friction < 0.0) throw InputError(who + ": friction must be >= 0");
            if (p.rollingFriction < 0.0) throw InputError(who + ": rollingFriction must be >= 0");
            PairCoeffs c;
            auto cE = [](const Material& m) { return m.rigid ? 0.0 : (1 - m.poissonRatio * m.poissonRatio) / m.youngsModulus; };
            auto cG = [](const Material& m) {
                return m.rigid ? 0.0 : 2 * (2 - m.poissonRatio) * (1 + m.poissonRatio) / m.youngsModulus;
            };
            const double sE = cE(A) + cE(B), sG = cG(A) + cG(B);
            if (A.rigid && B.rigid && normal == NormalKind::Hertz) {
                // two rigid bodies never meet in a scene (walls only touch particles)
                c.Estar = c.Gstar = 0.0;
            } else {
                c.Estar = sE > 0 ? 1.0 / sE : 0.0;
                c.Gstar = sG > 0 ? 1.0 / sG : 0.0;
            }
            c.kHertz = 4.0 / 3.0 * c.Estar;
            c.mdRatio = c.Gstar > 0 ? c.Estar / (4.0 * c.Gstar) : 0.0;
            // coarse graining: a linear spring's force k delta is similar (l^2) with k x l, as delta
            // scales with l; Hertz and Mindlin are similar with E, nu unchanged (stiffness ~ sqrt(R delta))
            const double l = pairCoarseGraining(a, b);
            c.kn = p.linearKn * l;
            c.kt = (p.linearKt > 0 ? p.linearKt : 2.0 / 7.0 * p.linearKn) * l;
            if (normal == NormalKind::Linear && !(c.kn > 0.0) && !(A.rigid && B.rigid))
                throw InputError(who + ": normal model 'linear' needs linearKn > 0");
            c.mu = p.friction;
            c.muRoll = p.rollingFriction;
            c.etaRoll = p.rollingDamping;
            c.clipNormal = !p.allowAttractiveDamping;
            if (p.damping == DampingMode::Restitution) {
                const double beta = restitutionBeta(p.restitution);
                if (normal == NormalKind::Hertz) {
                    // Tsuji et al. (1992) with the sqrt(5/6) of Antypov & Elliott (2011):
                    // c = -2 sqrt(5/6) beta sqrt(S m*) returns e exactly if the force may be attractive.
                    const double d = -2.0 * std::sqrt(5.0 / 6.0) * beta;
                    // the clipped force cannot dissipate more than the damping the calibration
                    // reaches: a smaller target would silently come out as that floor
                    if (c.clipNormal && p.restitution < smallestClippedRestitution())
                        throw InputError(who + ": restitution " + std::to_string(p.restitution) +
                                         " is below " + std::to_string(smallestClippedRestitution()) +
                                         ", the least a Hertz contact whose force is clipped at zero "
                                         "(allowAttractiveDamping false) reaches; allow the attractive "
                                         "damping or raise the restitution");
                    c.dampN = c.clipNormal ? calibratedHertzDamping(p.restitution) : d;
                    c.dampT = p.tangentialDamping ? d : 0.0;
                } else {
                    // linear spring-dashpot: e = exp(-pi zeta / sqrt(1 - zeta^2)) exactly (unclipped)
                    c.dampN = -2.0 * beta;
                    c.dampT = p.tangentialDamping ? -2.0 * beta : 0.0;
                }
            } else {
                if (p.cn < 0 || p.ct < 0) throw InputError(who + ": cn and ct must be >= 0");
                c.cn = p.cn;
                c.ct = p.tangentialDamping ? p.ct : 0.0;
            }
            if (normal == NormalKind::Hertz) {
                c.cnScale = c.dampN * std::sqrt(2.0 * c.Estar);
                c.ctScale = c.dampT * std::sqrt(8.0 * c.Gstar);
            } else {
                c.cnScale = c.dampN * std::sqrt(c.kn);
                c.ctScale = c.dampT * std::sqrt(c.kt);
            }
            for (int k = 0; k < 8; ++k) c.adhesion[k] = p.adhesion[k];
            out[a * n + b] = c;
        }
    }
    return out;
}

}  // namespace dem
