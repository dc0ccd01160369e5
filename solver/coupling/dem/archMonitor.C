#include "archMonitor.H"
#include "Time.H"
#include "OSspecific.H"
#include "dem/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <limits>

namespace
{
    const char* statisticsColumns =
        "contacts in the region | of which with walls | bridges |"
        " mean normal force / weight | max normal force / weight |"
        " strong-network share of the normal force (contacts above the mean;"
        " Radjai et al. 1998) | strong contacts / contacts |"
        " bridge-force share | particles in the scene";
}


Foam::wetDEM::archMonitor::archMonitor
(
    const fvMesh& mesh,
    const demContactNetwork& settings,
    const dem::System& sys,
    scalar tmax
)
:
    settings_(settings),
    vtkDir_(mesh.time().path()/"VTK"/"contactNetwork"),
    postDir_(mesh.time().path()/"postProcessing"/"contactNetwork"/"0")
{
    if (Pstream::master())
    {
        mkDir(vtkDir_);
        mkDir(postDir_);
    }
    const bool append = mesh.time().value() > 0;  // a restart keeps the rows
    if (append)
    {
        restart(mesh, sys, tmax);
    }
    if (!Pstream::master())
    {
        return;
    }
    events_os_.reset
    (
        new OFstream
        (
            postDir_/"archEvents.dat", IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, append
        )
    );
    stats_os_.reset
    (
        new OFstream
        (
            postDir_/"networkStatistics.dat", IOstream::ASCII,
            IOstream::currentVersion, IOstream::UNCOMPRESSED, append
        )
    );
    events_os_->precision(10);
    stats_os_->precision(10);
    if (!append)
    {
        *events_os_
            << "# arch events: no particle through the flow disc for "
            << settings_.archFactor << " mean intervals" << nl
            << "# event | time [s] | last crossing [s] | threshold [s] | "
            << statisticsColumns << " | file (VTK/contactNetwork/, - beyond maxEvents)"
            << endl;
        *stats_os_
            << "# the contact network of the region at write times" << nl
            << "# time [s] | " << statisticsColumns
            << " | particles through the flow disc since the start" << endl;
    }
    Info<< "DEM: contact network: arch events when no particle crosses the"
        << " disc at ("
        << settings_.discCentre.x() << ' ' << settings_.discCentre.y() << ' '
        << settings_.discCentre.z() << ")"
        << " (radius " << settings_.discRadius << " m) for "
        << settings_.archFactor << " mean intervals; networks in "
        << vtkDir_ << endl;
}


void Foam::wetDEM::archMonitor::restart
(
    const fvMesh& mesh,
    const dem::System& sys,
    scalar tmax
)
{
    // the output up to the restart time (master), its last rows for the
    // counts if the state is missing. Every row and event file is stamped
    // with the DEM's time, so the cut is the DEM's time at the checkpoint
    // plus half its step (the fluid's time + half the fluid step, tmax, kept
    // an event of the first fluid step after the restart, which the continued
    // run then wrote again)
    std::string lastEvent, lastStats;
    if (Pstream::master())
    {
        tmax = min(tmax, sys.time() + 0.5*sys.dt());
        lastEvent = trimRowsAfter(postDir_/"archEvents.dat", tmax, 1);
        lastStats = trimRowsAfter(postDir_/"networkStatistics.dat", tmax);
        pvdSeries dropped;
        readPVD(vtkDir_.path()/"contactNetwork.pvd", tmax, pvd_, &dropped);
        for (const auto& e : dropped)
        {
            rm(vtkDir_.path()/e.second);
        }
        writePVD(vtkDir_.path()/"contactNetwork.pvd", pvd_);
    }

    const fileName statePath(mesh.time().timePath()/"dem"/"archMonitor");
    std::ifstream in(statePath);
    std::string line;
    while (in && in.peek() == '#')
    {
        std::getline(in, line);
    }
    label recent = 0;
    if
    (
        in >> started_ >> inEvent_ >> events_ >> crossings_ >> lastCrossing_
           >> meanInterval_ >> recent
    )
    {
        for (label k = 0; k < recent && in; ++k)
        {
            double t;
            in >> t;
            recent_.push_back(t);
        }
    }
    if (!in || label(recent_.size()) != recent)
    {
        // a run that did not follow the network when it wrote this time:
        // the counts continue from the files, the mean rate starts afresh
        WarningInFunction
            << "No arch monitor state in " << statePath << ": the events and"
            << " crossings counted so far are read from "
            << postDir_ << ", the mean crossing interval starts afresh" << endl;
        started_ = inEvent_ = false;
        lastCrossing_ = -1;
        meanInterval_ = 0;
        recent_.clear();
        std::istringstream le(lastEvent), ls(lastStats);
        events_ = 0;
        le >> events_;
        crossings_ = 0;
        for (double v; ls >> v;)
        {
            crossings_ = long(v);  // the last column
        }
    }
    if (started_)
    {
        // the heights at the last step before the write, as afterStep left
        // them: the particles' positions now
        const dem::Particles& p = sys.particles();
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const std::size_t id = std::size_t(p.id[i]);
            if (id >= height_.size())
            {
                height_.resize(id + 1 + id/2, -std::numeric_limits<double>::infinity());
            }
            height_[id] = (p.x[i] - settings_.discCentre).dot(settings_.discNormal);
        }
    }
    Info<< "DEM: contact network restarted: " << events_ << " arch events, "
        << crossings_ << " crossings so far" << endl;
}


