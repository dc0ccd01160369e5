#include "demCloud.H"
#include "demCloudGuarded.H"
#include "restartFiles.H"
#include "OStringStream.H"
#include "Time.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "dem/atomic_file.hpp"
#include "dem/errors.hpp"

#include <cmath>
#include <sstream>
#include <string>

// The DEM's output at write times, and the restart from a written time.


Foam::scalar Foam::wetDEM::demCloud::restartTime() const
{
    return mesh_.time().value() + 0.5*mesh_.time().deltaTValue();
}


Foam::fileName Foam::wetDEM::demCloud::statePath(const word& timeName) const
{
    return mesh_.time().path()/timeName/"dem"/"state.bin";
}


void Foam::wetDEM::demCloud::restartIfPossible()
{
    if (mesh_.time().value() <= 0)
    {
        return;
    }
    // checkRestart() has made sure the state exists and fits the case
    const fileName state(statePath(mesh_.time().timeName()));
    Info<< "    restarting the DEM from " << state << nl;
    guarded(dict_, "restart", [&]{ system_.readCheckpoint(state); });
    lastWrite_ = mesh_.time().value();
    lastWriteDir_ = mesh_.time().timePath();
    checkAccounting();
    // the particle series up to the restart time
    readPVD(mesh_.time().path()/"VTK"/"particles.pvd", restartTime(), pvd_);
    Info<< "    restarted: t = " << system_.time() << ", " << system_.particleCount()
        << " particles in the domain, " << system_.outletLog().size()
        << " left through outlets, " << inserted() << " inserted" << nl;
}


void Foam::wetDEM::demCloud::writeDischarged() const
{
    // every particle that left through an outlet, rewritten whole at each
    // write time (so a restart needs no trimming), atomically
    std::ostringstream os;
    os.precision(12);
    os  << "# time [s] | id | diameter [m] | mass [kg] | liquid [m3] | outlet\n";
    for (const dem::OutletRecord& r : system_.outletLog())
    {
        os  << r.time << ' ' << r.id << ' ' << r.diameter << ' ' << r.mass
            << ' ' << r.liquid << ' ' << r.outlet << '\n';
    }
    dem::writeFileAtomically
    (
        mesh_.time().globalPath()/"postProcessing"/"dem"/"0"/"discharged.dat",
        os.str()
    );
}


void Foam::wetDEM::demCloud::writeLagrangian() const
{
    // the particles as an OpenFOAM cloud, <time>/lagrangian/particles/, so
    // that paraFoam (ParaView's OpenFOAM reader) shows them with the fluid
    // and foamToVTK converts them: OpenFOAM's own Cloud writes the positions
    // (barycentric coordinates in the tet of the cell, and the x y z form)
    const dem::Particles& P = system_.particles();
    passiveParticleCloud cloud(mesh_, "particles", IDLList<passiveParticle>());
    DynamicList<label> in;
    for (label i = 0; i < label(P.size()); ++i)
    {
        if (cells_[i] >= 0)   // not leaving through an outlet
        {
            in.append(i);
            cloud.addParticle
            (
                new passiveParticle
                (
                    mesh_, point(P.x[i].x(), P.x[i].y(), P.x[i].z()), cells_[i]
                )
            );
        }
    }
    cloud.write();
    if (in.empty())
    {
        return;
    }
    const std::vector<std::int32_t> coordination = system_.coordinationNumbers();
    auto vec = [](const dem::Vec3& v) { return vector(v.x(), v.y(), v.z()); };
    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), in.size());
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), in.size());
    IOField<vector> omega(cloud.fieldIOobject("omega", IOobject::NO_READ), in.size());
    IOField<vector> force(cloud.fieldIOobject("force", IOobject::NO_READ), in.size());
    IOField<label> coord(cloud.fieldIOobject("coordination", IOobject::NO_READ), in.size());
    IOField<label> id(cloud.fieldIOobject("id", IOobject::NO_READ), in.size());
    IOField<label> tag(cloud.fieldIOobject("tag", IOobject::NO_READ), in.size());
    IOField<scalar> liquid(cloud.fieldIOobject("liquid", IOobject::NO_READ), in.size());
    forAll(in, k)
    {
        const label i = in[k];
        d[k] = 2*P.radius[i];
        U[k] = vec(P.v[i]);
        omega[k] = vec(P.omega[i]);
        force[k] = vec(P.f[i]);
        coord[k] = coordination[i];
        id[k] = label(P.id[i]);
        tag[k] = P.tag[i];
        liquid[k] = P.liquid[i];
    }
    const bool ok =
        d.write() && U.write() && omega.write() && force.write() && coord.write()
     && id.write() && tag.write() && liquid.write();
    if (!ok)
    {
        throw dem::WriteError
        (
            "writing the particle fields of " + mesh_.time().timePath()
          + "/lagrangian/particles failed"
        );
    }
}


