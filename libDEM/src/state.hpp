// Internal state of dem::System, shared by the translation units of src/.
#pragma once

#include "dem/contact/liquid_bridge.hpp"
#include "dem/contact_network.hpp"
#include "dem/system.hpp"

#include <array>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace dem {

struct KernelSet;

// Storage that starts on a cache line (64 B): the contact histories. With std::allocator a large
// vector starts 16 B past a page (malloc's header), so a wet law's 8-double history (64 B per
// listed pair) straddled two lines and every pair's history load touched both.
template <class T>
struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::size_t kAlign = 64;
    CacheLineAllocator() noexcept = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
    }
    void deallocate(T* q, std::size_t) noexcept { ::operator delete(q, std::align_val_t(kAlign)); }
    template <class U>
    bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
    template <class U>
    bool operator!=(const CacheLineAllocator<U>&) const noexcept { return false; }
};
// H doubles per listed pair, each pair's history at k * H
using HistoryVector = std::vector<double, CacheLineAllocator<double>>;

// What the pair loop reads of a neighbour, packed in two cache lines (a gather copy of the
// SoA arrays, refreshed before each force pass; the SoA arrays stay the state).
struct alignas(64) HotParticle {
    Vec3 x;
    double r;
    Vec3 v;
    double invM;
    Vec3 w;
    double invI;
    int mat;
};

struct WallKey {
    int wall;
    std::uint64_t feature;
};

// A wall contact that needs the wet serial pass: slot m of near-wall entry q (m = -1: the
// bridge liquid `volume` lost its wall feature - wall switched off, feature gone - and goes back).
struct WallEvent {
    Index q;
    int m;
    double volume;
    int wallMaterial;
};

// Liquid-bridge state of a wet scene (null for dry scenes).
struct WetState {
    WetRuntime rt;                       // what the slot reads
    double pairRange = 0.0, wallRange = 0.0;  // current reach [m] (>= 1.1 x the largest s_c)
    double left = 0.0;                   // liquid carried out by removed particles [m^3]
    std::size_t detached = 0;            // entries of toRemove whose liquid is already accounted
    long formations = 0, ruptures = 0;
    int historyOffset = 0;               // adhesion part of the contact history
    bridge::RuptureSplit split = bridge::RuptureSplit::AsContributed;
    std::vector<std::vector<Index>> pairEvents;      // per thread, list positions k
    std::vector<std::vector<WallEvent>> wallEvents;  // per thread
};

struct InserterState {
    InsertionSpec spec;
    std::mt19937_64 rng;
    long inserted = 0;
    double nextTime = 0;
    bool done = false;
};

struct System::State {
    SystemConfig cfg;
    MaterialTable materials;
    WallSet walls;
    Particles p;

    // derived at setup
    bool isSetup = false;
    std::vector<PairCoeffs> coeffs;  // nMat x nMat
    int nMat = 0;
    std::vector<double> extraRange;  // nMat x nMat, adhesion reach added to the cut-off (0 for dry)
    double maxExtraRange = 0.0;
    std::vector<double> wallRange;   // per particle material: max reach towards walls
    const KernelSet* kernel = nullptr;
    std::string lawName;
    int H = 0;                       // history doubles per contact
    double dt = 0.0;
    double skin = 0.0;
    TimeStepInfo tsInfo;
    double minRadiusChecked = 0.0;

    // time
    double time = 0.0;
    long step = 0;
    GlobalId nextId = 0;

    // neighbour list (half list, pair stored in the row of the smaller global id)
    std::vector<Index> start;  // N+1
    std::vector<Index> nbr;
    std::vector<GlobalId> nbrId;  // the partner's global id per list pair (carries histories at the next build)
    HistoryVector hist;  // H per pair (cache-line aligned)
    std::vector<std::uint8_t> active;
    std::vector<Vec3> x0;      // positions at the last build
    bool needRebuild = true;
    long builds = 0;
    std::size_t listN = 0;     // particle count the list was built for
    std::vector<Index> cellStart, cellOf, cellOrder;
    // the cell grid of the last build (list_validity.cpp bins the current positions into it)
    Vec3 gridLo = Vec3::Zero(), gridInv = Vec3::Zero();
    int gridDims[3] = {0, 0, 0};
    // per particle: how far it may move before it could reach a wall the build did not see
    // (half the skin near a wall, the skin or the clearance elsewhere)
    std::vector<double> wallSlack;
    // per particle at the last list build: 1 if it took the wall reach of liquid bridges (it held a
    // wall bridge, or no old list), 0 if not (neighbour.cpp, wallReaches); checkpointed, so that the
    // restored build takes the same near set and slack
    std::vector<std::uint8_t> wallReachTaken;
    long buildsAvoided = 0;                       // steps past half the skin without a build
    std::vector<Vec3> blockLo, blockHi;           // scratch of listStillValid
    std::vector<std::array<int, 3>> fastCells;    // cells of the fast particles

