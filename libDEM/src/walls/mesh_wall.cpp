// Triangle-mesh walls: welding, adjacency, uniform grid and the sphere query.
// The contact rule is explained in dem/walls/mesh_wall.hpp.
#include "dem/walls/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace dem {

namespace {

// Region of the closest point on a triangle (a, b, c) = vertices 0, 1, 2.
// Edges are numbered 0 = (v0 v1), 1 = (v1 v2), 2 = (v2 v0).
enum class Region : std::uint8_t { Face, Edge0, Edge1, Edge2, Vertex0, Vertex1, Vertex2 };

// Closest point on triangle abc to p, classifying p by the Voronoi regions of
// the triangle's features. Algorithm of Ericson, Real-Time Collision Detection
// (Morgan Kaufmann 2005), sec. 5.1.5: successive tests of the vertex regions,
// then the edge regions through the signs of the barycentric numerators.
inline Region closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& q) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) {
        q = a;
        return Region::Vertex0;
    }
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) {
        q = b;
        return Region::Vertex1;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        q = a + (d1 / (d1 - d3)) * ab;
        return Region::Edge0;
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) {
        q = c;
        return Region::Vertex2;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        q = a + (d2 / (d2 - d6)) * ac;
        return Region::Edge2;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        q = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
        return Region::Edge1;
    }
    const double denom = 1.0 / (va + vb + vc);
    q = a + ab * (vb * denom) + ac * (vc * denom);
    return Region::Face;
}

// Cell size of the grid as a multiple of the mean triangle extent (measured
// with bench_walls on the 20k-facet hopper: see the commit message).
constexpr double kCellPerExtent = 0.5;

}  // namespace

struct MeshWall::Candidate {
    std::int32_t tri;
    Region region;
    Vec3 q;
    double dist2;
};

namespace {

struct CellKey {
    std::int64_t i, j, k;
    bool operator==(const CellKey& o) const { return i == o.i && j == o.j && k == o.k; }
};
struct CellKeyHash {
    std::size_t operator()(const CellKey& c) const {
        return std::size_t(c.i * 73856093LL ^ c.j * 19349663LL ^ c.k * 83492791LL);
    }
};

}  // namespace

