// WallSet: analytic primitives (plane, cylinder, cone frustum, disc) and
// triangle meshes behind one query(). See dem/walls/wall_set.hpp for the
// conventions (sidedness, feature keys, motion).
#include "dem/walls/wall_set.hpp"

#include "dem/walls/mesh_wall.hpp"
#include "dem/walls/triangle_mesh.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <stdexcept>

namespace dem {

namespace {

constexpr std::uint64_t kFace0 = makeWallFeature(WallFeatureKind::Face, 0);
constexpr std::uint64_t kEdge0 = makeWallFeature(WallFeatureKind::Edge, 0);
constexpr std::uint64_t kEdge1 = makeWallFeature(WallFeatureKind::Edge, 1);

Vec3 unitOrThrow(const Vec3& v, const std::string& what) {
    const double n = v.norm();
    if (!(n > 0.0) || !std::isfinite(n)) {
        throw std::invalid_argument("WallSet: " + what + " must be a non-zero finite vector");
    }
    return v / n;
}

// A unit vector perpendicular to unit `a` (deterministic).
Vec3 anyPerpendicular(const Vec3& a) {
    const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
    return (t - t.dot(a) * a).normalized();
}

}  // namespace

const char* wallTypeName(WallType type) {
    switch (type) {
        case WallType::Plane: return "plane";
        case WallType::Cylinder: return "cylinder";
        case WallType::ConeFrustum: return "coneFrustum";
        case WallType::Disc: return "disc";
        case WallType::TriangleMesh: return "triangleMesh";
    }
    return "unknown";
}

// One wall. Primitives keep their parameters here; meshes point into `meshes`.
// All geometry is in the body frame; `displacement` maps it to the world.
struct Wall {
    WallType type = WallType::Plane;
    std::string name;
    int material = 0;
    bool active = true;
    Vec3 velocity = Vec3::Zero();
    Vec3 displacement = Vec3::Zero();

    // Plane: origin, axis = normal. Cylinder/cone: origin = base, axis, r0, r1, length, inner.
    // Disc: origin = centre, axis = normal, r0 = inner radius, r1 = outer radius.
    Vec3 origin = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();
    double r0 = 0.0, r1 = 0.0, length = 0.0;
    bool inner = true;
    int mesh = -1;  // index into Impl::meshes
};

struct WallSet::Impl {
    std::vector<Wall> walls;
    std::vector<std::unique_ptr<MeshWall>> meshes;
    struct Event {
        int wall;
        double time;
        bool active;
    };
    std::vector<Event> events;  // pending scheduleActive() calls
    double time = 0.0;

