#include "demCloud.H"
#include "demCloudGuarded.H"
#include "restartFiles.H"
#include "caseRecord.H"
#include "OStringStream.H"
#include "wallPolyPatch.H"
#include "Time.H"
#include "OSspecific.H"
#include "boundBox.H"
#include "findCellNear.H"
#include "dem/walls/wall_vtp.hpp"
#include "dem/walls/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <unordered_map>

// A demCloud's construction, walls, outlets and gates, its time step and the
// location of its particles in the mesh; the checks are in demCloudChecks.C,
// the output and the restart in demCloudIO.C.

namespace Foam
{
namespace wetDEM
{
    defineTypeNameAndDebug(demCloud, 0);
}
}


namespace
{
    Foam::IOobject demPropertiesIO(const Foam::fvMesh& mesh)
    {
        return Foam::IOobject
        (
            "demProperties",
            mesh.time().constant(),
            mesh,
            Foam::IOobject::MUST_READ,
            Foam::IOobject::NO_WRITE
        );
    }
}


void Foam::wetDEM::demCloud::addMeshWalls()
{
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if
        (
            !isA<wallPolyPatch>(pp) && !setup_.outletPatches.found(pp.name())
         && !polyPatch::constraintType(pp.type()) && pp.size()
        )
        {
            Info<< "    patch " << pp.name() << " (type " << pp.type() << ") is"
                << " neither a wall nor an outlet: a particle that reaches it"
                << " leaves the mesh and stops the run" << nl;
        }
        if (!isA<wallPolyPatch>(pp) || setup_.outletPatches.found(pp.name()))
        {
            continue;
        }
        word material;
        for (const auto& wm : setup_.wallPatchMaterials)
        {
            if (wm.first().match(pp.name()))
            {
                material = wm.second();
            }
        }
        if (material.empty())
        {
            FatalIOErrorInFunction(dict_)
                << "Wall patch " << pp.name() << " of the mesh has no material:"
                << " add it (or a regular expression matching it) to walls/patches"
                << " in " << dict_.objectPath() << exit(FatalIOError);
        }
        // fan triangulation of each (convex) mesh face
        std::vector<dem::Vec3> pts;
        pts.reserve(pp.nPoints());
        for (const point& p : pp.localPoints())
        {
            pts.emplace_back(p.x(), p.y(), p.z());
        }
        std::vector<std::int32_t> tris;
        for (const face& f : pp.localFaces())
        {
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                tris.insert(tris.end(), {f[0], f[k], f[k + 1]});
            }
        }
        if (tris.empty())
        {
            continue;
        }
        guarded(dict_, ("walls/patches: mesh patch " + pp.name()).c_str(), [&]
        {
            system_.walls().addTriangleMesh
            (
                pts, tris, system_.materials().find(material), pp.name()
            );
        });
        Info<< "    wall patch " << pp.name() << ": " << tris.size()/3
            << " triangles, material " << material << nl;
    }
}


void Foam::wetDEM::demCloud::addAnalyticWalls()
{
    dem::WallSet& w = system_.walls();
    for (const demAnalyticWall& a : setup_.analyticWalls)
    {
        const int m = system_.materials().find(a.material);
        guarded(dict_, ("walls/analytic/" + a.name).c_str(), [&]
        {
            if (a.type == "plane") w.addPlane(a.point, a.axis, m, a.name);
            else if (a.type == "disc") w.addDisc(a.point, a.axis, a.rInner, a.radius, m, a.name);
            else if (a.type == "cylinder")
            {
                w.addCylinder(a.point, a.axis, a.r0, a.length, a.inner, m, a.name);
            }
            else w.addConeFrustum(a.point, a.axis, a.r0, a.r1, a.length, a.inner, m, a.name);
        });
        Info<< "    analytic wall " << a.name << ": " << a.type << ", material "
            << a.material << nl;
    }
}


