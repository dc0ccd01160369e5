#include "dem/system.hpp"

#include "state.hpp"
#include "dem/bridge/viscous.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace dem {

long insertBatch(System& sys, InserterState& ins, long n);  // insertion.cpp

void System::State::log(const std::string& m) const {
    if (cfg.log) cfg.log(m);
    else std::cerr << "libDEM: " << m << "\n";
}

System::System(SystemConfig cfg) : s_(std::make_unique<State>()) { s_->cfg = std::move(cfg); }
System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

const SystemConfig& System::config() const { return s_->cfg; }
MaterialTable& System::materials() { return s_->materials; }
WallSet& System::walls() { return s_->walls; }
System::State& System::state() { return *s_; }
Particles& System::particles() { return s_->p; }
const Particles& System::particles() const { return s_->p; }
std::size_t System::size() const { return s_->p.size(); }
std::size_t System::particleCount() const { return s_->p.size() - std::min(s_->p.size(), s_->toRemove.size()); }
bool System::leaving(Index i) const {
    return static_cast<std::size_t>(i) < s_->leaving.size() && s_->leaving[i] != 0;
}
double System::time() const { return s_->time; }
long System::stepCount() const { return s_->step; }
double System::dt() const { return s_->dt; }
TimeStepInfo System::timeStepInfo() const { return s_->tsInfo; }
const std::vector<OutletRecord>& System::outletLog() const { return s_->outletLog; }
long System::neighbourBuilds() const { return s_->builds; }
long System::neighbourBuildsAvoided() const { return s_->buildsAvoided; }
long System::contactCandidateBuilds() const { return s_->cand.builds; }
std::size_t System::neighbourPairs() const { return s_->nbr.size(); }
const std::string& System::lawName() const { return s_->lawName; }
void System::invalidateNeighbours() { s_->needRebuild = true; }
void System::setAdhesionData(const void* data) { s_->adhesionData = data; }

void System::setWallVelocity(int wall, const Vec3& v) {
    State& s = *s_;
    if (wall < 0 || wall >= s.walls.size()) throw InputError("setWallVelocity: no wall " + std::to_string(wall));
    s.walls.setVelocity(wall, v);
}

void System::setWallActive(int wall, bool active) {
    State& s = *s_;
    if (wall < 0 || wall >= s.walls.size()) throw InputError("setWallActive: no wall " + std::to_string(wall));
    // wet: a wall switched off loses its bridges now (the next build may drop the particle from the
    // near-wall list, and with it the history that holds the liquid)
    if (!active && s.wet && s.walls.active(wall)) wetWallDeactivated(s, wall);
    s.walls.setActive(wall, active);
    s.needRebuild = true;
}

double System::rayleighTime(double radius, double density, double E, double nu) {
    // Rayleigh wave time (e.g. Li et al. 2005; Thornton 2015):
    // dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))
    const double G = E / (2.0 * (1.0 + nu));
    return pi * radius * std::sqrt(density / G) / (0.1631 * nu + 0.8766);
}

double System::hertzContactTime(double Estar, double Reff, double meff, double v) {
    // Johnson (1985) sec. 11.4: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.9416 delta_max / v
    const double dmax = std::pow(15.0 * meff * v * v / (16.0 * Estar * std::sqrt(Reff)), 0.4);
    return 2.9416 * dmax / v;
}

