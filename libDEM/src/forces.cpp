// The force pass: one templated loop per contact law (slot combination),
// instantiated from the model lists and chosen once at set-up. The pair loop is here, the
// particle-wall loop in wall_contact_kernel.hpp, the contact network in contact_network_kernel.hpp.
//
// Determinism: the pair loop runs over the half list with a static schedule;
// with one thread forces go straight into the particle arrays, with T threads
// each thread writes its own buffer and the buffers are summed in thread order
// afterwards, so a run repeated with the same thread count gives the same bits
// and 1 vs T threads differ by round-off only.
#include "contact_network_kernel.hpp"
#include "dem/contact/model_list.hpp"
#include "pair_batch.hpp"
#include "state.hpp"
#include "wall_contact_kernel.hpp"

#include <immintrin.h>
#include <omp.h>

#include <cstddef>
#include <cstdint>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace dem {

namespace {

// The particle-particle loop in batches: pass 1 scans the list rows and collects the
// touching pairs (clearing the history of pairs that separated), pass 2 computes the square
// roots and the division of up to kBatch contacts in one vectorisable loop (the dependent chain
// sqrt(d^2) -> 1/(d rs msum) -> sqrt(R* delta) -> sqrt(m* a) of one contact no longer stalls the
// loop), pass 3 evaluates the slots contact by contact in list order. Every quantity is computed
// by the same expression as in the one-pair loop it replaced (Law::evaluate per pair), and forces
// are accumulated in the same order (F[j] at once, F[i] at the end of its row), so the results
// are bitwise the same.
constexpr Index kPrefetch = 12;  // list pairs ahead
constexpr Index kPrefetchRows = 16;  // rows ahead: the row's own gather entry (see kPrefetchActive)
constexpr Index kPrefetchRowStarts = 64;  // rows ahead: the contact candidates' row starts (ditto)

// The dry laws whose touching contacts pass 3 evaluates lane by lane in one vectorised loop
// (dryContactLanes): Hertz or linear normal force, incremental Hertz-Mindlin tangential
// force, no rolling resistance, no adhesion - the common scene. Other laws take the slot path.
// The lanes know the normal forces of NormalKind (Hertz, linear) only: a new normal slot takes the
// slot path until the lanes learn it (doc/developer.md, "A contact slot").
template <class Law>
constexpr bool kLaneNormal = std::is_same_v<typename Law::Normal, NormalHertz> ||
                             std::is_same_v<typename Law::Normal, NormalLinear>;
template <class Law>
constexpr bool kVectorPass3 = !Law::Adhesion::enabled && std::is_same_v<typename Law::Rolling, RollingNone> &&
                              std::is_same_v<typename Law::Tangential, TangentialHertzMindlin> && kLaneNormal<Law>;
// The same dry part with a stateful adhesion slot (liquid bridges): the touching contacts take the
// lanes for their dry force, and the slot's force of a bridge is added to the lane's result
// (wetContactAtLane); bridged pairs beyond contact take the slot path.
template <class Law>
constexpr bool kWetLanes = Law::Adhesion::enabled && std::is_same_v<typename Law::Rolling, RollingNone> &&
                           std::is_same_v<typename Law::Tangential, TangentialHertzMindlin> && kLaneNormal<Law>;

// The liquid-bridge slot on those lanes: the bridges of a batch of one pair of materials get their
// force in one more lane pass (liquidBridgeLanes), touching or beyond contact.
template <class Law>
constexpr bool kBridgeLanes = kWetLanes<Law> && std::is_same_v<typename Law::Adhesion, AdhesionLiquidBridge>;

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#define DEM_ROW_LANES 1
constexpr Index kPrefetchLanes = 32;  // list pairs ahead
// From this many particles the partners are fetched kPrefetchLanesFar pairs ahead: the gather array
// (8 MB here) and the step's other arrays are beyond the last-level cache, and a partner in the
// layer of cells above is first read this step from memory. Below it the nearer distance is
// faster (doc/performance.md, "Tuning constants").
constexpr Index kPrefetchLanesFarFrom = 65536;
constexpr Index kPrefetchLanesFar = 64;
// Pass 1 of one list row with AVX-512, 8 list pairs at a time: the partners' positions, radii
// and inverse masses gathered from the packed array, the touch test in lanes, and the kept pairs
// appended in list order with compress stores. Every value is the one the scalar loop computes
// by the same operations (d^2 = (dx^2 + dy^2) + dz^2, no contraction), so the batch - and the
// results - are bitwise the same. The scalar loop waited on the batch count of the previous pair
// (its appends form one dependent chain) and stored ten values per listed pair, kept or not.
// Cand: the row is one of the contact candidates' (contact_candidates.cpp): nbr[q] is the partner
// and lpos[q] the pair's list position (its history and active flag), for q in [kb, ke); else
// q is the list position itself.
// Wet: the kept pairs that are not touching (they hold a bridge, or held one) go to their own batch
// bb, whose pass 3 has no dry force to compute (processBeyond): mixed in one batch they took the dry
// lanes too (31 % of the wet hopper's interactions, the result dropped) and an unpredictable branch.
// The forces then depend on when each batch is evaluated relative to the other, so that this is
// the same for the contact candidates' rows and the whole list's (which group their pairs in
// eights differently): bb is evaluated only at the start of a row, when it holds kBeyondFlush pairs
// or more, and always right after the touching batch (its own flushes do not change the order of
// its writes). A row with more than kBatch - 8 - kBeyondFlush bridged pairs beyond contact (a large
// particle in a fine powder) flushes within the row, where the two paths may differ by round-off.
constexpr int kBeyondFlush = 32;
// Pass 1 prefetches the history lines of each group of eight list pairs (the whole list's rows:
// the lines of list positions k .. k+7, kept or not; the candidates' rows: each lane's line) when
// the history array is beyond L2. No mask, no loop over the kept lanes: that loop (a prefetch per
// kept pair, found by count-trailing-zeros) cost more than it saved while the histories were
// cached and took a share of the wet bed's pair loop itself. Below the threshold (histories that
// fit in L2) the prefetches cost more than they save (doc/performance.md, "Tuning constants").
constexpr std::size_t kPrefetchHistoryFrom = std::size_t(1) << 20;  // bytes of the history array
// Beyond the last-level cache (the settled 160,000 bed's arrays are ~20x its 32 MB) the pair loop
// stalled on lines that the hardware prefetchers do not bring in time: a profile of that bed's static
// phase put 11 % of pass 1's samples on the load of a candidate's active flag (act[lpos[q]]: a
// forward walk with gaps through a 0.8 MB array) against 2 % in the 10,000 bed, and 6 % on the next
// row's start. So the candidates' rows prefetch the flag kPrefetchActive pairs ahead, their partner
// and position arrays kPrefetchCandidates ahead, the row starts kPrefetchRowStarts ahead, and every
// row the own entry of the row kPrefetchRows ahead: a gain beyond the last-level cache, neutral
// within it (doc/performance.md, "Tuning constants").
constexpr Index kPrefetchActive = 64;      // candidate pairs ahead
constexpr Index kPrefetchCandidates = 160;  // candidate pairs ahead
template <bool Wet, int H, bool Cand, class Process, class ProcessBeyond>
DEM_INLINE void rowLanes(PairBatch& b, [[maybe_unused]] PairBatch& bb, const HotParticle* HP, const Index* nbr,
                         [[maybe_unused]] const Index* lpos, std::uint8_t* act, double* hist, bool prefetchHist,
                         Index prefetchLanes, Index i, Index kb, Index ke, Index kEnd, const Vec3* F, const Vec3* T,
                         Process& process, [[maybe_unused]] ProcessBeyond& processBeyond) {
    if constexpr (Wet) {
        if (bb.n >= kBeyondFlush) {
            process();
            processBeyond();
        }
    }
    static_assert(sizeof(HotParticle) == 128, "the gathers index HotParticle in steps of 16 doubles");
    const double* base = HP[0].x.data();
    const HotParticle& hi = HP[i];
    const __m512d xi = _mm512_set1_pd(hi.x.x()), yi = _mm512_set1_pd(hi.x.y()), zi = _mm512_set1_pd(hi.x.z());
    const __m512d ri = _mm512_set1_pd(hi.r), mi = _mm512_set1_pd(hi.invM);
    const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i iv = _mm256_set1_epi32(i);
    const __m512d zero = _mm512_setzero_pd();
    constexpr int oR = offsetof(HotParticle, r) / 8, oM = offsetof(HotParticle, invM) / 8;
    for (Index k = kb; k < ke; k += 8) {
        if (b.n > kBatch - 8) process();
        if constexpr (Wet) {
            if (bb.n > kBatch - 8) {
                process();
                processBeyond();
            }
        }
        const int cnt = static_cast<int>(std::min<Index>(8, ke - k));
        // the partners' line (x, r, invM) misses the caches: fetch those prefetchLanes pairs ahead
        for (int q = 0; q < cnt; ++q)
            if (k + q + prefetchLanes < kEnd) {
                const Index jp = nbr[k + q + prefetchLanes];
                __builtin_prefetch(&HP[jp]);
                __builtin_prefetch(reinterpret_cast<const char*>(&HP[jp]) + 64);
                __builtin_prefetch(&F[jp], 1);
                __builtin_prefetch(&T[jp], 1);
            }
        const __mmask8 lm = static_cast<__mmask8>((1u << cnt) - 1u);
        const __m256i jv = _mm256_maskz_loadu_epi32(lm, nbr + k);
        const __m256i off = _mm256_slli_epi32(jv, 4);  // j * 16 doubles
        const __m512d xj = _mm512_mask_i32gather_pd(zero, lm, off, base, 8);
        const __m512d yj = _mm512_mask_i32gather_pd(zero, lm, off, base + 1, 8);
        const __m512d zj = _mm512_mask_i32gather_pd(zero, lm, off, base + 2, 8);
        const __m512d rj = _mm512_mask_i32gather_pd(zero, lm, off, base + oR, 8);
        const __m512d mj = _mm512_mask_i32gather_pd(zero, lm, off, base + oM, 8);
        const __m512d dx = _mm512_sub_pd(xi, xj), dy = _mm512_sub_pd(yi, yj), dz = _mm512_sub_pd(zi, zj);
        const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                         _mm512_mul_pd(dz, dz));
        const __m512d rs = _mm512_add_pd(ri, rj);
        const __m512d ms = _mm512_add_pd(mi, mj);
        const __mmask8 touch = _mm512_mask_cmp_pd_mask(lm, d2, _mm512_mul_pd(rs, rs), _CMP_LT_OQ);
        __mmask8 am;
        __m256i kv;
        if constexpr (Cand) {
            if (k + kPrefetchActive < kEnd) __builtin_prefetch(act + lpos[k + kPrefetchActive], 1);
            if (k + kPrefetchCandidates < kEnd) {
                __builtin_prefetch(lpos + k + kPrefetchCandidates);
                __builtin_prefetch(nbr + k + kPrefetchCandidates);
            }
            kv = _mm256_maskz_loadu_epi32(lm, lpos + k);
            unsigned a = 0;
            for (int q = 0; q < cnt; ++q) a |= static_cast<unsigned>(act[lpos[k + q]] != 0) << q;
            am = static_cast<__mmask8>(a);
        } else {
            kv = _mm256_add_epi32(_mm256_set1_epi32(k), iota);
            const __m128i a8 = _mm_maskz_loadu_epi8(lm, act + k);
            am = static_cast<__mmask8>(_mm_test_epi8_mask(a8, a8));
        }
        const __mmask8 keepT = Wet ? static_cast<__mmask8>(touch | am) : touch;
        const __mmask8 keep = _mm512_mask_cmp_pd_mask(keepT, ms, zero, _CMP_NEQ_UQ);
        // the history lines of the group: pass 3 reads the kept pairs' when the batch is full, up
        // to 64 pairs later (a prefetch does not stall the appends; kPrefetchHistoryFrom). A prefetch
        // never faults: the lanes past the row (the next row's pairs, or position 0) are harmless
        if constexpr (H > 0) {
            if (prefetchHist) {
                if constexpr (Cand) {
                    alignas(32) Index kq[8];
                    _mm256_store_si256(reinterpret_cast<__m256i*>(kq), kv);
                    for (int q = 0; q < 8; ++q) __builtin_prefetch(hist + static_cast<std::ptrdiff_t>(kq[q]) * H);
                } else {
                    // (addresses as integers: the last group's lines may lie past the array's end)
                    const std::uintptr_t hk = reinterpret_cast<std::uintptr_t>(hist) +
                                              static_cast<std::uintptr_t>(k) * H * sizeof(double);
                    for (int o = 0; o < 8 * H; o += 8)  // a line per 8 doubles
                        __builtin_prefetch(reinterpret_cast<const void*>(hk + o * sizeof(double)));
                    if constexpr (H % 8 != 0)  // an unaligned range's last line
                        __builtin_prefetch(reinterpret_cast<const void*>(hk + (8 * H - 1) * sizeof(double)));
                }
            }
        }
        const __m512d rr = _mm512_mul_pd(ri, rj);
        auto append = [&](PairBatch& t, __mmask8 km) {
            const int m = t.n;
            _mm512_storeu_pd(t.dx + m, _mm512_maskz_compress_pd(km, dx));
            _mm512_storeu_pd(t.dy + m, _mm512_maskz_compress_pd(km, dy));
            _mm512_storeu_pd(t.dz + m, _mm512_maskz_compress_pd(km, dz));
            _mm512_storeu_pd(t.d2 + m, _mm512_maskz_compress_pd(km, d2));
            _mm512_storeu_pd(t.rs + m, _mm512_maskz_compress_pd(km, rs));
            _mm512_storeu_pd(t.ms + m, _mm512_maskz_compress_pd(km, ms));
            _mm512_storeu_pd(t.rr + m, _mm512_maskz_compress_pd(km, rr));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.i + m), iv);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.j + m), _mm256_maskz_compress_epi32(km, jv));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.k + m), _mm256_maskz_compress_epi32(km, kv));
            t.n = m + __builtin_popcount(km);
        };
        if constexpr (Wet) {
            // both appends unconditional: whether a group has a pair beyond contact is a coin flip.
            // The beyond-contact batch keeps the pairs' indices only (three stores, not ten, for
            // every group of a bed where few bridges stretch): its pass 3 recomputes the geometry
            append(b, static_cast<__mmask8>(keep & touch));
            const __mmask8 bm = static_cast<__mmask8>(keep & ~touch);
            const int m2 = bb.n;
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(bb.i + m2), iv);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(bb.j + m2), _mm256_maskz_compress_epi32(bm, jv));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(bb.k + m2), _mm256_maskz_compress_epi32(bm, kv));
            bb.n = m2 + __builtin_popcount(bm);
        } else {
            append(b, keep);
        }
        // separated (and no bridge): the history is dropped
        unsigned rel = static_cast<unsigned>(am & ~keepT & lm);
        while (rel) {
            Index kk = k + __builtin_ctz(rel);
            if constexpr (Cand) kk = lpos[kk];
            rel &= rel - 1;
            act[kk] = 0;
            if constexpr (H > 0) std::fill(hist + kk * H, hist + kk * H + H, 0.0);
        }
    }
}
#else
#define DEM_ROW_LANES 0
#endif

