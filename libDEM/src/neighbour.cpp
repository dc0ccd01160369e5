// Neighbour search: linked cells + Verlet half list with a skin.
//
// The list is rebuilt when the largest displacement since the last build
// exceeds half the skin (plus the travel of moving walls). A pair (i, j) is
// listed once, in the row of the particle with the smaller *global id*, when
// |x_i - x_j| < R_i + R_j + range_ij + skin, so the cut-off is exact for any
// size mix (the cell edge is the largest cut-off). Because the orientation of
// a pair depends on ids only, a contact's history never flips sign; it is
// carried from the old list to the new one by matching global ids, through
// spatial sorts and removals.
//
// Liquid bridges (an adhesion slot with state and a reach beyond contact): a pair needs the reach
// only while it holds a bridge, and a bridge forms at contact. So the cells and the candidate scan
// are the dry ones (contact + skin), and the pairs that held a bridge in the old list (or, when a
// checkpoint is restored, in the checkpoint) are appended to their rows if they are beyond contact
// + skin but within contact + reach + skin, in the old list's order (the checkpoint's).
#include "state.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

namespace dem {

void assignThreadBuffers(System::State& s) {
    const std::size_t N = s.p.size();
    s.qBuf.resize(s.nThreads);
    if (s.nThreads > 1) {
        s.fBuf.resize(s.nThreads);
        s.tBuf.resize(s.nThreads);
        for (int t = 0; t < s.nThreads; ++t) {
            s.fBuf[t].resize(N);
            s.tBuf[t].resize(N);
        }
    }
}

namespace {

// A growable output array of trivially copyable values that, unlike std::vector::resize, does not
// zero what it appends: the candidate scan writes every candidate and keeps the accepted ones.
template <class T>
class ScanBuffer {
public:
    // room for `extra` more values after the first `used`
    T* room(std::size_t used, std::size_t extra) {
        if (used + extra > cap_) {
            const std::size_t cap = std::max(2 * cap_, used + extra);
            std::unique_ptr<T[]> d(new T[cap]);
            std::copy(d_.get(), d_.get() + used, d.get());
            d_.swap(d);
            cap_ = cap;
        }
        return d_.get();
    }
    const T* data() const { return d_.get(); }

private:
    std::unique_ptr<T[]> d_;
    std::size_t cap_ = 0;
};

// Bin positions into cells; order = particle indices sorted by cell (stable).
void binCells(System::State& s, const std::vector<Vec3>& X, double cs, Vec3& lo, int dims[3], Vec3& invOut) {
    const std::size_t N = X.size();
    Vec3 hi;
    lo = X[0];
    hi = X[0];
    for (const Vec3& x : X) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    Vec3 ext = hi - lo;
    // keep the grid at most ~2 cells per particle for sparse scenes
    for (;;) {
        double cells = 1.0;
        for (int d = 0; d < 3; ++d) {
            dims[d] = std::max(1, static_cast<int>(std::floor(ext[d] / cs)));
            cells *= dims[d];
        }
        if (cells <= 2.0 * static_cast<double>(N) + 64.0) break;
        cs *= 1.26;
    }
    const double inv[3] = {dims[0] / std::max(ext[0], 1e-300), dims[1] / std::max(ext[1], 1e-300),
                           dims[2] / std::max(ext[2], 1e-300)};
    invOut = Vec3(inv[0], inv[1], inv[2]);
    const std::size_t nc = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    s.cellOf.resize(N);
    s.cellStart.assign(nc + 1, 0);
    for (std::size_t i = 0; i < N; ++i) {
        int c3[3];
        for (int d = 0; d < 3; ++d) {
            c3[d] = static_cast<int>((X[i][d] - lo[d]) * inv[d]);
            c3[d] = std::min(std::max(c3[d], 0), dims[d] - 1);
        }
        const Index c = (c3[2] * dims[1] + c3[1]) * dims[0] + c3[0];
        s.cellOf[i] = c;
        ++s.cellStart[c + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) s.cellStart[c + 1] += s.cellStart[c];
    s.cellOrder.resize(N);
    std::vector<Index> fill(s.cellStart.begin(), s.cellStart.end() - 1);
    for (std::size_t i = 0; i < N; ++i) s.cellOrder[fill[s.cellOf[i]]++] = static_cast<Index>(i);
}

// How far the particles that were not wall candidates moved since the last build (they are not
// queried again until the accumulated bound nears the candidate skin); read before removals
double wallCandidateTravel(const System::State& s, bool restoring) {
    const Particles& p = s.p;
    if (!restoring && s.walls.size() > 0 && s.x0.size() >= std::min(s.listN, p.size()) &&
        s.wallCand.size() >= std::min(s.listN, p.size())) {
        double moved = 0.0;
        const std::size_t n0 = std::min(s.listN, p.size());
        for (std::size_t i = 0; i < n0; ++i)
            if (!s.wallCand[i]) moved = std::max(moved, (p.x[i] - s.x0[i]).squaredNorm());
        return std::sqrt(moved) + s.wallDisp;
    }
    return 1e300;
}

// The list being replaced, taken out of the state: the histories are carried from it to the new
// list by global ids
struct OldList {
    std::size_t n = 0;  // its rows that may still be in the arrays (0 when restoring)
    std::vector<Index> start;
    std::vector<GlobalId> partner;  // read for active pairs only
    std::vector<Index> nbr;
    HistoryVector hist;
    std::vector<std::uint8_t> active;
    std::vector<Index> nearPos;  // per old row: its place in the old near-wall set, or -1
    std::vector<int> wallCount;
    std::vector<WallKey> wallKeys;
    std::vector<double> wallHist;
};

OldList takeOldList(System::State& s, bool restoring) {
    OldList old;
    old.n = restoring ? 0 : std::min(s.listN, s.p.size());
    if (old.n > 0 && s.start.size() == s.listN + 1) {
        old.start.swap(s.start);
        old.active.swap(s.active);
        old.hist.swap(s.hist);
        old.partner.swap(s.nbrId);
        old.nbr.swap(s.nbr);
        old.nearPos.assign(old.n, -1);
        for (std::size_t q = 0; q < s.wallNear.size(); ++q)
            if (static_cast<std::size_t>(s.wallNear[q]) < old.n) old.nearPos[s.wallNear[q]] = static_cast<Index>(q);
        old.wallCount.swap(s.wallCount);
        old.wallKeys.swap(s.wallKeys);
        old.wallHist.swap(s.wallHist);
    }
    return old;
}

// Drops the particles that entered an outlet; returns per particle its row in the old list (-1: a
// particle added since)
std::vector<Index> dropRemovedParticles(System::State& s, bool restoring, std::size_t oldN) {
    Particles& p = s.p;
    std::vector<Index> prev(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) prev[i] = i < oldN ? static_cast<Index>(i) : -1;
    if (!restoring && !s.toRemove.empty()) {
        std::sort(s.toRemove.begin(), s.toRemove.end());
        std::vector<Index> keep;
        keep.reserve(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!std::binary_search(s.toRemove.begin(), s.toRemove.end(), p.id[i])) keep.push_back(static_cast<Index>(i));
        s.toRemove.clear();
        s.leaving.clear();
        if (keep.size() != p.size()) {
            p.permute(keep);
            std::vector<Index> np(keep.size());
            for (std::size_t k = 0; k < keep.size(); ++k) np[k] = prev[keep[k]];
            prev.swap(np);
        }
    }
    return prev;
}

// Empties the pair and wall lists for the N particles now in the arrays; the thread count follows N
void resetLists(System::State& s, bool restoring) {
    const std::size_t N = s.p.size();
    s.start.assign(N + 1, 0);
    s.nbr.clear();
    s.nbrId.clear();
    s.hist.clear();
    s.active.clear();
    s.wallNear.clear();
    s.wallClear.clear();
    s.wallItemStart.assign(1, 0);
    s.wallItems.clear();
    s.wallCount.clear();
    s.wallKeys.clear();
    s.wallHist.clear();
    if (!restoring) s.x0 = s.p.x;
    s.hotFresh = false;  // particles renumbered or removed
    s.cand.valid = false;  // its positions index the old list
    s.forceInit = false;
    s.listN = N;
    s.needRebuild = false;
    s.wallDisp = 0.0;
    const long per = std::max(1, s.cfg.minParticlesPerThread);
    s.nThreads = static_cast<int>(std::max<long>(1, std::min<long>(s.requestedThreads, static_cast<long>(N) / per)));
    if (s.cfg.minParticlesPerThread <= 0) s.nThreads = std::max(1, s.requestedThreads);
    assignThreadBuffers(s);
}

// The cells, their edge the largest cut-off; every sortEvery-th build renumbers the particles in
// cell order (the scan then reads nearby memory). Liquid bridges: the dry cut-off (their pairs
// beyond contact + skin come from the old list, see the file's header)
void binAndSort(System::State& s, bool restoring, bool bridgeList, std::vector<Index>& prev) {
    Particles& p = s.p;
    const std::size_t N = p.size();
    double rmax = 0.0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    const double cut = 2.0 * rmax + (bridgeList ? 0.0 : s.maxExtraRange) + s.skin;
    Vec3 lo;
    int dims[3];
    binCells(s, restoring ? s.x0 : p.x, cut, lo, dims, s.gridInv);
    s.gridLo = lo;
    for (int d = 0; d < 3; ++d) s.gridDims[d] = dims[d];
    if (!restoring && s.cfg.sortEvery > 0 && s.builds % s.cfg.sortEvery == 0) {
        p.permute(s.cellOrder);
        std::vector<Index> np(N);
        std::vector<Index> nc(N);
        for (std::size_t k = 0; k < N; ++k) {
            np[k] = prev[s.cellOrder[k]];
            nc[k] = s.cellOf[s.cellOrder[k]];
        }
        prev.swap(np);
        s.cellOf.swap(nc);
        for (std::size_t k = 0; k < N; ++k) s.cellOrder[k] = static_cast<Index>(k);
        s.x0 = p.x;
    }
}

// Liquid bridges: the pairs that held a bridge in the old list (adhesion history > 0), or in the
// checkpoint being restored, per new row in the old list's order; each is appended to its row
// after the scan if it lies beyond contact + skin (the scan took it otherwise) and within contact
// + reach + skin. A restore appends the checkpoint's bridges by the same test, so it lists them
// as the build it repeats did: the pairs that build appended lay beyond contact + skin, so they
// cannot have touched since, and those still bridged are the checkpoint's, which lists them in
// that build's list order. The pairs left out would be released untouched by the force pass (no
// bridge, not touching before the next build).
struct BridgedPairs {
    std::vector<Index> start;  // N + 1 (empty: no bridged pairs kept in the list)
    std::vector<GlobalId> ids;  // partner's global id
    std::vector<Index> idx;     // partner's new index
};

BridgedPairs collectBridgedPairs(const System::State& s, const OldList& old, const std::vector<Index>& prev,
                                 bool restoring, const std::vector<std::pair<GlobalId, GlobalId>>* bridged) {
    const std::size_t N = s.p.size();
    const int H = s.H;
    BridgedPairs b;
    b.start.assign(N + 1, 0);
    std::vector<std::pair<GlobalId, Index>> rowB;
    auto endRow = [&](std::size_t i) {
        for (const auto& e : rowB) {
            b.ids.push_back(e.first);
            b.idx.push_back(e.second);
        }
        rowB.clear();
        b.start[i + 1] = static_cast<Index>(b.ids.size());
    };
    if (!restoring && !old.start.empty()) {
        const int off = s.kernel->adhesionOffset;
        std::vector<Index> newOf(old.n, -1);
        for (std::size_t i = 0; i < N; ++i)
            if (prev[i] >= 0) newOf[prev[i]] = static_cast<Index>(i);
        for (std::size_t i = 0; i < N; ++i) {
            const Index oi = prev[i];
            if (oi >= 0)
                for (Index ok = old.start[oi]; ok < old.start[oi + 1]; ++ok)
                    if (old.active[ok] && old.hist[static_cast<std::size_t>(ok) * H + off] > 0.0) {
                        const Index j = newOf[old.nbr[ok]];
                        if (j >= 0) rowB.emplace_back(old.partner[ok], j);
                    }
            endRow(i);
        }
    } else if (restoring && bridged && !bridged->empty()) {
        std::unordered_map<GlobalId, Index> index;
        for (std::size_t i = 0; i < N; ++i) index[s.p.id[i]] = static_cast<Index>(i);
        std::vector<std::vector<std::pair<GlobalId, Index>>> rows(N);
        for (const auto& pr : *bridged) {
            const auto a = index.find(pr.first), c = index.find(pr.second);
            if (a != index.end() && c != index.end()) rows[a->second].emplace_back(pr.second, c->second);
        }
        for (std::size_t i = 0; i < N; ++i) {
            rowB.swap(rows[i]);
            endRow(i);
        }
    }
    return b;
}

// The half list's partners per thread (rows in contiguous per-thread chunks): every pair within
// contact + skin (ranged: + the adhesion reach) from the 27 cells around each particle, then the
// row's bridged pairs. Fills s.start[1..N] with the row lengths.
struct ScannedRows {
    std::vector<ScanBuffer<Index>> part;      // partner index per accepted candidate
    std::vector<ScanBuffer<GlobalId>> partId;  // partner's global id
    std::vector<std::size_t> partN;           // accepted per thread
};

ScannedRows scanCandidates(System::State& s, const std::vector<Vec3>& X, bool ranged, bool bridgeList,
                           const BridgedPairs& bridgedPairs) {
    const Particles& p = s.p;
    const std::size_t N = p.size();
    const int nt = s.nThreads;
    const int dims[3] = {s.gridDims[0], s.gridDims[1], s.gridDims[2]};
    ScannedRows out;
    out.part.resize(nt);
    out.partId.resize(nt);
    out.partN.assign(nt, 0);
    const Index* BSTART = bridgedPairs.start.data();
    const GlobalId* BIDS = bridgedPairs.ids.data();
    const Index* BIDX = bridgedPairs.idx.data();
    const double skin = s.skin;
    // cell-ordered copies: the candidate scan reads contiguous memory
    std::vector<Vec3> cX(N);
    std::vector<double> cR(N);
    std::vector<GlobalId> cId(N);
    std::vector<int> cMat(ranged ? N : 0);
    for (std::size_t m = 0; m < N; ++m) {
        const Index j = s.cellOrder[m];
        cX[m] = X[j];
        cR[m] = p.radius[j] + s.skin;
        cId[m] = p.id[j];
        if (ranged) cMat[m] = p.material[j];
    }
    const int* CMAT = cMat.data();
    const int* MATI = p.material.data();
    const double* EXTRA = s.extraRange.data();
    const int nMat = s.nMat;
    const Index* cellStart = s.cellStart.data();
    const Index* cellOrder = s.cellOrder.data();
    const Index* cellOf = s.cellOf.data();
    const Vec3* CX = cX.data();
    const double* CR = cR.data();
    const GlobalId* CID = cId.data();
    const double* RAD = p.radius.data();
    const GlobalId* ID = p.id.data();
    Index* rowCount = s.start.data() + 1;
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        const std::size_t b = N * t / nt, e = N * (t + 1) / nt;
        ScanBuffer<Index>& outIdx = out.part[t];
        ScanBuffer<GlobalId>& outId = out.partId[t];
        std::size_t n = 0;  // accepted so far
        outIdx.room(0, (e - b) * 8);
        outId.room(0, (e - b) * 8);
        for (std::size_t i = b; i < e; ++i) {
            const Index c = cellOf[i];
            const int cx = c % dims[0], cy = (c / dims[0]) % dims[1], cz = c / (dims[0] * dims[1]);
            const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, dims[0] - 1);
            const Vec3 xi = X[i];
            const double Ri = RAD[i];
            const GlobalId idi = ID[i];
            const std::size_t before = n;
            for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1); ++z) {
                for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1); ++y) {
                    // the three cells along x are contiguous in the cell order
                    const Index row = (z * dims[1] + y) * dims[0];
                    const Index mb = cellStart[row + x0], me = cellStart[row + x1 + 1];
                    Index* o = outIdx.room(n, me - mb);
                    GlobalId* oid = outId.room(n, me - mb);
                    if (ranged) {
                        // the adhesion reach of the pair from the nMat x nMat table (the slot's
                        // range(), kept there by the wet set-up), branch-free as below
                        const double* rowRange = EXTRA + MATI[i] * nMat;
                        for (Index m = mb; m < me; ++m) {
                            const double rc = Ri + CR[m] + rowRange[CMAT[m]];
                            const Vec3 dd = xi - CX[m];
                            const bool take = (CID[m] > idi) & (dd.squaredNorm() < rc * rc);
                            o[n] = cellOrder[m];
                            oid[n] = CID[m];
                            n += take;
                        }
                    } else {
                        // branch-free: write every candidate, advance only over the accepted ones
                        for (Index m = mb; m < me; ++m) {
                            const double rc = Ri + CR[m];
                            const Vec3 dd = xi - CX[m];
                            const bool take = (CID[m] > idi) & (dd.squaredNorm() < rc * rc);
                            o[n] = cellOrder[m];
                            oid[n] = CID[m];
                            n += take;
                        }
                    }
                }
            }
            if (bridgeList && BSTART[i + 1] > BSTART[i]) {
                // the row's bridged pairs beyond contact + skin (the scan's test, d^2 < rt^2, with
                // the same expressions), within the reach
                const double* rowRange = EXTRA + MATI[i] * nMat;
                const Index qb = BSTART[i], qe = BSTART[i + 1];
                Index* o = outIdx.room(n, qe - qb);
                GlobalId* oid = outId.room(n, qe - qb);
                for (Index q = qb; q < qe; ++q) {
                    const Index j = BIDX[q];
                    const double rt = Ri + (RAD[j] + skin);
                    const double rc = rt + rowRange[MATI[j]];
                    const double d2 = (xi - X[j]).squaredNorm();
                    o[n] = j;
                    oid[n] = BIDS[q];
                    n += (d2 >= rt * rt) & (d2 < rc * rc);
                }
            }
            // the row order is the cell walk's, then the appended bridges in the old order: deterministic
            // for a given state (restart-safe)
            rowCount[i] = static_cast<Index>(n - before);
        }
        out.partN[t] = n;
    }
    return out;
}

