// dem::System - a DEM scene: particles, materials, walls, contact law, time
// integration, insertion/removal, diagnostics, output and checkpoints.
//
// Typical use (see README.md):
//   dem::SystemConfig cfg;  cfg.model.tangential = "hertzMindlin";
//   dem::System sys(cfg);
//   int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
//   sys.materials().setDefaultPair(props);
//   sys.walls().addPlane(...);
//   sys.addParticle(x, r, steel);
//   sys.step(1000);
#pragma once

#include "dem/bridge/liquid.hpp"
#include "dem/contact_network.hpp"
#include "dem/errors.hpp"
#include "dem/insertion.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/region.hpp"
#include "dem/types.hpp"
#include "dem/walls/wall_set.hpp"

#include <functional>
#include <memory>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dem {

// The contact-law slots, chosen by keyword (the valid keywords are listed in
// the InputError thrown for a wrong one).
struct ContactModel {
    std::string normal = "hertz";            // hertz | linear
    std::string tangential = "hertzMindlin"; // hertzMindlin | mindlinDeresiewicz | none
    std::string rolling = "none";            // none | constantTorque | epsd
    std::string adhesion = "none";           // none | liquidBridge (parameters: SystemConfig::wet)
};

// Wet contacts (adhesion = "liquidBridge"); see doc/liquid_bridges.md for every model and
// its source. SI units: m, m^3, N/m, Pa s, rad. Ignored when adhesion = "none".
struct WetConfig {
    // capillary force: toroidal (Fisher, paper eq. 4) | willett | willettAccurate | rabinovich | none
    std::string capillary = "toroidal";
    bool toroidalTable = true;          // toroidal fast path (ToroidalTable, 1 Newton polish step)
    bool rabinovichTensionTerm = true;  // Rabinovich et al. (2005) eq. (19) second term
    double surfaceTension = 0.072;      // sigma [N/m] (water-air, 20 C)
    double viscosity = 1.0e-3;          // eta [Pa s] of the bridge liquid (eqs. 5-6)
    bool viscousNormal = true;          // eq. (5)
    bool viscousTangential = true;      // eq. (6)
    double minGap = 1.0e-6;             // h_min [m] (roughness) regularising eqs. (5)-(6); > 0
    double contactAngle = 0.0;          // theta [rad] of every material not listed below
    // per material index [rad] (entries < 0 or missing: contactAngle); a pair uses the mean
    // of its two materials' angles (a wall pair: particle and wall material)
    std::vector<double> materialContactAngle;
    // formation: the bridge draws from both films (Shi & McCarthy 2008-type cap fraction)
    std::string filmTransfer = "capFraction";  // capFraction | constantFraction
    double transferFraction = 0.05;     // constantFraction only, (0, 1/2]
    double minFilmVolume = 0.0;         // no bridge unless each film holds this [m^3] (lubrication regime)
    double minFilmThickness = 0.0;      // ... and is at least this thick [m] (film / (4 pi R^2))
    double maxBridgeVolume = 0.0;       // optional cap [m^3] (0: none)
    std::string ruptureSplit = "asContributed";  // asContributed | equal
    bool wallBridges = true;            // particle-wall bridges (the wall holds no film)
    // wet sliding friction (explicit lubrication model): none | wetFriction
    std::string lubrication = "none";
    double muWet = 0.0;                 // friction of film-covered surfaces (wetFriction)
    bool wetFrictionWithBridge = false; // also use muWet under an active bridge
    // water content given to every particle added (addParticle, inserters); 0: dry films
    // (set them with System::setWaterContent or Particles::liquid)
    double waterContent = 0.0;          // fraction on `basis` (0.1 = 10 %)
    bridge::WaterContentBasis basis = bridge::WaterContentBasis::VolumePerSolidVolume;
    double liquidDensity = 1000.0;      // [kg/m^3], for the mass basis
    bridge::PendularLimit pendular;     // porosity and saturation limit of the pendular regime
};

