// Whether the neighbour list is still exact although a particle moved more than half the skin.
//
// The list holds every pair with |x0_i - x0_j| < R_i + R_j + range + skin at the build, so it is
// exact while |dx_i - dx_j| < skin for every pair that can touch now (dx = x - x0). The usual test,
// max |dx| < skin/2, bounds this by the absolute displacements; in a discharge the particles that
// fall freely below the orifice set it, though they fall together (their relative displacements
// are far smaller). Here the pairs that involve a particle with |dx| > skin/2 (the fast ones) are
// bounded by the spread of dx around them instead: a pair in contact now lies in one cell and
// its 26 neighbours of the build's cell grid (cells are as wide as the longest cut-off), which lie
// in at most 2 x 2 x 2 blocks of 2 x 2 x 2 cells; if the box of the displacements of everybody in
// those blocks has a diagonal below the skin, no pair there moved by a skin relative to the other.
// Pairs of two slow particles moved less than skin/2 each. The walls need absolute displacements:
// a fast particle must be farther from every wall than its displacement (State::wallSlack: skin
// for a particle away from the walls, half the skin for one near them, whose cache covers that).
// Everything is a bound computed from positions, so a run and its restart take the same steps.
#include "state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

bool listStillValid(System::State& s) {
    const Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    if (!s.cfg.relativeRebuild || s.needRebuild) return false;
    if (N == 0 || s.x0.size() != p.size() || s.wallSlack.size() != p.size() || s.gridDims[0] <= 0) return false;
    const double thr = 0.5 * s.skin - s.wallDisp;  // |dx| above this: a fast particle
    if (!(thr > 0.0)) return false;
    const double thr2 = thr * thr;
    int bd[3];
    for (int d = 0; d < 3; ++d) bd[d] = (s.gridDims[d] + 1) / 2;
    const std::size_t nb = static_cast<std::size_t>(bd[0]) * bd[1] * bd[2];
    constexpr double inf = std::numeric_limits<double>::infinity();
    s.blockLo.assign(nb, Vec3::Constant(inf));
    s.blockHi.assign(nb, Vec3::Constant(-inf));
    s.fastCells.clear();
    for (Index i = 0; i < N; ++i) {
        const Vec3 dx = p.x[i] - s.x0[i];
        int c[3];
        for (int d = 0; d < 3; ++d) {
            // clamped before the conversion (a float-to-int overflow raises FE_INVALID, which
            // OpenFOAM traps); one cell along d: the extent may be 0 and its inverse 1e300
            if (s.gridDims[d] == 1) {
                c[d] = 0;
                continue;
            }
            const double v = (p.x[i][d] - s.gridLo[d]) * s.gridInv[d];
            c[d] = v > 0.0 ? (v < s.gridDims[d] - 1 ? static_cast<int>(v) : s.gridDims[d] - 1) : 0;
        }
        const std::size_t b = (static_cast<std::size_t>(c[2] / 2) * bd[1] + c[1] / 2) * bd[0] + c[0] / 2;
        s.blockLo[b] = s.blockLo[b].cwiseMin(dx);
        s.blockHi[b] = s.blockHi[b].cwiseMax(dx);
        const double d2 = dx.squaredNorm();
        if (d2 > thr2) {
            if (std::sqrt(d2) + s.wallDisp >= s.wallSlack[i]) return false;  // it might reach a wall
            s.fastCells.push_back({c[0], c[1], c[2]});
        }
    }
    const double diagMax = 0.999 * s.skin;  // a margin for the round-off of the bound
    for (std::size_t k = 0; k < s.fastCells.size(); ++k) {
        const std::array<int, 3>& c = s.fastCells[k];
        int b0[3], b1[3];
        for (int d = 0; d < 3; ++d) {
            b0[d] = std::max(c[d] - 1, 0) / 2;
            b1[d] = std::min(c[d] + 1, s.gridDims[d] - 1) / 2;
        }
        Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
        for (int z = b0[2]; z <= b1[2]; ++z)
            for (int y = b0[1]; y <= b1[1]; ++y)
                for (int x = b0[0]; x <= b1[0]; ++x) {
                    const std::size_t b = (static_cast<std::size_t>(z) * bd[1] + y) * bd[0] + x;
                    lo = lo.cwiseMin(s.blockLo[b]);
                    hi = hi.cwiseMax(s.blockHi[b]);
                }
        if (!((hi - lo).norm() < diagMax)) return false;
    }
    ++s.buildsAvoided;
    return true;
}

}  // namespace dem