// The threads' rows concatenated in order into the list, with zero histories, none active
void assembleList(System::State& s, const ScannedRows& rows) {
    const std::size_t N = s.p.size();
    const int H = s.H;
    for (std::size_t i = 0; i < N; ++i) s.start[i + 1] += s.start[i];
    s.nbr.reserve(s.start[N]);
    s.nbrId.reserve(s.start[N]);
    for (std::size_t t = 0; t < rows.partN.size(); ++t) {
        s.nbr.insert(s.nbr.end(), rows.part[t].data(), rows.part[t].data() + rows.partN[t]);
        s.nbrId.insert(s.nbrId.end(), rows.partId[t].data(), rows.partId[t].data() + rows.partN[t]);
    }
    s.hist.assign(static_cast<std::size_t>(s.start[N]) * H, 0.0);
    s.active.assign(s.start[N], 0);
    Index ahead = 0;
    for (std::size_t i = 0; i < N; ++i)
        for (Index k = s.start[i]; k < s.start[i + 1]; ++k) ahead = std::max(ahead, s.nbr[k] - static_cast<Index>(i));
    s.listAhead = ahead;
}

// Each active pair of the old list hands its history to the same pair (by global ids) in the new
void carryPairHistories(System::State& s, const OldList& old, const std::vector<Index>& prev) {
    if (old.start.empty()) return;
    const std::size_t N = s.p.size();
    const int H = s.H;
    for (std::size_t i = 0; i < N; ++i) {
        const Index oi = prev[i];
        if (oi < 0) continue;
        for (Index ok = old.start[oi]; ok < old.start[oi + 1]; ++ok) {
            if (!old.active[ok]) continue;
            const GlobalId pid = old.partner[ok];
            for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
                if (s.nbrId[k] == pid) {
                    s.active[k] = 1;
                    std::copy(old.hist.begin() + static_cast<std::size_t>(ok) * H,
                              old.hist.begin() + static_cast<std::size_t>(ok + 1) * H,
                              s.hist.begin() + static_cast<std::size_t>(k) * H);
                    break;
                }
            }
        }
    }
}