// Row i's own entry of the gather array, both lines (kPrefetchRows).
DEM_INLINE void prefetchRowEntry(const HotParticle* HP, Index i) {
    __builtin_prefetch(&HP[i]);
    __builtin_prefetch(reinterpret_cast<const char*>(&HP[i]) + 64);
}

// Particle f's gather entry, force and torque, ahead of the first pair that reads them.
// The rows' partners in the layer of cells above (the arrays are sorted by cell, z slowest) are the
// pair loop's first reads of those particles in the step: at row i, the particle State::listAhead
// entries ahead (the list's farthest partner) is prefetched, so that the front of first reads moves
// one particle per row ahead of them (kPrefetchLanes* catch the rest); farther ahead gains less
// (doc/performance.md, "Tuning constants").
DEM_INLINE void prefetchFront(const HotParticle* HP, const Vec3* F, const Vec3* T, Index f) {
    prefetchRowEntry(HP, f);
    __builtin_prefetch(&F[f], 1);
    __builtin_prefetch(&T[f], 1);
}

// Shared by the pair loop's touching and bridged branches.
// The relative motion at the contact point and the pair's per-particle data; returns the lever
// arms c_i, c_j from the centres to the contact point (the torque needs them).
DEM_INLINE void setPairKinematics(ContactGeometry& g, const HotParticle& hi, const HotParticle& hj, Index i,
                                  Index j, double dt, double& ci, double& cj) {
    const double Ri = hi.r, Rj = hj.r;
    ci = Ri - 0.5 * g.delta;
    cj = Rj - 0.5 * g.delta;
    g.vrel = hi.v - hj.v - (ci * hi.w + cj * hj.w).cross(g.n);
    g.vn = g.vrel.dot(g.n);
    g.vt = g.vrel - g.vn * g.n;
    g.wrel = hi.w - hj.w;
    g.Ri = Ri;
    g.Rj = Rj;
    g.invIi = hi.invI;
    g.invIj = hj.invI;
    g.dt = dt;
    g.i = i;
    g.j = j;
    g.mi = hi.mat;
    g.mj = hj.mat;
}

