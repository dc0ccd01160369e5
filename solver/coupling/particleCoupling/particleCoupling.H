/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::particleCoupling

Description
    Unresolved (volume-averaged) two-way coupling between the water and the
    DEM particles of a demCloud, once per fluid step:

    1. update(), after the DEM has advanced and the cloud has located each
       particle's cell (demCloud::locate), the fluid fraction eps from the particles
       with the chosen kernel, the drag coefficient beta_i of each particle
       from the fluid at its old velocity, and the exchange fields
           K = sum_i beta_i w_ic / V_c,  K Us = sum_i beta_i u_i w_ic / V_c
       mapped with the same kernel weights w_ic as eps.
    2. setParticleForces(), after the fluid solve: the force on each
       particle, F_i = beta_i (U_i - u_i) - V_i rho grad(p)_i (Model A) or
       F_i = beta_i/eps_i (U_i - u_i) - rho V_i g (Model B), with U_i the
       fluid velocity mapped to the particle with the same kernel. With the
       same weights both ways the momentum the fluid loses through K equals
       the drag the particles gain, to round-off (reported every step).

    The fluid at the particle (keyword interpolation):
      cell       the kernel-weighted cell values (above; the default)
      cellPoint  U, eps and grad(p) (and the optional forces' fields)
                 interpolated linearly to the particle's centre in the tet
                 of its cell that holds it (OpenFOAM's cellPoint: the cell
                 value and the three point values, volPointInterpolation),
                 exact for a linear field. The drag law takes the
                 interpolated U and eps. To keep the exchange balanced to
                 round-off while K stays implicit in the fluid matrix, the
                 particle's velocity is split: U_i = U_kernel,i (new flow)
                 + dU_i, dU_i = U_interp,i - U_kernel,i from the flow at
                 update() (before the fluid solve); the fluid gets
                 -beta_i dU_i (mapped with the kernel weights) as an
                 explicit force in that solve (fluidForce()). So the
                 interpolation's correction lags the flow by one fluid step
                 (exact in a steady flow), and the fluid receives exactly the
                 drag the particles get. Stable: dU is the interpolation's
                 smoothing less the cell value: a flow mode that the
                 interpolation multiplies by q in [0, 1] changes per step
                 by (a + K (1 - q))/(a + K), a = rho eps/deltaT, which is
                 in (0, 1]: the explicit term does not amplify it.

    Optional forces (each off by default; off, nothing of it is computed):
      viscousStress  F = V_i (div tau)_i, tau = rho nu (grad U + grad U^T
                 - 2/3 div(U) I) the fluid's viscous stress (sign: the force
                 the surrounding fluid's stress would exert on the fluid the
                 sphere displaces, as -V grad p is for the pressure; the
                 momentum equation's term is +div(eps tau), so in a fully
                 developed channel flow div tau = grad p and this force
                 cancels the pressure gradient force: Zhou et al. 2010,
                 Model A, where the fluid carries eps grad p and div(eps tau)
                 and gets no reaction of either). Model A only.
      virtualMass    F = Cvm rho V_i (DU/Dt - du_i/dt) (Cvm = 0.5 for a
                 sphere), DU/Dt = dU/dt + (U.grad)U of the fluid at the
                 particle, du_i/dt the particle's acceleration over the last
                 coupling interval (the DEM time between the last two calls;
                 explicit, one step behind: the error is
                 multiplied by -Cvm rho/rho_p each step, so from rest the
                 acceleration converges to (rho_p - rho) g/(rho_p + Cvm rho);
                 refused for Cvm rho/rho_p >= 0.5). Its reaction -F goes to
                 the fluid as an explicit force per volume (fluidForce()),
                 mapped with the kernel weights.

    p is the kinematic pressure including the hydrostatic part (see
    wetDEMFoam.C), so in Model A the term -V rho grad(p) is the particle's
    buoyancy plus the dynamic pressure force, and no separate buoyancy is
    added; in Model B the fluid force is drag only, and buoyancy -rho V g is
    added explicitly (Zhou et al. 2010).

    Kernels (voidFractionKernels/, run-time selected by voidFraction)
        centre      the whole volume of a particle in the cell of its centre
        divided     19 sub-points of equal volume per sphere, each in its cell
        smoothed    centre, then one implicit diffusion step of length
                    smoothLength x (mean particle diameter):
                    f - L^2 laplacian(f) = f_centre (conservative)

    Where particles fill a cell beyond 1 - epsMin, eps is floored at epsMin
    and the number of floored cells is counted and reported.

