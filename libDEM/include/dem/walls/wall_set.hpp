// The walls of a DEM scene: analytic primitives and triangle meshes.
//
// The contact law never sees the wall geometry: it asks the WallSet for every
// wall point within reach of a sphere and gets back plain WallContactPoint
// records (closest point, normal, distance, wall velocity, material). Faces,
// edges and vertices of triangle meshes are reported once each, so a sphere on
// a flat triangulated plane feels exactly one contact (no double counting
// where facets meet).
//
// Sidedness.
// - Analytic primitives are one-sided: the plane's normal, the cylinder's and
//   cone's `inner` flag and the disc's normal name the particle side. Over the
//   face the distance is signed (positive on the particle side, negative once
//   the centre has passed the surface, so overlap = r - distance keeps pushing
//   the sphere back); a sphere whose centre is one radius or more behind the
//   face is taken to be on the far side and is not touched by it. The rims of
//   finite primitives (cylinder and cone ends, disc edges) are circles touched
//   from any side, with the unsigned distance.
// - Triangle meshes are two-sided (STL orientation is not reliable): distance
//   is unsigned and the normal points from the closest point to the centre.
//
// Feature keys. `feature` identifies what was touched within one wall, stable
// over time, so a contact law can key tangential history by (wall, feature):
//   kind Face   index 0 (primitives) or triangle index (meshes)
//   kind Edge   rim index (0 at axial 0 / disc inner edge, 1 at axial length /
//               disc outer edge) or the mesh's welded edge index
//   kind Vertex the mesh's welded vertex index
// When a sphere rolls from one facet to the next the feature changes;
// featuresAdjacent() tells whether two features of a mesh touch, so history
// can be handed over.
//
// Motion. Every wall has a translation velocity; advance(dt) moves it by
// velocity * dt. Geometry (and the spatial index of meshes) stays in the body
// frame; only an offset moves, so advance() is O(number of walls).
//
// Threads: query() is const and safe to call concurrently from many threads.
#pragma once

#include "dem/types.hpp"

