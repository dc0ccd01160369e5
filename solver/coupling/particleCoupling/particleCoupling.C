#include "particleCoupling.H"
#include "fvm.H"
#include "fvc.H"
#include "demPropertiesReader.H"
#include "volPointInterpolation.H"
#include "polyMeshTetDecomposition.H"

#include <cmath>
#include <memory>
#include <sstream>

namespace
{
    using namespace Foam;

    //- An on/off switch of momentumExchange (its optional forces)
    bool readOnOff(const dictionary& dict, const word& key, const word& deflt)
    {
        const word v(dict.getOrDefault<word>(key, deflt));
        if (v != "on" && v != "off")
        {
            FatalIOErrorInFunction(dict)
                << "Keyword " << key << " = " << v << " in " << dict.name()
                << " is not valid. Valid choices are (on off)"
                << exit(FatalIOError);
        }
        return v == "on";
    }
}


void Foam::wetDEM::particleCoupling::readInterpolation(const dictionary& dict)
{
    const word interp(dict.getOrDefault<word>("interpolation", "cell"));
    if (interp == "cell") interpolation_ = interpolationType::cell;
    else if (interp == "cellPoint") interpolation_ = interpolationType::cellPoint;
    else
    {
        FatalIOErrorInFunction(dict)
            << "Keyword interpolation = " << interp << " in " << dict.name()
            << " is not valid. Valid choices are (cell cellPoint)"
            << exit(FatalIOError);
    }
}


void Foam::wetDEM::particleCoupling::readOptionalForces(const dictionary& dict)
{
    pressureGradient_ = readOnOff(dict, "pressureGradient", "on");
    viscousStress_ = readOnOff(dict, "viscousStress", "off");
    virtualMass_ = readOnOff(dict, "virtualMass", "off");
    if (viscousStress_ && !modelA_)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword viscousStress = on in " << dict.name() << " needs"
            << " model A (constant/couplingProperties): in Model B the drag"
            << " stands for the whole fluid force but buoyancy"
            << exit(FatalIOError);
    }
    if (virtualMass_)
    {
        const scalar half = 0.5;
        Cvm_ = getInRange(dict, "Cvm", 0, 1, &half);
    }
    else if (dict.found("Cvm"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword Cvm in " << dict.name() << " is used only with"
            << " virtualMass on" << exit(FatalIOError);
    }
}


Foam::wetDEM::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    demCloud& cloud,
    const dictionary& dict,
    scalar rho,
    scalar mu,
    bool modelA,
    scalar epsMin
)
:
    mesh_(mesh),
    cloud_(cloud),
    dict_(dict),
    interpolation_(interpolationType::cell),
    pressureGradient_(true),
    viscousStress_(false),
    virtualMass_(false),
    Cvm_(0.5),
    modelA_(modelA),
    rho_(rho),
    mu_(mu),
    epsMin_(epsMin)
{
    checkKeywords
    (
        dict,
        {
            "type", "drag", "voidFraction", "smoothLength", "interpolation",
            "pressureGradient",
            "viscousStress", "virtualMass", "Cvm"
        }
    );
    drag_ = dragLaw::New(dict);
    const dem::MaterialTable& mats = cloud_.system().materials();
    for (int m = 0; m < mats.size(); ++m)
    {
        coarseGraining_.push_back(mats[m].coarseGraining);
    }
    kernel_ = voidFractionKernel::New(dict, mesh_, cloud_);
    readInterpolation(dict);
    readOptionalForces(dict);
}


template<class Type>
Foam::wetDEM::particleCoupling::sampler<Type>::sampler
(
    const particleCoupling& pc,
    const GeometricField<Type, fvPatchField, volMesh>& f
)
:
    pc_(pc),
    f_(f)
{
    if (pc.cellPoint())
    {
        // the point values as interpolationCellPoint builds them
        fp_ = volPointInterpolation::New(f.mesh()).interpolate(f);
    }
}


