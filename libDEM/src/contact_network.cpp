// The contact network: System::contactNetwork (the law's evaluation is in
// contact_network_kernel.hpp), its statistics, and its .vtp output (lines between the centres).
#include "dem/contact_network.hpp"

#include "state.hpp"
#include "vtk_xml.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

std::vector<NetworkContact> System::contactNetwork(const Region* within) const {
    std::vector<NetworkContact> out;
    const State& s = *s_;
    if (s.isSetup && s.kernel) s.kernel->network(s, within, out);
    return out;
}

NetworkStatistics networkStatistics(const std::vector<NetworkContact>& contacts, double weight) {
    if (!(weight > 0.0)) throw InputError("networkStatistics: the reference weight must be > 0, got " +
                                          std::to_string(weight));
    NetworkStatistics st;
    double sum = 0.0, maxF = 0.0, bridgeSum = 0.0, contactSum = 0.0;
    for (const NetworkContact& c : contacts) {
        if (c.bridge) ++st.bridges;
        bridgeSum += std::abs(c.bridgeForce);
        if (!(c.overlap > 0.0)) continue;
        ++st.contacts;
        if (c.id2 < 0) ++st.wallContacts;
        const double f = std::max(c.normalForce, 0.0);
        sum += f;
        maxF = std::max(maxF, c.normalForce);
    }
    contactSum = sum;
    if (st.contacts > 0) {
        const double mean = sum / st.contacts;
        double strong = 0.0;
        long nStrong = 0;
        for (const NetworkContact& c : contacts)
            if (c.overlap > 0.0 && c.normalForce > mean) {
                strong += c.normalForce;
                ++nStrong;
            }
        st.meanNormal = mean / weight;
        st.maxNormal = maxF / weight;
        st.strongShare = sum > 0.0 ? strong / sum : 0.0;
        st.strongFraction = static_cast<double>(nStrong) / st.contacts;
    }
    st.bridgeShare = bridgeSum + contactSum > 0.0 ? bridgeSum / (bridgeSum + contactSum) : 0.0;
    return st;
}

void writeContactNetworkVTP(const std::string& path, const std::vector<NetworkContact>& contacts, bool binary) {
    using namespace vtkxml;
    const std::size_t n = contacts.size();
    std::vector<Vec3> pts(2 * n), point(n), normal(n);
    std::vector<double> fn(n), ft(n), fb(n), overlap(n);
    std::vector<std::int64_t> id1(n), id2(n), conn(2 * n), offs(n);
    std::vector<std::int32_t> wall(n), bridged(n);
    for (std::size_t k = 0; k < n; ++k) {
        const NetworkContact& c = contacts[k];
        pts[2 * k] = c.x1;
        pts[2 * k + 1] = c.x2;
        point[k] = c.point;
        normal[k] = c.normal;
        fn[k] = c.normalForce;
        ft[k] = c.tangentialForce;
        fb[k] = c.bridgeForce;
        overlap[k] = c.overlap;
        id1[k] = c.id1;
        id2[k] = c.id2;
        wall[k] = c.wall;
        bridged[k] = c.bridge ? 1 : 0;
        conn[2 * k] = static_cast<std::int64_t>(2 * k);
        conn[2 * k + 1] = static_cast<std::int64_t>(2 * k + 1);
        offs[k] = static_cast<std::int64_t>(2 * k + 2);
    }
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\">\n  <PolyData>\n    <Piece NumberOfPoints=\""
      << 2 * n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    o << "      <CellData Scalars=\"normalForce\">\n";
    dataArray(o, "Float64", "normalForce", 1, fn, binary);
    dataArray(o, "Float64", "tangentialForce", 1, ft, binary);
    dataArray(o, "Float64", "bridgeForce", 1, fb, binary);
    dataArray(o, "Float64", "overlap", 1, overlap, binary);
    dataArray(o, "Int64", "id1", 1, id1, binary);
    dataArray(o, "Int64", "id2", 1, id2, binary);
    dataArray(o, "Int32", "wall", 1, wall, binary);
    dataArray(o, "Int32", "bridge", 1, bridged, binary);
    dataArray(o, "Float64", "contactPoint", 3, flat(point), binary);
    dataArray(o, "Float64", "normal", 3, flat(normal), binary);
    o << "      </CellData>\n      <Points>\n";
    dataArray(o, "Float64", "Points", 3, flat(pts), binary);
    o << "      </Points>\n      <Lines>\n";
    dataArray(o, "Int64", "connectivity", 1, conn, binary);
    dataArray(o, "Int64", "offsets", 1, offs, binary);
    o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    writeFileAtomically(path, o.str());
}

}  // namespace dem