void Foam::wetDEM::demCloud::addStlWalls()
{
    for (const demStlWall& sw : setup_.stlWalls)
    {
        fileName path(sw.file);
        path.expand();
        if (!path.isAbsolute())
        {
            path = mesh_.time().path()/path;
        }
        const word where("walls/stl/" + sw.name + "/file");
        if (!isFile(path))
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword " << where << " in " << dict_.objectPath()
                << ": the STL file " << sw.file << " (" << path << ") does not"
                << " exist. Give a path relative to the case directory, e.g."
                << " \"constant/triSurface/" << sw.name << ".stl\""
                << exit(FatalIOError);
        }
        int w = -1;
        try
        {
            w = system_.walls().addSTL
            (
                path, system_.materials().find(sw.material), sw.scale, sw.name
            );
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword " << where << " in " << dict_.objectPath()
                << ": the file is not a valid STL (ASCII or binary): " << e.what()
                << exit(FatalIOError);
        }
        const dem::MeshWall* mw = system_.walls().mesh(w);
        // an STL in other units (millimetres) lies wholly outside the mesh
        // and would silently hold nothing
        boundBox sb;
        for (const dem::Vec3& v : mw->vertices())
        {
            sb.add(point(v.x(), v.y(), v.z()));
        }
        boundBox mb(mesh_.bounds());
        mb.inflate(1e-6);
        if (!sb.overlaps(mb))
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword " << where << " in " << dict_.objectPath()
                << ": the STL " << path << " lies wholly outside the mesh"
                << " (its bounds " << sb << " m with scale " << sw.scale
                << ", the mesh's " << mesh_.bounds() << " m), so it would"
                << " touch no particle. Is it written in millimetres? Then set"
                << " scale 0.001" << exit(FatalIOError);
        }
        Info<< "    stl wall " << sw.name << ": " << path << ", "
            << label(mw->triangleCount()) << " triangles ("
            << label(mw->weldedVertices()) << " vertices welded, "
            << label(mw->droppedTriangles()) << " degenerate dropped), material "
            << sw.material << nl;
    }
}


void Foam::wetDEM::demCloud::addOutlets()
{
    scalar dmax = 0;
    for (const demInjection& in : setup_.injections)
    {
        dmax = max(dmax, in.spec.diameter.largest());
    }
    for (const word& name : setup_.outletPatches)
    {
        const label patchi = mesh_.boundaryMesh().findPatchID(name);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Outlet patch " << name << " (keyword outlets in "
                << dict_.objectPath() << ") does not exist. Patches are "
                << mesh_.boundaryMesh().names() << exit(FatalIOError);
        }
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        vector n(sum(pp.faceAreas()));
        n /= mag(n) + VSMALL;
        checkOutletPlane(pp, n);
        {
            // the outlet's narrowest extent across its normal
            const vector span(boundBox(pp.localPoints(), false).span());
            scalar width = GREAT;
            for (direction d = 0; d < 3; ++d)
            {
                if (mag(n[d]) < 0.5) width = min(width, span[d]);
            }
            checkParcelsAcross("Outlet", name, width);
        }
        // the removal region: a box from the patch outwards, 20 diameters
        // deep, so that a particle whose centre crosses the patch leaves
        boundBox bb(pp.localPoints(), false);
        const scalar depth = 20*max(dmax, SMALL);
        boundBox out(bb);
        out.add(bb.min() + depth*n);
        out.add(bb.max() + depth*n);
        out.inflate(0);
        const vector lateral(vector::one*dmax);
        const point lo(out.min() - lateral + 0.5*dmax*n - cmptMultiply(cmptMag(n), lateral));
        const point hi(out.max() + lateral + 0.5*dmax*n + cmptMultiply(cmptMag(n), lateral));
        // shift the face of the box that lies on the patch just outside it
        point blo(lo), bhi(hi);
        for (direction d = 0; d < 3; ++d)
        {
            if (n[d] > 0.5) { blo[d] = bb.min()[d]; }
            if (n[d] < -0.5) { bhi[d] = bb.max()[d]; }
        }
        system_.addOutlet
        (
            dem::Region::box(dem::Vec3(blo.x(), blo.y(), blo.z()), dem::Vec3(bhi.x(), bhi.y(), bhi.z())),
            name
        );
        Info<< "    outlet " << name << ": removal box " << blo << " " << bhi << nl;
    }
}


void Foam::wetDEM::demCloud::addGates()
{
    const scalar endTime = mesh_.time().endTime().value();
    for (const demGate& g : setup_.gates)
    {
        if (g.openAt > endTime)
        {
            FatalIOErrorInFunction(dict_)
                << "Gate " << g.name << " in " << dict_.objectPath()
                << " opens at openAt = " << g.openAt << " s, after endTime = "
                << endTime << " s (system/controlDict): it would never open"
                << exit(FatalIOError);
        }
        const int w = system_.walls().addDisc
        (
            g.centre, g.normal, 0, g.radius,
            system_.materials().find(g.material), g.name
        );
        // opened by evolve() at the first DEM step at or after openAt, so
        // that a restart opens it at the same step
        const bool open = mesh_.time().value() >= g.openAt;
        system_.setWallActive(w, !open);
        gates_.append({w, g.openAt, open});
        checkParcelsAcross("Gate", g.name, 2*g.radius);
    }
}


