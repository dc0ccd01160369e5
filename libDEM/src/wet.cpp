// Wet contacts in the System: set-up of the liquid-bridge slot from WetConfig, the serial
// formation/rupture pass after each force pass, liquid of removed particles, water content,
// liquid balance and wet diagnostics. The formulas are the dem::bridge kernels
// (doc/liquid_bridges.md: Fisher 1926 / the paper's eq. 4, Willett et al. 2000, Rabinovich et
// al. 2005, Lian et al. 1993, Washino et al. 2017, Shi & McCarthy 2008).
//
// Liquid conservation: liquid only moves between films and bridge histories inside the pure
// functions form_bridge / rupture_bridge (and their wall variants), in one serial pass in
// list order (pairs by list position, then walls by near-wall entry), so a run takes the same
// decisions on 1 and T threads. A particle that leaves first ruptures its bridges, then its
// film goes to the `left` account (and to its OutletRecord).
#include "state.hpp"

#include "dem/bridge/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem {

namespace {

constexpr double kReachMargin = AdhesionLiquidBridge::reachMargin;  // reach = margin x largest rupture distance
constexpr double kInf = std::numeric_limits<double>::infinity();

// Neumaier-compensated sum (the balance is checked to 1e-12 over 10^4 terms).
struct Sum {
    double s = 0, c = 0;
    void add(double x) {
        const double t = s + x;
        if (std::abs(s) >= std::abs(x)) c += (s - t) + x;
        else c += (x - t) + s;
        s = t;
    }
    double value() const { return s + c; }
};

double waterVolumeRatio(double w, bridge::WaterContentBasis basis, double rhoSolid, double rhoLiquid,
                        const bridge::PendularLimit& limit) {
    try {
        return bridge::check_pendular(bridge::WaterContent{w, basis}, rhoSolid, rhoLiquid, limit);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("water content: ") + e.what());
    }
}

bridge::RuptureSplit parseSplit(const std::string& k) {
    if (k == "asContributed") return bridge::RuptureSplit::AsContributed;
    if (k == "equal") return bridge::RuptureSplit::Equal;
    throw InputError("wet: unknown ruptureSplit '" + k + "'; valid: asContributed, equal");
}

bridge::FilmTransfer parseTransfer(const std::string& k) {
    if (k == "capFraction") return bridge::FilmTransfer::CapFraction;
    if (k == "constantFraction") return bridge::FilmTransfer::ConstantFraction;
    throw InputError("wet: unknown filmTransfer '" + k + "'; valid: capFraction, constantFraction");
}

// Largest rupture distances a bridge can have with the films present (and those given to new
// particles): pair V <= 2 f_max L_max, wall V <= f_wall L_max.
void reachFromFilms(const System::State& s, double& pairReach, double& wallReach) {
    const WetState& w = *s.wet;
    double Lmax = 0.0, rmin = kInf, rmax = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        Lmax = std::max(Lmax, s.p.liquid[i]);
        rmin = std::min(rmin, s.p.radius[i]);
        rmax = std::max(rmax, s.p.radius[i]);
    }
    for (const InserterState& ins : s.inserters) {
        rmin = std::min(rmin, 0.5 * ins.spec.diameter.smallest());
        rmax = std::max(rmax, 0.5 * ins.spec.diameter.largest());
        if (s.cfg.wet.waterContent > 0.0) {
            const Material& M = s.materials[ins.spec.material];
            const double wv = waterVolumeRatio(s.cfg.wet.waterContent, s.cfg.wet.basis, M.density,
                                               s.cfg.wet.liquidDensity, s.cfg.wet.pendular);
            Lmax = std::max(Lmax, bridge::film_volume(0.5 * ins.spec.diameter.largest(), wv));
        }
    }
    pairReach = wallReach = 0.0;
    if (!(Lmax > 0.0) || !(rmax > 0.0)) return;
    for (const bridge::WetContactParams& P : w.rt.pair) {
        const bridge::FormationParams& f = P.formation;
        const double Vp = std::min(2.0 * bridge::film_fraction(f, rmin, rmax) * Lmax, f.max_bridge_volume);
        const double Vw = std::min(bridge::film_fraction(f, rmin, kInf) * Lmax, f.max_bridge_volume);
        pairReach = std::max(pairReach, kReachMargin * bridge::rupture_distance(Vp, f.contact_angle));
        wallReach = std::max(wallReach, kReachMargin * bridge::rupture_distance(Vw, f.contact_angle));
    }
}

