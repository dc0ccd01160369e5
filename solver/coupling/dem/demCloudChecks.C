#include "demCloud.H"
#include "demCloudGuarded.H"
#include "caseRecord.H"
#include "OStringStream.H"
#include "Time.H"
#include "OSspecific.H"
#include "boundBox.H"
#include "unitConversion.H"
#include "dem/bridge/liquid.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

// The checks of a case before its first step (and of the accounting during
// the run): each stops with a message naming the file and keyword.


void Foam::wetDEM::demCloud::checkOutletPlane
(
    const polyPatch& pp,
    const vector& n
) const
{
    // an outlet removes the particles that cross its plane (a box from the
    // patch outwards): a curved or folded patch has no such plane, and the
    // box of its bounds would cover the domain
    scalar maxAngle = 0, maxOffset = 0;
    const point c(gAverage(pp.faceCentres()));
    for (const vector& a : pp.faceAreas())
    {
        const scalar cosA = (a & n)/(mag(a) + VSMALL);
        maxAngle = max(maxAngle, radToDeg(std::acos(min(max(cosA, -1.0), 1.0))));
    }
    for (const point& x : pp.localPoints())
    {
        maxOffset = max(maxOffset, mag((x - c) & n));
    }
    const boundBox bb(pp.localPoints(), false);
    if (maxAngle > 1 || maxOffset > 1e-3*mag(bb.span()))
    {
        FatalIOErrorInFunction(dict_)
            << "Outlet patch " << pp.name() << " (keyword outlets in "
            << dict_.objectPath() << ") is not planar: its face normals lie up"
            << " to " << maxAngle << " deg from their mean and its points up to "
            << maxOffset << " m off its plane. An outlet removes the particles"
            << " that cross a plane; name a planar patch (for example the"
            << " outflow face of a hole), or split this one into planar patches"
            << exit(FatalIOError);
    }
    // the box is aligned with the axes: for a tilted plane the box of the
    // patch's bounds reaches into the domain and removes particles that
    // have not crossed it
    if (cmptMax(cmptMag(n)) < std::cos(degToRad(1.0)))
    {
        FatalIOErrorInFunction(dict_)
            << "Outlet patch " << pp.name() << " (keyword outlets in "
            << dict_.objectPath() << ") is planar but tilted: its normal " << n
            << " lies more than 1 deg from the x, y and z axes. An outlet"
            << " removes the particles in a box from the patch outwards, which"
            << " is aligned with the axes; orient the mesh so that the outlet"
            << " is normal to an axis" << exit(FatalIOError);
    }
}


void Foam::wetDEM::demCloud::checkPairs() const
{
    // every particle material meets every particle material and every wall
    const label nMat = setup_.materials.size();
    DynamicList<label> particleMats, allMats;
    for (const demInjection& in : setup_.injections)
    {
        if (!particleMats.found(in.spec.material))
        {
            particleMats.append(in.spec.material);
        }
    }
    allMats = particleMats;
    const dem::WallSet& w = const_cast<dem::System&>(system_).walls();
    for (int k = 0; k < w.size(); ++k)
    {
        if (!allMats.found(w.material(k)))
        {
            allMats.append(w.material(k));
        }
    }
    for (const label a : particleMats)
    {
        for (const label b : allMats)
        {
            if (!setup_.pairGiven[a*nMat + b])
            {
                FatalIOErrorInFunction(dict_)
                    << "The material pair (" << setup_.materials[a].name.c_str()
                    << " " << setup_.materials[b].name.c_str() << ") can meet"
                    << " but is missing in 'pairs' of " << dict_.objectPath()
                    << nl << "Add for example  pair" << a << b
                    << " { materials (" << setup_.materials[a].name.c_str() << " "
                    << setup_.materials[b].name.c_str()
                    << "); friction 0.3; restitution 0.5; }"
                    << exit(FatalIOError);
            }
        }
    }
}