MeshWall::MeshWall(const TriangleMesh& mesh, double weldTolerance, const std::string& name) {
    const std::string who = "triangle mesh '" + name + "'";
    if (mesh.triangles.size() % 3 != 0) {
        throw std::invalid_argument(who + ": triangle index array length " +
                                    std::to_string(mesh.triangles.size()) + " is not a multiple of 3");
    }
    const auto nv = std::int64_t(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (mesh.triangles[i] < 0 || mesh.triangles[i] >= nv) {
            throw std::invalid_argument(who + ": triangle " + std::to_string(i / 3) + " has vertex index " +
                                        std::to_string(mesh.triangles[i]) + ", valid range 0.." +
                                        std::to_string(nv - 1));
        }
    }
    lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec3& v = mesh.vertices[i];
        if (!v.allFinite()) throw std::invalid_argument(who + ": vertex " + std::to_string(i) + " is not finite");
        lo_ = lo_.cwiseMin(v);
        hi_ = hi_.cwiseMax(v);
    }
    if (mesh.triangles.empty()) throw std::invalid_argument(who + ": no triangles");
    const double diag = (hi_ - lo_).norm();
    const double weld = weldTolerance < 0.0 ? 1e-6 * diag : weldTolerance;
    tol_ = 1e-10 * (diag + std::max(lo_.cwiseAbs().maxCoeff(), hi_.cwiseAbs().maxCoeff()));

    // 1. Weld vertices closer than `weld` (spatial hash of cell `h`, 27 neighbours).
    std::vector<std::int32_t> remap(mesh.vertices.size());
    {
        const double h = weld > 0.0 ? weld : std::max(1e-9 * diag, 1e-300);
        std::unordered_map<CellKey, std::vector<std::int32_t>, CellKeyHash> hash;
        hash.reserve(mesh.vertices.size());
        const double w2 = weld * weld;
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vec3& v = mesh.vertices[i];
            const CellKey key{std::int64_t(std::floor(v.x() / h)), std::int64_t(std::floor(v.y() / h)),
                              std::int64_t(std::floor(v.z() / h))};
            std::int32_t found = -1;
            for (int di = -1; di <= 1 && found < 0; ++di)
                for (int dj = -1; dj <= 1 && found < 0; ++dj)
                    for (int dk = -1; dk <= 1 && found < 0; ++dk) {
                        auto it = hash.find({key.i + di, key.j + dj, key.k + dk});
                        if (it == hash.end()) continue;
                        for (std::int32_t u : it->second) {
                            if ((vertices_[std::size_t(u)] - v).squaredNorm() <= w2) {
                                found = u;
                                break;
                            }
                        }
                    }
            if (found < 0) {
                found = std::int32_t(vertices_.size());
                vertices_.push_back(v);
                hash[key].push_back(found);
            }
            remap[i] = found;
        }
        welded_ = mesh.vertices.size() - vertices_.size();
    }

    // 2. Triangles on welded vertices; drop the degenerate ones (repeated
    //    vertex, or area below round-off of its longest edge squared).
    triangles_.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
        const std::int32_t a = remap[std::size_t(mesh.triangles[t])];
        const std::int32_t b = remap[std::size_t(mesh.triangles[t + 1])];
        const std::int32_t c = remap[std::size_t(mesh.triangles[t + 2])];
        const Vec3 &pa = vertices_[std::size_t(a)], &pb = vertices_[std::size_t(b)], &pc = vertices_[std::size_t(c)];
        const Vec3 n = (pb - pa).cross(pc - pa);
        const double l2 = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
        if (a == b || b == c || c == a || !(n.norm() > 1e-12 * l2)) {
            ++dropped_;
            continue;
        }
        triangles_.insert(triangles_.end(), {a, b, c});
        normals_.push_back(n.normalized());
    }
    if (triangles_.empty()) throw std::invalid_argument(who + ": every triangle is degenerate");
    const std::size_t nt = triangles_.size() / 3;
    packed_.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        packed_[t] = {vertices_[std::size_t(triangles_[3 * t])], vertices_[std::size_t(triangles_[3 * t + 1])],
                      vertices_[std::size_t(triangles_[3 * t + 2])], normals_[t]};
    }

    // 3. Edges: sort (vmin, vmax, triangle, k) and number the distinct pairs.
    {
        struct E {
            std::int32_t a, b, tri, k;
        };
        std::vector<E> all;
        all.reserve(3 * nt);
        for (std::size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k) {
                std::int32_t a = triangles_[3 * t + std::size_t(k)], b = triangles_[3 * t + std::size_t((k + 1) % 3)];
                if (a > b) std::swap(a, b);
                all.push_back({a, b, std::int32_t(t), k});
            }
        std::sort(all.begin(), all.end(), [](const E& x, const E& y) {
            return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.tri < y.tri);
        });
        triEdges_.assign(3 * nt, -1);
        edgeTris_.reserve(all.size());
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (i == 0 || all[i].a != all[i - 1].a || all[i].b != all[i - 1].b) {
                edges_.push_back({all[i].a, all[i].b});
                edgeTriStart_.push_back(std::int32_t(edgeTris_.size()));
            }
            edgeTris_.push_back(all[i].tri);
            triEdges_[3 * std::size_t(all[i].tri) + std::size_t(all[i].k)] = std::int32_t(edges_.size() - 1);
        }
        edgeTriStart_.push_back(std::int32_t(edgeTris_.size()));
    }

    // 4. Vertex -> triangles (CSR).
    vertTriStart_.assign(vertices_.size() + 1, 0);
    for (std::int32_t v : triangles_) ++vertTriStart_[std::size_t(v) + 1];
    for (std::size_t i = 0; i < vertices_.size(); ++i) vertTriStart_[i + 1] += vertTriStart_[i];
    vertTris_.resize(triangles_.size());
    {
        std::vector<std::int32_t> fill(vertTriStart_.begin(), vertTriStart_.end() - 1);
        for (std::size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k) {
                const auto v = std::size_t(triangles_[3 * t + std::size_t(k)]);
                vertTris_[std::size_t(fill[v]++)] = std::int32_t(t);
            }
    }

    // 5. Uniform grid over the bounding box. Cell size: the mean largest
    //    bounding-box extent of a triangle (each triangle then covers a few
    //    cells and a particle-sized query one to eight), grown if the grid
    //    would exceed 16 cells per triangle.
    double meanExtent = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
        const Vec3 &a = vertices_[std::size_t(triangles_[3 * t])], &b = vertices_[std::size_t(triangles_[3 * t + 1])],
                   &c = vertices_[std::size_t(triangles_[3 * t + 2])];
        meanExtent += (a.cwiseMax(b).cwiseMax(c) - a.cwiseMin(b).cwiseMin(c)).maxCoeff();
    }
    meanExtent /= double(nt);
    const Vec3 pad = Vec3::Constant(1e-9 * diag + 1e-300);
    lo_ -= pad;
    hi_ += pad;
    const Vec3 ext = hi_ - lo_;
    cell_ = std::max(kCellPerExtent * meanExtent, 1e-6 * diag);
    const double maxCells = std::max(64.0, 32.0 * double(nt));
    for (;;) {
        const double cells = std::ceil(ext.x() / cell_) * std::ceil(ext.y() / cell_) * std::ceil(ext.z() / cell_);
        if (cells <= maxCells) break;
        cell_ *= std::cbrt(cells / maxCells) * 1.01;
    }
    invCell_ = 1.0 / cell_;
    nx_ = std::max(1, int(std::ceil(ext.x() * invCell_)));
    ny_ = std::max(1, int(std::ceil(ext.y() * invCell_)));
    nz_ = std::max(1, int(std::ceil(ext.z() * invCell_)));
    auto cellRange = [&](const Vec3& bmin, const Vec3& bmax, int (&r)[6]) {
        const Vec3 a = (bmin - lo_) * invCell_, b = (bmax - lo_) * invCell_;
        r[0] = std::clamp(int(std::floor(a.x())), 0, nx_ - 1);
        r[1] = std::clamp(int(std::floor(b.x())), 0, nx_ - 1);
        r[2] = std::clamp(int(std::floor(a.y())), 0, ny_ - 1);
        r[3] = std::clamp(int(std::floor(b.y())), 0, ny_ - 1);
        r[4] = std::clamp(int(std::floor(a.z())), 0, nz_ - 1);
        r[5] = std::clamp(int(std::floor(b.z())), 0, nz_ - 1);
    };
    const std::size_t ncell = std::size_t(nx_) * std::size_t(ny_) * std::size_t(nz_);
    cellStart_.assign(ncell + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::int32_t> fill;
        if (pass == 1) {
            for (std::size_t i = 0; i < ncell; ++i) cellStart_[i + 1] += cellStart_[i];
            cellTris_.resize(std::size_t(cellStart_[ncell]));
            fill.assign(cellStart_.begin(), cellStart_.end() - 1);
        }
        for (std::size_t t = 0; t < nt; ++t) {
            const Vec3 &a = vertices_[std::size_t(triangles_[3 * t])],
                       &b = vertices_[std::size_t(triangles_[3 * t + 1])],
                       &c = vertices_[std::size_t(triangles_[3 * t + 2])];
            int r[6];
            cellRange(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), r);
            const Vec3& n = normals_[t];
            // Plane-box separating-axis test (the triangle's normal axis; the
            // box axes are covered by the bounding-box range): skip cells the
            // triangle's plane does not cross.
            const double reachN = (0.5 + 1e-6) * cell_ * n.cwiseAbs().sum();
            for (int k = r[4]; k <= r[5]; ++k)
                for (int j = r[2]; j <= r[3]; ++j)
                    for (int i = r[0]; i <= r[1]; ++i) {
                        const Vec3 centre = lo_ + cell_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
                        if (std::abs(n.dot(centre - a)) > reachN) continue;
                        const std::size_t id = (std::size_t(k) * std::size_t(ny_) + std::size_t(j)) * std::size_t(nx_) + std::size_t(i);
                        if (pass == 0)
                            ++cellStart_[id + 1];
                        else
                            cellTris_[std::size_t(fill[id]++)] = std::int32_t(t);
                    }
        }
    }
}