Foam::scalar Foam::wetDEM::archMonitor::weight(const dem::System& sys) const
{
    const dem::Particles& p = sys.particles();
    double m = 0;
    long n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!sys.leaving(dem::Index(i)))
        {
            m += p.mass[i];
            ++n;
        }
    }
    return n ? m/n*sys.config().gravity.norm() : 0;
}


void Foam::wetDEM::archMonitor::writeStatistics
(
    Ostream& os,
    const dem::System& sys,
    const std::vector<dem::NetworkContact>& net
) const
{
    const scalar w = weight(sys);
    if (!(w > 0))
    {
        os  << " 0 0 0 0 0 0 0 0 0";
        return;
    }
    const dem::NetworkStatistics st = dem::networkStatistics(net, w);
    os  << ' ' << label(st.contacts) << ' ' << label(st.wallContacts) << ' '
        << label(st.bridges) << ' ' << st.meanNormal << ' ' << st.maxNormal
        << ' ' << st.strongShare << ' ' << st.strongFraction << ' '
        << st.bridgeShare << ' ' << label(sys.particleCount());
}


void Foam::wetDEM::archMonitor::afterStep(const dem::System& sys)
{
    const dem::Particles& p = sys.particles();
    const double t = sys.time();
    const dem::Vec3& c = settings_.discCentre;
    const dem::Vec3& n = settings_.discNormal;
    const double r2 = sqr(settings_.discRadius);
    started_ = true;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::size_t id = std::size_t(p.id[i]);
        if (id >= height_.size())
        {
            height_.resize(id + 1 + id/2, -std::numeric_limits<double>::infinity());
        }
        const dem::Vec3 d = p.x[i] - c;
        const double h = d.dot(n);
        const double before = height_[id];
        height_[id] = h;
        // downwards (against n) through the plane, within the disc (not yet
        // seen: -inf, which compares without a floating-point exception,
        // unlike NaN under FOAM_SIGFPE)
        if (before >= 0 && h < 0 && (d - h*n).squaredNorm() <= r2)
        {
            ++crossings_;
            recent_.push_back(t);
            while (!recent_.empty() && recent_.front() < t - settings_.rateWindow)
            {
                recent_.pop_front();
            }
            lastCrossing_ = t;
            meanInterval_ =
                label(recent_.size()) >= settings_.minCrossings
              ? settings_.rateWindow/recent_.size()
              : 0;
            inEvent_ = false;
        }
    }
    if
    (
        inEvent_ || !(meanInterval_ > 0)
     || t - lastCrossing_ <= settings_.archFactor*meanInterval_
    )
    {
        return;
    }
    // a gap longer than archFactor mean intervals: an arch stands above the
    // disc now (once per gap)
    inEvent_ = true;
    ++events_;
    if (!Pstream::master())
    {
        return;
    }
    const std::vector<dem::NetworkContact> net = sys.contactNetwork(&settings_.region);
    word file("-");
    if (events_ <= settings_.maxEvents)
    {
        file = "event_" + Foam::name(events_) + ".vtp";
        dem::writeContactNetworkVTP(vtkDir_/file, net);
        pvd_.append({t, fileName("contactNetwork")/file});
        writePVD(vtkDir_.path()/"contactNetwork.pvd", pvd_);
    }
    *events_os_
        << events_ << ' ' << t << ' ' << lastCrossing_ << ' '
        << settings_.archFactor*meanInterval_;
    writeStatistics(*events_os_, sys, net);
    *events_os_ << ' ' << file << endl;
}


void Foam::wetDEM::archMonitor::write
(
    const dem::System& sys,
    const fileName& stateDir
)
{
    if (!Pstream::master())
    {
        return;
    }
    const std::vector<dem::NetworkContact> net = sys.contactNetwork(&settings_.region);
    *stats_os_ << sys.time();
    writeStatistics(*stats_os_, sys, net);
    *stats_os_ << ' ' << label(crossings_) << endl;
    checkAppended(*stats_os_);
    checkAppended(*events_os_);

    // the state for a restart (read by restart()), atomically
    std::ostringstream o;
    o.precision(17);  // doubles read back exactly
    o   << "# wetDEMFoam arch monitor at t = " << sys.time() << ": started,"
        << " in an event, events, crossings, last crossing [s], mean"
        << " interval [s], then the crossing times [s] within the rate window\n"
        << started_ << ' ' << inEvent_ << ' ' << events_ << ' ' << crossings_
        << ' ' << lastCrossing_ << ' ' << meanInterval_ << ' ' << recent_.size()
        << '\n';
    for (const double t : recent_)
    {
        o   << t << '\n';
    }
    dem::writeFileAtomically(stateDir/"archMonitor", o.str());
}