// The first bridge of a material pair fixes the R* whose viscous coefficients at contact the
// force pass reuses (wet_slot_force; R* = R/2 as there). Serial pass only.
void keepContactViscous(WetRuntime& rt, int pm, double R) {
    bridge::ContactViscous& cv = rt.contactViscous[static_cast<std::size_t>(pm)];
    const bridge::ViscousParams& v = rt.pair[static_cast<std::size_t>(pm)].viscous;
    if (cv.Rstar < 0.0 && v.viscosity > 0.0) cv = bridge::contact_viscous(v, 0.5 * R);
}

}  // namespace

void wetUpdateRange(System::State& s, double pairReach, double wallReach) {
    WetState& w = *s.wet;
    if (pairReach <= w.pairRange && wallReach <= w.wallRange) return;
    w.pairRange = std::max(w.pairRange, pairReach);
    w.wallRange = std::max(w.wallRange, wallReach);
    for (PairCoeffs& c : s.coeffs) {
        c.adhesion[0] = w.pairRange;
        c.adhesion[1] = w.wallRange;
    }
    // the neighbour search reads these; a bridge formed now is listed (it touches), and every
    // later build keeps pairs within the new reach
    std::fill(s.extraRange.begin(), s.extraRange.end(), w.pairRange);
    s.maxExtraRange = w.pairRange;
    std::fill(s.wallRange.begin(), s.wallRange.end(), w.wallRange);
}

