/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    The guard around demCloud's calls of libDEM: every exception libDEM (or
    the C++ library) throws becomes an OpenFOAM fatal error that names
    constant/demProperties and what was being done, so that no error ends
    as an unhandled exception that loses the log.

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_demCloudGuarded_H
#define wetDEM_demCloudGuarded_H

#include "dictionary.H"
#include "error.H"
#include "dem/errors.hpp"

#include <exception>
#include <functional>
#include <string>

namespace Foam
{
namespace wetDEM
{

// libDEM's own errors become OpenFOAM fatal errors naming the file;
// before the first step (atStart) every error is an input error
// during the run (atStart false) a StabilityError first calls onStop
// (writes the failing state for inspection) and names the last good one
template<class Fn>
inline void guarded
(
    const Foam::dictionary& dict,
    const char* what,
    Fn&& fn,
    bool atStart = true,
    const std::function<std::string()>& onStop = nullptr
)
{
    try
    {
        fn();
    }
    catch (const dem::InputError& e)
    {
        FatalIOErrorInFunction(dict)
            << "In " << dict.name() << " (" << what << "): " << e.what()
            << Foam::exit(Foam::FatalIOError);
    }
    catch (const dem::StabilityError& e)
    {
        if (atStart)
        {
            FatalIOErrorInFunction(dict)
                << "In " << dict.name() << " (" << what << "): " << e.what()
                << Foam::exit(Foam::FatalIOError);
        }
        const std::string where = onStop ? onStop() : std::string();
        FatalErrorInFunction
            << "DEM stopped (" << what << "): " << e.what() << Foam::nl
            << where.c_str() << Foam::exit(Foam::FatalError);
    }
    catch (const std::exception& e)
    {
        // anything else libDEM (or the C++ library: std::bad_alloc)
        // throws: never an unhandled exception that loses the log
        if (atStart)
        {
            FatalIOErrorInFunction(dict)
                << "In " << dict.name() << " (" << what << "): " << e.what()
                << Foam::exit(Foam::FatalIOError);
        }
        FatalErrorInFunction
            << "DEM stopped (" << what << "): " << e.what()
            << Foam::exit(Foam::FatalError);
    }
}

} // End namespace wetDEM
} // End namespace Foam

#endif