std::size_t MeshWall::boundaryEdgeCount() const {
    std::size_t n = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e) n += edgeTriStart_[e + 1] - edgeTriStart_[e] == 1;
    return n;
}

std::size_t MeshWall::nonManifoldEdgeCount() const {
    std::size_t n = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e) n += edgeTriStart_[e + 1] - edgeTriStart_[e] > 2;
    return n;
}

std::vector<std::int32_t> MeshWall::edgeTriangles(std::size_t e) const {
    return {edgeTris_.begin() + edgeTriStart_[e], edgeTris_.begin() + edgeTriStart_[e + 1]};
}

std::vector<std::int32_t> MeshWall::vertexTriangles(std::size_t v) const {
    return {vertTris_.begin() + vertTriStart_[v], vertTris_.begin() + vertTriStart_[v + 1]};
}

bool MeshWall::featuresAdjacent(std::uint64_t a, std::uint64_t b) const {
    if (a == b) return true;
    auto verts = [this](std::uint64_t f, std::int32_t (&v)[3]) -> int {
        const std::uint64_t i = wallFeatureIndex(f);
        switch (wallFeatureKind(f)) {
            case WallFeatureKind::Face:
                if (i >= triangleCount()) return 0;
                for (int k = 0; k < 3; ++k) v[k] = triangles_[3 * i + std::size_t(k)];
                return 3;
            case WallFeatureKind::Edge:
                if (i >= edges_.size()) return 0;
                v[0] = edges_[i][0];
                v[1] = edges_[i][1];
                return 2;
            case WallFeatureKind::Vertex:
                if (i >= vertices_.size()) return 0;
                v[0] = std::int32_t(i);
                return 1;
        }
        return 0;
    };
    std::int32_t va[3], vb[3];
    const int na = verts(a, va), nb = verts(b, vb);
    for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j)
            if (va[i] == vb[j]) return true;
    return false;
}

