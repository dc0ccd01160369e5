{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));
    if (faceMomentum)
    {
        // The momentum equation at the faces (PIMPLE faceMomentum yes):
        // the drag coefficient interpolated to a face as the series
        // resistance of its two half cells, the rest of the diagonal and
        // H interpolated on their own, the time derivative from the
        // superficial flux eps_f phi (continuous where eps jumps; the
        // interstitial U is not). In steady 1-D flow through cells of
        // eps_P, eps_N the pressure difference between the centres is
        // then U_s (r_P + r_N) dx/2, r = Kc/(c eps) (c = eps, Model A;
        // 1, Model B), the drag of the two half cells: the face form
        // above interpolates rAU = 1/(eps/dt + Kc) and the interstitial
        // U across the bed's support and surface and lost half the drag
        // of the half cell there (fluidisedBed: 15-20 Pa at each of the
        // two faces, 11 % of the bed's pressure drop)
        const volScalarField Kr("Kr", Kc/(pCoeffCell*eps));
        rAUf = 1.0/(fvc::interpolate(UEqn.A() - Kc) + pCoeff*epsf*fvc::interpolate(Kr));
        phiHbyA = rAUf*(fvc::flux(UEqn.H()) + fvc::ddtCorr(eps, U, epsPhi));
        // fixed-value and slip patches: the flux of U itself, as
        // constrainHbyA does
        surfaceScalarField::Boundary& phib = phiHbyA.boundaryFieldRef();
        forAll(U.boundaryField(), patchi)
        {
            if (!U.boundaryField()[patchi].assignable())
            {
                phib[patchi] =
                    U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi];
            }
        }
        // the explicit forces with the same face coefficient: the drag's
        // K Us as r eps Us of the half cells, fParticles, gravity
        phiForces =
            rAUf*(pCoeff*fvc::flux(Kc*Us/pCoeffCell) + fvc::flux(fParticles)
          + epsf*(g & mesh.Sf()));
    }
    else
    {
        phiHbyA += epsf*rAUf*fvc::ddtCorr(U, phi);
    }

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
