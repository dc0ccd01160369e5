// Volume-averaged momentum, divided by the fluid density. The continuity
// residual r = ddt(eps) + div(epsPhi) is subtracted (as DPMFoam does) so
// that the conservative form stays bounded while eps changes. The source
// -r U is linearised after its sign (Patankar 1980, Numerical Heat Transfer
// and Fluid Flow, the third basic rule: an implicit source part must not
// lower the diagonal): implicit where r < 0, explicit where r > 0. Implicit
// everywhere (fvm::Sp) the diagonal per volume is about
// eps_old/dt - div(epsPhi)/2 + the viscous and drag parts (central
// differencing), and it went negative where a particle left a
// cell smaller than itself in one step: tankFeeding, 4 mm grains in the
// 18 mm hole, an outlet cell's eps 0.3 -> 1 at 0.524 s, div(epsPhi) =
// 1834 1/s against eps_old/dt = 600 1/s, the diagonal -280 1/s, rAU < 0,
// and GAMG stopped with a floating-point exception in the p solve
// (tests/tankFeedingSmallHole.sh).
const volScalarField continuityResidual
(
    "continuityResidual", fvc::ddt(eps) + fvc::div(epsPhi)
);
fvVectorMatrix UEqn
(
    fvm::ddt(eps, U) + fvm::div(epsPhi, U)
  + fvm::SuSp(-continuityResidual, U)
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