Foam::label Foam::wetDEM::demCloud::inserted() const
{
    // global ids are handed out 0, 1, 2, ... in insertion order
    dem::GlobalId last = -1;
    for (const dem::GlobalId id : system_.particles().id)
    {
        last = std::max(last, id);
    }
    for (const dem::OutletRecord& r : system_.outletLog())
    {
        last = std::max(last, r.id);
    }
    return label(last + 1);
}


Foam::scalar Foam::wetDEM::demCloud::dischargedMass(scalar t) const
{
    scalar m = 0;
    for (const dem::OutletRecord& r : system_.outletLog())
    {
        if (r.time <= t)
        {
            m += r.mass;
        }
    }
    return m;
}


bool Foam::wetDEM::demCloud::stalled() const
{
    if (setup_.stallWindow <= 0 || system_.particleCount() == 0)
    {
        return false;
    }
    scalar opened = -1;
    for (const gateState& g : gates_)
    {
        if (!g.open) return false;
        opened = max(opened, g.openAt);
    }
    const scalar t = system_.time();
    scalar last = max(opened, 0);
    for (const dem::OutletRecord& r : system_.outletLog())
    {
        last = max(last, scalar(r.time));
    }
    if (t - last < setup_.stallWindow)
    {
        return false;
    }
    if (stallReported_)
    {
        return true;
    }
    stallReported_ = true;
    Info<< "DEM: discharge stalled: no particle has left through the outlets"
        << " since t = " << last << " s (" << t - last << " s, stallWindow "
        << setup_.stallWindow << " s) while " << label(system_.particleCount())
        << " particles remain";
    if (setup_.config.model.adhesion == "liquidBridge")
    {
        const dem::WetDiagnostics w = system_.wetDiagnostics();
        Info<< "; largest agglomerate " << label(w.largestCluster)
            << " particles joined by bridges, " << label(w.bridges) << " bridges";
    }
    Info<< nl << endl;
    return true;
}


Foam::scalar Foam::wetDEM::demCloud::massFlowRate() const
{
    const scalar t = system_.time();
    const scalar w = min(setup_.massFlowWindow, t);
    if (w <= 0)
    {
        return 0;
    }
    return (dischargedMass(t) - dischargedMass(t - w))/w;
}


Foam::wetDEM::demCloud::demCloud(const fvMesh& mesh, const vector& g)
:
    mesh_(mesh),
    dict_(demPropertiesIO(mesh)),
    setup_(readDemProperties(dict_, g)),
    system_(setup_.config),
    record_(caseRecord(dict_))
{
    reportDemSetup(setup_, Info);
    checkRestart();

    guarded(dict_, "materials", [&]
    {
        for (int i = 0; i < setup_.materials.size(); ++i)
        {
            system_.materials().add(setup_.materials[i]);
            for (int j = 0; j <= i; ++j)
            {
                system_.materials().setPair(i, j, setup_.materials.pair(i, j));
            }
        }
    });

    addMeshWalls();
    addAnalyticWalls();
    addStlWalls();
    addGates();
    addOutlets();
    checkPairs();
    checkInjectionRegions();
    checkMemory();
    guarded(dict_, "injections", [&]
    {
        for (const demInjection& in : setup_.injections)
        {
            const label before = system_.size();
            system_.addInserter(in.spec);
            const label placed = system_.size() - before;
            checkInserted(in, before);
            const bool packNow =
                in.pack && in.spec.start <= mesh_.time().value()
             && mesh_.time().value() == 0;
            if (packNow && placed < in.spec.count)
            {
                FatalIOErrorInFunction(dict_)
                    << "Injection " << in.name << " in " << dict_.objectPath()
                    << " placed only " << placed << " of " << in.spec.count
                    << " particles without overlap in its region: the region"
                    << " is too small or too full (each sphere must lie"
                    << " entirely inside it)" << exit(FatalIOError);
            }
        }
    });
    guarded(dict_, "keywords contactModel and timeStep", [&]{ system_.setup(); });
    checkPourBatches();
    checkStepCount();
    restartIfPossible();
    // the cells of the initial (or restored) particles, for the coupling's
    // first update
    locate();
    if (setup_.network.enabled)
    {
        arches_.reset(new archMonitor(mesh, setup_.network, system_, restartTime()));
    }

    const dem::TimeStepInfo ts = system_.timeStepInfo();
    Info<< "DEM time scales: dt " << ts.dt << " s = " << ts.fraction
        << " of the Rayleigh time " << ts.rayleigh << " s; Hertz contact time "
        << ts.hertz << " s; fluid step " << mesh.time().deltaTValue() << " s = "
        << mesh.time().deltaTValue()/ts.dt << " DEM steps; contact law "
        << system_.lawName().c_str() << nl << endl;

    if (Pstream::master())
    {
        mkDir(mesh.time().path()/"VTK"/"particles");
        mkDir(mesh.time().path()/"postProcessing"/"dem"/"0");
        guarded(dict_, "walls (VTK/walls.vtp)", [&]
        {
            dem::writeWallsVTP(system_.walls(), mesh.time().path()/"VTK"/"walls.vtp");
        });
        const fileName statsPath
        (
            mesh.time().path()/"postProcessing"/"dem"/"0"/"demStatistics.dat"
        );
        if (mesh.time().value() > 0)
        {
            // a restart: keep the rows up to the restart time only
            trimRowsAfter(statsPath, restartTime());
        }
        stats_.reset
        (
            new OFstream
            (
                statsPath,
                IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED,
                mesh.time().value() > 0  // append on restart
            )
        );
        stats_->precision(12);
        if (mesh.time().value() == 0)
        {
            *stats_
                << "# time [s] | particles | inserted | discharged mass [kg] |"
                << " mass flow rate [kg/s] (window " << setup_.massFlowWindow
                << " s) | kinetic energy [J] | contacts | wall contacts |"
                << " max overlap ratio | coordination | bridges | wall bridges |"
                << " film liquid [m3] | bridge liquid [m3] | liquid left [m3] |"
                << " largest agglomerate | agglomerates | bridge force / weight:"
                << " median | 90 % | max" << nl;
        }
    }
}