template<class Type>
Type Foam::wetDEM::particleCoupling::sampler<Type>::operator()(label i) const
{
    return fp_.valid()
        ? pc_.interpolated(i, f_.primitiveField(), fp_().primitiveField())
        : pc_.atParticle(i, f_.primitiveField());
}


void Foam::wetDEM::particleCoupling::mapWithKernel
(
    volVectorField& U,
    volScalarField& eps
) const
{
    // the kernel maps cell fields to particles through the same smoothing
    // that spreads the particles over the cells (smoothed: a self-adjoint
    // diffusion; the others leave the fields)
    kernel_->smooth(U);
    kernel_->smooth(eps);
}


void Foam::wetDEM::particleCoupling::kernelWeights()
{
    const label N = cloud_.system().particles().size();
    start_.assign(N + 1, 0);
    cells_.clear();
    weights_.clear();
    for (label i = 0; i < N; ++i)
    {
        // the cloud has located every particle (a particle past an outlet,
        // leaving, no longer belongs to the flow: -1)
        const label c = cloud_.cell(i);
        if (c >= 0)
        {
            kernel_->appendWeights(i, c, cells_, weights_);
        }
        start_[i + 1] = cells_.size();
    }
}


void Foam::wetDEM::particleCoupling::locateInTets()
{
    // the tet of the particle's own cell that holds its centre: the last
    // one first, with cellPointWeight's test (barycentric coordinates >=
    // -tol), else cellPointWeight's search of the cell
    const dem::Particles& P = cloud_.system().particles();
    const label N = P.size();
    tet_.assign(N, tetWeight());
    std::unordered_map<dem::GlobalId, tetIndices> tetOf;
    tetOf.reserve(N);
    const scalar tol = cellPointWeight::tol;
    for (label i = 0; i < N; ++i)
    {
        const label c = cloud_.cell(i);
        if (c < 0) continue;
        const point x(P.x[i].x(), P.x[i].y(), P.x[i].z());
        tetWeight& t = tet_[i];
        t.cell = c;
        const auto it = tetOf_.find(P.id[i]);
        if (it != tetOf_.end() && it->second.cell() == c)
        {
            const scalar det =
                it->second.tet(mesh_).pointToBarycentric(x, t.w);
            if
            (
                mag(det/mesh_.cellVolumes()[c]) > tol
             && t.w[0] + tol > 0 && t.w[1] + tol > 0
             && t.w[2] + tol > 0 && t.w[3] + tol > 0
            )
            {
                t.points = it->second.faceTriIs(mesh_);
                tetOf.emplace(P.id[i], it->second);
                continue;
            }
        }
        const cellPointWeight cpw(mesh_, x, c);
        t.w = cpw.weights();
        t.points = cpw.faceVertices();
        // the tet found: the one of the cell whose triangle cpw took
        for (const tetIndices& ti : polyMeshTetDecomposition::cellTetIndices(mesh_, c))
        {
            if (ti.faceTriIs(mesh_) == t.points)
            {
                tetOf.emplace(P.id[i], ti);
                break;
            }
        }
    }
    tetOf_.swap(tetOf);
}


void Foam::wetDEM::particleCoupling::checkParticlesFitCells() const
{
    // the centre kernel puts a whole particle into one cell: one that alone
    // fills its cell beyond 1 - epsMin cannot be represented (eps floored,
    // the fluid continuity sees the whole particle jump between cells, and
    // the pressure force becomes unphysical: a 12 mm sphere in 8 mm cells
    // fell at twice free fall); the divided and smoothed kernels spread it
    const dem::Particles& P = cloud_.system().particles();
    const scalarField& V = mesh_.V();
    for (label i = 0; i < label(P.size()); ++i)
    {
        if (start_[i] == start_[i + 1]) continue;
        const label c = cells_[start_[i]];
        const scalar f = 4.0/3.0*dem::pi*std::pow(P.radius[i], 3)/V[c];
        if (f > 1 - epsMin_)
        {
            FatalErrorInFunction
                << "Particle id " << P.id[i] << " (d = " << 2*P.radius[i]
                << " m) is larger than its cell " << c << ": alone it fills "
                << f << " of the cell volume " << V[c] << " m3, beyond 1 - epsMin = "
                << 1 - epsMin_ << ". The void-fraction kernel centre"
                << " (voidFraction in constant/couplingProperties) cannot"
                << " represent it; use voidFraction divided or smoothed, or"
                << " a mesh with cells larger than the particles. The"
                << " last written time holds the last good state."
                << exit(FatalError);
        }
    }
}