struct SystemConfig {
    ContactModel model;
    WetConfig wet;                    // liquid bridges (model.adhesion = "liquidBridge")
    double dt = 0.0;                  // time step [s]; 0: timeStepFraction x Rayleigh time
    double timeStepFraction = 0.2;    // warn when dt exceeds this fraction of the Rayleigh time
    double timeStepHardLimit = 1.0;   // refuse to run when dt exceeds this fraction
    Vec3 gravity = Vec3(0.0, 0.0, -9.81);
    double skin = 0.0;                // Verlet skin [m]; 0: 0.4 x smallest radius
    int sortEvery = 10;               // spatial sort at every n-th neighbour-list build (0: never)
    bool relativeRebuild = true;      // rebuild on relative displacements (list_validity.cpp); false: max |dx| > skin/2
    bool contactCandidates = true;    // the force pass scans only the list pairs that can touch before the
                                      // candidates' next build (contact_candidates.cpp; the same results);
                                      // used by pass 1, the AVX-512 lanes and the scalar form alike
    bool dryPassWithoutLiquid = true; // a liquid-bridge law in a scene without liquid (no bridge, no film
                                      // that can form one, no lubrication model) runs its dry law's force
                                      // pass: the wet pass's results (bitwise, unless a row's bridged-pairs
                                      // batch flushes within the row: round-off) at the dry cost (false:
                                      // the wet pass always)
    double maxOverlapRatio = 0.5;     // guard: stop when delta / min(R_i, R_j) exceeds this
    int threads = 0;                  // OpenMP threads; 0: omp_get_max_threads()
    int minParticlesPerThread = 2000; // use fewer threads on small scenes (thread start-up and barriers cost more)
    double characteristicVelocity = 1.0;  // impact speed for the Hertz contact-time estimate [m/s]
    std::function<void(const std::string&)> log;  // messages; default: std::cerr
};

struct TimeStepInfo {
    double dt = 0;           // the step in use
    double rayleigh = 0;     // Rayleigh time of the smallest particle [s]
    double hertz = 0;        // Hertz contact time of two smallest particles at characteristicVelocity [s]
    double fraction = 0;     // dt / rayleigh
};

struct Diagnostics {
    double kineticTranslational = 0, kineticRotational = 0;  // [J]
    double elastic = 0;                                       // stored in contacts [J]
    double potential = 0;                                     // -m g.x summed [J]
    long contacts = 0;                                        // particle-particle contacts
    long wallContacts = 0;
    double coordination = 0;        // 2 contacts / N (particle-particle)
    double maxOverlapRatio = 0;     // max delta / min(R_i, R_j)
    double meanOverlapRatio = 0;
    Vec3 momentum = Vec3::Zero();         // sum m v
    Vec3 angularMomentum = Vec3::Zero();  // sum (x cross m v + I omega)
    std::size_t particles = 0;
};

// Liquid account of a wet scene [m^3]: film + bridge + left is invariant (to round-off).
struct LiquidBalance {
    double film = 0;      // free film liquid on the particles present
    double bridge = 0;    // held in particle-particle and particle-wall bridges
    double left = 0;      // carried out by particles removed (outlets, removeParticle)
    double total() const { return film + bridge + left; }
};

struct WetDiagnostics {
    LiquidBalance liquid;
    long bridges = 0;            // particle-particle bridges
    long wallBridges = 0;        // particle-wall bridges
    long formations = 0, ruptures = 0;  // since the start (pair + wall)
    std::size_t clusters = 0;    // agglomerates (>= 2 particles joined by bridges)
    std::size_t largestCluster = 0;
    double maxBridgeToWeight = 0;   // largest capillary force of a bridge / weight of its lighter particle
    double meanBridgeToWeight = 0;
    // the distribution of that ratio over the particle-particle bridges (the paper, Section 3.3,
    // quotes its range: 0.36-1.06 for 1 mm steel particles, 0.01-0.042 the other way round for 2 mm):
    // smallest, the 10 %, 50 % and 90 % quantiles (nearest rank), and the bridges per decade
    // [0, 0.01), [0.01, 0.1), [0.1, 1), [1, 10), [10, 100), [100, inf)
    double minBridgeToWeight = 0, p10BridgeToWeight = 0, medianBridgeToWeight = 0, p90BridgeToWeight = 0;
    std::array<long, 6> bridgeToWeightDecades{};
};

// A pair in contact, by global ids (id1 < id2), with its history (law's layout).
struct ContactRecord {
    GlobalId id1, id2;
    std::vector<double> history;
};

class System {
public:
    explicit System(SystemConfig cfg = {});
    ~System();
    System(System&&) noexcept;
    System& operator=(System&&) noexcept;

    const SystemConfig& config() const;
    MaterialTable& materials();
    WallSet& walls();
    // Moving and removable walls: use these (not walls().setVelocity/setActive)
    // so that the neighbour search knows.
    void setWallVelocity(int wall, const Vec3& v);
    void setWallActive(int wall, bool active);

    // Adds a sphere; mass from the material density. Returns its global id.
    GlobalId addParticle(const Vec3& x, double radius, int material, const Vec3& v = Vec3::Zero(),
                         const Vec3& omega = Vec3::Zero(), int tag = 0);
    // Removes a particle (by global id) at the next step.
    void removeParticle(GlobalId id);
    // Fix a particle in place (infinite mass; it still exerts forces).
    void fixParticle(Index i);