namespace {

void checkTimeStep(System::State& s, bool announce) {
    // smallest Rayleigh time over the particles present (and the inserters to come)
    double tR = 0.0, rmin = 0.0;
    int mmin = -1;
    auto consider = [&](double r, int m) {
        if (m < 0 || m >= s.materials.size()) return;
        const Material& M = s.materials[m];
        if (M.rigid || M.density <= 0.0) return;
        const double t = System::rayleighTime(r, M.density, M.youngsModulus, M.poissonRatio);
        if (mmin < 0 || t < tR) {
            tR = t;
            rmin = r;
            mmin = m;
        }
    };
    for (std::size_t i = 0; i < s.p.size(); ++i) consider(s.p.radius[i], s.p.material[i]);
    for (const InserterState& ins : s.inserters)
        if (!ins.done) consider(0.5 * ins.spec.diameter.smallest(), ins.spec.material);
    if (mmin < 0) {
        if (s.cfg.dt <= 0.0)
            throw InputError("time step: config dt = 0 asks for a fraction of the Rayleigh time, but the scene has no "
                             "particles or inserters yet; give dt or add particles before setup()");
        s.dt = s.cfg.dt;
        s.tsInfo = TimeStepInfo{s.dt, 0, 0, 0};
        return;
    }
    // Viscous (lubrication) time of the liquid bridges, m*/c_n at the roughness gap h_min
    // (c_n = 6 pi eta R*^2 / h_min, the paper's eq. 5; smallest particle, against a wall
    // when wall bridges can form: R* = R, m* = m, else R* = R/2, m* = m/2). The explicit
    // viscous force makes v_rel <- v_rel (1 - dt/tV) per step: it overshoots for dt > tV and
    // grows without bound for dt > 2 tV (a very viscous liquid or a tiny h_min).
    double tV = 0.0;
    const WetConfig& wc = s.cfg.wet;
    if (s.cfg.model.adhesion == "liquidBridge" && wc.viscosity > 0.0 && wc.minGap > 0.0 &&
        (wc.viscousNormal || wc.viscousTangential)) {
        const bool wall = wc.wallBridges && s.walls.size() > 0;
        const double m = s.materials[mmin].density * 4.0 / 3.0 * pi * rmin * rmin * rmin;
        const double Rs = wall ? rmin : 0.5 * rmin, ms = wall ? m : 0.5 * m;
        // a parcel's bridges: eta and h_min x l (wet.cpp, coarse graining)
        const double l = s.materials[mmin].coarseGraining;
        const double eta = wc.viscosity * l, hMin = wc.minGap * l;
        const double cn = wc.viscousNormal ? bridge::viscous_normal_coefficient(Rs, 0.0, eta, hMin) : 0.0;
        const double ct = wc.viscousTangential ? bridge::viscous_tangential_coefficient(Rs, 0.0, eta, hMin) : 0.0;
        if (std::max(cn, ct) > 0.0) tV = ms / std::max(cn, ct);
    }
    if (s.cfg.dt <= 0.0 && s.dt <= 0.0) {
        s.dt = s.cfg.timeStepFraction * tR;
        if (tV > 0.0 && s.dt > 0.5 * tV) {
            s.dt = 0.5 * tV;
            std::ostringstream v;
            v.precision(4);
            v << "time step lowered to 0.5 x the viscous time of the liquid bridges " << tV << " s (viscosity "
              << wc.viscosity << " Pa s, minGap " << wc.minGap << " m, radius " << rmin << " m): "
              << s.dt / tR << " of the Rayleigh time";
            s.log(v.str());
        }
    } else if (s.cfg.dt > 0.0) {
        s.dt = s.cfg.dt;
    }
    if (tV > 0.0 && s.dt > tV * (1.0 + 1e-12)) {
        std::ostringstream e;
        e.precision(4);
        e << "time step " << s.dt << " s exceeds the viscous time of the liquid bridges m*/c_n = " << tV
          << " s (viscosity " << wc.viscosity << " Pa s, minGap " << wc.minGap << " m, radius " << rmin
          << " m, c_n = 6 pi eta R*^2/minGap): the explicit lubrication force would reverse the relative"
          << " velocity within one step (unstable beyond 2x); lower dt to <= " << 0.5 * tV
          << " s (or give dt 0 to have it chosen), or raise minGap";
        throw StabilityError(e.str());
    }
    const Material& M = s.materials[mmin];
    const PairCoeffs& c = s.pc(mmin, mmin);
    const double mass = M.density * 4.0 / 3.0 * pi * rmin * rmin * rmin;
    const double tH = c.Estar > 0 ? System::hertzContactTime(c.Estar, 0.5 * rmin, 0.5 * mass, s.cfg.characteristicVelocity) : 0.0;
    s.tsInfo = TimeStepInfo{s.dt, tR, tH, s.dt / tR};
    s.minRadiusChecked = rmin;
    std::ostringstream msg;
    msg.precision(4);
    msg << "time step " << s.dt << " s = " << s.dt / tR << " of the Rayleigh time " << tR << " s (radius " << rmin
        << " m, material '" << M.name << "'); Hertz contact time " << tH << " s at " << s.cfg.characteristicVelocity
        << " m/s (" << (tH > 0 ? tH / s.dt : 0.0) << " steps per contact)";
    if (s.dt > s.cfg.timeStepHardLimit * tR) {
        std::ostringstream e;
        e.precision(4);
        e << "time step " << s.dt << " s exceeds the hard limit " << s.cfg.timeStepHardLimit << " x Rayleigh time = "
          << s.cfg.timeStepHardLimit * tR << " s (Rayleigh time " << tR << " s for radius " << rmin
          << " m); lower dt (recommended <= " << s.cfg.timeStepFraction * tR << " s)";
        throw StabilityError(e.str());
    }
    if (s.dt > s.cfg.timeStepFraction * tR * (1.0 + 1e-12))
        s.log("warning: " + msg.str() + " - above the safety fraction " + std::to_string(s.cfg.timeStepFraction));
    else if (announce)
        s.log(msg.str());
}

}  // namespace