// Liquid bridges to walls: a particle needs the wall reach only while it holds a wall bridge, and
// one forms at contact. So a particle that held none in the old list is near only if it may touch
// before the next build (reach 0, as dry), and its cache covers what a bridge formed meanwhile can
// stretch to: its travel and the walls', under half the skin (a point farther away holds no
// bridge of it). Without an old list (first build) every particle takes the full reach; a
// checkpoint restore takes what the build it repeats took (State::wallReachTaken, checkpointed;
// older checkpoints: the full reach). Sets State::wallReachTaken.
struct WallReach {
    std::vector<double> near;   // reach beyond contact that makes a particle near a wall
    std::vector<double> cache;  // reach beyond contact of its near-wall cache
};

WallReach wallReaches(System::State& s, const OldList& old, const std::vector<Index>& prev, bool restoring,
                      double nearSkin) {
    const Particles& p = s.p;
    const std::size_t N = p.size();
    const int H = s.H;
    constexpr int MW = System::State::maxWall;
    WallReach r;
    r.near.resize(N);
    r.cache.resize(N);
    const bool bridgeState = s.kernel->adhesionEnabled && H > s.kernel->adhesionOffset;
    const bool wallBridgedOnly = bridgeState && (restoring ? !s.wallReachTaken.empty() : !old.nearPos.empty());
    std::vector<std::uint8_t> taken(N, 1);
    for (std::size_t i = 0; i < N; ++i) {
        const double reach = s.wallRange[p.material[i]];
        r.near[i] = r.cache[i] = reach;
        if (!wallBridgedOnly) continue;
        bool bridged = false;
        if (restoring) {
            bridged = i < s.wallReachTaken.size() && s.wallReachTaken[i];
        } else {
            const Index oi = prev[i];
            if (oi >= 0 && old.nearPos[oi] >= 0) {
                const std::size_t oq = static_cast<std::size_t>(old.nearPos[oi]);
                for (int m = 0; m < old.wallCount[oq]; ++m)
                    bridged |= old.wallHist[(oq * MW + m) * H + s.kernel->adhesionOffset] > 0.0;
            }
        }
        if (!bridged) {
            taken[i] = 0;
            r.near[i] = 0.0;
            r.cache[i] = std::min(reach, nearSkin);
        }
    }
    s.wallReachTaken.swap(taken);
    return r;
}