    // Contact candidates (contact_candidates.cpp): the neighbour-list pairs that can touch before
    // the candidates' next build, in the list's order - the pairs of a mobile particle, the active
    // ones and those within `reach` of contact at the candidates' build. The force pass scans
    // them instead of the whole list while `on`; no result depends on them.
    struct ContactCandidates {
        bool valid = false;    // built for the current neighbour list
        bool on = false;       // in use (off: the scene moves too much for them to pay)
        bool expired = false;  // a slow particle moved reach/2 since the build (System::step)
        double reach = 0.0;    // gap below which a pair of slow particles is a candidate [m]
        long builds = 0, stepsSinceBuild = 0;
        std::vector<Index> start, j, k;  // rows as the list's; partner and list position
        std::vector<Vec3> x;             // positions at the build
        std::vector<std::uint8_t> mobile;
    } cand;

    // walls near particles (found at the build, within skin + range)
    static constexpr int maxWall = 8;
    std::vector<Index> wallNear;
    std::vector<double> wallClear;  // surface clearance to the nearest wall at the build (<= 0: touching), without the wet reach
    std::vector<int> wallCount;
    std::vector<WallKey> wallKeys;  // maxWall per near particle
    std::vector<double> wallHist;   // maxWall * H per near particle
    std::vector<std::uint8_t> wallActive;
    // near-wall cache: per near particle q the walls and mesh triangles within its reach at the
    // build (wallItems[wallItemStart[q] .. wallItemStart[q+1]]); the force pass queries only those
    std::vector<Index> wallItemStart;
    std::vector<WallNearItem> wallItems;
    double wallDisp = 0.0;          // largest wall travel since the build
    // wall candidates: particles within candidateSkin of a wall at the last full wall query;
    // only they are queried at list builds (the full query is redone when the accumulated
    // displacement bound exceeds candidateSkin - 1.5 skin)
    std::vector<std::uint8_t> wallCand;
    double candDisp = 1e300;        // accumulated displacement bound since the full query
    double lastMaxDisp = 0.0;       // largest particle displacement at the moment of the build
    long fullWallQueries = 0;

    std::vector<HotParticle> hot;
    // set by the drift of System::step, cleared by a list build and by the force pass: hot holds
    // this step's state (hotFresh), p.f/p.torque hold gravity + external force and torque only
    // (forceInit, one thread), so the force pass need not copy or initialise them again
    bool hotFresh = false;
    bool forceInit = false;
    // how far ahead in the arrays the list's pairs reach: the largest j - i over its pairs (i the
    // row), set by each build; the pair loop prefetches the particles there (forces.cpp)
    Index listAhead = 0;
    const void* adhesionData = nullptr;  // handed to adhesion slots as ContactGeometry::user
    std::unique_ptr<WetState> wet;       // liquid bridges (adhesion liquidBridge)
    // threads
    int nThreads = 1;           // threads in use (set at each list build)
    int requestedThreads = 1;
    std::vector<std::vector<Vec3>> fBuf, tBuf;
    std::vector<std::vector<WallContactPoint>> qBuf;

    // statistics of the last force pass
    double maxOverlapRatio = 0.0;
    long nContacts = 0, nWallContacts = 0;

    // insertion / removal
    std::vector<InserterState> inserters;
    std::vector<Region> outlets;
    std::vector<std::string> outletNames;
    std::vector<OutletRecord> outletLog;
    std::vector<GlobalId> toRemove;
    std::vector<std::uint8_t> leaving;  // per particle: recorded by an outlet, removed at the next build

    // pvd series
    std::vector<std::pair<double, std::string>> pvd;

    void log(const std::string& m) const;
    const PairCoeffs& pc(int a, int b) const { return coeffs[a * nMat + b]; }
};

// The law-specific entry points, one set per slot combination.
using KernelForces = void (*)(System::State&);
struct KernelSet {
    const char* normal;
    const char* tangential;
    const char* rolling;
    const char* adhesion;
    int historySize;
    int adhesionOffset;  // first adhesion double of a contact's history
    bool adhesionEnabled;
    KernelForces forces;
    // a wet law's force pass for a scene without liquid (no bridge, no film that can form one, no
    // lubrication model): its dry law on the same history layout; null for the dry laws
    KernelForces forcesWithoutLiquid;
    double (*elasticEnergy)(const System::State&);
    double (*range)(const PairCoeffs&, double, double);
    // the contacts (whose contact point lies in the region, if one is given) with their forces
    // (contact_network_kernel.hpp)
    void (*network)(const System::State&, const Region*, std::vector<NetworkContact>&);
};

// The SoA arrays that the packed gather array copies, as raw pointers (a loop that reads them
// through the vectors reloads every array's address after each store it makes).
struct HotSource {
    const Vec3 *x, *v, *w;
    const double *r, *invM, *invI;
    const int* mat;
    explicit HotSource(const Particles& p)
        : x(p.x.data()), v(p.v.data()), w(p.omega.data()), r(p.radius.data()), invM(p.invMass.data()),
          invI(p.invInertia.data()), mat(p.material.data()) {}
};