// A pair that no longer interacts: inactive, its history cleared.
template <int H>
DEM_INLINE void releasePair(std::uint8_t* act, double* hist, Index k) {
    if (act[k]) {
        act[k] = 0;
        if constexpr (H > 0) std::fill(hist + k * H, hist + k * H + H, 0.0);
    }
}

// A contact of row `next` comes: the open row's sums go into its force and torque, and the sums
// restart for `next` (next = -1: the last row closed).
DEM_INLINE void switchRow(Vec3* F, Vec3* T, Index& row, Vec3& Fi, Vec3& Ti, Index next) {
    if (next == row) return;
    if (row >= 0) {
        F[row] += Fi;
        T[row] += Ti;
    }
    Fi.setZero();
    Ti.setZero();
    row = next;
}

// The pair's force and torque: on j at once, on i into its row's sums.
DEM_INLINE void addPairForce(const ContactGeometry& g, const ContactForce& cf, double ci, double cj, Vec3& Fi,
                             Vec3& Ti, Vec3& Fj, Vec3& Tj) {
    const Vec3 fc = cf.fn * g.n + cf.ft;
    const Vec3 nxt = g.n.cross(cf.ft);
    Fi += fc;
    Fj -= fc;
    Ti += cf.mroll - ci * nxt;
    Tj -= cf.mroll + cj * nxt;
}

// The beyond-contact batch of the AVX-512 pass 1 holds indices only (rowLanes): its pairs'
// separations and sums by pass 1's expressions (the same values)
DEM_INLINE void beyondBatchSeparations(PairBatch& b, const HotParticle* HP) {
    const int n = b.n;
    for (int m = 0; m < n; ++m) {
        const HotParticle& hi = HP[b.i[m]];
        const HotParticle& hj = HP[b.j[m]];
        const double dx = hi.x.x() - hj.x.x(), dy = hi.x.y() - hj.x.y(), dz = hi.x.z() - hj.x.z();
        b.dx[m] = dx;
        b.dy[m] = dy;
        b.dz[m] = dz;
        b.d2[m] = (dx * dx + dy * dy) + dz * dz;
        b.rs[m] = hi.r + hj.r;
        b.ms[m] = hi.invM + hj.invM;
        b.rr[m] = hi.r * hj.r;
    }
}

// Pass 2: a batch's normals, overlaps, effective radii and masses, contact radii and damping
// scales - the square roots and the division, vectorisable (no loop-carried dependence)
template <class NL>
DEM_INLINE void batchContactGeometry(PairBatch& b) {
    const int n = b.n;
    for (int m = 0; m < n; ++m) {
        const double d = std::sqrt(b.d2[m]);
        const double inv = 1.0 / (d * b.rs[m] * b.ms[m]);
        const double sc = b.rs[m] * b.ms[m] * inv;
        b.nx[m] = b.dx[m] * sc;
        b.ny[m] = b.dy[m] * sc;
        b.nz[m] = b.dz[m] * sc;
        const double delta = b.rs[m] - d;
        b.delta[m] = delta;
        const double reff = b.rr[m] * d * b.ms[m] * inv;
        b.reff[m] = reff;
        const double meff = d * b.rs[m] * inv;
        b.meff[m] = meff;
        // sqrt(R* max(delta, 0)), not sqrt(max(R* delta, 0)): GCC vectorises the latter as a
        // square root of the negative product masked afterwards, which raises the invalid flag
        // (a trap under OpenFOAM's FOAM_SIGFPE) for a bridged pair beyond contact; same bits
        const double a = std::sqrt(reff * std::max(delta, 0.0));
        b.a[m] = a;
        b.ds[m] = NL::dampingScaleOf(meff, a);
    }
}