void System::setup() {
    State& s = *s_;
    s.kernel = &selectKernel(s.cfg.model);
    s.lawName = s.cfg.model.normal + "/" + s.cfg.model.tangential + "/" + s.cfg.model.rolling + "/" + s.cfg.model.adhesion;
    s.H = s.kernel->historySize;
    const NormalKind kind = s.cfg.model.normal == "linear" ? NormalKind::Linear : NormalKind::Hertz;
    s.coeffs = s.materials.derive(kind);
    s.nMat = s.materials.size();
    for (std::size_t i = 0; i < s.p.size(); ++i)
        if (s.p.material[i] >= s.nMat) throw InputError("particle " + std::to_string(s.p.id[i]) + ": unknown material");
    // adhesion reach: per material pair, at the largest radius present
    double rmax = 0.0;
    for (double r : s.p.radius) rmax = std::max(rmax, r);
    for (const InserterState& ins : s.inserters) rmax = std::max(rmax, 0.5 * ins.spec.diameter.largest());
    s.extraRange.assign(s.nMat * s.nMat, 0.0);
    s.wallRange.assign(s.nMat, 0.0);
    s.maxExtraRange = 0.0;
    if (s.kernel->adhesionEnabled) {
        for (int a = 0; a < s.nMat; ++a)
            for (int b = 0; b < s.nMat; ++b) {
                const double r = s.kernel->range(s.pc(a, b), rmax, rmax);
                s.extraRange[a * s.nMat + b] = r;
                s.maxExtraRange = std::max(s.maxExtraRange, r);
                s.wallRange[a] = std::max(s.wallRange[a], s.kernel->range(s.pc(a, b), rmax, 0.0));
            }
    }
    wetSetup(s);  // liquid bridges: parameter tables and reach (no-op for dry laws)
    s.requestedThreads = s.cfg.threads > 0 ? s.cfg.threads : omp_get_max_threads();
    s.nThreads = 1;
    if (s.cfg.skin > 0.0) s.skin = s.cfg.skin;
    else {
        double rmin = 0.0;
        for (double r : s.p.radius) rmin = rmin > 0 ? std::min(rmin, r) : r;
        for (const InserterState& ins : s.inserters)
            rmin = rmin > 0 ? std::min(rmin, 0.5 * ins.spec.diameter.smallest()) : 0.5 * ins.spec.diameter.smallest();
        // an empty scene (no particle, no inserter) runs with skin 0 until addParticle sets it
        s.skin = 0.4 * rmin;
    }
    s.wallActive.resize(s.walls.size());
    for (int w = 0; w < s.walls.size(); ++w) s.wallActive[w] = s.walls.active(w);
    checkTimeStep(s, true);
    s.isSetup = true;
    s.needRebuild = true;
    std::ostringstream m;
    m << "contact law " << s.lawName << ", " << s.nMat << " materials, " << s.p.size() << " particles, skin " << s.skin
      << " m, up to " << s.requestedThreads << " thread(s)";
    s.log(m.str());
}