// The wall query of the candidates: per particle the clearance to the nearest wall minus the reach
// (clear, selects the near particles) and the surface clearance (touchClear: the force pass skips
// a particle without a wall bridge while it cannot touch: a bridge forms only at contact, so no
// reach is needed). full: every particle is queried, and the candidates are chosen anew
void queryWallClearances(System::State& s, const std::vector<Vec3>& X, const std::vector<double>& nearReach,
                         double candRange, bool full, std::vector<std::uint8_t>& cand, std::vector<double>& clear,
                         std::vector<double>& touchClear) {
    const Particles& p = s.p;
    const std::size_t N = p.size();
#pragma omp parallel num_threads(s.nThreads)
    {
        std::vector<WallContactPoint>& buf = s.qBuf[omp_get_thread_num()];
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < N; ++i) {
            if (!cand[i]) continue;
            buf.clear();
            const double reach = nearReach[i];
            s.walls.query(X[i], p.radius[i], candRange + reach, buf);
            if (full) cand[i] = !buf.empty();
            for (const WallContactPoint& pt : buf) {
                clear[i] = std::min(clear[i], pt.distance - p.radius[i] - reach);
                touchClear[i] = std::min(touchClear[i], pt.distance - p.radius[i]);
            }
        }
    }
}

// The near-wall set (clearance under half the skin) and every particle's wall slack
void selectNearWallParticles(System::State& s, const std::vector<double>& clear, const std::vector<double>& touchClear,
                             double nearSkin) {
    const std::size_t N = s.p.size();
    s.wallSlack.assign(N, s.skin);
    for (std::size_t i = 0; i < N; ++i) {
        if (clear[i] < nearSkin) {
            s.wallNear.push_back(static_cast<Index>(i));
            s.wallClear.push_back(touchClear[i]);
            s.wallSlack[i] = nearSkin;  // its cache holds what lies within half the skin
        } else {
            s.wallSlack[i] = std::min(clear[i], s.skin);
        }
    }
}

