// Contact candidates: the neighbour-list pairs that can touch before the candidates' next build.
//
// A settled bed lists every pair within the skin (0.4 mm for 2 mm spheres), but only 57 % of them
// touch and most of the others are far from touching: 26 % of the pairs of the settled 20,000 bed
// of bench_hopper are more than skin/4 apart, 33 % more than skin/8. Pass 1 of the force pass
// tests every listed pair each step. The candidates are a second, shorter list - a two-level
// Verlet list - and pass 1 scans them instead:
//
//   - every pair with a mobile particle (faster than mobileSpeed at the build),
//   - every active pair (touching at the last force pass, or holding a liquid bridge),
//   - every pair of two slow particles with |x_i - x_j| < R_i + R_j + reach at the build.
//
// A pair of two slow particles left out was at least `reach` from contact and cannot touch while
// each of them moved less than reach/2 since the build; System::step tracks the largest
// displacement of the slow particles and marks the candidates expired at reach/2 (then the force
// pass rebuilds them); a mobile particle's pairs are all in. Every pair that touches, or holds a
// bridge, is thus a candidate, and the candidates keep the list's order, so the force pass adds
// the same contacts in the same order: no result depends on them (bitwise).
//
// They pay only where most particles are slow for many steps: mobileSpeed is chosen so that a
// slow particle needs kLife steps to move reach/2; candidates that expired within kMinLife steps,
// or that hold more than kMaxShare of the list, are switched off until the next list build (a
// discharge, a pour: pass 1 scans the whole list, as without them).
#include "state.hpp"

#include <algorithm>

namespace dem {

namespace {
constexpr double kReachOfSkin = 0.125;  // reach = skin / 8
constexpr double kLife = 40.0;          // steps a slow particle needs to move reach / 2
constexpr long kMinLife = 8;            // candidates that lived fewer steps are not rebuilt
constexpr double kMaxShare = 0.8;       // of the list: more and the candidates do not pay
}  // namespace

void buildContactCandidates(System::State& s) {
    System::State::ContactCandidates& c = s.cand;
    const Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    const bool expiredEarly = c.valid && c.expired && c.stepsSinceBuild < kMinLife;
    c.valid = true;
    c.expired = false;
    c.stepsSinceBuild = 0;
    c.on = false;
    if (expiredEarly || !s.cfg.contactCandidates || N == 0 || s.start.size() != p.size() + 1 || !(s.dt > 0.0))
        return;
    c.reach = kReachOfSkin * s.skin;
    const double mobileSpeed = c.reach / (2.0 * kLife * s.dt);  // faster at the build: mobile
    const double v2 = mobileSpeed * mobileSpeed;
    c.x.assign(p.x.begin(), p.x.end());
    c.mobile.resize(p.size());
    for (Index i = 0; i < N; ++i) c.mobile[i] = p.v[i].squaredNorm() > v2;
    const Index* start = s.start.data();
    const Index* nbr = s.nbr.data();
    const std::uint8_t* act = s.active.data();
    const std::size_t listSize = s.nbr.size();
    c.start.resize(p.size() + 1);
    c.j.resize(listSize);
    c.k.resize(listSize);
    Index n = 0;
    for (Index i = 0; i < N; ++i) {
        c.start[i] = n;
        const Vec3 xi = p.x[i];
        const double ri = p.radius[i] + c.reach;
        const bool mi = c.mobile[i] != 0;
        for (Index k = start[i]; k < start[i + 1]; ++k) {
            const Index j = nbr[k];
            const double rs = ri + p.radius[j];
            const bool in = mi || c.mobile[j] || act[k] || (xi - p.x[j]).squaredNorm() < rs * rs;
            c.j[n] = j;
            c.k[n] = k;
            n += in;
        }
    }
    c.start[N] = n;
    if (static_cast<double>(n) > kMaxShare * static_cast<double>(listSize)) return;  // off until the next build
    c.on = true;
    ++c.builds;
}

}  // namespace dem