void Foam::wetDEM::particleCoupling::voidFraction(volScalarField& eps)
{
    const dem::Particles& P = cloud_.system().particles();
    const scalarField& V = mesh_.V();
    volScalarField solid
    (
        IOobject("solidFraction", mesh_.time().timeName(), mesh_),
        mesh_, dimensionedScalar(dimless, Zero),
        voidFractionKernel::smoothPatchTypes(mesh_)
    );
    scalarField& phi = solid.primitiveFieldRef();
    for (label i = 0; i < label(P.size()); ++i)
    {
        const scalar Vp = 4.0/3.0*dem::pi*std::pow(P.radius[i], 3);
        for (label k = start_[i]; k < start_[i + 1]; ++k)
        {
            phi[cells_[k]] += Vp*weights_[k]/V[cells_[k]];
        }
    }
    kernel_->smooth(solid);
    floored_ = 0;
    scalar added = 0;   // fluid volume the floor adds [m3]
    scalarField& e = eps.primitiveFieldRef();
    forAll(e, c)
    {
        e[c] = 1 - phi[c];
        if (e[c] < epsMin_)
        {
            added += (epsMin_ - e[c])*V[c];
            e[c] = epsMin_;
            ++floored_;
        }
    }
    eps.correctBoundaryConditions();
    flooredTotal_ += floored_;
    if (floored_)
    {
        WarningInFunction
            << floored_ << " cells with a fluid fraction below epsMin = "
            << epsMin_ << " floored (particles as large as cells, or"
            << " a packing denser than the mesh resolves); the floor adds "
            << added/gSum(V) << " of the domain volume as fluid; "
            << flooredTotal_ << " cell-steps so far" << endl;
    }
}


void Foam::wetDEM::particleCoupling::dragCoefficients
(
    const volVectorField& U,
    const volScalarField& eps
)
{
    const dem::Particles& P = cloud_.system().particles();
    const label N = P.size();
    volVectorField Uk("Ukernel", U);
    volScalarField ek("epskernel", eps);
    mapWithKernel(Uk, ek);
    beta_.assign(N, 0);
    const dragLaw& drag = drag_();
    const sampler<vector> UAt(*this, Uk);
    const sampler<scalar> epsAt(*this, ek);
    if (cellPoint())
    {
        epsAt_.assign(N, 1);
        dU_.assign(N, Zero);
    }
    for (label i = 0; i < N; ++i)
    {
        if (start_[i] == start_[i + 1])
        {
            continue;
        }
        const vector Up(UAt(i));
        const scalar ep = epsAt(i);
        const vector u(P.v[i].x(), P.v[i].y(), P.v[i].z());
        // a parcel (coarse graining l): l^3 times the drag of one particle of
        // its l times smaller diameter at the parcel's slip and the local eps,
        // the particle's Reynolds number (Radl & Sundaresan 2014, as
        // CFDEMcoupling-PFM's drag scale); the pressure-gradient, viscous
        // stress and virtual-mass forces act on the parcel's volume as they are
        const scalar l = coarseGraining_[P.material[i]];
        beta_[i] = l*l*l*drag.beta(2*P.radius[i]/l, ep, mag(Up - u), rho_, mu_);
        if (cellPoint())
        {
            epsAt_[i] = ep;
            dU_[i] = Up - atParticle(i, Uk);
        }
    }
}