// The near-wall cache: what lies within reach + nearSkin now is all a near particle can touch (or
// bridge to) before the next build; a little more for the round-off of moved walls
void gatherNearWallCache(System::State& s, const std::vector<Vec3>& X, const std::vector<double>& cacheReach,
                         double nearSkin) {
    const Particles& p = s.p;
    const int nt = s.nThreads;
    const std::size_t nn = s.wallNear.size();
    std::vector<std::vector<WallNearItem>> items(nt);
    std::vector<Index> count(nn + 1, 0);
#pragma omp parallel num_threads(nt)
    {
        std::vector<WallNearItem>& mine = items[omp_get_thread_num()];
#pragma omp for schedule(static)
        for (std::size_t q = 0; q < nn; ++q) {
            const Index i = s.wallNear[q];
            const std::size_t before = mine.size();
            const double reach = p.radius[i] + cacheReach[i] + nearSkin * 1.01;
            s.walls.gatherNear(X[i], reach, mine);
            count[q + 1] = static_cast<Index>(mine.size() - before);
        }
    }
    for (std::size_t q = 0; q < nn; ++q) count[q + 1] += count[q];
    s.wallItemStart.swap(count);
    s.wallItems.clear();
    s.wallItems.reserve(static_cast<std::size_t>(s.wallItemStart[nn]));
    for (const auto& v : items) s.wallItems.insert(s.wallItems.end(), v.begin(), v.end());  // thread order = q order
}

