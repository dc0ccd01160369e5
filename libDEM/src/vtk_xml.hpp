// The pieces of the built-in VTK XML writer shared by the .vtp outputs (particles: io.cpp,
// contact network: contact_network.cpp): inline base64 data arrays as the VTK File Formats
// document describes them (Kitware, "VTK XML formats": a UInt32 byte count, then the data, the
// whole base64-encoded). Files are written with dem::writeFileAtomically.
#pragma once

#include "dem/atomic_file.hpp"
#include "dem/errors.hpp"
#include "dem/types.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace dem {
namespace vtkxml {

inline std::string base64(const std::vector<unsigned char>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += t[(v >> 6) & 63];
        out += t[v & 63];
    }
    if (i < in.size()) {
        unsigned v = in[i] << 16;
        if (i + 1 < in.size()) v |= in[i + 1] << 8;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

template <class T>
void dataArray(std::ostringstream& o, const char* type, const char* name, int comps, const std::vector<T>& v,
               bool binary) {
    o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << comps
      << "\" format=\"" << (binary ? "binary" : "ascii") << "\">\n";
    const std::size_t nbytes = v.size() * sizeof(T);
    if (binary) {
        std::vector<unsigned char> buf(4 + nbytes);
        const std::uint32_t n32 = static_cast<std::uint32_t>(nbytes);
        std::memcpy(buf.data(), &n32, 4);
        if (nbytes) std::memcpy(buf.data() + 4, v.data(), nbytes);
        o << base64(buf) << "\n";
    } else {
        o.precision(17);
        for (const T& x : v) o << x << " ";
        o << "\n";
    }
    o << "        </DataArray>\n";
}

inline std::vector<double> flat(const std::vector<Vec3>& a) {
    std::vector<double> f(3 * a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int d = 0; d < 3; ++d) f[3 * i + d] = a[i][d];
    return f;
}

}  // namespace vtkxml
}  // namespace dem