// Wet laws (an adhesion slot with state, liquid bridges): pass 1 also keeps the pairs that are
// not touching but hold a bridge (adhesion history > 0: the slot's apply() adds its force), pass 3
// evaluates them as Law::evaluate does, and every alive contact the slot marks pending (formation,
// rupture) is listed in pairEv for the serial pass. The one-pair loop this replaced did the same
// per pair. With the AVX-512 pass 1 the pairs beyond contact are evaluated in their own batch
// (rowLanes), so a particle's force sums its pairs in another order than the list's: the same
// forces to round-off, and the serial pass sorts pairEv back into list order (wetPostForces).
// Stride: the history doubles per contact in the arrays (Law's own, or a wet law's when its dry
// law runs a scene without liquid: forcesWithoutLiquid).
template <class Law, int Stride = Law::historySize>
void pairLoopBatched(System::State& s, Vec3* F, Vec3* T, long& nc, double& maxRatio,
                     [[maybe_unused]] const void* user, [[maybe_unused]] std::vector<Index>* pairEv) {
    using NL = typename Law::Normal;
    using A = typename Law::Adhesion;
    static_assert(Stride >= Law::historySize, "a contact's history fits in its stride");
    constexpr int H = Stride;
    [[maybe_unused]] constexpr int HA = Law::historyT + Law::historyR;  // adhesion part of the history
    Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    const double dt = s.dt;
    const int nMat = s.nMat;
    const PairCoeffs* C = s.coeffs.data();
    const HotParticle* HP = s.hot.data();
    const Index* start = s.start.data();
    const Index* nbr = s.nbr.data();
    double* hist = s.hist.data();
    std::uint8_t* act = s.active.data();
    // the batch of touching pairs and (wet, AVX-512 pass 1) the batch of bridged pairs beyond
    // contact; `cur` is the one that pass 3 evaluates
    PairBatch batchT;
    [[maybe_unused]] PairBatch batchB;
    PairBatch* cur = &batchT;
    [[maybe_unused]] DryLanes L;
    [[maybe_unused]] BridgeLanes B;  // liquid bridges: the lanes' bridges
    [[maybe_unused]] const WetRuntime* W = nullptr;
    if constexpr (kBridgeLanes<Law>) W = s.wet ? &s.wet->rt : nullptr;
    Index row = -1;  // row whose F[i], T[i] sums are open
    Vec3 Fi = Vec3::Zero(), Ti = Vec3::Zero();
    long ncl = 0;
    double mr = maxRatio;
    const Index kEnd = start[N];

    // A listed pair beyond contact that holds a bridge (or d rounded up to R_i + R_j): the slot's
    // force as Law::evaluate without contact; released when the slot no longer keeps it.
    [[maybe_unused]] auto bridgedBeyondContact = [&](int m, Vec3& Fi_, Vec3& Ti_) {
        if constexpr (A::enabled) {
            const PairBatch& b = *cur;
            const Index i = b.i[m], j = b.j[m], k = b.k[m];
            const HotParticle& hi = HP[i];
            const HotParticle& hj = HP[j];
            ContactGeometry g;
            g.delta = b.delta[m];
            g.n = Vec3(b.nx[m], b.ny[m], b.nz[m]);
            g.Reff = b.reff[m];
            g.invMi = hi.invM;
            g.invMj = hj.invM;
            g.meff = b.meff[m];
            g.a = 0.0;
            double ci, cj;
            setPairKinematics(g, hi, hj, i, j, dt, ci, cj);
            g.user = user;
            const PairCoeffs& c = C[hi.mat * nMat + hj.mat];
            ContactForce cf;
            double* h = hist + static_cast<std::ptrdiff_t>(k) * H;
            Law::clearContactSprings(h);      // as Law::evaluate without contact
            if (!A::apply(g, c, h + HA, cf)) {
                releasePair<H>(act, hist, k);
                return;
            }
            act[k] = 1;
            if (pairEv && A::pending(g, h + HA)) pairEv->push_back(k);
            addPairForce(g, cf, ci, cj, Fi_, Ti_, F[j], T[j]);
        }
    };
    // A touching contact of a wet law whose dry force and torques (fc, ti, tj as the lanes give
    // them) are known: the slot adds the force of the pair's bridge at contact, and the contact is
    // listed for the serial pass if it is pending (formation). The bridge's force is added to the
    // dry one after the dry part's assembly (f = (fn_dry n + ft_dry) + (fn_bridge n + ft_bridge),
    // where the slot path sums fn and ft first): the same forces to round-off.
    [[maybe_unused]] auto wetContactAtLane = [&](int m, double* h, Vec3& fc, Vec3& ti, Vec3& tj) {
        if constexpr (A::enabled) {
            const PairBatch& b = *cur;
            const Index i = b.i[m], j = b.j[m];
            const HotParticle& hi = HP[i];
            const HotParticle& hj = HP[j];
            ContactGeometry g;
            g.delta = b.delta[m];
            g.i = i;
            g.j = j;
            g.Ri = hi.r;
            g.Rj = hj.r;
            g.user = user;
            if (h[HA] > 0.0) {  // a bridge: its force at contact needs the kinematics
                g.n = Vec3(b.nx[m], b.ny[m], b.nz[m]);
                double ci, cj;
                setPairKinematics(g, hi, hj, i, j, dt, ci, cj);
                ContactForce cf;
                A::apply(g, C[hi.mat * nMat + hj.mat], h + HA, cf);
                fc += cf.fn * g.n + cf.ft;
                const Vec3 nxt = g.n.cross(cf.ft);
                ti -= ci * nxt;
                tj += cj * nxt;
            }
            if (pairEv && A::pending(g, h + HA)) pairEv->push_back(b.k[m]);
        }
    };
    auto process = [&]() {
        PairBatch& b = *cur;
        // the batch of bridged pairs beyond contact: no dry force unless d rounded to R_i + R_j
        // made a lane touching after all (pass 1 tests d^2 < (R_i + R_j)^2, this pass delta > 0)
        [[maybe_unused]] const bool beyond = cur == &batchB;
        const int n = b.n;
        // the open row's sums, the counters and the arrays in locals: the closure's copies would be
        // reloaded and stored again after every store to a double (they might alias)
        Index rowL = row;
        Vec3 FiL = Fi, TiL = Ti;
        long nclL = ncl;
        double mrL = mr;
        Vec3* const FL = F;
        Vec3* const TL = T;
        double* const histL = hist;
        std::uint8_t* const actL = act;
        auto close = [&]() {
            row = rowL;
            Fi = FiL;
            Ti = TiL;
            ncl = nclL;
            mr = mrL;
            b.n = 0;
        };
        if (beyond) beyondBatchSeparations(b, HP);
        batchContactGeometry<NL>(b);
        if constexpr (kVectorPass3<Law> || kWetLanes<Law>) {
            // pass 3 vectorised: gather, evaluate all lanes at once, then accumulate in list order;
            // a batch of one pair of materials (the common case) reads its coefficients once
            int pairType[kBatch];
            const int type0 = n > 0 ? HP[b.i[0]].mat * nMat + HP[b.j[0]].mat : 0;
            bool uniform = true;
            [[maybe_unused]] bool oneType = true;    // wet: one pair of materials (mu aside)
            [[maybe_unused]] double laneMu[kBatch];  // wet: the slot's sliding friction per lane
            // wet without the lubrication model: every lane's friction is the pair's mu
            [[maybe_unused]] bool slotFriction = true;
            if constexpr (kBridgeLanes<Law>) {
                slotFriction = W && W->lubrication;
            }
            // the beyond-contact batch needs the dry lanes only if d rounded to R_i + R_j made a lane
            // touching; without them it needs no tangential history
            bool needDry = true;
            if constexpr (kWetLanes<Law>) {
                if (beyond) {
                    needDry = false;
                    for (int m = 0; m < n; ++m) needDry |= b.delta[m] > 0.0;
                }
            }
            [[maybe_unused]] int nBridged = 0;
            for (int m = 0; m < n; ++m) {
                const HotParticle& hi = HP[b.i[m]];
                const HotParticle& hj = HP[b.j[m]];
                L.vx[m] = hi.v.x() - hj.v.x();
                L.vy[m] = hi.v.y() - hj.v.y();
                L.vz[m] = hi.v.z() - hj.v.z();
                L.wix[m] = hi.w.x();
                L.wiy[m] = hi.w.y();
                L.wiz[m] = hi.w.z();
                L.wjx[m] = hj.w.x();
                L.wjy[m] = hj.w.y();
                L.wjz[m] = hj.w.z();
                L.ri[m] = hi.r;
                L.rj[m] = hj.r;
                const double* h = histL + static_cast<std::ptrdiff_t>(b.k[m]) * H;
                if (needDry) {
                    L.h0[m] = h[0];
                    L.h1[m] = h[1];
                    L.h2[m] = h[2];
                }
                pairType[m] = hi.mat * nMat + hj.mat;
                uniform &= pairType[m] == type0;
                if constexpr (kBridgeLanes<Law>) {
                    // the lane's bridge (volume > 0; 0: none) for the bridge lanes
                    B.vol[m] = h[HA];
                    B.sc[m] = h[HA + 3];
                    B.fc0[m] = h[HA + 4];
                    nBridged += h[HA] > 0.0;
                    if (!slotFriction) continue;  // every lane's friction is its pair's mu
                }
                if constexpr (A::enabled) {
                    // the slot's sliding friction (wet-friction lubrication model): a batch whose
                    // lanes all have the pair's mu keeps the uniform coefficients
                    ContactGeometry g;
                    g.i = b.i[m];
                    g.j = b.j[m];
                    g.mi = hi.mat;
                    g.mj = hj.mat;
                    g.user = user;
                    const PairCoeffs& c = C[pairType[m]];
                    laneMu[m] = A::friction(g, c, h + HA);
                    uniform &= laneMu[m] == c.mu;
                }
            }
            if constexpr (A::enabled) {
                oneType = uniform;
                if (!uniform) {
                    oneType = true;
                    for (int m = 0; m < n; ++m) oneType &= pairType[m] == type0;
                }
            }
            // the bridges in lanes when the batch has one pair of materials, else by the slot; a
            // touching batch whose bridges all take the values kept for contact gets their force in
            // the dry lanes (one lane pass, not two)
            [[maybe_unused]] bool bridgeLanes = false, bridgesInDry = false;
            if constexpr (kBridgeLanes<Law>) {
                bridgeLanes = oneType && W && nBridged > 0;
                const bridge::ViscousParams* vp = bridgeLanes ? &W->pair[type0].viscous : nullptr;
                if (bridgeLanes && needDry && uniform && !beyond && vp->viscosity > 0.0 && vp->normal &&
                    vp->tangential) {
                    bridgesInDry = touchingBridgesKept(b, L, B, n, vp->min_gap, W->contactViscous[type0]);
                    if (bridgesInDry) {
                        TouchingBridges tb;
                        tb.B = &B;
                        tb.cn = W->contactViscous[type0].cn;
                        tb.ct = W->contactViscous[type0].ct;
                        dryContactLanesUniformWithBridges<NL::kind>(b, L, n, dt, C[type0], tb);
                    }
                }
            }
            if (needDry && !bridgesInDry) {
                if (uniform) {
                    dryContactLanesUniform<NL::kind>(b, L, n, dt, C[type0]);
                } else {
                    for (int m = 0; m < n; ++m) setLaneCoefficients<NL::kind>(L, m, C[pairType[m]]);
                    if constexpr (A::enabled) {
                        if (slotFriction)  // else setLaneCoefficients gave each lane its pair's mu
                            for (int m = 0; m < n; ++m) L.mu[m] = laneMu[m];
                    }
                    dryContactLanes<NL::kind>(b, L, n, dt);
                }
            }
            if constexpr (kBridgeLanes<Law>) {
                if (bridgeLanes && !bridgesInDry)
                    liquidBridgeLanes(b, L, B, n, W->pair[type0], W->cosTheta[type0], W->contactViscous[type0]);
            }
            if constexpr (kBridgeLanes<Law>) {
                if (bridgeLanes) {
                    // Every lane's force comes from the lanes: this loop calls nothing (a call, even
                    // on a rare branch, kept the row's sums and counters in memory across the whole
                    // loop); the pairs that need the serial pass are listed after it, in the same
                    // order. The same operations as the general loop below, so the same bits.
                    Index ev[kBatch];
                    int nEv = 0;
                    const double* film = W->liquid;
                    for (int m = 0; m < n; ++m) {
                        const Index i = b.i[m], j = b.j[m], k = b.k[m];
                        switchRow(FL, TL, rowL, FiL, TiL, i);
                        double* h = histL + static_cast<std::ptrdiff_t>(k) * H;
                        if (!(b.delta[m] > 0.0)) {  // beyond contact (or d rounded up)
                            if (!(B.vol[m] > 0.0)) {  // no bridge: apply() does not keep it
                                releasePair<H>(actL, histL, k);
                                continue;
                            }
                            actL[k] = 1;
                            // no contact area: the tangential and rolling springs restart (Law::evaluate)
                            Law::clearContactSprings(h);
                            ev[nEv] = k;
                            nEv += -b.delta[m] >= B.sc[m];  // pending(): rupture
                            const Vec3 fc(B.fx[m], B.fy[m], B.fz[m]);
                            FiL += fc;
                            FL[j] -= fc;
                            TiL += Vec3(0.0 - B.qix[m], 0.0 - B.qiy[m], 0.0 - B.qiz[m]);
                            TL[j] -= Vec3(0.0 + B.qjx[m], 0.0 + B.qjy[m], 0.0 + B.qjz[m]);
                            continue;
                        }
                        h[0] = L.h0[m];
                        h[1] = L.h1[m];
                        h[2] = L.h2[m];
                        actL[k] = 1;
                        if (bridgesInDry && B.vol[m] > 0.0) {  // a touching bridge, its force in L's
                            const Vec3 fc(L.fx[m], L.fy[m], L.fz[m]);
                            FiL += fc;
                            FL[j] -= fc;
                            TiL += Vec3(L.tix[m], L.tiy[m], L.tiz[m]);
                            TL[j] -= Vec3(L.tjx[m], L.tjy[m], L.tjz[m]);
                            // pending(): gap >= s_c never holds for a touching bridge
                        } else if (B.vol[m] > 0.0) {  // a touching bridge: dry lane + bridge lane
                            FiL += Vec3(L.fx[m] + B.fx[m], L.fy[m] + B.fy[m], L.fz[m] + B.fz[m]);
                            FL[j] -= Vec3(L.fx[m] + B.fx[m], L.fy[m] + B.fy[m], L.fz[m] + B.fz[m]);
                            TiL += Vec3(L.tix[m] - B.qix[m], L.tiy[m] - B.qiy[m], L.tiz[m] - B.qiz[m]);
                            TL[j] -= Vec3(L.tjx[m] + B.qjx[m], L.tjy[m] + B.qjy[m], L.tjz[m] + B.qjz[m]);
                            ev[nEv] = k;
                            nEv += -b.delta[m] >= B.sc[m];  // pending() (gap < 0: never)
                        } else {  // touching, no bridge: the dry force; pending(): formation
                            const Vec3 fc(L.fx[m], L.fy[m], L.fz[m]);
                            FiL += fc;
                            FL[j] -= fc;
                            TiL += Vec3(L.tix[m], L.tiy[m], L.tiz[m]);
                            TL[j] -= Vec3(L.tjx[m], L.tjy[m], L.tjz[m]);
                            ev[nEv] = k;
                            nEv += W->formable(film[i], L.ri[m]) && W->formable(film[j], L.rj[m]);
                        }
                        ++nclL;
                        mrL = largerOverlapRatio(mrL, b.delta[m], std::min(L.ri[m], L.rj[m]));
                    }
                    if (pairEv) pairEv->insert(pairEv->end(), ev, ev + nEv);
                    close();
                    return;
                }
            }
            for (int m = 0; m < n; ++m) {
                const Index i = b.i[m], j = b.j[m], k = b.k[m];
                switchRow(FL, TL, rowL, FiL, TiL, i);
                // (a wet batch whose bridges took the lanes was accumulated above)
                if (!(b.delta[m] > 0.0)) {
                    // wet: a bridge beyond contact (or d rounded up to R_i + R_j); dry: d rounded up to R_i + R_j,
                    // not touching (as evaluate)
                    if constexpr (A::enabled) bridgedBeyondContact(m, FiL, TiL);
                    else releasePair<H>(actL, histL, k);
                    continue;
                }
                double* h = histL + static_cast<std::ptrdiff_t>(k) * H;
                h[0] = L.h0[m];
                h[1] = L.h1[m];
                h[2] = L.h2[m];
                actL[k] = 1;
                if constexpr (A::enabled) {
                    Vec3 fc(L.fx[m], L.fy[m], L.fz[m]);
                    Vec3 ti(L.tix[m], L.tiy[m], L.tiz[m]), tj(L.tjx[m], L.tjy[m], L.tjz[m]);
                    wetContactAtLane(m, h, fc, ti, tj);
                    FiL += fc;
                    FL[j] -= fc;
                    TiL += ti;
                    TL[j] -= tj;
                } else {
                    const Vec3 fc(L.fx[m], L.fy[m], L.fz[m]);
                    FiL += fc;
                    FL[j] -= fc;
                    TiL += Vec3(L.tix[m], L.tiy[m], L.tiz[m]);
                    TL[j] -= Vec3(L.tjx[m], L.tjy[m], L.tjz[m]);
                }
                ++nclL;
                mrL = largerOverlapRatio(mrL, b.delta[m], std::min(L.ri[m], L.rj[m]));
            }
            close();
            return;
        }
        // pass 3: the slots, contact by contact in list order
        for (int m = 0; m < n; ++m) {
            const Index i = b.i[m], j = b.j[m], k = b.k[m];
            switchRow(FL, TL, rowL, FiL, TiL, i);
            const HotParticle& hi = HP[i];
            const HotParticle& hj = HP[j];
            ContactGeometry g;
            g.delta = b.delta[m];
            if (!(g.delta > 0.0)) {
                // wet: a bridge beyond contact (or d rounded up to R_i + R_j); dry: d rounded up to R_i + R_j,
                // not touching (as evaluate)
                if constexpr (A::enabled) bridgedBeyondContact(m, FiL, TiL);
                else releasePair<H>(actL, histL, k);
                continue;
            }
            g.n = Vec3(b.nx[m], b.ny[m], b.nz[m]);
            g.Reff = b.reff[m];
            g.invMi = hi.invM;
            g.invMj = hj.invM;
            g.meff = b.meff[m];
            g.a = b.a[m];
            g.dampScale = b.ds[m];
            double ci, cj;
            setPairKinematics(g, hi, hj, i, j, dt, ci, cj);
            if constexpr (A::enabled) g.user = user;
            const PairCoeffs& c = C[hi.mat * nMat + hj.mat];
            ContactForce cf;
            double fe;
            Law::evaluateTouching(g, c, histL + static_cast<std::ptrdiff_t>(k) * H, cf, fe);
            actL[k] = 1;
            if constexpr (A::enabled) {
                if (pairEv && A::pending(g, histL + static_cast<std::ptrdiff_t>(k) * H + HA)) pairEv->push_back(k);
            }
            addPairForce(g, cf, ci, cj, FiL, TiL, FL[j], TL[j]);
            ++nclL;
            mrL = largerOverlapRatio(mrL, g.delta, std::min(hi.r, hj.r));
        }
        close();
    };

    auto processT = [&]() {
        cur = &batchT;
        process();
    };
    [[maybe_unused]] auto processB = [&]() {
        cur = &batchB;
        process();
    };
    PairBatch& b = batchT;  // the scalar pass 1 keeps every pair in one batch

    // the scalar pass 1's pair: partner j at list position k, appended to the batch when it touches
    // (or, wet, when active); the same operations for the whole list's rows and the candidates'
    [[maybe_unused]] auto scalarPair = [&](Index i, const Vec3& xi, double Ri, const HotParticle& hi, Index j,
                                           Index k) {
            const HotParticle& hj = HP[j];
            const Vec3 dx = xi - hj.x;
            const double d2 = dx.squaredNorm();
            const double Rj = hj.r;
            const double rs = Ri + Rj;
            const double msum = hi.invM + hj.invM;
            // branch-free append (touching or not is a coin flip in a dense bed: the branch was
            // mispredicted often); a pair is kept when touching and not both fixed
            const bool touch = d2 < rs * rs;
            // wet: a listed pair with a bridge interacts without contact; only an active pair can
            // hold one, so every active pair is kept and the batch releases those without (the
            // history is not read here: its load would stall this pass's chain of appends)
            bool keep = touch;
            if constexpr (A::enabled) keep = touch | (act[k] != 0);
            const int m = b.n;
            b.dx[m] = dx.x();
            b.dy[m] = dx.y();
            b.dz[m] = dx.z();
            b.d2[m] = d2;
            b.rs[m] = rs;
            b.ms[m] = msum;
            b.rr[m] = Ri * Rj;
            b.i[m] = i;
            b.j[m] = j;
            b.k[m] = k;
            b.n += keep & (msum != 0.0);
            if (!keep & (act[k] != 0)) {  // separated (and no bridge): the history is dropped
                act[k] = 0;
                if constexpr (H > 0) std::fill(hist + k * H, hist + k * H + H, 0.0);
            }
            if (b.n == kBatch) processT();
    };
    // the gather of HP[j] misses the caches (measured: the loads of hj took ~45 % of this pass):
    // fetch the partner a few pairs ahead, both lines, and its force/torque slots
    [[maybe_unused]] auto prefetchPartner = [&](Index jp) {
        __builtin_prefetch(&HP[jp]);
        __builtin_prefetch(reinterpret_cast<const char*>(&HP[jp]) + 64);
        __builtin_prefetch(&F[jp], 1);
        __builtin_prefetch(&T[jp], 1);
    };
    // pass 1, over this thread's rows (static schedule: one contiguous chunk, in order)
    const Index front = s.listAhead;  // the first reads' front: row i + front
#if DEM_ROW_LANES
    [[maybe_unused]] const bool prefetchHist = s.hist.size() * sizeof(double) >= kPrefetchHistoryFrom;
    [[maybe_unused]] const Index prefetchLanes = N >= kPrefetchLanesFarFrom ? kPrefetchLanesFar : kPrefetchLanes;
#endif
    // the contact candidates' rows (contact_candidates.cpp): the pairs that can touch, in the list's
    // order, so the same kept pairs in the same order as the whole rows (the same bits)
    if (s.cand.on && s.cand.start.size() == p.size() + 1) {
        const Index* cs = s.cand.start.data();
        const Index* cj = s.cand.j.data();
        const Index* ck = s.cand.k.data();
        const Index cEnd = cs[N];
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < N; ++i) {
            if (i + kPrefetchRows < N) prefetchRowEntry(HP, i + kPrefetchRows);
            if (i + front < N) prefetchFront(HP, F, T, i + front);
            if (i + kPrefetchRowStarts <= N) __builtin_prefetch(cs + i + kPrefetchRowStarts);
            if (cs[i] == cs[i + 1]) continue;
#if DEM_ROW_LANES
            rowLanes<A::enabled, H, true>(batchT, batchB, HP, cj, ck, act, hist, prefetchHist, prefetchLanes, i, cs[i],
                                          cs[i + 1], cEnd, F, T, processT, processB);
#else
            const HotParticle& hi = HP[i];
            for (Index q = cs[i]; q < cs[i + 1]; ++q) {
                if (q + kPrefetch < cEnd) prefetchPartner(cj[q + kPrefetch]);
                scalarPair(i, hi.x, hi.r, hi, cj[q], ck[q]);
            }
#endif
        }
    } else