// A near particle that was near in the old list keeps its wall contacts and their histories
void carryWallHistories(System::State& s, const OldList& old, const std::vector<Index>& prev) {
    const int H = s.H;
    constexpr int MW = System::State::maxWall;
    const std::size_t nn = s.wallNear.size();
    s.wallCount.assign(nn, 0);
    s.wallKeys.assign(nn * MW, WallKey{-1, 0});
    s.wallHist.assign(nn * MW * H, 0.0);
    if (old.nearPos.empty()) return;
    for (std::size_t q = 0; q < nn; ++q) {
        const Index oi = prev[s.wallNear[q]];
        if (oi < 0 || old.nearPos[oi] < 0) continue;
        const std::size_t oq = old.nearPos[oi];
        s.wallCount[q] = old.wallCount[oq];
        std::copy(old.wallKeys.begin() + oq * MW, old.wallKeys.begin() + (oq + 1) * MW, s.wallKeys.begin() + q * MW);
        std::copy(old.wallHist.begin() + oq * MW * H, old.wallHist.begin() + (oq + 1) * MW * H,
                  s.wallHist.begin() + q * MW * H);
    }
}

// Particles near walls (within skin + range), with their wall histories; only the wall candidates
// are queried (candMoved: wallCandidateTravel)
void buildWallLists(System::State& s, const OldList& old, const std::vector<Index>& prev, const std::vector<Vec3>& X,
                    bool restoring, double candMoved) {
    const std::size_t N = s.p.size();
    s.wallSlack.assign(N, 1e300);  // no walls
    if (s.walls.size() == 0) return;
    const double candSkin = 5.0 * s.skin;
    s.candDisp = restoring || s.wallCand.size() < old.n || old.n == 0 ? 1e300 : s.candDisp + candMoved;
    std::vector<std::uint8_t> cand(N, 1);
    const bool full = !(s.candDisp <= candSkin - 1.5 * s.skin);
    if (!full)
        for (std::size_t i = 0; i < N; ++i) cand[i] = prev[i] < 0 ? 1 : s.wallCand[prev[i]];
    // near: within half the skin (+ reach) - a wall farther away cannot be reached before the
    // next build (the build criterion counts particle and wall travel)
    std::vector<double> clear(N, 1e300), touchClear(N, 1e300);
    const double nearSkin = 0.5 * s.skin;
    // candidates are queried up to the skin: the wall slack of listStillValid is the
    // clearance up to the skin (non-candidates are >= 1.5 skin away, see `full`)
    const double candRange = full ? candSkin : s.skin;
    const WallReach reach = wallReaches(s, old, prev, restoring, nearSkin);
    queryWallClearances(s, X, reach.near, candRange, full, cand, clear, touchClear);
    if (full) {
        s.candDisp = 0.0;
        ++s.fullWallQueries;
    }
    s.wallCand.swap(cand);
    selectNearWallParticles(s, clear, touchClear, nearSkin);
    gatherNearWallCache(s, X, reach.cache, nearSkin);
    carryWallHistories(s, old, prev);
}

}  // namespace

