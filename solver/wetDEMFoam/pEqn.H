{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + epsf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    const surfaceScalarField rAUp("rAUp", rAUf*pCoeff);

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, U, phiHbyA, rAUp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(epsf*rAUp, p)
         ==
            fvc::ddt(eps) + fvc::div(epsf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/epsf;

            p.relax();

            if (faceFluxVelocity)
            {
                // superficial cell velocity from the new face fluxes
                // (see createCoupling.H)
                U = fvc::reconstruct(epsf*phi)/eps;
            }
            else
            {
                // cell velocity from the cell gradient (as pimpleFoam does):
                // the face-flux reconstruction of DPMFoam amplified errors on
                // curved, non-orthogonal O-grids (tankFeeding) into a blow-up
                U = HbyA + rAU*(Kc*Us + fParticles + eps*g - pCoeffCell*fvc::grad(p));
            }
            U.correctBoundaryConditions();
        }
    }

    epsPhi = epsf*phi;

    #include "continuityErrs.H"
}
