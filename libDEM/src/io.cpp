// Output: VTK XML PolyData (.vtp) written by a small built-in writer (ASCII or
// inline base64), .pvd series, and the versioned binary checkpoint.
#include "state.hpp"
#include "vtk_xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace dem {


using namespace vtkxml;

std::vector<std::int32_t> System::coordinationNumbers() const {
    const State& s = *s_;
    const Particles& p = s.p;
    const std::size_t N = p.size();
    std::vector<std::int32_t> coord(N, 0);
    if (s.start.size() == N + 1)
        for (std::size_t i = 0; i < N; ++i)
            for (Index k = s.start[i]; k < s.start[i + 1]; ++k) {
                const Index j = s.nbr[k];
                if (p.radius[i] + p.radius[j] > (p.x[i] - p.x[j]).norm()) {
                    ++coord[i];
                    ++coord[j];
                }
            }
    return coord;
}

void System::writeVTP(const std::string& path, bool binary) const {
    const State& s = *s_;
    const Particles& p = s.p;
    const std::size_t N = p.size();
    const std::vector<std::int32_t> coord = coordinationNumbers();
    std::vector<double> diam(N);
    for (std::size_t i = 0; i < N; ++i) diam[i] = 2.0 * p.radius[i];
    std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
    std::vector<std::int32_t> tags(p.tag.begin(), p.tag.end()), mats(p.material.begin(), p.material.end());
    std::vector<std::int64_t> conn(N), offs(N);
    for (std::size_t i = 0; i < N; ++i) {
        conn[i] = static_cast<std::int64_t>(i);
        offs[i] = static_cast<std::int64_t>(i + 1);
    }
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\">\n  <PolyData>\n    <Piece NumberOfPoints=\""
      << N << "\" NumberOfVerts=\"" << N << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    o << "      <PointData Scalars=\"radius\">\n";
    dataArray(o, "Float64", "radius", 1, p.radius, binary);
    dataArray(o, "Float64", "diameter", 1, diam, binary);
    dataArray(o, "Float64", "velocity", 3, flat(p.v), binary);
    dataArray(o, "Float64", "omega", 3, flat(p.omega), binary);
    dataArray(o, "Float64", "force", 3, flat(p.f), binary);
    dataArray(o, "Int32", "coordination", 1, coord, binary);
    dataArray(o, "Int64", "id", 1, ids, binary);
    dataArray(o, "Int32", "tag", 1, tags, binary);
    dataArray(o, "Int32", "material", 1, mats, binary);
    o << "      </PointData>\n      <Points>\n";
    dataArray(o, "Float64", "Points", 3, flat(p.x), binary);
    o << "      </Points>\n      <Verts>\n";
    dataArray(o, "Int64", "connectivity", 1, conn, binary);
    dataArray(o, "Int64", "offsets", 1, offs, binary);
    o << "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    writeFileAtomically(path, o.str());
}

void System::addToPVD(const std::string& pvdPath, const std::string& vtpFile) {
    State& s = *s_;
    s.pvd.emplace_back(s.time, vtpFile);
    std::ostringstream o;
    o.precision(12);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
    for (const auto& e : s.pvd)
        o << "    <DataSet timestep=\"" << e.first << "\" group=\"\" part=\"0\" file=\"" << e.second << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(pvdPath, o.str());
}