GlobalId System::addParticle(const Vec3& x, double radius, int material, const Vec3& v, const Vec3& omega, int tag) {
    State& s = *s_;
    if (!(radius > 0.0)) throw InputError("addParticle: radius must be > 0");
    if (material < 0 || material >= s.materials.size())
        throw InputError("addParticle: material " + std::to_string(material) + " not defined (have " +
                         std::to_string(s.materials.size()) + ")");
    const Material& M = s.materials[material];
    if (!(M.density > 0.0)) throw InputError("addParticle: material '" + M.name + "' has no density");
    const double m = M.density * 4.0 / 3.0 * pi * radius * radius * radius;
    Particles& p = s.p;
    p.x.push_back(x);
    p.v.push_back(v);
    p.omega.push_back(omega);
    p.f.push_back(Vec3::Zero());
    p.torque.push_back(Vec3::Zero());
    p.fExt.push_back(Vec3::Zero());
    p.torqueExt.push_back(Vec3::Zero());
    p.radius.push_back(radius);
    p.mass.push_back(m);
    p.invMass.push_back(1.0 / m);
    p.invInertia.push_back(1.0 / (0.4 * m * radius * radius));
    p.material.push_back(material);
    p.id.push_back(s.nextId);
    p.tag.push_back(tag);
    p.liquid.push_back(0.0);
    wetFilmOfNewParticle(s, static_cast<Index>(p.size() - 1));
    s.x0.push_back(x);
    s.needRebuild = true;
    if (s.isSetup && radius < s.minRadiusChecked) checkTimeStep(s, false);
    if (s.isSetup && s.skin <= 0.0) {  // the first particle of a scene set up empty
        s.skin = 0.4 * radius;
        s.needRebuild = true;
    }
    return s.nextId++;
}

void System::removeParticle(GlobalId id) {
    s_->toRemove.push_back(id);
    s_->needRebuild = true;
}

void System::fixParticle(Index i) {
    Particles& p = s_->p;
    p.invMass.at(i) = 0.0;
    p.invInertia.at(i) = 0.0;
    p.v[i].setZero();
    p.omega[i].setZero();
}

Index System::indexOf(GlobalId id) const {
    const Particles& p = s_->p;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] == id) return static_cast<Index>(i);
    return -1;
}

void System::setExternalForce(Index i, const Vec3& f) { s_->p.fExt.at(i) = f; }
void System::setExternalTorque(Index i, const Vec3& t) { s_->p.torqueExt.at(i) = t; }

int System::addOutlet(const Region& region, const std::string& name) {
    s_->outlets.push_back(region);
    s_->outletNames.push_back(name);
    return static_cast<int>(s_->outlets.size()) - 1;
}

void System::addInserter(const InsertionSpec& spec) {
    State& s = *s_;
    spec.diameter.check();
    if (spec.material < 0 || spec.material >= s.materials.size())
        throw InputError("inserter '" + spec.name + "': material " + std::to_string(spec.material) + " not defined");
    if (spec.count < 0 || spec.rate < 0) throw InputError("inserter '" + spec.name + "': count and rate must be >= 0");
    InserterState ins;
    ins.spec = spec;
    ins.rng.seed(spec.seed);
    ins.nextTime = spec.start;
    s.inserters.push_back(ins);
    InserterState& me = s.inserters.back();
    if (spec.rate == 0.0 && spec.start <= s.time) {
        const long got = insertBatch(*this, me, spec.count);
        me.inserted = got;
        me.done = true;
        if (got < spec.count)
            s.log("warning: inserter '" + spec.name + "' placed " + std::to_string(got) + " of " +
                  std::to_string(spec.count) + " particles (region too full)");
    }
}

