// The contact network's evaluation, one template per contact law (instantiated with the force
// loop's laws in forces.cpp, reached through KernelSet::network). Read-only: every contact is
// evaluated by the law's slots on a copy of its history, with the geometry built as the force
// pass builds it (forces.cpp), so the forces are the law's at the current configuration; the
// contact normal force (normal slot), the friction (tangential slot, with the wet friction of the
// adhesion slot) and the bridge force (adhesion slot) are kept apart.
#pragma once

#include "dem/contact_network.hpp"
#include "state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dem {

template <class Law>
void networkKernel(const System::State& s, const Region* within, std::vector<NetworkContact>& out) {
    using NL = typename Law::Normal;
    using TL = typename Law::Tangential;
    using A = typename Law::Adhesion;
    constexpr int H = Law::historySize;
    constexpr int HA = Law::historyT + Law::historyR;
    constexpr int MW = System::State::maxWall;
    const Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    out.clear();
    if (s.start.size() != p.size() + 1) return;  // no neighbour list yet (before the first step)
    const void* user = s.adhesionData;
    bool wetFilms = false;  // the adhesion slot has its tables (a wet scene)
    if constexpr (A::enabled) {
        if (s.wet) {
            // the slot reads the films through this view; the force pass refreshes it before it
            // runs, and so does this one (particles added since may have moved the array)
            const_cast<WetState&>(*s.wet).rt.liquid = p.liquid.data();
            user = &s.wet->rt;
            wetFilms = true;
        }
    }
    double hcopy[H + 1];

    // The slots of one contact; fills the forces of `nc`. g: geometry and kinematics as set by
    // the force pass; h: the contact's history (copied, never written back).
    auto evaluate = [&](ContactGeometry& g, const PairCoeffs& c, const double* h, NetworkContact& nc) {
        std::copy(h, h + H, hcopy);
        if (g.delta > 0.0) {
            g.dampScale = NL::dampingScale(g);
            double fe;
            const double fn = NL::force(g, c, fe);
            PairCoeffs cw = c;
            if constexpr (A::enabled) {
                if (wetFilms) cw.mu = A::friction(g, c, hcopy + HA);
            }
            const Vec3 ft = TL::template force<NL>(g, cw, fn, hcopy);
            nc.normalForce = fn;
            nc.tangentialForce = ft.norm();
        }
        if constexpr (A::enabled) {
            if (wetFilms && hcopy[HA] > 0.0) {
                ContactForce bf;
                A::apply(g, c, hcopy + HA, bf);
                nc.bridgeForce = bf.fn;
                nc.bridge = true;
            }
        }
    };
    auto selected = [&](const Vec3& point) { return !within || within->contains(point, 0.0); };
    auto leaving = [&](Index i) { return static_cast<std::size_t>(i) < s.leaving.size() && s.leaving[i] != 0; };

    // particle-particle: the half list, in list order
    for (Index i = 0; i < N; ++i) {
        if (leaving(i)) continue;
        for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
            const Index j = s.nbr[k];
            if (leaving(j) || !s.active[k]) continue;  // active: touching or bridged at the last pass
            const Vec3 dx = p.x[i] - p.x[j];
            const double d = dx.norm();
            if (!(d > 0.0)) continue;
            ContactGeometry g;
            g.n = dx / d;
            g.delta = p.radius[i] + p.radius[j] - d;
            const double* h = s.hist.data() + static_cast<std::size_t>(k) * H;
            const bool bridged = A::enabled && H > 0 && h[HA] > 0.0;
            if (!(g.delta > 0.0) && !bridged) continue;
            const double ci = p.radius[i] - 0.5 * g.delta;
            const Vec3 point = p.x[i] - ci * g.n;
            if (!selected(point)) continue;
            g.Reff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
            g.invMi = p.invMass[i];
            g.invMj = p.invMass[j];
            g.meff = 1.0 / (g.invMi + g.invMj);
            g.a = std::sqrt(g.Reff * std::max(g.delta, 0.0));
            const double cj = p.radius[j] - 0.5 * g.delta;
            g.vrel = p.v[i] - p.v[j] - (ci * p.omega[i] + cj * p.omega[j]).cross(g.n);
            g.vn = g.vrel.dot(g.n);
            g.vt = g.vrel - g.vn * g.n;
            g.wrel = p.omega[i] - p.omega[j];
            g.Ri = p.radius[i];
            g.Rj = p.radius[j];
            g.invIi = p.invInertia[i];
            g.invIj = p.invInertia[j];
            g.dt = s.dt;
            g.i = i;
            g.j = j;
            g.mi = p.material[i];
            g.mj = p.material[j];
            g.user = user;
            NetworkContact nc;
            nc.id1 = p.id[i];
            nc.id2 = p.id[j];
            nc.x1 = p.x[i];
            nc.x2 = p.x[j];
            nc.point = point;
            nc.normal = g.n;
            nc.overlap = g.delta;
            evaluate(g, s.pc(p.material[i], p.material[j]), h, nc);
            out.push_back(nc);
        }
    }

    // particle-wall: the particles near a wall at the last build, queried as the force pass does
    static const double zero[H + 1] = {};
    std::vector<WallContactPoint> buf;
    for (std::size_t q = 0; q < s.wallNear.size(); ++q) {
        const Index i = s.wallNear[q];
        if (leaving(i)) continue;
        bool bridged = false;
        if constexpr (A::enabled && H > 0) {
            for (int m = 0; m < s.wallCount[q]; ++m) bridged |= s.wallHist[(q * MW + m) * H + HA] > 0.0;
        }
        const double Ri = p.radius[i];
        buf.clear();
        s.walls.query(p.x[i], Ri, bridged ? s.wallRange[p.material[i]] : 0.0, buf);
        for (const WallContactPoint& pt : buf) {
            if (pt.material < 0 || pt.material >= s.nMat) continue;
            const double* h = zero;
            for (int m = 0; m < s.wallCount[q] && H > 0; ++m) {
                const WallKey& key = s.wallKeys[q * MW + m];
                if (key.wall == pt.wall && key.feature == pt.feature) h = &s.wallHist[(q * MW + m) * H];
            }
            ContactGeometry g;
            g.n = pt.normal;
            g.delta = Ri - pt.distance;
            if (!(g.delta > 0.0) && !(A::enabled && H > 0 && h[HA] > 0.0)) continue;
            const double ci = Ri - 0.5 * g.delta;
            const Vec3 point = p.x[i] - ci * g.n;
            if (!selected(point)) continue;
            g.Reff = Ri;
            g.invMi = p.invMass[i];
            g.invMj = 0.0;
            g.meff = 1.0 / g.invMi;
            g.a = g.delta > 0.0 ? std::sqrt(Ri * g.delta) : 0.0;
            g.vrel = p.v[i] - ci * p.omega[i].cross(g.n) - pt.wallVelocity;
            g.vn = g.vrel.dot(g.n);
            g.vt = g.vrel - g.vn * g.n;
            g.wrel = p.omega[i];
            g.Ri = Ri;
            g.Rj = 0.0;
            g.invIi = p.invInertia[i];
            g.invIj = 0.0;
            g.dt = s.dt;
            g.i = i;
            g.wall = pt.wall;
            g.mi = p.material[i];
            g.mj = pt.material;
            g.user = user;
            NetworkContact nc;
            nc.id1 = p.id[i];
            nc.wall = pt.wall;
            nc.x1 = p.x[i];
            nc.x2 = pt.point;
            nc.point = point;
            nc.normal = g.n;
            nc.overlap = g.delta;
            evaluate(g, s.pc(p.material[i], pt.material), h, nc);
            out.push_back(nc);
        }
    }
}

}  // namespace dem