// ---------------------------------------------------------------- checkpoint
namespace {
constexpr char kMagic[8] = {'L', 'I', 'B', 'D', 'E', 'M', 'C', 'K'};
// 1: original; 2: Particles::liquid; 3: OutletRecord::liquid and the wet block (reach, left
// liquid, counters). Versions 1 and 2 are still read (liquid 0 when absent).
// 4: State::wallReachTaken (liquid bridges); 5: the application's note right after the version,
// and the materials (name, E, nu, rho, rigid, coarse graining ratio) after the counts.
constexpr std::uint32_t kVersion = 5;
// OutletRecord before version 3
struct OutletRecordV2 {
    double time;
    GlobalId id;
    double mass;
    double diameter;
    int outlet;
};

struct Writer {
    std::string b;
    template <class T>
    void put(const T& v) {
        b.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    void str(const std::string& s) {
        put<std::uint64_t>(s.size());
        b += s;
    }
    template <class T>
    void vec(const std::vector<T>& v) {
        put<std::uint64_t>(v.size());
        if (!v.empty()) b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
};
struct Reader {
    const std::string& b;
    std::size_t pos = 0;
    std::string file;
    void need(std::size_t n) {
        if (pos + n > b.size()) throw InputError("checkpoint '" + file + "' is truncated");
    }
    template <class T>
    T get() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, b.data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
    std::string str() {
        const auto n = get<std::uint64_t>();
        need(n);
        std::string s = b.substr(pos, n);
        pos += n;
        return s;
    }
    template <class T>
    void vec(std::vector<T>& v) {
        const auto n = get<std::uint64_t>();
        need(n * sizeof(T));
        v.resize(n);
        if (n) std::memcpy(static_cast<void*>(v.data()), b.data() + pos, n * sizeof(T));
        pos += n * sizeof(T);
    }
};
}  // namespace

void System::writeCheckpoint(const std::string& path, const std::string& note) const {
    const State& s = *s_;
    Writer w;
    w.b.append(kMagic, 8);
    w.put(kVersion);
    w.str(note);
    w.str(s.lawName);
    w.put<std::int32_t>(s.nMat);
    w.put<std::int32_t>(s.H);
    for (int m = 0; m < s.materials.size(); ++m) {
        const Material& mat = s.materials[m];
        w.str(mat.name);
        w.put(mat.youngsModulus);
        w.put(mat.poissonRatio);
        w.put(mat.density);
        w.put<std::uint8_t>(mat.rigid);
        w.put(mat.coarseGraining);
    }
    w.put(s.time);
    w.put<std::int64_t>(s.step);
    w.put(s.dt);
    w.put<std::int64_t>(s.nextId);
    w.put<std::int64_t>(s.builds);
    w.put(s.wallDisp);
    w.put<std::uint8_t>(s.needRebuild);
    s.p.forEachArray([&](const auto& a) { w.vec(a); });
    w.vec(s.x0);
    w.put<std::uint8_t>(s.wet ? 1 : 0);
    if (s.wet) {
        w.put(s.wet->pairRange);
        w.put(s.wet->wallRange);
        w.put(s.wet->left);
        w.put<std::uint64_t>(s.wet->detached);
        w.put<std::int64_t>(s.wet->formations);
        w.put<std::int64_t>(s.wet->ruptures);
        w.vec(s.wallReachTaken);
    }
    // particle-particle histories by global ids
    std::vector<ContactRecord> cs = contacts();
    w.put<std::uint64_t>(cs.size());
    for (const ContactRecord& c : cs) {
        w.put<std::int64_t>(c.id1);
        w.put<std::int64_t>(c.id2);
        for (double h : c.history) w.put(h);
    }
    // wall histories by (particle id, wall, feature)
    std::uint64_t nw = 0;
    for (std::size_t q = 0; q < s.wallNear.size(); ++q) nw += s.wallCount[q];
    w.put(nw);
    for (std::size_t q = 0; q < s.wallNear.size(); ++q)
        for (int m = 0; m < s.wallCount[q]; ++m) {
            const WallKey& k = s.wallKeys[q * State::maxWall + m];
            w.put<std::int64_t>(s.p.id[s.wallNear[q]]);
            w.put<std::int32_t>(k.wall);
            w.put<std::uint64_t>(k.feature);
            for (int h = 0; h < s.H; ++h) w.put(s.wallHist[(q * State::maxWall + m) * s.H + h]);
        }
    w.vec(s.outletLog);
    w.vec(s.toRemove);
    w.put<std::uint64_t>(s.inserters.size());
    for (const InserterState& ins : s.inserters) {
        w.put<std::int64_t>(ins.inserted);
        w.put(ins.nextTime);
        w.put<std::uint8_t>(ins.done);
        std::ostringstream r;
        r << ins.rng;
        w.str(r.str());
    }
    writeFileAtomically(path, w.b, true);  // a restart point: durable before its name appears
}

namespace {

std::string readWholeFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("cannot open checkpoint '" + path + "'");
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Checks the magic and the version; leaves r after the version (and the note from version 5).
std::uint32_t readHeader(Reader& r, std::string* note) {
    r.need(8);
    if (std::memcmp(r.b.data(), kMagic, 8) != 0) throw InputError("'" + r.file + "' is not a libDEM checkpoint");
    r.pos = 8;
    const auto version = r.get<std::uint32_t>();
    if (version < 1 || version > kVersion)
        throw InputError("checkpoint '" + r.file + "' has version " + std::to_string(version) +
                         ", this libDEM reads 1 to " + std::to_string(kVersion));
    const std::string n = version >= 5 ? r.str() : std::string();
    if (note) *note = n;
    return version;
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// A restored state that holds a NaN or an impossible value would fail at its first step far from
// the cause (a floating-point trap, or a wrong result): refuse it here, naming the particle.
void checkRestoredParticles(const Particles& p, const std::string& file) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const char* bad = nullptr;
        if (!finite(p.x[i])) bad = "position";
        else if (!finite(p.v[i])) bad = "velocity";
        else if (!finite(p.omega[i])) bad = "angular velocity";
        else if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0)) bad = "radius";
        else if (!(std::isfinite(p.invMass[i]) && p.invMass[i] >= 0)) bad = "mass";
        else if (!(std::isfinite(p.invInertia[i]) && p.invInertia[i] >= 0)) bad = "moment of inertia";
        else if (!(std::isfinite(p.liquid[i]) && p.liquid[i] >= 0)) bad = "film liquid";
        else if (!finite(p.fExt[i]) || !finite(p.torqueExt[i])) bad = "external force";
        if (bad) {
            std::ostringstream m;
            m.precision(6);
            m << "checkpoint '" << file << "' is damaged: particle id " << p.id[i] << " (of " << p.size()
              << ") has the " << bad << " x (" << p.x[i].transpose() << "), v (" << p.v[i].transpose()
              << "), radius " << p.radius[i] << ", film " << p.liquid[i]
              << "; restart from an earlier time";
            throw InputError(m.str());
        }
    }
}

}  // namespace

