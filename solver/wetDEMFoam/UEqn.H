// Volume-averaged momentum, divided by the fluid density. The continuity
// residual is subtracted (as DPMFoam does) so that the conservative form
// stays bounded while eps changes.
fvVectorMatrix UEqn
(
    fvm::ddt(eps, U) + fvm::div(epsPhi, U)
  - fvm::Sp(fvc::ddt(eps) + fvc::div(epsPhi), U)
  - fvm::laplacian(epsf*nu, U)
  - fvc::div(eps*nu*dev2(T(fvc::grad(U))))
  + fvm::Sp(Kc, U)
);

UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

// Coefficient of grad(p): eps (Model A) or 1 (Model B)
surfaceScalarField pCoeff("pCoeff", epsf);
volScalarField pCoeffCell("pCoeffCell", eps);
if (!modelA)
{
    pCoeff = dimensionedScalar("one", dimless, 1.0);
    pCoeffCell = dimensionedScalar("one", dimless, 1.0);
}

// Explicit forces as face fluxes: gravity (eps g) and the explicit part of
// the momentum exchange (Kc Us) and the particles' other forces on the
// fluid (fParticles)
surfaceScalarField phiForces
(
    "phiForces",
    fvc::flux(rAU*(Kc*Us + fParticles)) + rAUf*epsf*(g & mesh.Sf())
);

if (pimple.momentumPredictor())
{
    solve(UEqn == Kc*Us + fParticles + eps*g - pCoeffCell*fvc::grad(p));
}