#pragma omp for schedule(static) nowait
    for (Index i = 0; i < N; ++i) {
        const Index kb = start[i], ke = start[i + 1];
        if (i + kPrefetchRows < N) prefetchRowEntry(HP, i + kPrefetchRows);
        if (i + front < N) prefetchFront(HP, F, T, i + front);
        if (kb == ke) continue;
#if DEM_ROW_LANES
        rowLanes<A::enabled, H, false>(batchT, batchB, HP, nbr, nullptr, act, hist, prefetchHist, prefetchLanes, i, kb,
                                       ke, kEnd, F, T, processT, processB);
        continue;
#else
        const HotParticle& hi = HP[i];
        for (Index k = kb; k < ke; ++k) {
            if (k + kPrefetch < kEnd) prefetchPartner(nbr[k + kPrefetch]);
            scalarPair(i, hi.x, hi.r, hi, nbr[k], k);
        }
#endif
    }
    processT();
    if constexpr (A::enabled) processB();  // only wet laws fill the beyond-contact batch
    switchRow(F, T, row, Fi, Ti, -1);
    nc += ncl;
    maxRatio = mr;
#pragma omp barrier
}

// This thread's force and torque sums for the force pass: on one thread the particles' own arrays,
// started from gravity and the external loads unless the drift did that (State::forceInit); on
// several, the thread's buffers from zero (sumThreadForces adds the loads)
void startThreadForces(System::State& s, int t, Vec3*& F, Vec3*& T) {
    Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    if (s.nThreads == 1) {
        F = p.f.data();
        T = p.torque.data();
        if (!s.forceInit) {
            const Vec3 grav = s.cfg.gravity;
            for (Index i = 0; i < N; ++i) {
                F[i] = p.mass[i] * grav + p.fExt[i];
                T[i] = p.torqueExt[i];
            }
        }
    } else {
        F = s.fBuf[t].data();
        T = s.tBuf[t].data();
        std::fill(F, F + N, Vec3::Zero());
        std::fill(T, T + N, Vec3::Zero());
    }
}