namespace {

void runInserters(System& sys, System::State& s) {
    for (InserterState& ins : s.inserters) {
        if (ins.done || s.time + 0.5 * s.dt < ins.nextTime) continue;
        const InsertionSpec& sp = ins.spec;
        if (sp.rate == 0.0) {
            ins.inserted = insertBatch(sys, ins, sp.count);
            ins.done = true;
            continue;
        }
        const double interval = sp.interval > 0 ? sp.interval : 100.0 * s.dt;
        const long target = std::min<long>(sp.count, static_cast<long>(std::ceil(sp.rate * (ins.nextTime - sp.start + interval))));
        if (target > ins.inserted) ins.inserted += insertBatch(sys, ins, target - ins.inserted);
        ins.nextTime += interval;
        if (ins.inserted >= sp.count) ins.done = true;
    }
}

[[noreturn]] void reportBad(System::State& s, Index i, const std::string& what, const std::string& cause) {
    const Particles& p = s.p;
    std::ostringstream m;
    m.precision(6);
    m << what << " at t = " << s.time << " s (step " << s.step << "): particle id " << p.id[i] << " at ("
      << p.x[i].transpose() << "), radius " << p.radius[i] << "; neighbours in contact:";
    int shown = 0;
    for (std::size_t j = 0; j < p.size() && shown < 12; ++j) {
        if (j == static_cast<std::size_t>(i)) continue;
        const double d = (p.x[i] - p.x[j]).norm();
        const double delta = p.radius[i] + p.radius[j] - d;
        if (delta > 0 || !std::isfinite(d)) {
            m << " id " << p.id[j] << " (overlap/min R = " << delta / std::min(p.radius[i], p.radius[j]) << ")";
            ++shown;
        }
    }
    if (shown == 0) m << " none";
    m << ". Likely cause: " << cause;
    throw StabilityError(m.str());
}

void guard(System::State& s, bool bad) {
    const Particles& p = s.p;
    const std::string cause = "time step too large for the stiffness (dt = " + std::to_string(s.dt) +
                              " s, Rayleigh time " + std::to_string(s.tsInfo.rayleigh) +
                              " s), an impact faster than the stiffness allows, or a particle placed inside another/a wall";
    if (bad) {
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite())
                reportBad(s, static_cast<Index>(i), "NaN/Inf in the particle state", cause);
    }
    if (s.maxOverlapRatio > s.cfg.maxOverlapRatio) {
        // find the pair
        for (std::size_t i = 0; i < p.size(); ++i)
            for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
                const Index j = s.nbr[k];
                const double delta = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
                if (delta / std::min(p.radius[i], p.radius[j]) > s.cfg.maxOverlapRatio)
                    reportBad(s, static_cast<Index>(i),
                              "overlap beyond the bound maxOverlapRatio = " + std::to_string(s.cfg.maxOverlapRatio) +
                                  " (max " + std::to_string(s.maxOverlapRatio) + ")",
                              cause);
            }
        std::ostringstream m;
        m << "wall overlap beyond the bound maxOverlapRatio = " << s.cfg.maxOverlapRatio << " (max "
          << s.maxOverlapRatio << ") at t = " << s.time << " s; particles near walls:";
        std::vector<WallContactPoint> buf;
        for (Index i : s.wallNear) {
            buf.clear();
            s.walls.query(p.x[i], p.radius[i], 0.0, buf);
            for (const WallContactPoint& pt : buf)
                if ((p.radius[i] - pt.distance) / p.radius[i] > s.cfg.maxOverlapRatio)
                    m << " id " << p.id[i] << " with wall '" << s.walls.name(pt.wall) << "'";
        }
        m << ". Likely cause: " << cause;
        throw StabilityError(m.str());
    }
}

// The second half kick of the velocity Verlet step (eqs. 7-8) for particle i; returns 1 if its state
// is then NaN/Inf (the guard's test). Called by the kick loop and, deferred, by the next step's
// kick-and-drift loop: one expression for both, so the deferral keeps the bits.
inline int secondHalfKick(Vec3* V, Vec3* W, const Vec3* X, const Vec3* F, const Vec3* T, const double* IM,
                          const double* II, double hdt, Index i) {
    V[i] += (hdt * IM[i]) * F[i];
    W[i] += (hdt * II[i]) * T[i];
    return std::isfinite(V[i].x() + V[i].y() + V[i].z() + X[i].x() + X[i].y() + X[i].z()) ? 0 : 1;
}

}  // namespace

// From this many particles the drift writes the force pass's gather array with non-temporal
// stores (streamHot, state.hpp): 65,536 entries are 8 MB, and the step streams ~600 B per particle
// (~40 MB), beyond the last-level cache of the machines measured (32 MB).
constexpr Index kStreamHotFrom = 65536;