template <class Visit>
void MeshWall::forEachGridTriangle(const Vec3& c, double reach, Visit&& visit) const {
    // Sphere box against the grid box.
    const Vec3 bmin = c.array() - reach, bmax = c.array() + reach;
    if ((bmax.array() < lo_.array()).any() || (bmin.array() > hi_.array()).any()) return;
    const Vec3 a = (bmin - lo_) * invCell_, b = (bmax - lo_) * invCell_;
    const int i0 = std::max(0, int(a.x())), i1 = std::min(nx_ - 1, int(b.x()));
    const int j0 = std::max(0, int(a.y())), j1 = std::min(ny_ - 1, int(b.y()));
    const int k0 = std::max(0, int(a.z())), k1 = std::min(nz_ - 1, int(b.z()));

    // Scratch per thread: the queries are const and called from OpenMP loops.
    // A triangle listed in several cells is visited once: per-thread stamps
    // (generation counter) instead of sorting the gathered list.
    thread_local std::vector<std::uint32_t> stamp;
    thread_local std::uint32_t generation = 0;
    if (stamp.size() < packed_.size()) stamp.resize(packed_.size(), 0);
    if (++generation == 0) {
        std::fill(stamp.begin(), stamp.end(), 0);
        generation = 1;
    }
    for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const std::size_t id = (std::size_t(k) * std::size_t(ny_) + std::size_t(j)) * std::size_t(nx_) + std::size_t(i);
                for (std::int32_t p = cellStart_[id], e = cellStart_[id + 1]; p < e; ++p) {
                    const std::int32_t t = cellTris_[std::size_t(p)];
                    if (stamp[std::size_t(t)] == generation) continue;
                    stamp[std::size_t(t)] = generation;
                    visit(t);
                }
            }
}

// The closest point of triangle t to c if it lies within reach (the candidate test of the queries).
bool MeshWall::nearTriangle(const Vec3& c, double reach, std::int32_t t, Candidate& out) const {
    const PackedTriangle& tr = packed_[std::size_t(t)];
    const double s = tr.n.dot(c - tr.a);
    if (s >= reach || s <= -reach) return false;
    Vec3 q;
    const Region reg = closestOnTriangle(c, tr.a, tr.b, tr.c, q);
    const double d2 = (c - q).squaredNorm();
    if (d2 >= reach * reach) return false;
    out = {t, reg, q, d2};
    return true;
}

void MeshWall::query(const Vec3& c, double reach, int wallId, int material, const Vec3& velocity,
                     std::vector<WallContactPoint>& out) const {
    thread_local std::vector<Candidate> cand;
    cand.clear();
    forEachGridTriangle(c, reach, [&](std::int32_t t) {
        Candidate cd;
        if (nearTriangle(c, reach, t, cd)) cand.push_back(cd);
    });
    resolve(c, cand, wallId, material, velocity, out);
}

double MeshWall::trianglesNear(const Vec3& c, double reach, std::vector<std::int32_t>& out,
                               std::vector<double>* distances) const {
    thread_local std::vector<std::pair<std::int32_t, double>> found;
    found.clear();
    double d2min = std::numeric_limits<double>::infinity();
    forEachGridTriangle(c, reach, [&](std::int32_t t) {
        Candidate cd;
        if (nearTriangle(c, reach, t, cd)) {
            found.emplace_back(t, cd.dist2);
            d2min = std::min(d2min, cd.dist2);
        }
    });
    std::sort(found.begin(), found.end());
    for (const auto& f : found) {
        out.push_back(f.first);
        if (distances) distances->push_back(std::sqrt(f.second));
    }
    return std::sqrt(d2min);
}