// Several threads: each particle's force is its loads plus the threads' sums in thread order (the
// same bits for any schedule)
void sumThreadForces(System::State& s) {
    Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    const int nt = s.nThreads;
    const Vec3 grav = s.cfg.gravity;
#pragma omp parallel for num_threads(nt) schedule(static)
    for (Index i = 0; i < N; ++i) {
        Vec3 f = p.mass[i] * grav + p.fExt[i];
        Vec3 tq = p.torqueExt[i];
        for (int t = 0; t < nt; ++t) {
            f += s.fBuf[t][i];
            tq += s.tBuf[t][i];
        }
        p.f[i] = f;
        p.torque[i] = tq;
    }
}

template <class Law, int Stride = Law::historySize>
void forcesKernel(System::State& s) {
    using A = typename Law::Adhesion;
    static_assert(Stride >= Law::historySize, "a contact's history fits in its stride");
    constexpr int MW = System::State::maxWall;
    const int nt = s.nThreads;
    refreshHot(s);
    if (!s.cand.valid || s.cand.expired) buildContactCandidates(s);  // pass 1 scans them
    double maxRatio = 0.0;
    long nc = 0, nw = 0;
    int badWallMaterial = 0, wallOverflow = 0;
    // adhesion slots with per-particle state (liquid bridges): their tables, and per-thread lists
    // of the contacts that need the serial pass after this one (formation, rupture)
    const void* user = s.adhesionData;
    if constexpr (A::enabled) {
        if (s.wet) {
            s.wet->rt.liquid = s.p.liquid.data();
            user = &s.wet->rt;
            s.wet->pairEvents.resize(nt);
            s.wet->wallEvents.resize(nt);
            for (int t = 0; t < nt; ++t) {
                s.wet->pairEvents[t].clear();
                s.wet->wallEvents[t].clear();
            }
        }
    }

#pragma omp parallel num_threads(nt) reduction(max : maxRatio) reduction(+ : nc, nw, badWallMaterial, wallOverflow)
    {
        const int t = omp_get_thread_num();
        [[maybe_unused]] std::vector<Index>* pairEv = nullptr;
        [[maybe_unused]] std::vector<WallEvent>* wallEv = nullptr;
        if constexpr (A::enabled) {
            if (s.wet) {
                pairEv = &s.wet->pairEvents[t];
                wallEv = &s.wet->wallEvents[t];
            }
        }
        Vec3* F;
        Vec3* T;
        startThreadForces(s, t, F, T);
        pairLoopBatched<Law, Stride>(s, F, T, nc, maxRatio, user, pairEv);
        wallLoop<Law, Stride>(s, F, T, nw, maxRatio, badWallMaterial, wallOverflow, user, wallEv);
    }
    if (nt > 1) sumThreadForces(s);
    s.hotFresh = false;
    s.forceInit = false;
    s.maxOverlapRatio = maxRatio;
    s.nContacts = nc;
    s.nWallContacts = nw;
    if (badWallMaterial > 0)
        throw InputError("a wall reports a material index outside the material table (have " +
                         std::to_string(s.nMat) + " materials)");
    if (wallOverflow > 0)
        s.log("warning: a particle touched more than " + std::to_string(MW) + " wall features; extra ones ignored");
}

