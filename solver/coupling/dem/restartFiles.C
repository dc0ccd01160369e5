#include "restartFiles.H"
#include "dem/atomic_file.hpp"
#include "dem/errors.hpp"

#include <fstream>
#include <sstream>


void Foam::wetDEM::writePVD(const fileName& path, const pvdSeries& series)
{
    std::ostringstream o;
    o.precision(12);
    o   << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\""
        << " version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& e : series)
    {
        o   << "    <DataSet timestep=\"" << e.first << "\" group=\"\""
            << " part=\"0\" file=\"" << e.second.c_str() << "\"/>\n";
    }
    o   << "  </Collection>\n</VTKFile>\n";
    dem::writeFileAtomically(path, o.str());
}


void Foam::wetDEM::readPVD
(
    const fileName& path,
    scalar tmax,
    pvdSeries& kept,
    pvdSeries* dropped
)
{
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
    {
        const auto ts = line.find("timestep=\"");
        const auto fs = line.find("file=\"");
        if (ts == std::string::npos || fs == std::string::npos)
        {
            continue;
        }
        const double t = std::stod(line.substr(ts + 10));
        const auto fe = line.find('"', fs + 6);
        const std::pair<scalar, fileName> e
        (
            t, fileName(line.substr(fs + 6, fe - fs - 6))
        );
        if (t <= tmax)
        {
            kept.append(e);
        }
        else if (dropped)
        {
            dropped->append(e);
        }
    }
}


std::string Foam::wetDEM::trimRowsAfter
(
    const fileName& path,
    scalar tmax,
    label timeColumn
)
{
    std::ifstream in(path);
    if (!in)
    {
        return std::string();
    }
    std::ostringstream kept;
    std::string line, last;
    while (std::getline(in, line))
    {
        std::istringstream ls(line);
        double t = 0;
        for (label c = 0; c <= timeColumn && ls; ++c)
        {
            ls >> t;
        }
        const bool row = !line.empty() && line[0] != '#';
        if (!row || !ls || t <= tmax)
        {
            kept << line << '\n';
            if (row)
            {
                last = line;
            }
        }
    }
    in.close();
    dem::writeFileAtomically(path, kept.str());
    return last;
}


void Foam::wetDEM::checkAppended(OFstream& os)
{
    os.flush();
    if (!os.good() || !os.stdStream().good())
    {
        throw dem::WriteError
        (
            "appending to '" + os.name() + "' failed (disk full or a file-size"
            " limit?): its last row is incomplete"
        );
    }
}
