#include "readGravitationalAcceleration.H"
// a gravity beyond 1e4 m/s2 (1000 g) is an input slip; 1e250 overflowed
// to inf in the first step (a floating-point trap without a message)
if (!(cmptMax(cmptMag(g.value())) <= 1e4))   // no squares: 1e250^2 overflows
{
    FatalErrorInFunction
        << "Keyword value = " << g.value() << " in " << runTime.path()/runTime.constant()/"g"
        << " is out of range: allowed are components |g_i| <= 1e4 m/s2 (1000 g)"
        << exit(FatalError);
}

// The coupling dictionary decides what is solved; read and checked first.
wetDEM::couplingProperties coupling(mesh);
coupling.report(Info);

// Without a flow (fluid none) U, p and transportProperties are optional
const IOobject::readOption flowRead =
    coupling.solveFluid() ? IOobject::MUST_READ : IOobject::READ_IF_PRESENT;

Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        flowRead,
        IOobject::NO_WRITE
    )
);
if (!coupling.solveFluid() && !transportProperties.found("nu"))
{
    transportProperties.add("nu", 1.0);
    transportProperties.add("rho", 1.0);
}

// Newtonian water: kinematic viscosity and density, both checked > 0
const dimensionedScalar nu("nu", dimViscosity, transportProperties);
const dimensionedScalar rhoFluid("rho", dimDensity, transportProperties);

for (const dimensionedScalar* q : {&nu, &rhoFluid})
{
    if (q->value() <= 0)
    {
        FatalIOErrorInFunction(transportProperties)
            << "Keyword " << q->name() << " = " << q->value() << " in "
            << transportProperties.objectPath()
            << " must be > 0 (nu [m2/s], rho [kg/m3])"
            << exit(FatalIOError);
    }
}

// U and p: read when the flow is solved; zero placeholders (never solved,
// never written) for a DEM-only case
autoPtr<volVectorField> Uptr;
autoPtr<volScalarField> pPtr;
if (coupling.solveFluid())
{
    Info<< "Reading field U\n" << endl;
    Uptr.reset
    (
        new volVectorField
        (
            IOobject
            (
                "U", runTime.timeName(), mesh,
                IOobject::MUST_READ, IOobject::AUTO_WRITE
            ),
            mesh
        )
    );
    Info<< "Reading field p (kinematic, with the hydrostatic part)\n" << endl;
    pPtr.reset
    (
        new volScalarField
        (
            IOobject
            (
                "p", runTime.timeName(), mesh,
                IOobject::MUST_READ, IOobject::AUTO_WRITE
            ),
            mesh
        )
    );
}
else
{
    Uptr.reset
    (
        new volVectorField
        (
            IOobject("U", runTime.timeName(), mesh),
            mesh,
            dimensionedVector(dimVelocity, Zero)
        )
    );
    pPtr.reset
    (
        new volScalarField
        (
            IOobject("p", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(sqr(dimVelocity), Zero)
        )
    );
}
volVectorField& U = Uptr();
volScalarField& p = pPtr();

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
if (coupling.solveFluid())
{
    setRefCell(p, pimple.dict(), pRefCell, pRefValue);
}
mesh.setFluxRequired(p.name());