// Particle i's entry of the packed gather array, from the SoA state.
inline void fillHot(HotParticle& h, const HotSource& p, Index i) {
    h.x = p.x[i];
    h.r = p.r[i];
    h.v = p.v[i];
    h.invM = p.invM[i];
    h.w = p.w[i];
    h.invI = p.invI[i];
    h.mat = p.mat[i];
}

// fillHot with non-temporal stores, for scenes whose arrays far exceed the caches (System::step,
// kStreamHotFrom): the drift writes every entry in full, and a normal store first reads the two
// lines it overwrites (read for ownership); by the force pass they are evicted anyway, since the
// step streams several hundred bytes per particle. A gain where the array exceeds the last-level
// cache, a loss where it still fits (hence kStreamHotFrom; doc/performance.md, "Tuning
// constants"). The thread that streams must fence (_mm_sfence) before another reads the entries. Same bytes as fillHot
// (padding zeroed); test Threads.LargeSceneStreamsItsGatherArrayAndGivesEachRowTheMotionOfTheRowAlone.
#if defined(__AVX512F__)
inline void streamHot(HotParticle& h, const HotSource& p, Index i) {
    static_assert(offsetof(HotParticle, r) == 24 && offsetof(HotParticle, v) == 32 &&
                      offsetof(HotParticle, invM) == 56 && offsetof(HotParticle, w) == 64 &&
                      offsetof(HotParticle, invI) == 88 && offsetof(HotParticle, mat) == 96,
                  "streamHot writes HotParticle's two lines by this layout");
    const Vec3 &x = p.x[i], &v = p.v[i], &w = p.w[i];
    const std::uint64_t mb = static_cast<std::uint32_t>(p.mat[i]);  // the int in the low half
    double md;
    std::memcpy(&md, &mb, sizeof md);
    double* d = reinterpret_cast<double*>(&h);
    _mm512_stream_pd(d, _mm512_setr_pd(x.x(), x.y(), x.z(), p.r[i], v.x(), v.y(), v.z(), p.invM[i]));
    _mm512_stream_pd(d + 8, _mm512_setr_pd(w.x(), w.y(), w.z(), p.invI[i], md, 0.0, 0.0, 0.0));
}
#endif

// Copies the SoA state into the packed gather array (parallel), unless the drift of this step
// already did (State::hotFresh).
inline void refreshHot(System::State& s) {
    const Particles& p = s.p;
    const Index N = static_cast<Index>(p.size());
    if (s.hotFresh && s.hot.size() == p.size()) return;
    if (s.hot.size() != p.size()) s.hot.resize(p.size());
    HotParticle* h = s.hot.data();
    const HotSource src(p);
#pragma omp parallel for num_threads(s.nThreads) schedule(static) firstprivate(h, src)
    for (Index i = 0; i < N; ++i) fillHot(h[i], src, i);
}

// Looks up the kernel for a model choice; throws InputError listing valid names.
const KernelSet& selectKernel(const ContactModel& m);

// Wet scenes (wet.cpp): set-up from WetConfig, the serial formation/rupture pass after the
// force pass, and the liquid of particles about to be removed.
void wetSetup(System::State& s);
void wetPostForces(System::State& s);
void wetDetachRemoved(System::State& s);
// Whether a wet scene holds no liquid that can act: no live bridge (formations = ruptures), no
// film that can form one (WetRuntime::formable), no lubrication model (films change the friction).
// Then the force pass may run the law's dry law (KernelSet::forcesWithoutLiquid): the wet pass's
// results (bitwise but for a row whose beyond-contact batch flushes within it, forces.cpp rowLanes:
// round-off). The scan of the films is serial, O(N) per step while no bridge lives.
bool wetSceneHoldsNoLiquid(const System::State& s);
void wetWallDeactivated(System::State& s, int wall);  // its bridges rupture (liquid back to the films)
void wetUpdateRange(System::State& s, double pairReach, double wallReach);
void wetFilmOfNewParticle(System::State& s, Index i);

// Neighbour list build with history transfer (neighbour.cpp).
void buildNeighbourList(System::State& s);
// restoring: the list of a checkpoint's last build, from s.x0, without sorting, removing or
// counting a build; bridged: the checkpoint's pairs that hold a liquid bridge (row particle's id,
// partner's id), listed again as the build being repeated listed them (see neighbour.cpp).
void buildNeighbourListImpl(System::State& s, bool restoring,
                            const std::vector<std::pair<GlobalId, GlobalId>>* bridged = nullptr);
// Whether the list is still exact after a particle moved more than half the skin: the relative
// displacements around the fast particles (list_validity.cpp).
bool listStillValid(System::State& s);
// Contact candidates (contact_candidates.cpp): rebuilt by the force pass when invalid or expired.
void buildContactCandidates(System::State& s);
void assignThreadBuffers(System::State& s);

}  // namespace dem