void Foam::wetDEM::demCloud::checkInjectionRegions() const
{
    const boundBox& mb = mesh_.bounds();
    for (const demInjection& in : setup_.injections)
    {
        dem::Vec3 lo, hi;
        in.spec.region.bounds(lo, hi);
        const point plo(lo.x(), lo.y(), lo.z()), phi(hi.x(), hi.y(), hi.z());
        const point centre(0.5*(plo + phi));
        if (!mb.contains(plo) || !mb.contains(phi) || mesh_.findCell(centre) < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "The region of injection " << in.name << " in "
                << dict_.objectPath() << " (bounds " << plo << " " << phi
                << ") lies (partly) outside the mesh (bounds " << mb << ")"
                << exit(FatalIOError);
        }
    }
}


void Foam::wetDEM::demCloud::checkInserted
(
    const demInjection& inj,
    label from
) const
{
    const dem::Particles& P = system_.particles();
    label outside = 0;
    point first(Zero);
    for (label i = from; i < label(P.size()); ++i)
    {
        const point x(P.x[i].x(), P.x[i].y(), P.x[i].z());
        if (mesh_.findCell(x) < 0)
        {
            if (outside++ == 0)
            {
                first = x;
            }
        }
    }
    if (outside)
    {
        FatalIOErrorInFunction(dict_)
            << "Injection " << inj.name << " in " << dict_.objectPath()
            << " placed " << outside << " of " << label(P.size()) - from
            << " particles outside the mesh (the first at " << first << " m):"
            << " its region lies within the mesh's bounds but reaches beyond"
            << " the domain (the mesh's cells are where particles may be)."
            << " Shrink or move the region so that it lies inside the mesh"
            << exit(FatalIOError);
    }
}