    Wall& at(int wall) {
        if (wall < 0 || wall >= int(walls.size())) {
            throw std::out_of_range("WallSet: no wall " + std::to_string(wall) + " (set has " +
                                    std::to_string(walls.size()) + ")");
        }
        return walls[std::size_t(wall)];
    }
    const Wall& at(int wall) const { return const_cast<Impl*>(this)->at(wall); }
};

WallSet::WallSet() : impl_(std::make_unique<Impl>()) {}
WallSet::~WallSet() = default;
WallSet::WallSet(WallSet&&) noexcept = default;
WallSet& WallSet::operator=(WallSet&&) noexcept = default;

int WallSet::addPlane(const Vec3& point, const Vec3& normal, int material, const std::string& name) {
    Wall w;
    w.type = WallType::Plane;
    w.name = name;
    w.material = material;
    w.origin = point;
    w.axis = unitOrThrow(normal, "plane '" + name + "' normal");
    impl_->walls.push_back(std::move(w));
    return size() - 1;
}

int WallSet::addCylinder(const Vec3& base, const Vec3& axis, double radius, double length, bool inner,
                         int material, const std::string& name) {
    if (!(radius > 0.0) || !(length > 0.0)) {
        throw std::invalid_argument("WallSet: cylinder '" + name + "' needs radius > 0 and length > 0");
    }
    const int id = addConeFrustum(base, axis, radius, radius, length, inner, material, name);
    impl_->walls.back().type = WallType::Cylinder;
    return id;
}

int WallSet::addConeFrustum(const Vec3& base, const Vec3& axis, double r0, double r1, double length,
                            bool inner, int material, const std::string& name) {
    if (!(r0 >= 0.0) || !(r1 >= 0.0) || !(r0 + r1 > 0.0) || !(length > 0.0)) {
        throw std::invalid_argument("WallSet: cone '" + name +
                                    "' needs r0 >= 0, r1 >= 0, r0 + r1 > 0 and length > 0");
    }
    Wall w;
    w.type = WallType::ConeFrustum;
    w.name = name;
    w.material = material;
    w.origin = base;
    w.axis = unitOrThrow(axis, "cone '" + name + "' axis");
    w.r0 = r0;
    w.r1 = r1;
    w.length = length;
    w.inner = inner;
    impl_->walls.push_back(std::move(w));
    return size() - 1;
}

int WallSet::addDisc(const Vec3& centre, const Vec3& normal, double rInner, double rOuter, int material,
                     const std::string& name) {
    if (!(rInner >= 0.0) || !(rOuter > rInner)) {
        throw std::invalid_argument("WallSet: disc '" + name + "' needs 0 <= rInner < rOuter");
    }
    Wall w;
    w.type = WallType::Disc;
    w.name = name;
    w.material = material;
    w.origin = centre;
    w.axis = unitOrThrow(normal, "disc '" + name + "' normal");
    w.r0 = rInner;
    w.r1 = rOuter;
    impl_->walls.push_back(std::move(w));
    return size() - 1;
}

int WallSet::addTriangleMesh(const std::vector<Vec3>& vertices, const std::vector<std::int32_t>& triangles,
                             int material, const std::string& name) {
    TriangleMesh m;
    m.vertices = vertices;
    m.triangles = triangles;
    return addTriangleMesh(m, material, name, -1.0);
}

int WallSet::addTriangleMesh(const TriangleMesh& mesh, int material, const std::string& name,
                             double weldTolerance) {
    auto mw = std::make_unique<MeshWall>(mesh, weldTolerance, name);
    Wall w;
    w.type = WallType::TriangleMesh;
    w.name = name;
    w.material = material;
    w.mesh = int(impl_->meshes.size());
    impl_->meshes.push_back(std::move(mw));
    impl_->walls.push_back(std::move(w));
    return size() - 1;
}

int WallSet::addSTL(const std::string& path, int material, double scale, const std::string& name) {
    std::string n = name;
    if (n.empty()) {
        const auto slash = path.find_last_of('/');
        n = slash == std::string::npos ? path : path.substr(slash + 1);
    }
    return addTriangleMesh(readSTL(path, scale), material, n, -1.0);
}

void WallSet::setActive(int wall, bool active) { impl_->at(wall).active = active; }
bool WallSet::active(int wall) const { return impl_->at(wall).active; }

void WallSet::scheduleActive(int wall, double time, bool active) {
    impl_->at(wall);  // range check now, not when the event fires
    impl_->events.push_back({wall, time, active});
    // Keep events in time order (stable for equal times: the later call wins).
    std::stable_sort(impl_->events.begin(), impl_->events.end(),
                     [](const Impl::Event& a, const Impl::Event& b) { return a.time < b.time; });
}

void WallSet::setVelocity(int wall, const Vec3& velocity) { impl_->at(wall).velocity = velocity; }

void WallSet::advance(double dt) {
    for (Wall& w : impl_->walls) w.displacement += w.velocity * dt;
    impl_->time += dt;
    auto& ev = impl_->events;
    std::size_t k = 0;
    // Tolerance of a tenth of the step so that an event at exactly n*dt fires
    // at step n despite round-off in the accumulated time.
    while (k < ev.size() && ev[k].time <= impl_->time + 0.1 * std::abs(dt)) {
        impl_->walls[std::size_t(ev[k].wall)].active = ev[k].active;
        ++k;
    }
    ev.erase(ev.begin(), ev.begin() + std::ptrdiff_t(k));
}

double WallSet::time() const { return impl_->time; }
int WallSet::size() const { return int(impl_->walls.size()); }
const std::string& WallSet::name(int wall) const { return impl_->at(wall).name; }
WallType WallSet::type(int wall) const { return impl_->at(wall).type; }
int WallSet::material(int wall) const { return impl_->at(wall).material; }
const Vec3& WallSet::velocity(int wall) const { return impl_->at(wall).velocity; }
const Vec3& WallSet::displacement(int wall) const { return impl_->at(wall).displacement; }

const MeshWall* WallSet::mesh(int wall) const {
    const Wall& w = impl_->at(wall);
    return w.mesh >= 0 ? impl_->meshes[std::size_t(w.mesh)].get() : nullptr;
}

bool WallSet::featuresAdjacent(int wall, std::uint64_t a, std::uint64_t b) const {
    const MeshWall* m = mesh(wall);
    if (m == nullptr) return a == b;
    return m->featuresAdjacent(a, b);
}

namespace {

// Plane: signed distance along the normal.
inline void queryPlane(const Wall& w, int id, const Vec3& c, double r, double reach,
                       std::vector<WallContactPoint>& out) {
    const double s = w.axis.dot(c - w.origin);
    if (s <= -r || s >= reach) return;
    WallContactPoint cp;
    cp.normal = w.axis;
    cp.distance = s;
    cp.point = c - s * w.axis;
    cp.wallVelocity = w.velocity;
    cp.wall = id;
    cp.material = w.material;
    cp.feature = kFace0;
    out.push_back(cp);
}

// Cone frustum (cylinder when r0 == r1). The closest point of a surface of
// revolution lies in the meridian half-plane of the centre, so the problem is
// the 2-D distance from (rho, t) to the generatrix segment (r0,0)-(r1,L).
inline void queryCone(const Wall& w, int id, const Vec3& c, double r, double reach,
                      std::vector<WallContactPoint>& out) {
    const Vec3 d = c - w.origin;
    const double t = d.dot(w.axis);
    const Vec3 radial = d - t * w.axis;
    const double rho = radial.norm();
    const Vec3 er = rho > 1e-300 ? Vec3(radial / rho) : anyPerpendicular(w.axis);

    // Quick reject: farther from the segment's bounding box than `reach`.
    const double rmax = std::max(w.r0, w.r1), rmin = std::min(w.r0, w.r1);
    const double dRho = rho > rmax ? rho - rmax : (rho < rmin ? rmin - rho : 0.0);
    const double dT = t > w.length ? t - w.length : (t < 0.0 ? -t : 0.0);
    if (dRho * dRho + dT * dT >= reach * reach) return;

    const double gx = w.r1 - w.r0, gy = w.length;  // generatrix direction (rho, t)
    const double len2 = gx * gx + gy * gy;
    const double u = ((rho - w.r0) * gx + t * gy) / len2;

    WallContactPoint cp;
    cp.wallVelocity = w.velocity;
    cp.wall = id;
    cp.material = w.material;
    if (u >= 0.0 && u <= 1.0) {
        const double len = std::sqrt(len2);
        // Normal in the meridian plane pointing away from the axis is (L, -(r1 - r0)).
        double nx = gy / len, ny = -gx / len;
        if (w.inner) {
            nx = -nx;
            ny = -ny;
        }
        const double qx = w.r0 + u * gx, qy = u * gy;
        const double s = (rho - qx) * nx + (t - qy) * ny;
        if (s <= -r || s >= reach) return;
        cp.normal = nx * er + ny * w.axis;
        cp.distance = s;
        cp.point = w.origin + qx * er + qy * w.axis;
        cp.feature = kFace0;
    } else {
        const bool atBase = u < 0.0;
        const double qx = atBase ? w.r0 : w.r1, qy = atBase ? 0.0 : w.length;
        const Vec3 q = w.origin + qx * er + qy * w.axis;
        const Vec3 v = c - q;
        const double dist = v.norm();
        if (dist >= reach) return;
        cp.normal = dist > 0.0 ? Vec3(v / dist) : Vec3(w.inner ? -er : er);
        cp.distance = dist;
        cp.point = q;
        cp.feature = atBase ? kEdge0 : kEdge1;
    }
    out.push_back(cp);
}

// Flat annulus: signed distance over the face, circle distance beyond its edges.
inline void queryDisc(const Wall& w, int id, const Vec3& c, double r, double reach,
                      std::vector<WallContactPoint>& out) {
    const Vec3 d = c - w.origin;
    const double s = d.dot(w.axis);
    if (s <= -reach || s >= reach) return;
    const Vec3 radial = d - s * w.axis;
    const double rho = radial.norm();
    WallContactPoint cp;
    cp.wallVelocity = w.velocity;
    cp.wall = id;
    cp.material = w.material;
    if (rho >= w.r0 && rho <= w.r1) {
        if (s <= -r) return;
        cp.normal = w.axis;
        cp.distance = s;
        cp.point = c - s * w.axis;
        cp.feature = kFace0;
    } else {
        const bool innerEdge = rho < w.r0;
        const double R = innerEdge ? w.r0 : w.r1;
        const Vec3 er = rho > 1e-300 ? Vec3(radial / rho) : anyPerpendicular(w.axis);
        const Vec3 q = w.origin + R * er;
        const Vec3 v = c - q;
        const double dist = v.norm();
        if (dist >= reach) return;
        cp.normal = dist > 0.0 ? Vec3(v / dist) : w.axis;
        cp.distance = dist;
        cp.point = q;
        cp.feature = innerEdge ? kEdge0 : kEdge1;
    }
    out.push_back(cp);
}

// The contact points of an analytic wall (plane, cylinder/cone, disc) with the sphere (c, r) out to
// `reach`, c in the wall's body frame; a mesh is queried by its own functions.
inline void queryAnalytic(const Wall& w, int id, const Vec3& c, double r, double reach,
                          std::vector<WallContactPoint>& out) {
    switch (w.type) {
        case WallType::Plane: queryPlane(w, id, c, r, reach, out); break;
        case WallType::Cylinder:
        case WallType::ConeFrustum: queryCone(w, id, c, r, reach, out); break;
        case WallType::Disc: queryDisc(w, id, c, r, reach, out); break;
        case WallType::TriangleMesh: break;
    }
}

// Points found in the wall's body frame (out[first..]) back into the world frame.
inline void toWorldFrame(const Wall& w, std::vector<WallContactPoint>& out, std::size_t first) {
    if (!w.displacement.isZero(0.0))
        for (std::size_t k = first; k < out.size(); ++k) out[k].point += w.displacement;
}

}  // namespace

void WallSet::query(const Vec3& c, double r, double range, std::vector<WallContactPoint>& out) const {
    const double reach = r + std::max(range, 0.0);
    const int n = size();
    for (int id = 0; id < n; ++id) {
        const Wall& w = impl_->walls[std::size_t(id)];
        if (!w.active) continue;
        const std::size_t first = out.size();
        const Vec3 cb = c - w.displacement;  // centre in the wall's body frame
        if (w.type == WallType::TriangleMesh)
            impl_->meshes[std::size_t(w.mesh)]->query(cb, reach, id, w.material, w.velocity, out);
        else
            queryAnalytic(w, id, cb, r, reach, out);
        toWorldFrame(w, out, first);
    }
}

double WallSet::gatherNear(const Vec3& c, double reach, std::vector<WallNearItem>& out) const {
    thread_local std::vector<WallContactPoint> probe;
    thread_local std::vector<std::int32_t> tris;
    thread_local std::vector<double> dist;
    double nearest = std::numeric_limits<double>::infinity();
    const int n = size();
    for (int id = 0; id < n; ++id) {
        const Wall& w = impl_->walls[std::size_t(id)];
        if (!w.active) continue;  // switching a wall on forces a list build (System::step)
        const Vec3 cb = c - w.displacement;
        if (w.type == WallType::TriangleMesh) {
            tris.clear();
            dist.clear();
            nearest = std::min(nearest, impl_->meshes[std::size_t(w.mesh)]->trianglesNear(cb, reach, tris, &dist));
            for (std::size_t k = 0; k < tris.size(); ++k) {
                // rounded down: the item's distance is a lower bound
                float d = static_cast<float>(dist[k]);
                if (static_cast<double>(d) > dist[k]) d = std::nextafter(d, 0.0f);
                out.push_back({id, tris[k], d});
            }
            continue;
        }
        // r = reach: also a centre up to reach behind a plane (a one-sided wall) is in the cache
        probe.clear();
        queryAnalytic(w, id, cb, reach, reach, probe);
        if (probe.empty()) continue;
        out.push_back({id, -1});
        for (const WallContactPoint& pt : probe) nearest = std::min(nearest, pt.distance);
    }
    return nearest;
}

void WallSet::queryNear(const Vec3& c, double r, double range, const WallNearItem* items, int count,
                        std::vector<WallContactPoint>& out, double travel) const {
    const double reach = r + std::max(range, 0.0);
    for (int m = 0; m < count;) {
        const int id = items[m].wall;
        int e = m + 1;
        while (e < count && items[e].wall == id) ++e;
        const Wall& w = impl_->walls[std::size_t(id)];
        if (w.active) {
            const std::size_t first = out.size();
            const Vec3 cb = c - w.displacement;
            if (w.type == WallType::TriangleMesh)
                impl_->meshes[std::size_t(w.mesh)]->queryListed(cb, reach, id, w.material, w.velocity, items + m,
                                                                e - m, out, travel);
            else
                queryAnalytic(w, id, cb, r, reach, out);
            toWorldFrame(w, out, first);
        }
        m = e;
    }
}

void WallSet::tessellate(int wall, std::vector<Vec3>& vertices, std::vector<std::int32_t>& triangles,
                         const TessellationOptions& options) const {
    const Wall& w = impl_->at(wall);
    const auto base = std::int32_t(vertices.size());
    const int nseg = std::max(options.segments, 3);
    auto tri = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        triangles.push_back(base + a);
        triangles.push_back(base + b);
        triangles.push_back(base + c);
    };
    switch (w.type) {
        case WallType::Plane: {
            const Vec3 e1 = anyPerpendicular(w.axis), e2 = w.axis.cross(e1);
            const double h = options.planeHalfSize;
            vertices.push_back(w.origin + h * (-e1 - e2));
            vertices.push_back(w.origin + h * (e1 - e2));
            vertices.push_back(w.origin + h * (e1 + e2));
            vertices.push_back(w.origin + h * (-e1 + e2));
            tri(0, 1, 2);
            tri(0, 2, 3);
            break;
        }
        case WallType::Cylinder:
        case WallType::ConeFrustum:
        case WallType::Disc: {
            const Vec3 e1 = anyPerpendicular(w.axis), e2 = w.axis.cross(e1);
            const bool disc = w.type == WallType::Disc;
            // Two rings: (radius, axial) of each.
            const double ra = w.r0, rb = w.r1;
            const double ta = 0.0, tb = disc ? 0.0 : w.length;
            for (int ring = 0; ring < 2; ++ring) {
                const double rr = ring == 0 ? ra : rb, tt = ring == 0 ? ta : tb;
                for (int i = 0; i < nseg; ++i) {
                    const double phi = 2.0 * pi * i / nseg;
                    vertices.push_back(w.origin + rr * (std::cos(phi) * e1 + std::sin(phi) * e2) + tt * w.axis);
                }
            }
            for (int i = 0; i < nseg; ++i) {
                const int i2 = (i + 1) % nseg;
                tri(i, i2, nseg + i2);
                tri(i, nseg + i2, nseg + i);
            }
            break;
        }
        case WallType::TriangleMesh: {
            const MeshWall& m = *impl_->meshes[std::size_t(w.mesh)];
            for (const Vec3& v : m.vertices()) vertices.push_back(v);
            for (std::int32_t i : m.triangles()) triangles.push_back(base + i);
            break;
        }
    }
    for (std::size_t k = std::size_t(base); k < vertices.size(); ++k) vertices[k] += w.displacement;
}

}  // namespace dem