void wetSetup(System::State& s) {
    if (!s.kernel->adhesionEnabled || s.cfg.model.adhesion != AdhesionLiquidBridge::name) {
        s.wet.reset();
        return;
    }
    const WetConfig& c = s.cfg.wet;
    std::unique_ptr<WetState> old = std::move(s.wet);
    s.wet = std::make_unique<WetState>();
    WetState& w = *s.wet;
    if (old) {  // setup() called again: keep the accounts
        w.left = old->left;
        w.detached = old->detached;
        w.formations = old->formations;
        w.ruptures = old->ruptures;
        w.pairRange = old->pairRange;
        w.wallRange = old->wallRange;
    }
    w.historyOffset = s.kernel->adhesionOffset;
    w.split = parseSplit(c.ruptureSplit);
    bridge::CapillaryModel model;
    try {
        model = bridge::parse_capillary_model(c.capillary);
    } catch (const std::invalid_argument&) {
        throw InputError("wet: unknown capillary model '" + c.capillary +
                         "'; valid: " + std::string(bridge::capillary_model_keywords()));
    }
    bridge::LubricationModel lub;
    try {
        lub = bridge::parse_lubrication_model(c.lubrication);
    } catch (const std::invalid_argument&) {
        throw InputError("wet: unknown lubrication model '" + c.lubrication + "'; valid: none, wetFriction");
    }
    if (!(c.surfaceTension >= 0.0)) throw InputError("wet: surfaceTension must be >= 0 [N/m]");
    if (lub == bridge::LubricationModel::WetFriction && !(c.muWet >= 0.0))
        throw InputError("wet: muWet must be >= 0 with lubrication wetFriction");
    if (c.filmTransfer == "constantFraction" && !(c.transferFraction > 0.0 && c.transferFraction <= 0.5))
        throw InputError("wet: transferFraction must be in (0, 0.5]");
    if (c.minFilmVolume < 0.0 || c.minFilmThickness < 0.0 || c.maxBridgeVolume < 0.0)
        throw InputError("wet: minFilmVolume, minFilmThickness and maxBridgeVolume must be >= 0");
    const int nMat = s.nMat;
    auto theta = [&](int m) {
        const double t = m < static_cast<int>(c.materialContactAngle.size()) && c.materialContactAngle[m] >= 0.0
                             ? c.materialContactAngle[m]
                             : c.contactAngle;
        if (!(t >= 0.0 && t < 0.5 * pi))
            throw InputError("wet: contact angle of material " + std::to_string(m) + " must be in [0, pi/2) rad");
        return t;
    };
    w.rt.nMat = nMat;
    w.rt.pair.resize(static_cast<std::size_t>(nMat) * nMat);
    w.rt.contactViscous.assign(static_cast<std::size_t>(nMat) * nMat, bridge::ContactViscous{});
    w.rt.minFilmVolume = c.minFilmVolume;
    w.rt.minFilmThickness = c.minFilmThickness;
    w.rt.wallBridges = c.wallBridges;
    w.rt.lubrication = lub != bridge::LubricationModel::None;
    std::vector<double> thetas;
    for (int a = 0; a < nMat; ++a)
        for (int b = 0; b < nMat; ++b) {
            bridge::WetContactParams& P = w.rt.pair[a * nMat + b];
            const double th = 0.5 * (theta(a) + theta(b));
            // coarse graining (doc/coarse_graining.md): in the similar state of a parcel pair (radii,
            // gap and bridge volume^(1/3) x l) every capillary model gives l x the particle force and
            // the lubrication forces of eqs. (5)-(6) l x too (R*^2/h and R* ln(R*/h) with h_min x l);
            // stress similarity needs l^2 (Thakur, Ooi & Ahmadian 2016; Chan & Washino 2018): sigma and
            // eta x l. The thresholds on films follow the volume (l^3) and the thickness (l).
            const double l = s.materials.pairCoarseGraining(a, b);
            P.capillary.model = model;
            P.capillary.surface_tension = c.surfaceTension * l;
            P.capillary.contact_angle = th;
            P.capillary.rabinovich_tension_term = c.rabinovichTensionTerm;
            P.viscous.viscosity = c.viscosity * l;
            P.viscous.min_gap = c.minGap * l;
            P.viscous.normal = c.viscousNormal;
            P.viscous.tangential = c.viscousTangential;
            try {
                bridge::validate(P.viscous);
            } catch (const std::invalid_argument& e) {
                throw InputError(std::string("wet: ") + e.what());
            }
            P.formation.transfer = parseTransfer(c.filmTransfer);
            P.formation.fraction = c.transferFraction;
            P.formation.min_film_volume = c.minFilmVolume * l * l * l;
            P.formation.min_film_thickness = c.minFilmThickness * l;
            P.formation.max_bridge_volume = c.maxBridgeVolume > 0.0 ? c.maxBridgeVolume * l * l * l : kInf;
            P.formation.contact_angle = th;
            P.rupture_split = w.split;
            P.lubrication.model = lub;
            P.lubrication.mu_wet = c.muWet;
            P.lubrication.min_film_volume = c.minFilmVolume * l * l * l;
            P.lubrication.with_bridge = c.wetFrictionWithBridge;
            if (std::find(thetas.begin(), thetas.end(), th) == thetas.end()) thetas.push_back(th);
        }
    w.rt.cosTheta.resize(w.rt.pair.size());
    for (std::size_t k = 0; k < w.rt.pair.size(); ++k) w.rt.cosTheta[k] = std::cos(w.rt.pair[k].capillary.contact_angle);
    if (model == bridge::CapillaryModel::Toroidal && c.toroidalTable) {
        for (double th : thetas) {
            // tabulate up to V/R^3 = 2: the films of two particles at the
            // largest water content the pendular check admits (beyond the
            // default table's 0.1 every call fell back to the exact solve,
            // 9-11x the dry cost at w = 30 %)
            bridge::ToroidalTable::Options opt;
            opt.v_max = 2.0;
            opt.n_volume = 80;
            w.rt.tables.push_back(std::make_unique<bridge::ToroidalTable>(th, opt));
            for (bridge::WetContactParams& P : w.rt.pair)
                if (P.capillary.contact_angle == th) P.capillary.table = w.rt.tables.back().get();
        }
    }
    for (PairCoeffs& pc : s.coeffs) {
        pc.adhesion[0] = w.pairRange;
        pc.adhesion[1] = w.wallRange;
    }
    s.extraRange.assign(static_cast<std::size_t>(nMat) * nMat, w.pairRange);
    s.wallRange.assign(nMat, w.wallRange);
    s.maxExtraRange = w.pairRange;
    double pr, wr;
    reachFromFilms(s, pr, wr);
    wetUpdateRange(s, pr, wr);
}

