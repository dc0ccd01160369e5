/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::archMonitor

Description
    Dynamic arches above an outlet: the flow of particles through a disc
    (the feeding hole's entrance) is followed at every DEM step; when no
    particle has crossed it for archFactor mean intervals (the mean over
    the preceding rateWindow), an arch event is recorded once for that gap:
    the contact network of a region above the disc (libDEM's
    System::contactNetwork) is written as VTK/contactNetwork/event_<k>.vtp
    (lines between the centres; cell data normal, tangential and bridge
    force; series VTK/contactNetwork.pvd) and its statistics as a line of
    postProcessing/contactNetwork/0/archEvents.dat. At every write time
    the same statistics are written to networkStatistics.dat, so the arch
    events can be compared with the flowing state.

    Why the disc and not the outlet: a particle needs the hole's length to
    reach the outlet (20 mm, tens of milliseconds), so a gap at the outlet
    is seen after the arch that made it may have broken again.

    Forces are made dimensionless by the weight m g of the mean particle of
    the scene (not buoyant).

    Restart: the monitor's state (the recent crossings, the last one, the
    event and crossing counts) is written with the DEM state at every write
    time (<time>/dem/archMonitor); a restart reads it back and keeps the
    rows, the .pvd entries and the event files up to the restart time only
    (restartFiles.H), so the continued run writes what the uninterrupted
    one does.

SourceFiles
    archMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_archMonitor_H
#define wetDEM_archMonitor_H

#include "fvMesh.H"
#include "OFstream.H"
#include "demPropertiesReader.H"
#include "restartFiles.H"
#include "dem/contact_network.hpp"
#include "dem/system.hpp"

#include <deque>
#include <memory>
#include <vector>

namespace Foam
{
namespace wetDEM
{

class archMonitor
{
    const demContactNetwork settings_;
    const fileName vtkDir_;
    const fileName postDir_;
    //- Signed height above the disc's plane of each particle at the last
    //  step, by global id (-inf: not seen yet)
    std::vector<double> height_;
    //- Crossing times within the last rateWindow
    std::deque<double> recent_;
    //- Time of the last crossing and the mean interval then (0: none yet)
    double lastCrossing_ = -1;
    double meanInterval_ = 0;
    bool inEvent_ = false;
    //- afterStep has run (the gates are open): the heights are followed
    bool started_ = false;
    label events_ = 0;
    long crossings_ = 0;
    std::unique_ptr<OFstream> events_os_;
    std::unique_ptr<OFstream> stats_os_;
    pvdSeries pvd_;

    scalar weight(const dem::System& sys) const;
    void writeStatistics
    (
        Ostream& os,
        const dem::System& sys,
        const std::vector<dem::NetworkContact>& net
    ) const;
    //- On restart: the state written at the restart time, and the output
    //  trimmed to it (tmax)
    void restart(const fvMesh& mesh, const dem::System& sys, scalar tmax);

public:

    //- At the start or on restart (mesh time > 0: the DEM restarted in
    //  sys; the output is kept up to tmax)
    archMonitor
    (
        const fvMesh& mesh,
        const demContactNetwork& settings,
        const dem::System& sys,
        scalar tmax
    );

    //- Follow the flow through the disc after a DEM step (gates open);
    //  records an arch event when a gap begins to exceed the threshold
    void afterStep(const dem::System& sys);

    //- At a write time: the network statistics of the region, and the
    //  monitor's state into stateDir (the DEM state's folder)
    void write(const dem::System& sys, const fileName& stateDir);

    label events() const { return events_; }
    long crossings() const { return crossings_; }
};

} // End namespace wetDEM
} // End namespace Foam

#endif
