/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (it links OpenFOAM, GPL v3).

Application
    wetDEMFoam

Group
    grpLagrangianSolvers

Description
    Transient solver (PIMPLE) for the volume-averaged incompressible
    Navier-Stokes equations of the interstitial water of a bed of particles,
    with the fluid fraction eps in continuity and momentum:

        d(eps)/dt + div(eps U) = 0
        d(eps U)/dt + div(eps U U) - div(eps nu grad U ...)
            = -c grad(p) + eps g - (K_m/rho)(U - Us)

    with c = eps, K_m = K for Model A and c = 1, K_m = K/eps for Model B
    (Zhou et al. 2010, J. Fluid Mech. 661:482-510, Table 1). p is the
    kinematic pressure [m2/s2] including the hydrostatic part; gravity enters
    the momentum equation as eps g, so that in Model A the particles'
    pressure-gradient force -V_p rho grad(p) carries their buoyancy once and
    no separate buoyancy force may be added.

    Without particles eps and K come from the case (a prescribed porous
    zone, see momentumExchangeModel).

Usage
    \b wetDEMFoam [OPTIONS]

    Case files: constant/demProperties (the particles, optional; with
    fluid none in couplingProperties only the DEM runs, the mesh supplies
    the walls and output), constant/transportProperties (nu, rho),
    constant/couplingProperties (fluid, model, epsMin, momentumExchange),
    constant/g, 0/U, 0/p, 0/eps [, 0/K].

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "couplingProperties.H"
#include "momentumExchangeModel.H"
#include "demCloud.H"
#include "particleCoupling.H"
#include "runProgress.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for the volume-averaged flow of the interstitial"
        " water in a bed of (wet) particles: the fluid half of wetDEMFoam."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createCoupling.H"
    #include "createDEM.H"
    #include "createParticleCoupling.H"
    #include "initContinuityErrs.H"
    scalar lastGlobalContErr = 0;

    // wall time of each part of a coupling step (see costSplit.H); the
    // particle coupling times its own parts
    wetDEM::costSplit ownCost;
    wetDEM::costSplit& cost = particleForces ? particleForces->cost() : ownCost;
    cost.reset();
    auto nParticles = [&]() -> long
    {
        return demParticles ? long(demParticles->system().particles().size()) : 0;
    };

    wetDEM::runProgress progress(runTime, demParticles.get());

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;
        cost.startStep();

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (demParticles)
        {
            wetDEM::costSplit::scope timer(cost, wetDEM::costSplit::dem);
            demParticles->evolve();
        }
        if (demParticles)
        {
            // every particle in a cell, or the run stops naming the ones
            // that left the mesh other than through an outlet
            wetDEM::costSplit::scope timer(cost, wetDEM::costSplit::locate);
            demParticles->locate();
        }

        if (coupling.solveFluid())
        {
            if (particleForces)
            {
                particleForces->update(U, eps, K, Us);
                // the explicit force on the fluid for this solve (virtual
                // mass reaction of the last forces, cellPoint correction)
                if (!particleForces->fluidForce().empty())
                {
                    fParticles.primitiveFieldRef() =
                        particleForces->fluidForce()/rhoFluid.value();
                }
            }

            epsf = fvc::interpolate(eps);
            epsPhi = epsf*phi;

            // --- Pressure-velocity PIMPLE corrector loop
            auto tFluid = wetDEM::costSplit::clock::now();
            while (pimple.loop())
            {
                #include "updateMomentumExchange.H"
                #include "UEqn.H"

                // --- PISO loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }

            cost.add(wetDEM::costSplit::fluid, wetDEM::costSplit::seconds(tFluid));

            cumulativeContErr += lastGlobalContErr;
            Info<< "fluid volume: cumulative continuity error "
                << cumulativeContErr << " of the domain volume" << endl;

            if (particleForces)
            {
                particleForces->setParticleForces(U, p, eps, K, Us, g.value());
                Info<< "coupling: momentum balance fluid/particles, relative "
                    << particleForces->momentumImbalance() << endl;
                const std::string unstable(particleForces->dragInstability());
                if (!unstable.empty())
                {
                    // the fluid and the particles at this time are still
                    // good (the unstable force is not applied yet): keep them
                    runTime.writeNow();
                    demParticles->write();
                    FatalErrorInFunction
                        << unstable.c_str() << nl << "The last good state is"
                        << " written at time " << runTime.timeName()
                        << exit(FatalError);
                }
            }
        }

        if (demParticles && demParticles->stalled())
        {
            // write this state and stop: a stalled discharge is reported,
            // not run on silently
            runTime.writeAndEnd();
        }
        const bool writing = runTime.writeTime();
        if (!runTime.write() && writing)
        {
            FatalErrorInFunction
                << "Writing the fluid fields of time " << runTime.timeName()
                << " failed (the messages above name the file): the time is"
                << " incomplete, and a restart refuses it" << exit(FatalError);
        }
        if (demParticles)
        {
            demParticles->write();
        }
        cost.endStep();
        if (demParticles && runTime.writeTime())
        {
            cost.writeInterval(Info, nParticles());
        }

        progress.report();
        runTime.printExecutionTime(Info);
    }

    if (demParticles)
    {
        cost.writeTotal(Info, nParticles());
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