void Foam::wetDEM::demCloud::tagTracerLayers()
{
    const label n = setup_.tracerLayers;
    dem::Particles& p = system_.particles();
    if (n <= 0 || p.size() == 0)
    {
        return;
    }
    // layer k at
    // zmin + k (zmax - zmin)/(n + 1), one mean diameter thick
    // bed bottom and top: the 1st and 99th percentiles of the centres'
    // heights (single particles in the hole or on top do not count)
    std::vector<scalar> z(p.size());
    scalar dMean = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        z[i] = p.x[i].z();
        dMean += 2*p.radius[i];
    }
    dMean /= p.size();
    std::sort(z.begin(), z.end());
    const scalar zmin = z[std::size_t(0.01*(z.size() - 1))];
    const scalar zmax = z[std::size_t(0.99*(z.size() - 1))];
    labelList count(n, 0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (label k = 1; k <= n; ++k)
        {
            const scalar zk = zmin + k*(zmax - zmin)/(n + 1);
            if (mag(p.x[i].z() - zk) < 0.5*dMean)
            {
                p.tag[i] = k;
                ++count[k - 1];
            }
        }
    }
    Info<< "DEM: tracer layers (tags 1.." << n << ", " << dMean
        << " m thick, bed from z = " << zmin << " to " << zmax << " m): "
        << count << " particles" << endl;
}


std::function<std::string()> Foam::wetDEM::demCloud::stopReport() const
{
    return [this]() -> std::string
    {
        // the state that failed, for inspection only (not a restart point)
        const fileName bad
        (
            mesh_.time().path()/"VTK"/"particles"/"guardStop.vtp"
        );
        try { system_.writeVTP(bad); } catch (...) {}
        std::ostringstream m;
        m.precision(10);
        m << "The failing state (t = " << system_.time() << " s) is in " << bad
          << "; the last good state is ";
        if (lastWrite_ >= 0)
        {
            m << "time " << lastWrite_ << " (" << lastWriteDir_.c_str()
              << "/dem/state.bin and the fluid fields there, the last write)";
        }
        else
        {
            m << "the initial one (nothing written yet: rerun from the start"
              << " with a smaller writeInterval to keep one)";
        }
        return m.str();
    };
}