void Foam::wetDEM::particleCoupling::exchangeFields
(
    volScalarField& K,
    volVectorField& Us
)
{
    const dem::Particles& P = cloud_.system().particles();
    const scalarField& V = mesh_.V();
    K.primitiveFieldRef() = 0;
    vectorField KUs(mesh_.nCells(), Zero);
    if (cellPoint())
    {
        dragCorrection_.setSize(mesh_.nCells());
        dragCorrection_ = Zero;
    }
    // with the eps kernel's weights, so that the fluid loses what the
    // particles gain
    for (label i = 0; i < label(P.size()); ++i)
    {
        const vector u(P.v[i].x(), P.v[i].y(), P.v[i].z());
        for (label k = start_[i]; k < start_[i + 1]; ++k)
        {
            const label c = cells_[k];
            K[c] += beta_[i]*weights_[k]/V[c];
            KUs[c] += beta_[i]*weights_[k]/V[c]*u;
            if (cellPoint())
            {
                dragCorrection_[c] -= beta_[i]*weights_[k]/V[c]*dU_[i];
            }
        }
    }
    volVectorField KUsField
    (
        IOobject("KUs", mesh_.time().timeName(), mesh_),
        mesh_, dimensionedVector(K.dimensions()*dimVelocity, Zero),
        voidFractionKernel::smoothPatchTypes(mesh_)
    );
    KUsField.primitiveFieldRef() = KUs;
    if (kernel_->smooths())
    {
        volScalarField Ks
        (
            IOobject("Ksmooth", mesh_.time().timeName(), mesh_),
            mesh_, dimensionedScalar(K.dimensions(), Zero),
            voidFractionKernel::smoothPatchTypes(mesh_)
        );
        Ks.primitiveFieldRef() = K.primitiveField();
        kernel_->smooth(Ks);
        K.primitiveFieldRef() = Ks.primitiveField();
        kernel_->smooth(KUsField);
    }
    forAll(K, c)
    {
        Us[c] = K[c] > VSMALL ? KUsField[c]/K[c] : vector::zero;
    }
    K.correctBoundaryConditions();
    Us.correctBoundaryConditions();
}


void Foam::wetDEM::particleCoupling::update
(
    const volVectorField& U,
    volScalarField& eps,
    volScalarField& K,
    volVectorField& Us
)
{
    {
        costSplit::scope timer(cost_, costSplit::locate);
        kernelWeights();
        if (cellPoint())
        {
            locateInTets();
        }
    }
    if (kernel_->wholeInOneCell())
    {
        checkParticlesFitCells();
    }

    auto t0 = costSplit::clock::now();
    voidFraction(eps);
    cost_.add(costSplit::eps, costSplit::seconds(t0));

    // the drag coefficients from the old flow at the particles
    costSplit::scope dragTimer(cost_, costSplit::drag);
    dragCoefficients(U, eps);
    exchangeFields(K, Us);
    combineFluidForce();
}


void Foam::wetDEM::particleCoupling::combineFluidForce()
{
    // the explicit force on the fluid for the next solve: the virtual mass
    // reaction and the cellPoint drag correction (Model B: the drag on the
    // fluid is K/eps (U - Us), so the correction is divided by the
    // particle's eps as its drag is)
    fluidForce_.clear();
    if (virtualMassReaction_.size())
    {
        fluidForce_ = virtualMassReaction_;
    }
    if (dragCorrection_.size())
    {
        vectorField corr(dragCorrection_);
        if (!modelA_)
        {
            const dem::Particles& P = cloud_.system().particles();
            const scalarField& V = mesh_.V();
            corr = Zero;
            for (label i = 0; i < label(P.size()) && i < label(dU_.size()); ++i)
            {
                for (label k = start_[i]; k < start_[i + 1]; ++k)
                {
                    const label c = cells_[k];
                    corr[c] -= beta_[i]/epsAt_[i]*weights_[k]/V[c]*dU_[i];
                }
            }
        }
        if (fluidForce_.size())
        {
            fluidForce_ += corr;
        }
        else
        {
            fluidForce_.transfer(corr);
        }
    }
}


