/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    The DEM's output files that a run continues on restart: tables with one
    row per time (demStatistics.dat, networkStatistics.dat, archEvents.dat)
    and ParaView series (.pvd), and the check of an appended table. A restart from time t keeps what was written
    up to t and drops the rest, so that the continued run writes each time
    once, as an uninterrupted run does.

SourceFiles
    restartFiles.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_restartFiles_H
#define wetDEM_restartFiles_H

#include "fileName.H"
#include "OFstream.H"
#include "DynamicList.H"

#include <string>
#include <utility>

namespace Foam
{
namespace wetDEM
{

//- A ParaView series: (time, file relative to the .pvd's folder)
typedef DynamicList<std::pair<scalar, fileName>> pvdSeries;

//- Write the series to path, atomically (a .tmp renamed; a failure throws
//  dem::WriteError and leaves the file as it was)
void writePVD(const fileName& path, const pvdSeries& series);

//- Read the series in path (none: empty); the entries with time <= tmax
//  are appended to kept, the later ones to dropped (if given)
void readPVD
(
    const fileName& path,
    scalar tmax,
    pvdSeries& kept,
    pvdSeries* dropped = nullptr
);

//- Keep the comment lines ('#') and the rows of the table in path whose
//  time (the number in column timeColumn, 0-based) is <= tmax; the file is
//  rewritten atomically (dem::WriteError on failure). Returns the last row
//  kept ("" for none).
std::string trimRowsAfter
(
    const fileName& path,
    scalar tmax,
    label timeColumn = 0
);

//- Flush a table that rows are appended to and throw dem::WriteError
//  naming it when a row could not be written (disk full, size limit)
void checkAppended(OFstream& os);

} // End namespace wetDEM
} // End namespace Foam

#endif
