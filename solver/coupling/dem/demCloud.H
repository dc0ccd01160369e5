/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::demCloud

Description
    The particle scene of a case: owns libDEM's System, built from
    constant/demProperties, with the mesh's wall patches as triangle walls
    (and STL files as triangle walls),
    outlet patches that remove particles, gates that open at a given time.

    Each fluid time step it sub-cycles the DEM up to the fluid time; at each
    write time it writes the particles (VTK/particles/*.vtp + particles.pvd),
    the DEM state for restart (<time>/dem/state.bin, atomically) and a line of
    postProcessing/dem/0/demStatistics.dat.

    Accounting is checked every fluid step: particles inserted = in the domain
    + left through outlets.

SourceFiles
    demCloud.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_demCloud_H
#define wetDEM_demCloud_H

#include "fvMesh.H"
#include "OFstream.H"
#include "demPropertiesReader.H"
#include "archMonitor.H"
#include "restartFiles.H"
#include "dem/system.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace Foam
{
namespace wetDEM
{

class demCloud
{
    const fvMesh& mesh_;
    const IOdictionary dict_;
    demSetup setup_;
    dem::System system_;
    std::unique_ptr<OFstream> stats_;
    //- Gates: wall index, opening time, open yet
    struct gateState { int wall; scalar openAt; bool open; };
    DynamicList<gateState> gates_;
    mutable bool stallReported_ = false;
    //- Arch events and the contact network above the outlet (demProperties
    //  contactNetwork; null without it)
    std::unique_ptr<archMonitor> arches_;

    //- The .pvd series: (time, file relative to VTK/)
    pvdSeries pvd_;

    //- DEM steps per fluid step at the last evolve
    label subSteps_ = 0;

    //- Time and folder of the last DEM state written (-1: none yet)
    scalar lastWrite_ = -1;
    fileName lastWriteDir_;

    //- Called on a DEM stop during the run: writes the failing state as
    //  VTK/particles/guardStop.vtp and says where the last good state is
    std::function<std::string()> stopReport() const;

    void addMeshWalls();
    void addAnalyticWalls();
    void addStlWalls();
    void addOutlets();
    void addGates();
    void checkPairs() const;
    void checkInjectionRegions() const;
    void checkAccounting() const;
    void checkLiquid() const;
    label inserted() const;
    void restartIfPossible();
    void tagTracerLayers();
    void writeDischarged() const;
    //- On restart: the time up to which the output files are kept (the
    //  restart time and half a fluid step, for its rounding)
    scalar restartTime() const;

    //- Discharged mass [kg] through all outlets until time t
    scalar dischargedMass(scalar t) const;

public:

    TypeName("demCloud");

    demCloud(const fvMesh& mesh, const vector& g);

    //- Advance the DEM to the mesh's current time
    void evolve();

    //- Write particles, restart state and statistics at write times
    void write();

    const dem::System& system() const { return system_; }
    dem::System& system() { return system_; }
    scalar massFlowRate() const;

    //- True once the discharge has stalled (see output/stallWindow); the
    //  message says when and how many particles remain
    bool stalled() const;
};

} // End namespace wetDEM
} // End namespace Foam

#endif