namespace {

// What the kick-and-drift loop measured
struct DriftBounds {
    bool sameList = false;    // the arrays are those of the list's build (x0 is theirs)
    bool candidates = false;  // contact candidates in use and built for these arrays
    double maxd2 = 0.0;       // largest squared displacement since the list's build
    double maxc2 = 0.0;       // ... of a slow particle since the candidates' build
    int badKick = 0;          // particles NaN/Inf after the deferred second half kick
};

// Velocity Verlet (the paper's eqs. 7-8): the previous step's deferred second half kick (kick2),
// this step's first half kick and the drift, in one pass over the particle arrays. The pass also
// fills the force pass's gather array and, on one thread, starts the forces from gravity and the
// external force (the force pass skips both unless a list build came in between: State::hotFresh,
// forceInit).
DriftBounds kickAndDrift(System::State& s, bool kick2, double dt, double hdt) {
    Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    const int nt = s.nThreads;
    double maxd2 = 0.0;
    const bool sameList = s.x0.size() == p.size();
    HotParticle* hot = s.hot.size() == p.size() ? s.hot.data() : nullptr;
    const bool initForce = nt == 1;
    const Vec3 grav = s.cfg.gravity;
    // contact candidates in use: the largest displacement of a slow particle since their build
    const bool cand = s.cand.on && s.cand.x.size() == p.size();
    const Vec3* xc = s.cand.x.data();
    const std::uint8_t* mobile = s.cand.mobile.data();
    double maxc2 = 0.0;
    // the arrays as raw pointers, private to each thread: through the vectors the loop reloaded
    // every array's address after each store
    Vec3* X = p.x.data();
    Vec3* V = p.v.data();
    Vec3* W = p.omega.data();
    Vec3* F = p.f.data();
    Vec3* T = p.torque.data();
    const Vec3* X0 = sameList ? s.x0.data() : nullptr;
    const Vec3* FE = p.fExt.data();
    const Vec3* TE = p.torqueExt.data();
    const double* M = p.mass.data();
    const double* IM = p.invMass.data();
    const double* II = p.invInertia.data();
    const HotSource src(p);
    int badKick = 0;
#if defined(__AVX512F__)
    const bool streamHotEntries = hot && N >= kStreamHotFrom;
#endif
#pragma omp parallel num_threads(nt) reduction(max : maxd2, maxc2) reduction(+ : badKick) \
    firstprivate(X, V, W, F, T, X0, FE, TE, M, IM, II, xc, mobile, hot, src)
    {
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < N; ++i) {
            if (kick2) badKick += secondHalfKick(V, W, X, F, T, IM, II, hdt, i);
            V[i] += (hdt * IM[i]) * F[i];
            W[i] += (hdt * II[i]) * T[i];
            X[i] += dt * V[i];
            if (sameList) maxd2 = std::max(maxd2, (X[i] - X0[i]).squaredNorm());
            if (cand) maxc2 = std::max(maxc2, mobile[i] ? 0.0 : (X[i] - xc[i]).squaredNorm());
            if (hot) {
#if defined(__AVX512F__)
                if (streamHotEntries) streamHot(hot[i], src, i);
                else
#endif
                    fillHot(hot[i], src, i);
            }
            if (initForce) {
                F[i] = M[i] * grav + FE[i];
                T[i] = TE[i];
            }
        }
#if defined(__AVX512F__)
        if (streamHotEntries) _mm_sfence();  // this thread's streamed entries, before the force pass reads them
#endif
    }
    s.hotFresh = hot != nullptr;
    s.forceInit = initForce;
    return DriftBounds{sameList, cand, maxd2, maxc2, badKick};
}

// The contact candidates expire when a slow particle moved half their reach since their build
void expireContactCandidates(System::State& s, const DriftBounds& drift) {
    if (drift.candidates) {
        ++s.cand.stepsSinceBuild;
        // a margin of 1e-3 for the round-off of the bound (contact_candidates.cpp)
        const double half = 0.4995 * s.cand.reach;
        if (!(drift.maxc2 < half * half)) s.cand.expired = true;
    } else if (s.cand.on) {
        s.cand.expired = true;  // particles appended: the candidates no longer match the arrays
    }
}

// Moves the walls by a step; a wall switched on or off asks for a list build, and the fastest
// active wall's travel counts towards the next one
void advanceWalls(System::State& s, double dt) {
    s.walls.advance(dt);
    double vw = 0.0;
    if (static_cast<int>(s.wallActive.size()) != s.walls.size()) {
        s.wallActive.resize(s.walls.size(), 2);
        s.needRebuild = true;
    }
    for (int w = 0; w < s.walls.size(); ++w) {
        const bool a = s.walls.active(w);
        if (a) vw = std::max(vw, s.walls.velocity(w).norm());
        if (s.wallActive[w] != static_cast<std::uint8_t>(a)) {
            s.wallActive[w] = a;
            s.needRebuild = true;
        }
    }
    s.wallDisp += vw * dt;
}