template <class Law>
double energyKernel(const System::State& s) {
    constexpr int H = Law::historySize;
    const Particles& p = s.p;
    double e = 0.0;
    const Index N = static_cast<Index>(p.size());
    if (s.start.size() != p.size() + 1) return 0.0;
    for (Index i = 0; i < N; ++i) {
        for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
            const Index j = s.nbr[k];
            const Vec3 dx = p.x[i] - p.x[j];
            const double d = dx.norm();
            ContactGeometry g;
            g.n = dx / d;
            g.delta = p.radius[i] + p.radius[j] - d;
            if (g.delta <= 0.0) continue;
            g.Reff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
            g.a = std::sqrt(g.Reff * g.delta);
            e += Law::elasticEnergy(g, s.pc(p.material[i], p.material[j]), s.hist.data() + static_cast<std::size_t>(k) * H);
        }
    }
    std::vector<WallContactPoint> buf;
    for (std::size_t q = 0; q < s.wallNear.size(); ++q) {
        const Index i = s.wallNear[q];
        buf.clear();
        s.walls.query(p.x[i], p.radius[i], 0.0, buf);
        for (const WallContactPoint& pt : buf) {
            ContactGeometry g;
            g.n = pt.normal;
            g.delta = p.radius[i] - pt.distance;
            if (g.delta <= 0.0 || pt.material < 0 || pt.material >= s.nMat) continue;
            g.Reff = p.radius[i];
            g.a = std::sqrt(g.Reff * g.delta);
            static const double zero[16] = {};
            const double* h = zero;
            for (int m = 0; m < s.wallCount[q]; ++m) {
                const WallKey& key = s.wallKeys[q * System::State::maxWall + m];
                if (key.wall == pt.wall && key.feature == pt.feature && H > 0)
                    h = &s.wallHist[(q * System::State::maxWall + m) * H];
            }
            e += Law::elasticEnergy(g, s.pc(p.material[i], pt.material), h);
        }
    }
    return e;
}