Foam::tmp<Foam::volVectorField>
Foam::wetDEM::particleCoupling::viscousStressDivergence
(
    const volVectorField& U
) const
{
    // div(tau)/rho, tau/rho = nu (grad U + grad U^T - 2/3 div(U) I):
    // nu laplacian(U) + div(nu dev2(grad(U)^T)), the fluid equation's
    // viscous term without eps; the divergence of the second part as the
    // surface integral of its linear face values (no scheme entry)
    const scalar nu = mu_/rho_;
    return nu*
    (
        fvc::laplacian(U)
      + fvc::div(mesh_.Sf() & fvc::interpolate(dev2(T(fvc::grad(U)))))
    );
}


Foam::tmp<Foam::volVectorField>
Foam::wetDEM::particleCoupling::fluidAcceleration
(
    const volVectorField& U
) const
{
    // DU/Dt = dU/dt + (U.grad)U, Euler in time
    return (U - U.oldTime())/mesh_.time().deltaT() + (U & fvc::grad(U));
}


void Foam::wetDEM::particleCoupling::trackDragStability
(
    label i,
    scalar betaEff,
    scalar ep,
    scalar deltaT
)
{
    // the particle with the largest deltaT beta/m: the first to overshoot
    const dem::Particles& P = cloud_.system().particles();
    if (P.invMass[i] > 0 && betaEff*deltaT*P.invMass[i] > dragStab_.a)
    {
        dragStab_.a = betaEff*deltaT*P.invMass[i];
        dragStab_.tau = 1/(betaEff*P.invMass[i]);
        dragStab_.d = 2*P.radius[i];
        dragStab_.eps = ep;
        dragStab_.id = P.id[i];
        dragStab_.cell = cells_[start_[i]];
    }
}


Foam::vector Foam::wetDEM::particleCoupling::virtualMassForce
(
    label i,
    const vector& DUDt,
    std::unordered_map<dem::GlobalId, vector>& velocity
)
{
    const dem::System& sys = cloud_.system();
    const dem::Particles& P = sys.particles();
    const vector u(P.v[i].x(), P.v[i].y(), P.v[i].z());
    const scalar Vp = 4.0/3.0*dem::pi*std::pow(P.radius[i], 3);
    // over the DEM time since the last call (the DEM sub-steps overshoot or
    // fall short of the fluid step by a sub-step)
    const auto it = lastVelocity_.find(P.id[i]);
    const scalar dtDEM = sys.time() - lastDEMTime_;
    const vector dudt = it == lastVelocity_.end() || dtDEM <= 0
        ? vector::zero : (u - it->second)/dtDEM;
    velocity[P.id[i]] = u;
    const scalar mP = P.invMass[i] > 0 ? 1/P.invMass[i] : GREAT;
    if (Cvm_*rho_*Vp/mP >= 0.5)
    {
        FatalErrorInFunction
            << "virtualMass with Cvm = " << Cvm_ << " (constant/"
            << "couplingProperties): particle id " << P.id[i]
            << " has Cvm rho/rho_p = " << Cvm_*rho_*Vp/mP << " >= 0.5;"
            << " the explicit virtual mass (one fluid step behind)"
            << " converges too slowly or diverges for particles this"
            << " light. Use a smaller Cvm or virtualMass off."
            << exit(FatalError);
    }
    const vector Fvm = Cvm_*rho_*Vp*(DUDt - dudt);
    // its reaction on the fluid, with the kernel's weights
    const scalarField& V = mesh_.V();
    for (label k = start_[i]; k < start_[i + 1]; ++k)
    {
        virtualMassReaction_[cells_[k]] -= weights_[k]*Fvm/V[cells_[k]];
    }
    return Fvm;
}