Foam::label Foam::wetDEM::demCloud::writeIndex()
{
    // the index of this write time, counted in write intervals (not in
    // fluid steps: with a fluid step that does not divide the write
    // interval, a count in steps skipped nearly every frame), so that a
    // restart continues the count
    const Time& rt = mesh_.time();
    const word control(rt.controlDict().get<word>("writeControl"));
    const scalar interval = rt.controlDict().get<scalar>("writeInterval");
    if (control == "timeStep")
    {
        return std::lround(rt.timeIndex()/interval);
    }
    if (control == "runTime" || control == "adjustableRunTime" || control == "adjustable")
    {
        return std::lround(rt.value()/interval);
    }
    // clockTime, cpuTime: the write times of this run
    return writesThisRun_++;
}


void Foam::wetDEM::demCloud::writeStatisticsRow(const dem::Diagnostics& d)
{
    *stats_
        << system_.time() << ' ' << label(system_.particleCount()) << ' '
        << inserted() << ' ' << dischargedMass(system_.time()) << ' '
        << massFlowRate() << ' '
        << d.kineticTranslational + d.kineticRotational << ' '
        << label(d.contacts) << ' ' << label(d.wallContacts) << ' '
        << d.maxOverlapRatio << ' ' << d.coordination;
    if (setup_.config.model.adhesion == "liquidBridge")
    {
        const dem::WetDiagnostics w = system_.wetDiagnostics();
        *stats_
            << ' ' << label(w.bridges) << ' ' << label(w.wallBridges) << ' '
            << w.liquid.film << ' ' << w.liquid.bridge << ' ' << w.liquid.left
            << ' ' << label(w.largestCluster) << ' ' << label(w.clusters)
            << ' ' << w.medianBridgeToWeight << ' ' << w.p90BridgeToWeight
            << ' ' << w.maxBridgeToWeight;
    }
    else
    {
        *stats_ << " 0 0 0 0 0 0 0 0 0 0";
    }
    *stats_ << endl;
    checkAppended(*stats_);
}


void Foam::wetDEM::demCloud::write()
{
    const Time& rt = mesh_.time();
    if (!rt.writeTime())
    {
        return;
    }
    const dem::Diagnostics d = system_.diagnostics();
    checkLiquid();
    if (!Pstream::master())
    {
        return;
    }
    const label k = writeIndex();
    try
    {
        if (setup_.particleWriteEvery == 1 || k % setup_.particleWriteEvery == 0)
        {
            const fileName name("particles_" + rt.timeName() + ".vtp");
            system_.writeVTP(rt.path()/"VTK"/"particles"/name);
            pvd_.append({system_.time(), "particles/" + name});
            writePVD(rt.path()/"VTK"/"particles.pvd", pvd_);
            if (setup_.lagrangian)
            {
                writeLagrangian();
            }
        }
        writeDischarged();
        mkDir(rt.timePath()/"dem");
        if (arches_)
        {
            arches_->write(system_, rt.timePath()/"dem");
        }
        writeStatisticsRow(d);
        // the DEM state last: a time is complete (restartable) once its
        // state.bin exists, and only then
        system_.writeCheckpoint(statePath(rt.timeName()), record_);
    }
    catch (const std::exception& e)
    {
        OStringStream last;
        if (lastWrite_ >= 0)
        {
            last<< "The last complete time is " << lastWrite_ << " ("
                << lastWriteDir_ << "): free space (or raise the file-size"
                << " limit) and restart from it; time " << rt.timeName()
                << " has no DEM state and a restart refuses it.";
        }
        else
        {
            last<< "No time is complete yet: free space (or raise the"
                << " file-size limit) and run again from the start.";
        }
        FatalErrorInFunction
            << "Writing the DEM output of time " << rt.timeName() << " failed: "
            << e.what() << nl << last.str().c_str() << exit(FatalError);
    }
    lastWrite_ = rt.value();
    lastWriteDir_ = rt.timePath();
}