// A wet law's dry law (the same slots, adhesion none) on the wet law's history layout: the force
// pass of a scene that holds no liquid (System::step decides), whose results are the dry law's
// (test WetContact.WetSlotSwitchedOffGivesTheDryBitsInAHopper), at the dry law's cost.
template <class Law>
KernelForces withoutLiquid() {
    using A = typename Law::Adhesion;
    if constexpr (A::enabled) {
        using Dry = ContactLaw<typename Law::Normal, typename Law::Tangential, typename Law::Rolling, AdhesionNone>;
        static_assert(Dry::historyT + Dry::historyR == Law::historyT + Law::historyR,
                      "the dry part of the history leads in both laws");
        return &forcesKernel<Dry, Law::historySize>;
    } else {
        return nullptr;
    }
}

template <class N, class T, class R, class A>
const KernelSet& kernelFor() {
    using Law = ContactLaw<N, T, R, A>;
    static const KernelSet k{N::name,          T::name,   R::name, A::name, Law::historySize,
                             Law::historyT + Law::historyR, A::enabled,
                             &forcesKernel<Law>, withoutLiquid<Law>(), &energyKernel<Law>, &A::range,
                             &networkKernel<Law>};
    return k;
}

template <class... Ts>
bool hasName(const std::string& s, TypeList<Ts...>) {
    return ((s == Ts::name) || ...);
}

template <class N, class T, class R, class... As>
const KernelSet* pickA(const ContactModel& m, TypeList<As...>) {
    const KernelSet* r = nullptr;
    ((m.adhesion == As::name ? (r = &kernelFor<N, T, R, As>(), true) : false) || ...);
    return r;
}
template <class N, class T, class... Rs>
const KernelSet* pickR(const ContactModel& m, TypeList<Rs...>) {
    const KernelSet* r = nullptr;
    ((m.rolling == Rs::name ? (r = pickA<N, T, Rs>(m, AdhesionModels{}), true) : false) || ...);
    return r;
}
template <class N, class... Ts>
const KernelSet* pickT(const ContactModel& m, TypeList<Ts...>) {
    const KernelSet* r = nullptr;
    ((m.tangential == Ts::name ? (r = pickR<N, Ts>(m, RollingModels{}), true) : false) || ...);
    return r;
}
template <class... Ns>
const KernelSet* pickN(const ContactModel& m, TypeList<Ns...>) {
    const KernelSet* r = nullptr;
    ((m.normal == Ns::name ? (r = pickT<Ns>(m, TangentialModels{}), true) : false) || ...);
    return r;
}

}  // namespace

bool contactCandidatesSupported() { return true; }

const KernelSet& selectKernel(const ContactModel& m) {
    auto check = [](const std::string& slot, const std::string& v, bool ok, const std::string& valid) {
        if (!ok)
            throw InputError("contact model: unknown " + slot + " model '" + v + "'; valid: " + valid);
    };
    check("normal", m.normal, hasName(m.normal, NormalModels{}), namesOf(NormalModels{}));
    check("tangential", m.tangential, hasName(m.tangential, TangentialModels{}), namesOf(TangentialModels{}));
    check("rolling", m.rolling, hasName(m.rolling, RollingModels{}), namesOf(RollingModels{}));
    check("adhesion", m.adhesion, hasName(m.adhesion, AdhesionModels{}), namesOf(AdhesionModels{}));
    return *pickN(m, NormalModels{});
}

}  // namespace dem