Foam::scalar Foam::wetDEM::particleCoupling::exchangeImbalance
(
    const volVectorField& U,
    const volScalarField& K,
    const volVectorField& Us,
    const vector& dragOnParticles
) const
{
    // momentum the fluid gave through the exchange term, Model A convention
    vector fromFluid(Zero);
    const scalarField& V = mesh_.V();
    forAll(V, c)
    {
        fromFluid += V[c]*K[c]*(U[c] - Us[c]);
    }
    forAll(dragCorrection_, c)
    {
        fromFluid -= V[c]*dragCorrection_[c];
    }
    const scalar scale = max(mag(dragOnParticles), mag(fromFluid));
    return scale > VSMALL ? mag(dragOnParticles - fromFluid)/scale : 0;
}


void Foam::wetDEM::particleCoupling::warnDragOvershoot(scalar deltaT)
{
    if (dragStab_.a > 1 && dragStab_.a <= 2 && !overshootWarned_)
    {
        overshootWarned_ = true;
        WarningInFunction
            << "The drag relaxation time m/beta = " << dragStab_.tau
            << " s of particle id " << dragStab_.id << " is shorter than the"
            << " fluid step deltaT = " << deltaT << " s: its slip velocity"
            << " overshoots and oscillates (factor " << 1 - dragStab_.a
            << " per step); it stops at 2 x (see below). Reported once." << endl;
    }
}


void Foam::wetDEM::particleCoupling::setParticleForces
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& eps,
    const volScalarField& K,
    const volVectorField& Us,
    const vector& g
)
{
    costSplit::scope timer(cost_, costSplit::forces);
    dem::System& sys = cloud_.system();
    const dem::Particles& P = sys.particles();
    const label N = P.size();

    const volVectorField gradp(fvc::grad(p));
    // the optional forces' cell fields, computed only when on
    tmp<volVectorField> tDivTau, tDUDt;
    if (viscousStress_)
    {
        tDivTau = viscousStressDivergence(U);
    }
    std::unordered_map<dem::GlobalId, vector> velocity;
    if (virtualMass_)
    {
        tDUDt = fluidAcceleration(U);
        virtualMassReaction_.setSize(mesh_.nCells());
        virtualMassReaction_ = Zero;
        velocity.reserve(N);
    }
    volVectorField Uk("Ukernel", U);
    volScalarField ek("epskernel", eps);
    mapWithKernel(Uk, ek);
    // the fields at the particles, by the selected interpolation (U: the
    // kernel value of the new flow plus the lagged dU_i, see the header)
    const sampler<vector> gradpAt(*this, gradp);
    std::unique_ptr<sampler<vector>> divTauAt, DUDtAt;
    if (viscousStress_) divTauAt.reset(new sampler<vector>(*this, tDivTau()));
    if (virtualMass_) DUDtAt.reset(new sampler<vector>(*this, tDUDt()));

    vector dragOnParticles(Zero);
    const scalar deltaT = mesh_.time().deltaTValue();
    dragStab_ = dragStability();
    for (label i = 0; i < N && i < label(beta_.size()); ++i)
    {
        if (start_[i] == start_[i + 1])
        {
            sys.setExternalForce(i, dem::Vec3::Zero());
            continue;
        }
        const vector Up
        (
            cellPoint() ? atParticle(i, Uk) + dU_[i] : atParticle(i, Uk)
        );
        const vector gp(gradpAt(i));
        const scalar ep = cellPoint() ? epsAt_[i] : atParticle(i, ek);
        const vector u(P.v[i].x(), P.v[i].y(), P.v[i].z());
        const scalar Vp = 4.0/3.0*dem::pi*std::pow(P.radius[i], 3);
        const scalar betaEff = modelA_ ? beta_[i] : beta_[i]/ep;
        vector F = betaEff*(Up - u);
        trackDragStability(i, betaEff, ep, deltaT);
        dragOnParticles += beta_[i]*(Up - u);
        if (modelA_ && pressureGradient_)
        {
            F -= Vp*rho_*gp;        // buoyancy + dynamic pressure force
        }
        if (!modelA_)
        {
            F -= rho_*Vp*g;         // buoyancy (Model B)
        }
        if (viscousStress_)
        {
            F += Vp*rho_*(*divTauAt)(i);
        }
        if (virtualMass_)
        {
            F += virtualMassForce(i, (*DUDtAt)(i), velocity);
        }
        sys.setExternalForce(i, dem::Vec3(F.x(), F.y(), F.z()));
    }

    if (virtualMass_)
    {
        lastVelocity_.swap(velocity);
        lastDEMTime_ = sys.time();
    }
    lastImbalance_ = exchangeImbalance(U, K, Us, dragOnParticles);
    warnDragOvershoot(deltaT);
}