void MeshWall::queryListed(const Vec3& c, double reach, int wallId, int material, const Vec3& velocity,
                           const WallNearItem* items, int count, std::vector<WallContactPoint>& out,
                           double travel) const {
    thread_local std::vector<Candidate> cand;
    cand.clear();
    // nearTriangle rejects a distance >= reach; the current distance is >= the item's less the
    // travel (the item's is rounded down), so the skip changes no result. The margin (1e-9 of the
    // reach) covers the round-off of the travel and of the distances, ~1e-16 of the coordinates.
    const double skipFrom = reach * (1.0 + 1e-9) + travel;
    for (int m = 0; m < count; ++m) {
        if (items[m].distance >= skipFrom) continue;
        Candidate cd;
        if (nearTriangle(c, reach, items[m].tri, cd)) cand.push_back(cd);
    }
    resolve(c, cand, wallId, material, velocity, out);
}

void MeshWall::resolve(const Vec3& c, const std::vector<Candidate>& cand, int wallId, int material,
                       const Vec3& velocity, std::vector<WallContactPoint>& out) const {
    if (cand.empty()) return;

    // Validity of edge and vertex results: every incident triangle must have
    // its closest point at the same place.
    const double tol2 = tol_ * tol_;
    auto sameClosest = [&](const std::int32_t* first, const std::int32_t* last, const Vec3& q) {
        for (const std::int32_t* p = first; p != last; ++p) {
            bool ok = false;
            for (const Candidate& o : cand) {
                if (o.tri == *p) {
                    ok = (o.q - q).squaredNorm() <= tol2;
                    break;
                }
            }
            if (!ok) return false;
        }
        return true;
    };

    // Keep, in order face < edge < vertex (then by index), the valid results
    // whose feature and point are new. Few candidates: quadratic is fine.
    struct Kept {
        std::uint64_t feature;
        std::size_t cand;
    };
    thread_local std::vector<Kept> kept;
    kept.clear();
    for (std::size_t i = 0; i < cand.size(); ++i) {
        const Candidate& cd = cand[i];
        const std::size_t t3 = 3 * std::size_t(cd.tri);
        std::uint64_t feature;
        switch (cd.region) {
            case Region::Face: feature = makeWallFeature(WallFeatureKind::Face, std::uint64_t(cd.tri)); break;
            case Region::Edge0:
            case Region::Edge1:
            case Region::Edge2: {
                const auto e = std::size_t(triEdges_[t3 + std::size_t(int(cd.region) - int(Region::Edge0))]);
                if (!sameClosest(&edgeTris_[std::size_t(edgeTriStart_[e])],
                                 &edgeTris_[0] + edgeTriStart_[e + 1], cd.q))
                    continue;
                feature = makeWallFeature(WallFeatureKind::Edge, e);
                break;
            }
            default: {
                const auto v = std::size_t(triangles_[t3 + std::size_t(int(cd.region) - int(Region::Vertex0))]);
                if (!sameClosest(&vertTris_[std::size_t(vertTriStart_[v])],
                                 &vertTris_[0] + vertTriStart_[v + 1], cd.q))
                    continue;
                feature = makeWallFeature(WallFeatureKind::Vertex, v);
                break;
            }
        }
        kept.push_back({feature, i});
    }
    // by feature, then by triangle: the result does not depend on the order of the candidates
    // (grid order in query(), list order in queryListed())
    std::sort(kept.begin(), kept.end(), [&](const Kept& x, const Kept& y) {
        return x.feature < y.feature || (x.feature == y.feature && cand[x.cand].tri < cand[y.cand].tri);
    });
    const std::size_t first = out.size();
    for (const Kept& k : kept) {
        const Candidate& cd = cand[k.cand];
        bool dup = false;
        for (std::size_t o = first; o < out.size() && !dup; ++o) {
            dup = out[o].feature == k.feature || (out[o].point - cd.q).squaredNorm() <= tol2;
        }
        if (dup) continue;
        WallContactPoint cp;
        const Vec3& n = normals_[std::size_t(cd.tri)];
        if (cd.region == Region::Face) {
            // Over the face: distance along the facet normal (exact for a plane).
            const double s = n.dot(c - vertices_[std::size_t(triangles_[3 * std::size_t(cd.tri)])]);
            cp.distance = std::abs(s);
            cp.normal = s >= 0.0 ? n : Vec3(-n);
            cp.point = c - s * n;
        } else {
            cp.distance = std::sqrt(cd.dist2);
            cp.point = cd.q;
            cp.normal = cp.distance > 0.0 ? Vec3((c - cd.q) / cp.distance) : n;
        }
        cp.wallVelocity = velocity;
        cp.wall = wallId;
        cp.material = material;
        cp.feature = k.feature;
        out.push_back(cp);
    }
}

}  // namespace dem