void Foam::wetDEM::demCloud::checkMemory() const
{
    // a lower bound of libDEM's memory per particle: a loose dry bed of
    // libDEM/bench/bench_memory.cpp peaks at 531 B per particle, a settled
    // one (bench_hopper) at about 1.4 kB (more contacts); wet laws keep
    // longer histories
    const scalar bytesPerParticle = 500;
    scalar count = 0;
    for (const demInjection& in : setup_.injections)
    {
        count += in.spec.count;
    }
    const scalar need = count*bytesPerParticle;
    // MemAvailable of Linux's /proc/meminfo [kB]; elsewhere no check
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    scalar kB = -1;
    while (meminfo >> key)
    {
        if (key == "MemAvailable:")
        {
            meminfo >> kB;
            break;
        }
        meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
    if (kB > 0 && need > 1024*kB)
    {
        FatalIOErrorInFunction(dict_)
            << "The injections of " << dict_.objectPath() << " insert "
            << label(count) << " particles, which need at least "
            << need/1e9 << " GB (" << bytesPerParticle << " bytes per particle,"
            << " a lower bound: a settled dry bed takes about 1.4 kB), and this"
            << " machine has " << 1024*kB/1e9 << " GB available. Insert fewer"
            << " (or coarser) particles, or run on a larger machine"
            << exit(FatalIOError);
    }
}


void Foam::wetDEM::demCloud::checkPourBatches() const
{
    // a pour places rate x interval particles at a time (libDEM's default
    // interval: 100 DEM steps) and they fall out of the region before the
    // next batch: the batch, not the count, must fit
    for (const demInjection& in : setup_.injections)
    {
        if (in.pack)
        {
            continue;
        }
        const dem::InsertionSpec& sp = in.spec;
        const scalar interval = sp.interval > 0 ? sp.interval : 100*system_.dt();
        const scalar batch = std::ceil(sp.rate*interval);
        const scalar dmean = 0.5*(sp.diameter.smallest() + sp.diameter.largest());
        const scalar fraction = batch*dem::pi/6*pow3(dmean)/sp.region.volume();
        if (fraction > 0.55)
        {
            FatalIOErrorInFunction(dict_)
                << "Injection " << in.name << " in " << dict_.objectPath()
                << " pours " << sp.rate << " particles/s in batches of "
                << label(batch) << " every " << interval << " s (100 DEM"
                << " steps), which fill " << 100*fraction << " % of its"
                << " region's volume; a random insertion reaches at most"
                << " about 55 %. Use a larger region or a lower rate"
                << exit(FatalIOError);
        }
    }
}


void Foam::wetDEM::demCloud::checkStepCount() const
{
    // a time step that the run can never finish with (a tiny particle, a
    // very viscous bridge at a tiny minGap): refuse it with the figures
    const Time& rt = mesh_.time();
    const scalar steps = (rt.endTime().value() - rt.value())/system_.dt();
    const scalar perFluidStep = rt.deltaTValue()/system_.dt();
    if (!(steps < 1e12) || !(perFluidStep < 1e9))
    {
        const dem::TimeStepInfo ts = system_.timeStepInfo();
        FatalIOErrorInFunction(dict_)
            << "The DEM time step " << system_.dt() << " s (" << ts.fraction
            << " of the Rayleigh time " << ts.rayleigh << " s) needs "
            << steps << " steps to endTime " << rt.endTime().value() << " s ("
            << perFluidStep << " per fluid step): the run would never finish."
            << " Check the smallest diameter, E, and with liquid bridges the"
            << " viscosity and minGap (the viscous time m*/c_n bounds the step)"
            << exit(FatalIOError);
    }
}


void Foam::wetDEM::demCloud::checkAccounting() const
{
    const label inserted = this->inserted();
    // particles past an outlet stay in the arrays, flagged leaving, until
    // the next neighbour-list build: count them as discharged only
    const label inside = system_.particleCount();
    const label out = system_.outletLog().size();
    if (inserted != inside + out)
    {
        FatalErrorInFunction
            << "Particle accounting broken at t = " << system_.time()
            << ": inserted " << inserted << " != in the domain " << inside
            << " + left through outlets " << out << nl
            << "A particle left the domain another way (through a wall or a"
            << " patch that is not an outlet)." << exit(FatalError);
    }
}


void Foam::wetDEM::demCloud::checkLiquid() const
{
    if (setup_.config.model.adhesion != "liquidBridge")
    {
        return;
    }
    // every particle got w_v x its volume (mass basis: w x its mass / rho_l,
    // with its own material's density); the liquid that left is counted
    const dem::LiquidBalance b = system_.liquidBalance();
    const dem::WetConfig& w = setup_.config.wet;
    const bool massBasis =
        w.basis == dem::bridge::WaterContentBasis::MassPerSolidMass;
    scalar expected = 0;
    const dem::Particles& P = system_.particles();
    for (label i = 0; i < label(P.size()); ++i)
    {
        if (!system_.leaving(i))    // a leaving particle is in the outlet log
        {
            const scalar V = 4.0/3.0*dem::pi*std::pow(P.radius[i], 3);
            expected += massBasis
                ? w.waterContent*setup_.materials[P.material[i]].density*V/w.liquidDensity
                : w.waterContent*V;
        }
    }
    for (const dem::OutletRecord& r : system_.outletLog())
    {
        expected += massBasis
            ? w.waterContent*r.mass/w.liquidDensity
            : w.waterContent*dem::pi/6*std::pow(r.diameter, 3);
    }
    const scalar err = mag(b.total() - expected)/max(expected, VSMALL);
    if (err > 1e-9)
    {
        FatalErrorInFunction
            << "Liquid balance broken at t = " << system_.time() << ": films "
            << b.film << " + bridges " << b.bridge << " + left " << b.left
            << " = " << b.total() << " m3, expected " << expected
            << " m3 (relative error " << err << ")" << exit(FatalError);
    }
}


void Foam::wetDEM::demCloud::checkRestart() const
{
    const Time& rt = mesh_.time();
    if (rt.value() <= 0)
    {
        return;
    }
    const fileName state(statePath(rt.timeName()));
    if (!isFile(state))
    {
        // the latest time with a DEM state, and the incomplete ones after it
        const instantList times(rt.times());
        word complete;
        std::string incomplete;
        for (const instant& t : times)
        {
            if (t.value() <= 0)
            {
                continue;
            }
            if (isFile(statePath(t.name())))
            {
                complete = t.name();
                incomplete.clear();
            }
            else
            {
                incomplete += (incomplete.empty() ? "" : " ") + t.name();
            }
        }
        FatalErrorInFunction
            << "Cannot restart from time " << rt.timeName() << ": "
            << rt.timeName()/"dem"/"state.bin" << " is missing, so this time"
            << " is incomplete (the run stopped while writing it, a write"
            << " failed, or the time came from reconstructPar, which does not"
            << " carry the DEM state). A restart needs both the fluid fields"
            << " and the DEM state of one time." << nl;
        if (complete.empty())
        {
            FatalError
                << "No time of this case has a DEM state: start from 0"
                << " (startFrom startTime; startTime 0; in system/controlDict)";
        }
        else
        {
            FatalError
                << "The latest complete time is " << complete << ": delete the"
                << " incomplete time folder(s) " << incomplete.c_str()
                << " (startFrom latestTime then takes " << complete << "), or"
                << " set startFrom startTime; startTime " << complete << ";"
                << " in system/controlDict";
        }
        FatalError << exit(FatalError);
    }

    // the checkpoint must have been written by this case (caseRecord.H)
    std::string record;
    guarded(dict_, "restart", [&]{ record = dem::System::checkpointNote(state); });
    if (record.empty())
    {
        WarningInFunction
            << state << " was written by an earlier wetDEMFoam that kept no"
            << " record of its case: the case cannot be checked against it"
            << endl;
        return;
    }
    const DynamicList<caseChange> changes(compareCaseRecord(record, dict_));
    OStringStream refused;
    for (const caseChange& c : changes)
    {
        if (c.applied)
        {
            Info<< "    restart: " << c.keyword.c_str() << " changed from "
                << c.was.c_str() << " to " << c.now.c_str()
                << " since the checkpoint; applied from t = " << rt.timeName()
                << nl;
        }
        else
        {
            refused
                << "    " << c.keyword.c_str() << ": " << c.now.c_str()
                << " in the case, " << c.was.c_str() << " in the checkpoint" << nl;
        }
    }
    if (!refused.str().empty())
    {
        FatalIOErrorInFunction(dict_)
            << "Cannot restart from " << state << ": " << dict_.objectPath()
            << " differs from the case that wrote it in keywords that the"
            << " particles' state depends on:" << nl << refused.str().c_str()
            << "A restart continues the run it restarts; these cannot change"
            << " within a run (the particles carry their material, size,"
            << " liquid and walls). Restore the values, or start afresh from"
            << " time 0. A restart applies changes of pairs, timeStep, skin,"
            << " threads, maxOverlapRatio, output (but tracerLayers), the"
            << " liquid's force parameters and contactNetwork."
            << exit(FatalIOError);
    }
}


void Foam::wetDEM::demCloud::checkParcelsAcross
(
    const word& what,
    const word& name,
    scalar width
) const
{
    // the limit that coarse graining cannot scale away: arches and Beverloo's
    // empty annulus k l d grow with the parcel, so a hole narrower than a few
    // parcels discharges otherwise than the particles would
    const scalar minParcels = 8;
    for (const demInjection& in : setup_.injections)
    {
        if (in.ratio == 1)
        {
            continue;
        }
        const scalar parcel = in.spec.diameter.largest();
        if (width < minParcels*parcel)
        {
            WarningInFunction
                << what << " " << name << " is " << width << " m across, "
                << width/parcel << " parcel diameters of injection " << in.name
                << " (l = " << in.ratio << ", parcels of " << parcel << " m): below "
                << minParcels << " the coarse-grained flow through it deviates from"
                << " the particles' (doc/coarse_graining.md gives the measured"
                << " error against the number of parcels across)" << endl;
        }
    }
}