#include <Eigen/Geometry>  // cross()

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace dem {

enum class WallFeatureKind : std::uint8_t { Face = 0, Edge = 1, Vertex = 2 };

inline constexpr std::uint64_t wallFeatureIndexMask = (std::uint64_t(1) << 62) - 1;

inline constexpr std::uint64_t makeWallFeature(WallFeatureKind kind, std::uint64_t index) {
    return (std::uint64_t(kind) << 62) | (index & wallFeatureIndexMask);
}
inline constexpr WallFeatureKind wallFeatureKind(std::uint64_t feature) {
    return WallFeatureKind(feature >> 62);
}
inline constexpr std::uint64_t wallFeatureIndex(std::uint64_t feature) {
    return feature & wallFeatureIndexMask;
}

struct WallContactPoint {
    Vec3 normal;             // unit vector from the wall point towards the sphere centre
    double distance = 0.0;   // centre-to-wall distance; overlap = radius - distance
    Vec3 point;              // closest point on the wall
    Vec3 wallVelocity;       // velocity of the wall material at `point`
    int wall = -1;           // index of the wall in its WallSet
    int material = 0;        // material index of the wall
    std::uint64_t feature = 0;  // stable key of the touched feature within the wall
};

// One entry of a particle's near-wall cache: a wall, and for a triangle mesh one of its triangles
// (tri = -1 for an analytic wall), with a lower bound of the triangle's distance from the centre
// the cache was gathered at (rounded down to a float; 0 for an analytic wall). A query from a
// centre that has moved by at most `travel` since then skips the triangle when distance - travel
// is beyond its reach: by the triangle inequality the triangle cannot be within reach.
struct WallNearItem {
    int wall;
    std::int32_t tri;
    float distance = 0.0f;
};

enum class WallType { Plane, Cylinder, ConeFrustum, Disc, TriangleMesh };

// Name of a wall type ("plane", "cylinder", "coneFrustum", "disc", "triangleMesh").
const char* wallTypeName(WallType type);

struct TriangleMesh;  // dem/walls/triangle_mesh.hpp
class MeshWall;       // dem/walls/mesh_wall.hpp

// How primitives are turned into triangles for output (tessellate, writeWallsVTP).
struct TessellationOptions {
    int segments = 72;            // azimuthal segments of cylinders, cones, discs
    double planeHalfSize = 0.25;  // planes are drawn as a square of this half side [m]
};

class WallSet {
public:
    // Analytic primitives. Each returns the wall index.
    // Plane through `point` with unit `normal` pointing into the particle side.
    int addPlane(const Vec3& point, const Vec3& normal, int material, const std::string& name = "plane");

    // Finite cylinder surface about the axis through `base` along unit `axis`,
    // from axial coordinate 0 to `length`; particles inside (inner=true) or outside.
    int addCylinder(const Vec3& base, const Vec3& axis, double radius, double length, bool inner,
                    int material, const std::string& name = "cylinder");

    // Cone frustum surface about the axis through `base` along unit `axis`:
    // radius r0 at axial 0, r1 at axial `length`.
    int addConeFrustum(const Vec3& base, const Vec3& axis, double r0, double r1, double length,
                       bool inner, int material, const std::string& name = "cone");

    // Flat annulus (disc when rInner = 0) centred at `centre` with unit `normal`
    // pointing into the particle side.
    int addDisc(const Vec3& centre, const Vec3& normal, double rInner, double rOuter, int material,
                const std::string& name = "disc");

    // Triangle mesh from arrays (vertex coordinates, 3 vertex indices per triangle).
    // Vertices closer than the weld tolerance (1e-6 of the bounding-box diagonal)
    // are merged so that facets share edges; degenerate triangles are dropped.
    int addTriangleMesh(const std::vector<Vec3>& vertices, const std::vector<std::int32_t>& triangles,
                        int material, const std::string& name = "mesh");
    // Same, with an explicit absolute weld tolerance [m] (0 = weld exact duplicates only).
    int addTriangleMesh(const TriangleMesh& mesh, int material, const std::string& name,
                        double weldTolerance);

    // Triangle mesh from an STL file (ASCII or binary); `scale` multiplies coordinates.
    // Throws std::runtime_error naming the file (and line) on malformed input.
    int addSTL(const std::string& path, int material, double scale = 1.0, const std::string& name = "");

    // Walls can be switched off (a gate that opens) or moved with a constant velocity.
    void setActive(int wall, bool active);
    bool active(int wall) const;
    // Switch `wall` on or off when the time reaches `time` (applied in advance()).
    void scheduleActive(int wall, double time, bool active);
    void setVelocity(int wall, const Vec3& velocity);  // translation; positions advance in advance()
    void advance(double dt);
    double time() const;                              // sum of all dt given to advance()

    int size() const;
    const std::string& name(int wall) const;
    WallType type(int wall) const;
    int material(int wall) const;
    const Vec3& velocity(int wall) const;
    const Vec3& displacement(int wall) const;  // translation since the wall was added
    const MeshWall* mesh(int wall) const;      // nullptr unless type(wall) == TriangleMesh

    // Whether two features of `wall` touch (equal, or sharing a vertex). For
    // primitives: equal keys only.
    bool featuresAdjacent(int wall, std::uint64_t a, std::uint64_t b) const;

    // Append to `out` every contact point of the active walls with the sphere of
    // centre c and radius r whose distance is below r + range (range >= 0 lets
    // liquid bridges see walls they no longer touch). `out` is not cleared.
    void query(const Vec3& c, double r, double range, std::vector<WallContactPoint>& out) const;

    // The active walls (for triangle meshes: the triangles) with a point within `reach` of c, in
    // wall order (appended to out): the near-wall cache of a particle, gathered at a neighbour-list
    // build; returns the distance from c to the nearest of those points (infinity if none; signed
    // for planes and discs: negative behind them). queryNear() over such a cache gives the same
    // points as query() as long as every wall point within r + range is in it (the cache's reach
    // covers the travel allowed until the next build; switching a wall on forces a build).
    double gatherNear(const Vec3& c, double reach, std::vector<WallNearItem>& out) const;
    // travel: how far c and the walls may have moved since the cache was gathered (an upper
    // bound; infinity: unknown, no triangle skipped by its distance).
    void queryNear(const Vec3& c, double r, double range, const WallNearItem* items, int count,
                   std::vector<WallContactPoint>& out,
                   double travel = std::numeric_limits<double>::infinity()) const;

    // Triangulated surface of `wall` at its current position, appended to the
    // arrays (triangle indices refer to `vertices`, offset included).
    void tessellate(int wall, std::vector<Vec3>& vertices, std::vector<std::int32_t>& triangles,
                    const TessellationOptions& options = {}) const;

    ~WallSet();
    WallSet();
    WallSet(WallSet&&) noexcept;
    WallSet& operator=(WallSet&&) noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dem