void wetFilmOfNewParticle(System::State& s, Index i) {
    const WetConfig& c = s.cfg.wet;
    if (!(c.waterContent > 0.0)) return;
    const Material& M = s.materials[s.p.material[i]];
    const double wv = waterVolumeRatio(c.waterContent, c.basis, M.density, c.liquidDensity, c.pendular);
    s.p.liquid[i] = bridge::film_volume(s.p.radius[i], wv);
    if (s.wet && s.isSetup) {
        double pr, wr;
        reachFromFilms(s, pr, wr);
        wetUpdateRange(s, pr, wr);
    }
}

void wetPostForces(System::State& s) {
    WetState& w = *s.wet;
    Particles& p = s.p;
    double* L = p.liquid.data();
    const int H = s.H, off = w.historyOffset;
    constexpr int MW = System::State::maxWall;
    double pairReach = 0.0, wallReach = 0.0;
    const Index* start = s.start.data();
    const Index nRows = static_cast<Index>(s.listN);
    // particle-particle, in list order (thread lists are contiguous chunks of rows, in order; within
    // one the force pass lists the touching and the beyond-contact batches' events as they come, so
    // they are sorted first: the films then change in list order however the batches fell)
    for (std::vector<Index>& ev : w.pairEvents) {
        std::sort(ev.begin(), ev.end());
        Index i = 0;
        for (const Index k : ev) {
            i = static_cast<Index>(std::upper_bound(start + i, start + nRows + 1, k) - start) - 1;
            const Index j = s.nbr[k];
            double* h = &s.hist[static_cast<std::size_t>(k) * H];
            const bridge::BridgeState b = bridge::unpack(h + off);
            if (b.active) {
                const bridge::LiquidTransfer t = bridge::rupture_bridge(w.split, L[i], L[j], b);
                L[i] = t.film_i;
                L[j] = t.film_j;
                std::fill(h, h + H, 0.0);  // beyond s_c: not touching, the pair is gone
                s.active[k] = 0;
                ++w.ruptures;
            } else {
                const int pm = p.material[i] * w.rt.nMat + p.material[j];
                const bridge::WetContactParams& P = w.rt.pair[pm];
                bridge::LiquidTransfer t = bridge::form_bridge(P.formation, p.radius[i], p.radius[j], L[i], L[j], b);
                if (!t.bridge.active) continue;
                L[i] = t.film_i;
                L[j] = t.film_j;
                t.bridge.contact_force = bridge::bridge_contact_force(P, t.bridge, p.radius[i], p.radius[j], w.rt.cosTheta[pm]);
                bridge::pack(t.bridge, h + off);
                keepContactViscous(w.rt, pm, bridge::effective_radius(p.radius[i], p.radius[j]));
                ++w.formations;
                pairReach = std::max(pairReach, kReachMargin * t.bridge.rupture_gap);
            }
        }
    }
    // particle-wall (the wall holds no film: everything comes from and returns to i)
    for (const std::vector<WallEvent>& ev : w.wallEvents) {
        for (const WallEvent& e : ev) {
            const Index i = s.wallNear[e.q];
            if (e.m < 0) {  // the bridge's wall feature vanished: liquid back to the particle
                L[i] += e.volume;
                ++w.ruptures;
                continue;
            }
            double* h = &s.wallHist[(static_cast<std::size_t>(e.q) * MW + e.m) * H];
            const bridge::BridgeState b = bridge::unpack(h + off);
            if (b.active) {
                L[i] = bridge::rupture_wall_bridge(L[i], b).film_i;
                std::fill(h, h + H, 0.0);
                ++w.ruptures;
            } else {
                const int pm = p.material[i] * w.rt.nMat + e.wallMaterial;
                const bridge::WetContactParams& P = w.rt.pair[pm];
                bridge::LiquidTransfer t = bridge::form_wall_bridge(P.formation, p.radius[i], L[i], b);
                if (!t.bridge.active) continue;
                L[i] = t.film_i;
                t.bridge.contact_force = bridge::bridge_contact_force(P, t.bridge, p.radius[i], 0.0, w.rt.cosTheta[pm]);
                bridge::pack(t.bridge, h + off);
                keepContactViscous(w.rt, pm, bridge::effective_radius(p.radius[i], kInf));
                ++w.formations;
                wallReach = std::max(wallReach, kReachMargin * t.bridge.rupture_gap);
            }
        }
    }
    wetUpdateRange(s, pairReach, wallReach);
}