// restoring: build from s.x0 (a checkpoint's last-build positions) without
// sorting, removing or counting a build, so the list equals the original one; bridged: the
// checkpoint's bridged pairs (row id, partner id), which that build had appended.
void buildNeighbourListImpl(System::State& s, bool restoring, const std::vector<std::pair<GlobalId, GlobalId>>* bridged) {
    const double candMoved = wallCandidateTravel(s, restoring);
    const OldList old = takeOldList(s, restoring);
    std::vector<Index> prev = dropRemovedParticles(s, restoring, old.n);
    resetLists(s, restoring);
    if (s.p.size() == 0) {
        if (!restoring) ++s.builds;
        return;
    }
    // liquid bridges: the pairs beyond contact + skin come from the old list (the file's header);
    // an adhesion reach without state (every pair within it interacts): the cut-off includes it
    const bool bridgeList = s.kernel->adhesionEnabled && s.maxExtraRange > 0.0 && s.H > s.kernel->adhesionOffset;
    const bool ranged = s.kernel->adhesionEnabled && s.maxExtraRange > 0.0 && !bridgeList;
    binAndSort(s, restoring, bridgeList, prev);
    if (!restoring) ++s.builds;
    const std::vector<Vec3>& X = restoring ? s.x0 : s.p.x;
    const BridgedPairs bridgedPairs = bridgeList ? collectBridgedPairs(s, old, prev, restoring, bridged) : BridgedPairs{};
    assembleList(s, scanCandidates(s, X, ranged, bridgeList, bridgedPairs));
    carryPairHistories(s, old, prev);
    buildWallLists(s, old, prev, X, restoring, candMoved);
}

void buildNeighbourList(System::State& s) { buildNeighbourListImpl(s, false); }

}  // namespace dem