void Foam::wetDEM::demCloud::evolve()
{
    const scalar t = mesh_.time().value();
    const scalar dt = system_.dt();
    long n = std::lround((t - system_.time())/dt);
    subSteps_ = n;
    for (gateState& g : gates_)
    {
        if (g.open || g.openAt > system_.time() + n*dt)
        {
            continue;
        }
        const long k = std::min
        (
            n, std::max(0L, long(std::ceil((g.openAt - system_.time())/dt - 1e-9)))
        );
        guarded(dict_, "time step", [&]{ system_.step(k); }, false, stopReport());
        n -= k;
        system_.setWallActive(g.wall, false);
        if (std::none_of(gates_.begin(), gates_.end(), [](const gateState& o){ return o.open; }))
        {
            tagTracerLayers();
        }
        g.open = true;
        Info<< "DEM: gate " << system_.walls().name(g.wall).c_str()
            << " opened at t = " << system_.time() << endl;
    }
    const bool opened = std::all_of
    (
        gates_.begin(), gates_.end(), [](const gateState& o){ return o.open; }
    );
    if (n > 0 && arches_ && opened)
    {
        // step by step: the flow through the hole is followed at every step
        // (the same steps as step(n))
        guarded(dict_, "time step", [&]
        {
            for (long k = 0; k < n; ++k)
            {
                system_.step(1);
                arches_->afterStep(system_);
            }
        }, false, stopReport());
    }
    else if (n > 0)
    {
        guarded(dict_, "time step", [&]{ system_.step(n); }, false, stopReport());
    }
    checkAccounting();
    Info<< "DEM: t = " << system_.time() << ", " << n << " steps, "
        << system_.particleCount() << " particles, discharged "
        << system_.outletLog().size() << endl;
}


std::pair<Foam::label, Foam::scalar> Foam::wetDEM::demCloud::nearestPatch
(
    const point& x
) const
{
    label best = -1;
    scalar d = GREAT;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        for (const point& c : pp.faceCentres())
        {
            if (mag(c - x) < d)
            {
                d = mag(c - x);
                best = pp.index();
            }
        }
    }
    return {best, d};
}


void Foam::wetDEM::demCloud::locate()
{
    const dem::Particles& P = system_.particles();
    const label N = P.size();
    // guesses: the cells of the last locate(), index by index while the
    // arrays keep their order (between sorts and removals), else by id
    const bool sameOrder = locatedIds_ == P.id;
    std::unordered_map<dem::GlobalId, label> byId;
    if (!sameOrder)
    {
        byId.reserve(locatedIds_.size());
        for (std::size_t k = 0; k < locatedIds_.size(); ++k)
        {
            byId.emplace(locatedIds_[k], cells_[k]);
        }
    }
    std::vector<label> cells(N, -1);
    DynamicList<label> lost;
    for (label i = 0; i < N; ++i)
    {
        if (system_.leaving(i))
        {
            continue;   // past an outlet: counted as discharged
        }
        label guess = -1;
        if (sameOrder)
        {
            guess = cells_[i];
        }
        else
        {
            const auto it = byId.find(P.id[i]);
            guess = it == byId.end() ? -1 : it->second;
        }
        const point x(P.x[i].x(), P.x[i].y(), P.x[i].z());
        cells[i] = findCellNear(mesh_, x, guess);
        if (cells[i] < 0)
        {
            lost.append(i);
        }
    }
    cells_.swap(cells);
    locatedIds_ = P.id;
    if (lost.empty())
    {
        return;
    }
    OStringStream which;
    which.precision(6);
    for (label k = 0; k < min(lost.size(), label(5)); ++k)
    {
        const label i = lost[k];
        const point x(P.x[i].x(), P.x[i].y(), P.x[i].z());
        const std::pair<label, scalar> np = nearestPatch(x);
        const polyPatch& pp = mesh_.boundaryMesh()[np.first];
        which
            << "    particle id " << label(P.id[i]) << " at " << x << " m, velocity ("
            << P.v[i].x() << " " << P.v[i].y() << " " << P.v[i].z() << ") m/s;"
            << " the nearest boundary patch is " << pp.name() << " (type "
            << pp.type() << ", " << np.second << " m away)" << nl;
    }
    FatalErrorInFunction
        << lost.size() << " of " << label(system_.particleCount())
        << " particles have left the mesh other than through an outlet, at"
        << " t = " << system_.time() << " s:" << nl << which.str().c_str()
        << "A particle leaves this way through a boundary patch that is"
        << " neither a DEM wall (type wall in constant/polyMesh/boundary and"
        << " a material in walls/patches of " << dict_.objectPath() << ") nor"
        << " an outlet (outlets), or through a wall that it crossed within one"
        << " step (a time step too large for its speed)." << nl
        << stopReport()().c_str() << exit(FatalError);
}