bool wetSceneHoldsNoLiquid(const System::State& s) {
    const WetState& w = *s.wet;
    if (w.rt.lubrication) return false;            // the films set the sliding friction
    if (w.formations != w.ruptures) return false;  // live bridges (pair and wall)
    const Particles& p = s.p;
    const double* L = p.liquid.data();
    const double* R = p.radius.data();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (L[i] > 0.0 && w.rt.formable(L[i], R[i])) return false;  // a film that can form a bridge
    return true;
}

void wetDetachRemoved(System::State& s) {
    WetState& w = *s.wet;
    if (s.toRemove.size() <= w.detached) return;
    Particles& p = s.p;
    double* L = p.liquid.data();
    const int H = s.H, off = w.historyOffset;
    constexpr int MW = System::State::maxWall;
    std::vector<GlobalId> ids(s.toRemove.begin() + static_cast<std::ptrdiff_t>(w.detached), s.toRemove.end());
    w.detached = s.toRemove.size();
    std::vector<GlobalId> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::uint8_t> gone(p.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (std::binary_search(sorted.begin(), sorted.end(), p.id[i])) gone[i] = 1, any = true;
    if (!any) return;
    // 1. their bridges rupture (liquid back to both films, in list order)
    if (s.start.size() == s.listN + 1 && s.listN <= p.size()) {
        auto rupture = [&](std::size_t i, Index k) {
            const Index j = s.nbr[k];
            double* h = &s.hist[static_cast<std::size_t>(k) * H + off];
            if (!(h[0] > 0.0)) return;
            const bridge::LiquidTransfer t = bridge::rupture_bridge(w.split, L[i], L[j], bridge::unpack(h));
            L[i] = t.film_i;
            L[j] = t.film_j;
            std::fill(h, h + bridge::bridge_history_size, 0.0);
            ++w.ruptures;
        };
        // The rows that can hold a pair of a leaving particle g: g's own, and those of the particles
        // whose position at the list build lay within the longest cut-off of g's (2 R_max + reach +
        // skin; bridged pairs appended beyond the scan's cut-off included): the cells of the build's
        // grid around g's. Their pairs with a leaving particle, in list order, are those a scan of
        // the whole list finds (as before; ~27 cells instead of every row).
        const std::size_t nRows = s.listN;
        const bool grid = s.cellOf.size() >= nRows && s.cellOrder.size() >= nRows &&
                          s.cellStart.size() == static_cast<std::size_t>(s.gridDims[0]) * s.gridDims[1] * s.gridDims[2] + 1 &&
                          s.gridDims[0] > 0;
        if (!grid) {
            for (std::size_t i = 0; i < nRows; ++i)
                for (Index k = s.start[i]; k < s.start[i + 1]; ++k)
                    if (gone[i] || gone[s.nbr[k]]) rupture(i, k);  // (before the history: most pairs stay)
        } else {
            double rmax = 0.0;
            for (double r : p.radius) rmax = std::max(rmax, r);
            const double D = 2.0 * rmax + s.maxExtraRange + s.skin;
            int reach[3];
            for (int d = 0; d < 3; ++d) {
                const double c = D * s.gridInv[d];
                reach[d] = c < s.gridDims[d] ? static_cast<int>(c) + 1 : s.gridDims[d];
            }
            const int nx = s.gridDims[0], ny = s.gridDims[1], nz = s.gridDims[2];
            std::vector<std::pair<Index, Index>> hits;  // (list position, row)
            auto scanRow = [&](Index i) {
                for (Index k = s.start[i]; k < s.start[i + 1]; ++k)
                    if (gone[i] || gone[s.nbr[k]]) hits.emplace_back(k, i);
            };
            for (std::size_t g = 0; g < nRows; ++g) {
                if (!gone[g]) continue;
                const Index c = s.cellOf[g];
                const int cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
                for (int z = std::max(cz - reach[2], 0); z <= std::min(cz + reach[2], nz - 1); ++z)
                    for (int y = std::max(cy - reach[1], 0); y <= std::min(cy + reach[1], ny - 1); ++y)
                        for (int x = std::max(cx - reach[0], 0); x <= std::min(cx + reach[0], nx - 1); ++x) {
                            const Index cell = (z * ny + y) * nx + x;
                            for (Index m = s.cellStart[cell]; m < s.cellStart[cell + 1]; ++m) scanRow(s.cellOrder[m]);
                        }
            }
            std::sort(hits.begin(), hits.end());
            hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
            for (const auto& hk : hits) rupture(static_cast<std::size_t>(hk.second), hk.first);
        }
        for (std::size_t q = 0; q < s.wallNear.size(); ++q) {
            const Index i = s.wallNear[q];
            if (!gone[i]) continue;
            for (int m = 0; m < s.wallCount[q]; ++m) {
                double* h = &s.wallHist[(q * MW + m) * H + off];
                if (!(h[0] > 0.0)) continue;
                L[i] = bridge::rupture_wall_bridge(L[i], bridge::unpack(h)).film_i;
                std::fill(h, h + bridge::bridge_history_size, 0.0);
                ++w.ruptures;
            }
        }
    }
    // 2. their films leave with them (recorded in the outlet log when an outlet took them)
    for (const GlobalId id : ids) {
        Index i = -1;
        for (std::size_t k = 0; k < p.size(); ++k)
            if (gone[k] && p.id[k] == id) {
                i = static_cast<Index>(k);
                break;
            }
        if (i < 0 || L[i] == 0.0) continue;
        w.left += L[i];
        for (std::size_t r = s.outletLog.size(); r-- > 0;)
            if (s.outletLog[r].id == id) {
                s.outletLog[r].liquid = L[i];
                break;
            }
        L[i] = 0.0;
    }
}

void wetWallDeactivated(System::State& s, int wall) {
    WetState& w = *s.wet;
    const int H = s.H, off = w.historyOffset;
    constexpr int MW = System::State::maxWall;
    for (std::size_t q = 0; q < s.wallNear.size(); ++q) {
        const Index i = s.wallNear[q];
        for (int m = 0; m < s.wallCount[q]; ++m) {
            if (s.wallKeys[q * MW + m].wall != wall) continue;
            double* h = &s.wallHist[(q * MW + m) * H + off];
            if (!(h[0] > 0.0)) continue;
            s.p.liquid[i] = bridge::rupture_wall_bridge(s.p.liquid[i], bridge::unpack(h)).film_i;
            std::fill(h, h + bridge::bridge_history_size, 0.0);
            ++w.ruptures;
        }
    }
}

void System::setWaterContent(double wc, bridge::WaterContentBasis basis, double liquidDensity,
                             const bridge::PendularLimit& limit) {
    State& s = *s_;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        const Material& M = s.materials[s.p.material[i]];
        s.p.liquid[i] = bridge::film_volume(s.p.radius[i], waterVolumeRatio(wc, basis, M.density, liquidDensity, limit));
    }
    if (s.wet && s.isSetup) {
        double pr, wr;
        reachFromFilms(s, pr, wr);
        wetUpdateRange(s, pr, wr);
        s.needRebuild = true;
    }
}

