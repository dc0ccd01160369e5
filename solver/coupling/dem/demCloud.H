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
    write time it writes the particles (VTK/particles/particles_<time>.vtp and
    VTK/particles.pvd),
    the DEM state for restart (<time>/dem/state.bin, atomically) and a line of
    postProcessing/dem/0/demStatistics.dat.

    Accounting is checked every fluid step: particles inserted = in the domain
    + left through outlets; and every particle lies in a cell of the mesh
    (locate), or the run stops naming the ones that left it another way.
    A restart checks that its time is complete and that the case is the one
    that wrote it (caseRecord.H).

SourceFiles
    demCloud.C (set-up, time step, particles located in the mesh)
    demCloudChecks.C (the checks of the case and of the accounting)
    demCloudIO.C (output at write times, restart)

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_demCloud_H
#define wetDEM_demCloud_H

#include "fvMesh.H"
#include "OFstream.H"
#include "demPropertiesReader.H"
#include "archMonitor.H"
#include "restartFiles.H"
#include "dem/system.hpp"

#include <vector>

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
    //- What the checkpoints record of this case (caseRecord.H)
    const std::string record_;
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

    //- At the last locate(): each particle's id and cell, index by index
    std::vector<dem::GlobalId> locatedIds_;
    std::vector<label> cells_;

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
    //- Stop unless outlet patch pp (mean normal n) is planar and normal to
    //  an axis
    void checkOutletPlane(const polyPatch& pp, const vector& n) const;
    void addGates();
    void checkPairs() const;
    //- Warn when an opening (outlet, gate) of the given width is fewer
    //  than 8 parcel diameters across (coarse graining)
    void checkParcelsAcross(const word& what, const word& name, scalar width) const;
    void checkInjectionRegions() const;
    //- Stop when the injections need more memory than the machine has
    void checkMemory() const;
    //- Stop when a pour's batch does not fit its region
    void checkPourBatches() const;
    //- Stop when the DEM time step could never reach endTime
    void checkStepCount() const;
    //- Stop when injection inj has placed particles outside the mesh
    //  (those from index `from` on)
    void checkInserted(const demInjection& inj, label from) const;
    //- The boundary patch nearest to x and its distance
    std::pair<label, scalar> nearestPatch(const point& x) const;
    void checkAccounting() const;
    void checkLiquid() const;
    label inserted() const;
    //- The DEM state of a time (<time>/dem/state.bin)
    fileName statePath(const word& timeName) const;
    //- On restart: the start time's DEM state exists and was written by
    //  this case (caseRecord.H); stops naming what is wrong otherwise
    void checkRestart() const;
    //- On restart: the state of the start time restored
    void restartIfPossible();
    void tagTracerLayers();
    void writeDischarged() const;
    //- The particles as the OpenFOAM cloud <time>/lagrangian/particles
    //  (positions, d, U, omega, force, coordination, id, tag, liquid)
    void writeLagrangian() const;
    //- A row of demStatistics.dat (dem::WriteError if it cannot be written)
    void writeStatisticsRow(const dem::Diagnostics& d);
    //- The index of this write time, for particleWriteEvery
    label writeIndex();
    //- Write times of this run (for writeControl clockTime, cpuTime)
    label writesThisRun_ = 0;
    //- On restart: the time up to which the output files are kept (the
    //  restart time and half a fluid step, for its rounding)
    scalar restartTime() const;

    //- Discharged mass [kg] through all outlets until time t
    scalar dischargedMass(scalar t) const;

public:

    TypeName("demCloud");

    demCloud(const fvMesh& mesh, const vector& g);

    //- TypeName declares a virtual type(): the destructor is virtual too
    virtual ~demCloud() = default;

    //- Advance the DEM to the mesh's current time
    void evolve();

    //- Find every particle's cell (after evolve); stops the run, naming
    //  them, when particles have left the mesh other than through an outlet
    void locate();

    //- The cell of particle i (its current index) at the last locate();
    //  -1 for a particle leaving through an outlet
    label cell(label i) const { return cells_[i]; }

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