// A particle that enters an outlet is recorded now and dropped from the arrays at the next list
// build (it falls freely below the outlet meanwhile), so outflow does not force a rebuild every
// few steps
void recordOutletEntries(System::State& s, double dt) {
    const Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    if (s.leaving.size() != p.size()) s.leaving.resize(p.size(), 0);  // appended particles only
    // a centre outside an outlet's bounding box is not in it: the exact test only inside
    const std::size_t nOut = s.outlets.size();
    Vec3 blo[4], bhi[4];
    for (std::size_t o = 0; o < std::min<std::size_t>(nOut, 4); ++o) {
        s.outlets[o].bounds(blo[o], bhi[o]);
        const Vec3 pad = Vec3::Constant(1e-9 * (1.0 + (bhi[o] - blo[o]).norm()));  // round-off of bounds()
        blo[o] -= pad;
        bhi[o] += pad;
    }
    auto inBox = [&](std::size_t o, const Vec3& x) {
        return o >= 4 || ((x.array() >= blo[o].array()).all() && (x.array() <= bhi[o].array()).all());
    };
    for (Index i = 0; i < N; ++i) {
        if (s.leaving[i]) continue;
        for (std::size_t o = 0; o < nOut; ++o)
            if (inBox(o, p.x[i]) && s.outlets[o].contains(p.x[i])) {
                s.outletLog.push_back(OutletRecord{s.time + dt, p.id[i], p.mass[i], 2.0 * p.radius[i], static_cast<int>(o)});
                s.toRemove.push_back(p.id[i]);
                s.leaving[i] = 1;
                break;
            }
    }
}

// The contact forces of the step: a wet law in a scene without liquid (w = 0, or every film below
// the formation threshold, and no bridge) runs the dry law's pass, the wet law's results at the
// dry cost
void contactForces(System::State& s) {
    if (s.wet && s.kernel->forcesWithoutLiquid && s.cfg.dryPassWithoutLiquid && wetSceneHoldsNoLiquid(s)) {
        s.wet->rt.liquid = s.p.liquid.data();  // (as the wet pass sets it for the serial pass)
        for (auto& e : s.wet->pairEvents) e.clear();
        for (auto& e : s.wet->wallEvents) e.clear();
        s.kernel->forcesWithoutLiquid(s);
    } else {
        s.kernel->forces(s);
    }
}

// The second half kick of every particle, on nt threads; returns how many are NaN/Inf after it
int secondHalfKicks(System::State& s, double hdt, int nt) {
    Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    Vec3* X = p.x.data();
    Vec3* V = p.v.data();
    Vec3* W = p.omega.data();
    Vec3* F = p.f.data();
    Vec3* T = p.torque.data();
    const double* IM = p.invMass.data();
    const double* II = p.invInertia.data();
    int bad = 0;
#pragma omp parallel for num_threads(nt) schedule(static) reduction(+ : bad) firstprivate(X, V, W, F, T, IM, II)
    for (Index i = 0; i < N; ++i) bad += secondHalfKick(V, W, X, F, T, IM, II, hdt, i);
    return bad;
}

}  // namespace

