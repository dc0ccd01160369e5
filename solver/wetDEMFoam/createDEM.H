// The particle scene: present when the case has constant/demProperties.
// Read after the coupling so that a DEM-only case (fluid none) needs no
// flow fields to be valid.
autoPtr<wetDEM::demCloud> demParticles;
{
    IOobject demHeader
    (
        "demProperties", runTime.constant(), mesh, IOobject::MUST_READ
    );
    if (demHeader.typeHeaderOk<IOdictionary>(false) && Pstream::parRun())
    {
        // Each processor would build the whole DEM scene from its own part
        // of the mesh (its walls, its outlets) and only the master would
        // write: a wrong answer with exit 0. Refuse until the particles are
        // decomposed with the mesh.
        FatalErrorInFunction
            << "This case has particles (constant/demProperties), and"
            << " wetDEMFoam cannot run particles in parallel yet: each"
            << " processor would see only its part of the walls and outlets"
            << " and the result would be wrong." << nl
            << "Run it serially (wetDEMFoam without -parallel, on the"
            << " undecomposed case; reconstructPar first if it has run in"
            << " parallel). Fluid-only cases (no constant/demProperties) run"
            << " in parallel." << exit(FatalError);
    }
    if (demHeader.typeHeaderOk<IOdictionary>(false))
    {
        Info<< "Creating the DEM particle scene (constant/demProperties)" << nl;
        demParticles.reset(new wetDEM::demCloud(mesh, g.value()));
    }
    else if (!coupling.solveFluid())
    {
        FatalErrorInFunction
            << "fluid none in constant/couplingProperties, but there is no"
            << " constant/demProperties: nothing to solve"
            << exit(FatalError);
    }
}
