// Two-way coupling with the DEM particles (momentumExchange type particles)
autoPtr<wetDEM::particleCoupling> particleForces;
if (particleExchange)
{
    if (!demParticles)
    {
        FatalErrorInFunction
            << "momentumExchange type particles in constant/couplingProperties"
            << " needs the particles of constant/demProperties, which is missing"
            << exit(FatalError);
    }
    particleForces.reset
    (
        new wetDEM::particleCoupling
        (
            mesh, demParticles(), coupling.momentumExchangeDict(),
            rhoFluid.value(), (rhoFluid*nu).value(), modelA, coupling.epsMin()
        )
    );
    particleForces->update(U, eps, K, Us);
    eps.oldTime();
    epsf = fvc::interpolate(eps);
    particleForces->setParticleForces(U, p, eps, K, Us, g.value());
    if (!particleForces->fluidForce().empty())
    {
        fParticles.primitiveFieldRef() =
            particleForces->fluidForce()/rhoFluid.value();
    }
    particleForces->report(Info, runTime.deltaTValue());
    if (!particleForces->dragInstability().empty())
    {
        FatalErrorInFunction
            << particleForces->dragInstability().c_str() << nl
            << "Stopped before the first time step." << exit(FatalError);
    }
}