std::string Foam::wetDEM::particleCoupling::dragInstability() const
{
    if (dragStab_.a <= 2)
    {
        return std::string();
    }
    const scalar deltaT = mesh_.time().deltaTValue();
    std::ostringstream m;
    m.precision(4);
    m   << "The explicit drag is unstable at t = " << mesh_.time().value()
        << " s: particle id " << dragStab_.id << " (d = " << dragStab_.d
        << " m, in cell " << dragStab_.cell << ", eps " << dragStab_.eps
        << ", drag " << drag_->type() << ") has the drag relaxation time m/beta = "
        << dragStab_.tau << " s, shorter than half the fluid step deltaT = "
        << deltaT << " s (system/controlDict). The drag, held over a fluid"
        << " step, would multiply its slip velocity by 1 - deltaT beta/m = "
        << 1 - dragStab_.a << " each step (|.| > 1: a blow-up). Lower deltaT"
        << " to <= " << dragStab_.tau << " s. Likely cause: small particles, a"
        << " viscous fluid (nu in constant/transportProperties) or a dense bed.";
    return m.str();
}


void Foam::wetDEM::particleCoupling::report(Ostream& os, scalar deltaT) const
{
    const dem::Particles& P = cloud_.system().particles();
    scalar rhoP = 0, dmin = GREAT;
    for (label i = 0; i < label(P.size()); ++i)
    {
        dmin = min(dmin, 2*P.radius[i]);
        rhoP = max(rhoP, P.mass[i]/(4.0/3.0*dem::pi*std::pow(P.radius[i], 3)));
    }
    os  << "particle coupling: drag " << drag_->type() << ", void fraction ";
    kernel_->describe(os);
    os  << ", fluid at the particle " << (cellPoint() ? "cellPoint" : "cell");
    os  << ", pressure gradient force " << (pressureGradient_ ? "on" : "off")
        << ", viscous stress force " << (viscousStress_ ? "on" : "off")
        << ", virtual mass ";
    if (virtualMass_)
    {
        os  << "on (Cvm " << Cvm_ << ")";
    }
    else
    {
        os  << "off";
    }
    os
        << ", Model " << (modelA_ ? "A" : "B") << nl;
    if (P.size())
    {
        // Stokes relaxation time of the smallest particle
        const scalar tauP = rhoP*dmin*dmin/(18*mu_);
        os  << "    particle relaxation time (Stokes, d = " << dmin << " m) "
            << tauP << " s, coupling interval " << deltaT << " s" << nl;
        if (tauP < deltaT)
        {
            WarningInFunction
                << "The particle relaxation time " << tauP << " s is shorter"
                << " than the coupling interval (fluid step) " << deltaT
                << " s: the explicit drag may overshoot; reduce deltaT"
                << endl;
        }
    }
}
