const bool modelA =
    coupling.model() == wetDEM::couplingProperties::modelType::A;

// Momentum exchange with DEM particles, or a prescribed porous zone
const bool particleExchange =
    coupling.solveFluid()
 && coupling.momentumExchangeDict().get<word>("type") == "particles";

// Fluid fraction: from the case while no particles are present.
IOobject epsHeader("eps", runTime.timeName(), mesh, IOobject::MUST_READ);
if
(
    coupling.solveFluid() && !particleExchange
 && !epsHeader.typeHeaderOk<volScalarField>(true)
)
{
    FatalErrorInFunction
        << "The fluid fraction field file " << epsHeader.objectPath()
        << " is missing or unreadable: with fluid volumeAveraged and no"
        << " particles, eps (0 < eps <= 1) must be given in the case"
        << exit(FatalError);
}

volScalarField eps
(
    IOobject
    (
        "eps",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        coupling.solveFluid() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0)
);

if (min(eps).value() < coupling.epsMin() || max(eps).value() > 1 + SMALL)
{
    FatalErrorInFunction
        << "Field " << eps.objectPath() << " has values in ["
        << min(eps).value() << ", " << max(eps).value()
        << "]; allowed is [epsMin, 1] with epsMin = " << coupling.epsMin()
        << " (constant/couplingProperties)"
        << exit(FatalError);
}

surfaceScalarField epsf("epsf", fvc::interpolate(eps));
surfaceScalarField epsPhi("epsPhi", epsf*phi);

// Momentum exchange: K [kg/m3/s] implicit on U, K Us explicit
volScalarField K
(
    IOobject
    (
        "K",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        coupling.solveFluid() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero)
);

volVectorField Us
(
    IOobject
    (
        "Us",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        coupling.solveFluid() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector(dimVelocity, Zero)
);

// Kinematic coefficient the fluid matrix sees [1/s]
volScalarField Kc("Kc", K/rhoFluid);

// Explicit force of the particles on the fluid besides the drag's
// K (Us - U), per unit fluid mass [m/s2]: the virtual mass reaction
// (particleCoupling::fluidForce); zero unless that force is on
volVectorField fParticles
(
    IOobject("fParticles", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(dimAcceleration, Zero)
);

autoPtr<wetDEM::momentumExchangeModel> momentumExchange;
if (coupling.solveFluid() && !particleExchange)
{
    momentumExchange = wetDEM::momentumExchangeModel::New
    (
        coupling.momentumExchangeDict(), mesh, rhoFluid, nu
    );
    momentumExchange->report(Info);
}
Info<< "transportProperties: nu " << nu.value() << " m2/s, rho "
    << rhoFluid.value() << " kg/m3" << nl << endl;

// Cell velocity after each pressure correction (PIMPLE keyword cellVelocity
// in system/fvSolution):
//   cellGradient  U = HbyA + rAU (Kc Us + eps g - c grad p), pimpleFoam's form
//                 (default; stable on curved, non-orthogonal O-grids)
//   faceFlux      U = reconstruct(eps_f phi)/eps: the superficial cell
//                 velocity from the conservative face fluxes, so that the
//                 drag at a cell where eps jumps (the bed's support and
//                 surface) sees the flow that really passes through it; the
//                 cell-gradient form averages the pressure jump over the
//                 cell and gave 0.4 of the flux there (fluidisedBed)
bool faceFluxVelocity = false;
{
    const dictionary& pimpleDict = mesh.solutionDict().subDict("PIMPLE");
    const word cv(pimpleDict.getOrDefault<word>("cellVelocity", "cellGradient"));
    if (cv == "faceFlux")
    {
        faceFluxVelocity = true;
    }
    else if (cv != "cellGradient")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Keyword cellVelocity = " << cv << " in " << pimpleDict.name()
            << " is not valid. Valid choices are (cellGradient faceFlux)"
            << exit(FatalIOError);
    }
    Info<< "cell velocity: " << cv << endl;
}

// Face fluxes from the momentum equation at the faces (PIMPLE keyword
// faceMomentum, default no; see pEqn.H): the drag coefficient interpolated
// as the series resistance of the two half cells, so that a face where eps
// jumps (a bed's support and surface) carries the drag of its half cells
bool faceMomentum = false;
{
    const dictionary& pimpleDict = mesh.solutionDict().subDict("PIMPLE");
    const word fm(pimpleDict.getOrDefault<word>("faceMomentum", "no"));
    const Switch sw(fm, true);
    if (!sw.valid())
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Keyword faceMomentum = " << fm << " in " << pimpleDict.name()
            << " is not valid. Valid choices are (yes no)"
            << exit(FatalIOError);
    }
    faceMomentum = sw;
    Info<< "face momentum: " << (faceMomentum ? "yes" : "no") << endl;
}