    void addInserter(const InsertionSpec& spec);     // pack now (rate = 0) or pour over time
    int addOutlet(const Region& region, const std::string& name = "outlet");
    const std::vector<OutletRecord>& outletLog() const;

    // Derive the pair tables, choose the force kernel, check the time step.
    // Called by the first step(); call it yourself to see the numbers early.
    void setup();
    void step(long n = 1);

    double time() const;
    long stepCount() const;
    double dt() const;
    TimeStepInfo timeStepInfo() const;
    static double rayleighTime(double radius, double density, double E, double nu);
    static double hertzContactTime(double Estar, double Reff, double meff, double v);

    // The particle arrays (structure of arrays). Positions/velocities may be
    // edited between steps (then call invalidateNeighbours()).
    Particles& particles();
    const Particles& particles() const;
    std::size_t size() const;           // length of the particle arrays
    // Particles in the scene: size() minus those that entered an outlet this build period (they
    // stay in the arrays, flagged by leaving(i), until the next neighbour-list build drops them).
    std::size_t particleCount() const;
    bool leaving(Index i) const;
    Index indexOf(GlobalId id) const;  // -1 if absent
    void setExternalForce(Index i, const Vec3& f);
    void setExternalTorque(Index i, const Vec3& t);
    void invalidateNeighbours();
    // Opaque pointer handed to the adhesion slot in every ContactGeometry (ContactGeometry::user),
    // e.g. the wet-contact parameter tables of a liquid-bridge slot. Not owned.
    void setAdhesionData(const void* data);

    Diagnostics diagnostics() const;

    // Wet scenes. Sets every particle's free film from a water content w on `basis`
    // (volumePerSolidVolume: V_liquid/V_solid; massPerSolidMass: m_liquid/m_solid, converted
    // with the material density and liquidDensity): V_film = w_v (4/3) pi R^3. Rejects (InputError)
    // w < 0 or beyond the pendular regime of `limit`. Bridges present keep their liquid.
    void setWaterContent(double w, bridge::WaterContentBasis basis = bridge::WaterContentBasis::VolumePerSolidVolume,
                         double liquidDensity = 1000.0, const bridge::PendularLimit& limit = {});
    LiquidBalance liquidBalance() const;   // films + bridges + left [m^3]
    WetDiagnostics wetDiagnostics() const; // liquid balance, bridge counts, agglomerates, force/weight
    std::vector<ContactRecord> contacts() const;  // particle-particle pairs in contact (or alive)
    // The contact network: every touching (or bridged) particle-particle and particle-wall contact
    // whose contact point lies in `within` (all if null), with its normal, friction and bridge
    // forces at the current configuration (dem/contact_network.hpp). Empty before the first step.
    std::vector<NetworkContact> contactNetwork(const Region* within = nullptr) const;
    long neighbourBuilds() const;
    long neighbourBuildsAvoided() const;  // steps past half the skin on which the list was still exact
    long contactCandidateBuilds() const;  // builds of the contact candidates in use (SystemConfig::contactCandidates)
    std::size_t neighbourPairs() const;
    const std::string& lawName() const;

    // Particle-particle contacts (touching spheres) of each particle, index by index.
    std::vector<std::int32_t> coordinationNumbers() const;

    // Output: particles as VTK XML PolyData (.vtp); a .pvd time series; checkpoint.
    void writeVTP(const std::string& path, bool binary = true) const;
    // Appends `vtpFile` at time() to the series file (rewritten atomically).
    void addToPVD(const std::string& pvdPath, const std::string& vtpFile);
    // Versioned binary checkpoint with contact histories; written atomically and durably (fsync
    // before the rename). `note`: the application's own record kept with the state (for example the
    // settings of the case, to check a restart against); read back with checkpointNote.
    void writeCheckpoint(const std::string& path, const std::string& note = std::string()) const;
    static std::string checkpointNote(const std::string& path);  // "" for checkpoints before version 5
    // Restores a checkpoint into a System built with the same config, materials and walls
    // (checked: the contact law, the materials - names, order, E, nu, rho, rigid, coarseGraining - and that every
    // restored value is finite and physical; InputError names what differs or which particle).
    void readCheckpoint(const std::string& path);

    struct State;  // implementation (src/state.hpp)
    State& state();

private:
    std::unique_ptr<State> s_;
};

// Whether this build of libDEM uses SystemConfig::contactCandidates: its force pass scans them with
// the AVX-512 pass 1 (LIBDEM_MARCH with AVX-512F/VL/BW); otherwise the whole list rows, the same forces.
bool contactCandidatesSupported();

}  // namespace dem