std::string System::checkpointNote(const std::string& path) {
    const std::string b = readWholeFile(path);
    Reader r{b, 0, path};
    std::string note;
    readHeader(r, &note);
    return note;
}

void System::readCheckpoint(const std::string& path) {
    State& s = *s_;
    if (!s.isSetup) setup();
    const std::string b = readWholeFile(path);
    Reader r{b, 0, path};
    const auto version = readHeader(r, nullptr);
    const std::string law = r.str();
    const int nMat = r.get<std::int32_t>(), H = r.get<std::int32_t>();
    if (law != s.lawName || nMat != s.nMat || H != s.H)
        throw InputError("checkpoint '" + path + "' was written with contact law " + law + ", " +
                         std::to_string(nMat) + " materials and " + std::to_string(H) +
                         " history doubles per contact; this scene has " + s.lawName + ", " +
                         std::to_string(s.nMat) + " and " + std::to_string(s.H));
    if (version >= 5) {
        // the particles' masses and the pair tables of the state follow from these: a scene that
        // restarts with other materials (or in another order) would run a different state
        for (int m = 0; m < nMat; ++m) {
            const std::string name = r.str();
            const double E = r.get<double>(), nu = r.get<double>(), rho = r.get<double>();
            const bool rigid = r.get<std::uint8_t>();
            const double l = r.get<double>();
            const Material& now = s.materials[m];
            std::ostringstream diff;
            diff.precision(10);
            if (name != now.name) diff << "material " << m << " is '" << now.name << "', it was '" << name << "'";
            else if (E != now.youngsModulus) diff << "youngsModulus " << now.youngsModulus << ", it was " << E;
            else if (nu != now.poissonRatio) diff << "poissonRatio " << now.poissonRatio << ", it was " << nu;
            else if (rho != now.density) diff << "density " << now.density << ", it was " << rho;
            else if (rigid != now.rigid) diff << "rigid " << now.rigid << ", it was " << rigid;
            else if (l != now.coarseGraining) diff << "coarseGraining " << now.coarseGraining << ", it was " << l;
            if (!diff.str().empty())
                throw InputError("checkpoint '" + path + "' was written with other materials: in this scene " +
                                 (name == now.name ? "material '" + name + "' has " : std::string()) + diff.str() +
                                 "; a restart needs the materials of the run it continues, in the same order");
        }
    }
    s.time = r.get<double>();
    s.step = r.get<std::int64_t>();
    // the step stays the one this scene's setup() chose from its config: the checkpoint's unless the
    // time step's settings changed, which then apply from here on
    const double dt = r.get<double>();
    if (dt != s.dt) {
        std::ostringstream m;
        m.precision(10);
        m << "restart: time step " << s.dt << " s (the checkpoint's was " << dt << " s)";
        s.log(m.str());
    }
    s.nextId = r.get<std::int64_t>();
    s.builds = r.get<std::int64_t>();
    s.wallDisp = r.get<double>();
    const bool needRebuild = r.get<std::uint8_t>();
    // version 1 files exist with and without the liquid array (it was added before the bump):
    // it is there if the count after `tag` and the one after a double array of that length
    // both equal the particle count (the second would otherwise fall inside x0's data)
    bool hasLiquid = version >= 2;
    s.p.forEachArray([&](auto& a) {
        if (static_cast<const void*>(&a) == static_cast<const void*>(&s.p.liquid)) {
            if (version == 1) {
                const std::size_t n = s.p.id.size();
                std::uint64_t c1 = 0, c2 = 0;
                if (r.pos + 16 + 8 * n <= b.size()) {
                    std::memcpy(&c1, b.data() + r.pos, 8);
                    std::memcpy(&c2, b.data() + r.pos + 8 + 8 * n, 8);
                }
                hasLiquid = c1 == n && c2 == n;
            }
            if (!hasLiquid) {
                s.p.liquid.assign(s.p.id.size(), 0.0);
                return;
            }
        }
        r.vec(a);
    });
    r.vec(s.x0);
    checkRestoredParticles(s.p, path);
    if (version >= 3 && r.get<std::uint8_t>()) {
        const double pairRange = r.get<double>(), wallRange = r.get<double>(), left = r.get<double>();
        const auto detached = r.get<std::uint64_t>();
        const auto formations = r.get<std::int64_t>(), ruptures = r.get<std::int64_t>();
        if (!s.wet)
            throw InputError("checkpoint '" + path + "' holds liquid bridges but this scene's adhesion is not liquidBridge");
        // the list must be rebuilt with the reach it had, so that every bridge is found again
        s.wet->pairRange = s.wet->wallRange = 0.0;
        wetUpdateRange(s, pairRange, wallRange);
        s.wet->left = left;
        s.wet->detached = detached;
        s.wet->formations = formations;
        s.wet->ruptures = ruptures;
        s.wallReachTaken.clear();  // version 3: every particle takes the wall reach
        if (version >= 4) r.vec(s.wallReachTaken);
    }
    // particle-particle histories by global ids; the liquid bridges among them are listed by the
    // build as the one being repeated listed them
    const auto nc = r.get<std::uint64_t>();
    std::vector<GlobalId> pairIds;
    std::vector<double> pairHist;
    std::vector<std::pair<GlobalId, GlobalId>> bridged;
    const int off = s.kernel->adhesionOffset;
    for (std::uint64_t c = 0; c < nc; ++c) {
        const GlobalId a = r.get<std::int64_t>(), bb = r.get<std::int64_t>();
        pairIds.push_back(a);
        pairIds.push_back(bb);
        for (int k = 0; k < H; ++k) pairHist.push_back(r.get<double>());
        if (!std::all_of(pairHist.end() - H, pairHist.end(), [](double v) { return std::isfinite(v); }))
            throw InputError("checkpoint '" + path + "' is damaged: the contact history of particles " +
                             std::to_string(a) + " and " + std::to_string(bb) +
                             " is not finite; restart from an earlier time");
        if (s.wet && H > off && pairHist[c * H + off] > 0.0) bridged.emplace_back(a, bb);
    }
    const double wallDisp = s.wallDisp;
    buildNeighbourListImpl(s, true, &bridged);
    s.wallDisp = wallDisp;
    s.needRebuild = needRebuild;
    std::unordered_map<GlobalId, Index> index;
    for (std::size_t i = 0; i < s.p.size(); ++i) index[s.p.id[i]] = static_cast<Index>(i);
    std::vector<double> h(H);
    for (std::uint64_t c = 0; c < nc; ++c) {
        const GlobalId a = pairIds[2 * c], bb = pairIds[2 * c + 1];
        auto it = index.find(a);
        if (it == index.end()) continue;
        const Index i = it->second;
        for (Index k = s.start[i]; k < s.start[i + 1]; ++k)
            if (s.p.id[s.nbr[k]] == bb) {
                s.active[k] = 1;
                std::copy(pairHist.begin() + c * H, pairHist.begin() + (c + 1) * H,
                          s.hist.begin() + static_cast<std::size_t>(k) * H);
            }
    }
    std::unordered_map<Index, std::size_t> nearPos;
    for (std::size_t q = 0; q < s.wallNear.size(); ++q) nearPos[s.wallNear[q]] = q;
    const auto nw = r.get<std::uint64_t>();
    for (std::uint64_t c = 0; c < nw; ++c) {
        const GlobalId pid = r.get<std::int64_t>();
        const int wall = r.get<std::int32_t>();
        const auto feature = r.get<std::uint64_t>();
        for (int k = 0; k < H; ++k) h[k] = r.get<double>();
        auto it = index.find(pid);
        if (it == index.end()) continue;
        auto q = nearPos.find(it->second);
        if (q == nearPos.end()) continue;
        int& cnt = s.wallCount[q->second];
        if (cnt >= State::maxWall) continue;
        s.wallKeys[q->second * State::maxWall + cnt] = WallKey{wall, feature};
        std::copy(h.begin(), h.end(), s.wallHist.begin() + (q->second * State::maxWall + cnt) * H);
        ++cnt;
    }
    if (version >= 3) {
        r.vec(s.outletLog);
    } else {
        std::vector<OutletRecordV2> old;
        r.vec(old);
        s.outletLog.clear();
        for (const OutletRecordV2& o : old) s.outletLog.push_back(OutletRecord{o.time, o.id, o.mass, o.diameter, o.outlet, 0, 0.0});
    }
    r.vec(s.toRemove);
    s.leaving.assign(s.p.size(), 0);
    for (std::size_t i = 0; i < s.p.size(); ++i)
        if (std::find(s.toRemove.begin(), s.toRemove.end(), s.p.id[i]) != s.toRemove.end()) s.leaving[i] = 1;
    const auto ni = r.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < ni; ++k) {
        const long inserted = r.get<std::int64_t>();
        const double next = r.get<double>();
        const bool done = r.get<std::uint8_t>();
        std::istringstream rs(r.str());
        if (k < s.inserters.size()) {
            s.inserters[k].inserted = inserted;
            s.inserters[k].nextTime = next;
            s.inserters[k].done = done;
            rs >> s.inserters[k].rng;
        }
    }
}

}  // namespace dem