Usage
    \verbatim
    momentumExchange
    {
        type            particles;
        drag            SchillerNaumann; // SchillerNaumann | DiFelice | Gidaspow | KochHill | Beetstra
        voidFraction    centre;          // centre | divided | smoothed
        interpolation   cell;            // cell | cellPoint: fluid at the particle
        smoothLength    3;               // smoothed: in particle diameters
        pressureGradient on;             // on | off (Model A)
        viscousStress   off;             // on | off (Model A)
        virtualMass     off;             // on | off
        Cvm             0.5;             // virtualMass: coefficient [0, 1]
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_particleCoupling_H
#define wetDEM_particleCoupling_H

#include "volFields.H"
#include "demCloud.H"
#include "dragLaw.H"
#include "voidFractionKernel.H"
#include "costSplit.H"
#include "cellPointWeight.H"
#include "tetIndices.H"

#include <string>
#include <unordered_map>
#include <vector>

namespace Foam
{
namespace wetDEM
{

class particleCoupling
{
public:

    enum class interpolationType { cell, cellPoint };

private:

    const fvMesh& mesh_;
    demCloud& cloud_;
    const dictionary& dict_;
    autoPtr<voidFractionKernel> kernel_;
    interpolationType interpolation_;
    autoPtr<dragLaw> drag_;
    bool pressureGradient_;
    bool viscousStress_;
    bool virtualMass_;
    scalar Cvm_;
    const bool modelA_;
    const scalar rho_, mu_, epsMin_;

    //- Per particle (current index): weights into cells (flattened)
    std::vector<label> start_, cells_;
    std::vector<scalar> weights_;
    std::vector<scalar> beta_;
    //- cellPoint: each particle's tet and barycentric weights (current
    //  index; -1 cell: not in the flow), the fluid fraction at it and the
    //  lagged correction dU_i of its velocity (see above)
    struct tetWeight
    {
        label cell = -1;
        barycentric w;
        triFace points;
    };
    std::vector<tetWeight> tet_;
    //- cellPoint: the tet that held each particle at the last update, by
    //  global id (tried first; a particle moves a fraction of a cell)
    std::unordered_map<dem::GlobalId, tetIndices> tetOf_;
    std::vector<scalar> epsAt_;
    std::vector<vector> dU_;
    //- cellPoint: the fluid's share -beta_i dU_i per volume [N/m3]
    //  (Model A convention, beta_i; empty for cell)
    vectorField dragCorrection_;
    //- virtualMass: each particle's velocity at the last
    //  setParticleForces, by global id
    std::unordered_map<dem::GlobalId, vector> lastVelocity_;
    //- virtualMass: the DEM time of that call
    scalar lastDEMTime_ = 0;
    //- virtualMass: the reaction on the fluid [N/m3] (empty when off)
    vectorField virtualMassReaction_;
    //- The fluid's explicit force applied in the solve [N/m3] (empty when
    //  neither virtualMass nor cellPoint is on)
    vectorField fluidForce_;

    label floored_ = 0, flooredTotal_ = 0;

    //- Each material's coarse graining ratio l (1: particles; see the drag)
    std::vector<scalar> coarseGraining_;

    //- Explicit-drag stability at the last setParticleForces: the largest
    //  a = deltaT beta_i/m_i (Model B: beta_i/eps_i) and where it is
    struct dragStability
    {
        scalar a = 0, tau = 0, d = 0, eps = 1;
        label id = -1, cell = -1;
    };
    dragStability dragStab_;
    bool overshootWarned_ = false;
    scalar lastImbalance_ = 0;

    //- Wall time of each part of the coupling step (the solver adds DEM
    //  and fluid)
    costSplit cost_;

    //- fluidForce_ from the virtual mass reaction and the drag correction
    void combineFluidForce();

    //- Cell fields as the particles see them (smoothed kernel: smoothed)
    void mapWithKernel(volVectorField& U, volScalarField& eps) const;

    // The parts of the constructor

        //- interpolation (cell or cellPoint)
        void readInterpolation(const dictionary& dict);
        //- pressureGradient, viscousStress, virtualMass and Cvm
        void readOptionalForces(const dictionary& dict);

    // The phases of update()

        //- Each particle's cells and weights (start_, cells_, weights_)
        void kernelWeights();
        //- cellPoint: the tet of its cell that holds each particle (tet_)
        void locateInTets();
        //- A kernel that puts a particle whole into one cell (centre):
        //  stop at a particle that alone fills its cell beyond 1 - epsMin
        void checkParticlesFitCells() const;
        //- eps from the particles' volumes, floored at epsMin
        void voidFraction(volScalarField& eps);
        //- beta_ of each particle from the flow at it (cellPoint: also
        //  epsAt_ and dU_)
        void dragCoefficients(const volVectorField& U, const volScalarField& eps);
        //- K and Us (cellPoint: dragCorrection_) from beta_, with the
        //  kernel's weights
        void exchangeFields(volScalarField& K, volVectorField& Us);

    // The parts of setParticleForces()

        //- div(tau)/rho of the fluid (viscousStress)
        tmp<volVectorField> viscousStressDivergence(const volVectorField& U) const;
        //- DU/Dt of the fluid (virtualMass)
        tmp<volVectorField> fluidAcceleration(const volVectorField& U) const;
        //- dragStab_: keep particle i if its drag is the stiffest so far
        void trackDragStability(label i, scalar betaEff, scalar ep, scalar deltaT);
        //- The virtual mass force on particle i (DUDt: the fluid's at it),
        //  its reaction added to virtualMassReaction_ and its velocity to
        //  velocity
        vector virtualMassForce
        (
            label i,
            const vector& DUDt,
            std::unordered_map<dem::GlobalId, vector>& velocity
        );
        //- |drag on the particles - momentum the fluid gave|, relative
        scalar exchangeImbalance
        (
            const volVectorField& U,
            const volScalarField& K,
            const volVectorField& Us,
            const vector& dragOnParticles
        ) const;
        //- Warn once when the drag overshoots (1 < a <= 2)
        void warnDragOvershoot(scalar deltaT);

    //- The cellPoint interpolate of a cell field (values f, point
    //  values fp) at particle i's centre
    template<class Type>
    Type interpolated(label i, const UList<Type>& f, const UList<Type>& fp) const
    {
        const tetWeight& t = tet_[i];
        return f[t.cell]*t.w[0] + fp[t.points[0]]*t.w[1]
            + fp[t.points[1]]*t.w[2] + fp[t.points[2]]*t.w[3];
    }

    //- A cell field at each particle, by the selected interpolation
    template<class Type>
    class sampler
    {
        const particleCoupling& pc_;
        const GeometricField<Type, fvPatchField, volMesh>& f_;
        tmp<GeometricField<Type, pointPatchField, pointMesh>> fp_;
    public:
        sampler
        (
            const particleCoupling& pc,
            const GeometricField<Type, fvPatchField, volMesh>& f
        );
        Type operator()(label i) const;
    };

    //- The kernel-weighted value of a (mapped) cell field at particle i
    template<class Type>
    Type atParticle(label i, const UList<Type>& f) const
    {
        Type v = Zero;
        for (label k = start_[i]; k < start_[i + 1]; ++k)
        {
            v += weights_[k]*f[cells_[k]];
        }
        return v;
    }

public:

    particleCoupling
    (
        const fvMesh& mesh,
        demCloud& cloud,
        const dictionary& dict,
        scalar rho,
        scalar mu,
        bool modelA,
        scalar epsMin
    );

    //- Locate, eps, beta, K and Us (after the DEM step)
    void update
    (
        const volVectorField& U,
        volScalarField& eps,
        volScalarField& K,
        volVectorField& Us
    );

    //- Forces on the particles from the new flow (after the fluid solve)
    void setParticleForces
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& eps,
        const volScalarField& K,
        const volVectorField& Us,
        const vector& g
    );

    void report(Ostream& os, scalar deltaT) const;

    //- Empty while the explicit drag is stable; else the reason, naming
    //  the particle, its cell and deltaT. The drag force is held constant
    //  over a fluid step deltaT, so a free particle's slip velocity is
    //  multiplied by (1 - deltaT/tau), tau = m/beta, each step: it
    //  oscillates for deltaT > tau and grows without bound for
    //  deltaT > 2 tau.
    std::string dragInstability() const;
    label flooredCells() const { return floored_; }
    //- The explicit force per volume on the fluid besides the drag's K
    //  (U - Us) [N/m3], for the next fluid solve: the virtual mass reaction
    //  of the last setParticleForces and the cellPoint drag correction of
    //  the last update; empty when no force has one
    const vectorField& fluidForce() const { return fluidForce_; }
    bool cellPoint() const
    {
        return interpolation_ == interpolationType::cellPoint;
    }
    scalar momentumImbalance() const { return lastImbalance_; }
    costSplit& cost() { return cost_; }
};

} // End namespace wetDEM
} // End namespace Foam

#endif
