// Materials and per-material-pair contact properties.
//
// A material is what a body is made of (E, nu, rho). A *pair* of materials
// carries what only exists between two surfaces: friction, restitution,
// rolling friction, damping coefficients. Particle-particle and particle-wall
// pairs are both material pairs (walls carry a material index too), so the
// wall friction may differ from the inter-particle friction.
//
// Effective moduli (Johnson 1985, ch. 4; Di Renzo & Di Maio 2004):
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
//   1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j
// A rigid material (rigid = true, e.g. the plane of Chung & Ooi 2011 tests 2-4)
// contributes 0 to both sums.
#pragma once

#include "dem/types.hpp"

#include <string>
#include <vector>

namespace dem {

struct Material {
    std::string name;
    double youngsModulus = 0.0;  // E [Pa]
    double poissonRatio = 0.3;   // nu [-]
    double density = 0.0;        // rho [kg/m^3] (unused for walls)
    bool rigid = false;          // infinitely stiff (walls): no compliance
    // Coarse graining ratio l >= 1: a particle of this material is a parcel of diameter l d that
    // stands for l^3 particles of diameter d (its own radius is the parcel's). The laws keep stress
    // similarity - every contact force on a parcel is l^2 times the force on a particle in the
    // geometrically similar state, body forces l^3 (Bierwisch et al. 2009, Radl et al. 2011) -
    // through the pair scale of pairCoarseGraining (doc/coarse_graining.md has each slot's law).
    // l = 1: the fine model, bitwise.
    double coarseGraining = 1.0;
};

// How the viscous normal/tangential damping of the paper's eq. (2) is set.
enum class DampingMode {
    Restitution,   // from the coefficient of restitution e (Tsuji et al. 1992 form)
    Coefficients,  // c_n and c_t given directly [N s/m]
};

// What the user states for one pair of materials.
struct PairProperties {
    double friction = 0.3;          // sliding friction mu [-]
    double restitution = 0.5;       // normal coefficient of restitution e (0, 1]
    DampingMode damping = DampingMode::Restitution;
    double cn = 0.0, ct = 0.0;      // given damping coefficients [N s/m] (Coefficients mode)
    bool tangentialDamping = true;  // apply c_t (restitution mode: same beta on S_t)
    // Let the damped normal force become attractive near separation (true, as
    // in LIGGGHTS' default). With the Hertz + delta^1/4 damping of Tsuji et
    // al. this returns the target e exactly. If false the force is clipped at
    // zero and the damping is re-calibrated numerically so that e still comes
    // out right (see calibratedHertzDamping).
    bool allowAttractiveDamping = true;
    double rollingFriction = 0.0;   // mu_r [-]: M_r,max = mu_r R* |F_n|
    double rollingDamping = 0.3;    // eta_r [-] of the elastic-plastic model (Ai et al. 2011)
    double linearKn = 0.0;          // linear spring stiffness [N/m] (normal "linear")
    double linearKt = 0.0;          // linear tangential stiffness [N/m]; 0 -> 2/7 kn
    // Free parameters for an adhesion slot (liquid bridge): their meaning is the
    // slot's (documented in its header). Eight doubles, zero by default.
    double adhesion[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};

// What the hot loop reads for one pair of materials (derived once).
struct PairCoeffs {
    double Estar = 0, Gstar = 0;   // effective moduli [Pa]
    double kHertz = 0;             // 4/3 E* [Pa]
    double kn = 0, kt = 0;         // linear spring stiffnesses [N/m]
    double mu = 0;                 // friction
    double dampN = 0, dampT = 0;   // c = damp * sqrt(m* S) (restitution mode)
    // the same folded with the stiffness constants, so that both dampings share one sqrt:
    // c_n = cnScale * g.dampScale, c_t = ctScale * g.dampScale with dampScale = sqrt(m* a) (Hertz;
    // S_n = 2E* a, S_t = 8G* a) or sqrt(m*) (linear; S_n = k_n, S_t = k_t)
    double cnScale = 0, ctScale = 0;
    double cn = 0, ct = 0;         // constant coefficients (coefficient mode)
    bool clipNormal = false;       // clip the total normal force at zero
    double mdRatio = 0;            // E*/(4 G*) = (2-nu)/(2(1-nu)) for equal materials
    double muRoll = 0, etaRoll = 0;
    double adhesion[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};

enum class NormalKind { Hertz, Linear };

class MaterialTable {
public:
    int add(const Material& m);                 // returns the material index
    int size() const { return static_cast<int>(materials_.size()); }
    const Material& operator[](int i) const { return materials_.at(i); }
    int find(const std::string& name) const;    // -1 if absent

    // Properties of every pair not set explicitly.
    void setDefaultPair(const PairProperties& p) { default_ = p; }
    void setPair(int a, int b, const PairProperties& p);  // symmetric
    const PairProperties& pair(int a, int b) const;

    // The coarse graining ratio of a pair of materials: the larger of the two (a particle-wall pair
    // takes the particle's, as walls are not coarse-grained; two parcels of different l meet
    // as the coarser one: an approximation, there is no similar fine state for them).
    double pairCoarseGraining(int a, int b) const;

    // The derived table, size() x size(), row-major; checked (throws InputError).
    std::vector<PairCoeffs> derive(NormalKind normal) const;

private:
    std::vector<Material> materials_;
    std::vector<int> set_;  // index into pairs_ or -1, size()*size()
    std::vector<PairProperties> pairs_;
    PairProperties default_;
};

// beta = ln e / sqrt(ln^2 e + pi^2) (Tsuji et al. 1992; Antypov & Elliott 2011).
double restitutionBeta(double e);

// The factor d such that c_n = d sqrt(m* S_n), S_n = 2 E* sqrt(R* delta), gives
// restitution e for Hertz contact when the total normal force is clipped at
// zero. The dimensionless impact ODE is velocity independent, so d depends on e
// only; it is found by bisection on a numerical integration of that ODE.
double calibratedHertzDamping(double e);
// The smallest restitution that calibration reaches (its largest damping factor): a smaller one is
// refused (InputError), not delivered as this floor.
double smallestClippedRestitution();

// Restitution of the Hertz + Tsuji damping ODE for a damping factor d (see
// above), with or without clipping; used by the calibration and its test.
double hertzRestitution(double d, bool clip);

}  // namespace dem
