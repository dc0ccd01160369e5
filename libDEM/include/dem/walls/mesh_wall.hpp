// A triangle-mesh wall: welded vertices, edge and vertex adjacency, a uniform
// grid of triangles, and the sphere query with face/edge/vertex contacts.
//
// Contact rule (no double counting where facets meet). For every triangle near
// the sphere the closest point and its Voronoi feature (face interior, one of
// its edges, one of its vertices) are found with Ericson's method (Real-Time
// Collision Detection, 2005, sec. 5.1.5). A face result is a true local minimum
// of the distance to the surface and is always kept. An edge or vertex result
// is kept only if it is the closest point of *every* triangle incident to that
// edge or vertex (within a round-off tolerance): then the centre lies in the
// feature's own Voronoi region of the surface, not over a neighbouring face or
// edge. Results that name the same feature, or the same point within the
// tolerance (a centre exactly over a shared edge, seen as "face" by one
// triangle and "edge" by the other), are reported once, preferring face over
// edge over vertex. Consequences: on a flat triangulation exactly one contact,
// equal to the plane's; on a convex edge one; in a concave corner one per face.
#pragma once

#include "dem/types.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "dem/walls/wall_set.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace dem {

class MeshWall {
public:
    // weldTolerance < 0: 1e-6 of the bounding-box diagonal. Throws
    // std::invalid_argument (naming `name`) on bad indices, non-finite
    // coordinates or a mesh with no non-degenerate triangle.
    MeshWall(const TriangleMesh& mesh, double weldTolerance, const std::string& name);

    // Append the contacts of the sphere centre c (body frame) with distance < reach.
    void query(const Vec3& c, double reach, int wallId, int material, const Vec3& velocity,
               std::vector<WallContactPoint>& out) const;

    // The triangles whose closest point to c is within reach, sorted by index (appended to out,
    // and their distances from c to `distances` if given); returns the distance to the nearest of
    // them (infinity if none).
    double trianglesNear(const Vec3& c, double reach, std::vector<std::int32_t>& out,
                         std::vector<double>* distances = nullptr) const;
    // query() over the listed triangles only (items[0..count).tri, entries of this wall's part of a
    // WallSet near-wall cache), without the grid: the same contacts as query() when the list holds
    // every triangle within reach (a list from trianglesNear() with a larger reach). An item whose
    // distance (at the centre it was gathered at) less `travel` is not below reach is skipped.
    void queryListed(const Vec3& c, double reach, int wallId, int material, const Vec3& velocity,
                     const WallNearItem* items, int count, std::vector<WallContactPoint>& out,
                     double travel) const;

    bool featuresAdjacent(std::uint64_t a, std::uint64_t b) const;

    const std::vector<Vec3>& vertices() const { return vertices_; }
    const std::vector<std::int32_t>& triangles() const { return triangles_; }
    std::size_t triangleCount() const { return triangles_.size() / 3; }
    std::size_t edgeCount() const { return edges_.size(); }
    std::size_t droppedTriangles() const { return dropped_; }
    std::size_t weldedVertices() const { return welded_; }  // input vertices merged away
    // Edges with one triangle (open boundary), two, or more (non-manifold).
    std::size_t boundaryEdgeCount() const;
    std::size_t nonManifoldEdgeCount() const;
    const std::array<std::int32_t, 2>& edge(std::size_t e) const { return edges_[e]; }
    // Triangles around an edge / a vertex.
    std::vector<std::int32_t> edgeTriangles(std::size_t e) const;
    std::vector<std::int32_t> vertexTriangles(std::size_t v) const;
    // Edge of triangle t opposite to nothing: k = 0 (v0 v1), 1 (v1 v2), 2 (v2 v0).
    std::int32_t triangleEdge(std::size_t t, int k) const { return triEdges_[3 * t + std::size_t(k)]; }
    const Vec3& boxMin() const { return lo_; }
    const Vec3& boxMax() const { return hi_; }
    std::array<int, 3> gridSize() const { return {nx_, ny_, nz_}; }

private:
    struct Candidate;
    // The closest point of triangle t to c, if within reach (the candidate test of the queries).
    bool nearTriangle(const Vec3& c, double reach, std::int32_t t, Candidate& out) const;
    template <class Visit>
    void forEachGridTriangle(const Vec3& c, double reach, Visit&& visit) const;
    void resolve(const Vec3& c, const std::vector<Candidate>& cand, int wallId, int material, const Vec3& velocity,
                 std::vector<WallContactPoint>& out) const;

    std::vector<Vec3> vertices_;
    std::vector<std::int32_t> triangles_;
    std::vector<Vec3> normals_;                       // unit normal per triangle (vertex order)
    struct PackedTriangle {
        Vec3 a, b, c, n;
    };
    std::vector<PackedTriangle> packed_;  // contiguous copy for the query loop
    std::vector<std::array<std::int32_t, 2>> edges_;  // welded vertex pairs, lower first
    std::vector<std::int32_t> triEdges_;              // 3 edge ids per triangle
    std::vector<std::int32_t> edgeTriStart_, edgeTris_;  // CSR: triangles of each edge
    std::vector<std::int32_t> vertTriStart_, vertTris_;  // CSR: triangles of each vertex
    std::size_t dropped_ = 0, welded_ = 0;
    double tol_ = 0.0;  // coincidence tolerance of closest points [m]

    // Uniform grid (CSR): cell -> triangles whose bounding box overlaps it.
    Vec3 lo_, hi_;
    double cell_ = 1.0, invCell_ = 1.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::int32_t> cellStart_, cellTris_;
};

}  // namespace dem