void System::step(long n) {
    State& s = *s_;
    if (!s.isSetup) setup();
    // The second half kick of step k and the first of step k + 1 use the same forces, so within
    // one call the first is deferred into the next step's kick-and-drift loop: one pass over the
    // particle arrays less per step, the same operations in the same order (the same bits). Not
    // across a call's end, an inserter's step (it changes the arrays in between) or an overlap
    // beyond the bound (the guard reports the state of the step that had it). A particle that is
    // NaN/Inf after the deferred kick is reported by the guard after that loop.
    bool kickDeferred = false;
    for (long it = 0; it < n; ++it) {
        if (!s.inserters.empty()) runInserters(*this, s);
        const double dt = s.dt;
        const double hdt = 0.5 * dt;
        const int nt = s.nThreads;  // the drift's (a list build may change s.nThreads)
        const DriftBounds drift = kickAndDrift(s, kickDeferred, dt, hdt);
        if (drift.badKick) guard(s, true);
        expireContactCandidates(s, drift);
        if (s.walls.size() > 0) advanceWalls(s, dt);
        if (!s.outlets.empty()) recordOutletEntries(s, dt);
        s.lastMaxDisp = drift.sameList ? std::sqrt(drift.maxd2) : 1e300;
        // wet: particles about to leave rupture their bridges and take their film along
        if (s.wet && s.toRemove.size() > s.wet->detached) wetDetachRemoved(s);
        if (s.needRebuild || (s.lastMaxDisp + s.wallDisp > 0.5 * s.skin && !listStillValid(s))) buildNeighbourList(s);
        if (s.wet && s.toRemove.empty()) s.wet->detached = 0;
        contactForces(s);
        if (s.wet) wetPostForces(s);  // bridge formation and rupture, serial, in list order
        // second half kick, deferred into the next step's first loop when it may be
        const bool insertersDone = std::all_of(s.inserters.begin(), s.inserters.end(),
                                               [](const InserterState& ins) { return ins.done; });
        kickDeferred = it + 1 < n && insertersDone && !(s.maxOverlapRatio > s.cfg.maxOverlapRatio);
        const int bad = kickDeferred ? 0 : secondHalfKicks(s, hdt, nt);
        s.time += dt;
        ++s.step;
        if (!kickDeferred && (bad || s.maxOverlapRatio > s.cfg.maxOverlapRatio)) guard(s, bad > 0);
    }
}

Diagnostics System::diagnostics() const {
    const State& s = *s_;
    const Particles& p = s.p;
    Diagnostics d;
    d.particles = particleCount();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double m = p.invMass[i] > 0 ? p.mass[i] : 0.0;
        const double I = p.invInertia[i] > 0 ? 1.0 / p.invInertia[i] : 0.0;
        d.kineticTranslational += 0.5 * m * p.v[i].squaredNorm();
        d.kineticRotational += 0.5 * I * p.omega[i].squaredNorm();
        d.potential -= m * s.cfg.gravity.dot(p.x[i]);
        d.momentum += m * p.v[i];
        d.angularMomentum += p.x[i].cross(m * p.v[i]) + I * p.omega[i];
    }
    if (s.isSetup && s.kernel) d.elastic = s.kernel->elasticEnergy(s);
    double sum = 0.0;
    if (s.start.size() == p.size() + 1) {
        for (std::size_t i = 0; i < p.size(); ++i)
            for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
                const Index j = s.nbr[k];
                const double delta = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
                if (delta > 0.0) {
                    const double r = delta / std::min(p.radius[i], p.radius[j]);
                    ++d.contacts;
                    sum += r;
                    d.maxOverlapRatio = std::max(d.maxOverlapRatio, r);
                }
            }
    }
    std::vector<WallContactPoint> buf;
    for (Index i : s.wallNear) {
        buf.clear();
        s.walls.query(p.x[i], p.radius[i], 0.0, buf);
        for (const WallContactPoint& pt : buf) {
            const double delta = p.radius[i] - pt.distance;
            if (delta > 0.0) {
                ++d.wallContacts;
                sum += delta / p.radius[i];
                d.maxOverlapRatio = std::max(d.maxOverlapRatio, delta / p.radius[i]);
            }
        }
    }
    const long all = d.contacts + d.wallContacts;
    d.meanOverlapRatio = all > 0 ? sum / all : 0.0;
    d.coordination = p.size() > 0 ? 2.0 * d.contacts / p.size() : 0.0;
    return d;
}

std::vector<ContactRecord> System::contacts() const {
    const State& s = *s_;
    const Particles& p = s.p;
    std::vector<ContactRecord> out;
    if (s.start.size() != p.size() + 1) return out;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = s.start[i]; k < s.start[i + 1]; ++k)
            if (s.active[k]) {
                ContactRecord r;
                r.id1 = p.id[i];
                r.id2 = p.id[s.nbr[k]];
                r.history.assign(s.hist.begin() + static_cast<std::size_t>(k) * s.H,
                                 s.hist.begin() + static_cast<std::size_t>(k + 1) * s.H);
                out.push_back(std::move(r));
            }
    return out;
}

}  // namespace dem