LiquidBalance System::liquidBalance() const {
    const State& s = *s_;
    Sum film, br;
    for (double l : s.p.liquid) film.add(l);
    LiquidBalance b;
    if (s.wet) {
        const int H = s.H, off = s.wet->historyOffset;
        if (s.start.size() == s.listN + 1)
            for (std::size_t k = 0; k < s.nbr.size(); ++k) {
                const double v = s.hist[k * H + off];
                if (v > 0.0) br.add(v);
            }
        for (std::size_t q = 0; q < s.wallNear.size(); ++q)
            for (int m = 0; m < s.wallCount[q]; ++m) {
                const double v = s.wallHist[(q * State::maxWall + m) * H + off];
                if (v > 0.0) br.add(v);
            }
        b.left = s.wet->left;
    }
    b.film = film.value();
    b.bridge = br.value();
    return b;
}

WetDiagnostics System::wetDiagnostics() const {
    const State& s = *s_;
    WetDiagnostics d;
    d.liquid = liquidBalance();
    if (!s.wet) return d;
    const WetState& w = *s.wet;
    d.formations = w.formations;
    d.ruptures = w.ruptures;
    const Particles& p = s.p;
    const int H = s.H, off = w.historyOffset;
    const double g = s.cfg.gravity.norm();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    double sumRatio = 0.0;
    std::vector<double> ratios;  // F / W per bridge (with a weight)
    if (s.start.size() == s.listN + 1 && s.listN <= p.size()) {
        for (std::size_t i = 0; i < s.listN; ++i)
            for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
                const double* h = &s.hist[static_cast<std::size_t>(k) * H + off];
                if (!(h[0] > 0.0)) continue;
                const Index j = s.nbr[k];
                ++d.bridges;
                pairs.emplace_back(i, j);
                const double gap = (p.x[i] - p.x[j]).norm() - p.radius[i] - p.radius[j];
                const bridge::WetContactParams& P = w.rt.at(p.material[i], p.material[j]);
                const double F = gap < h[3] ? bridge::capillary_force(P.capillary,
                                                                      bridge::effective_radius(p.radius[i], p.radius[j]),
                                                                      gap, h[0])
                                            : 0.0;
                const double weight = std::min(p.mass[i], p.mass[j]) * g;
                if (weight > 0.0) {
                    d.maxBridgeToWeight = std::max(d.maxBridgeToWeight, F / weight);
                    sumRatio += F / weight;
                    ratios.push_back(F / weight);
                }
            }
    }
    for (std::size_t q = 0; q < s.wallNear.size(); ++q)
        for (int m = 0; m < s.wallCount[q]; ++m)
            if (s.wallHist[(q * State::maxWall + m) * H + off] > 0.0) ++d.wallBridges;
    d.meanBridgeToWeight = d.bridges > 0 ? sumRatio / d.bridges : 0.0;
    if (!ratios.empty()) {
        std::sort(ratios.begin(), ratios.end());
        const std::size_t n = ratios.size();
        // nearest rank: the smallest value with at least q n values at or below it
        auto quantile = [&](double q) {
            const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
            return ratios[std::min(n, std::max<std::size_t>(rank, 1)) - 1];
        };
        d.minBridgeToWeight = ratios.front();
        d.p10BridgeToWeight = quantile(0.1);
        d.medianBridgeToWeight = quantile(0.5);
        d.p90BridgeToWeight = quantile(0.9);
        const double edges[5] = {0.01, 0.1, 1.0, 10.0, 100.0};
        for (double r : ratios) {
            std::size_t bin = 0;
            while (bin < 5 && r >= edges[bin]) ++bin;
            ++d.bridgeToWeightDecades[bin];
        }
    }
    const bridge::ClusterStats cs = bridge::bridge_clusters(p.size(), pairs);
    d.clusters = cs.clusters;
    d.largestCluster = cs.largest;
    return d;
}

}  // namespace dem
