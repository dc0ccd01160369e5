/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    What a DEM checkpoint (<time>/dem/state.bin) records of the case that
    wrote it, and the check of a restart against it.

    The record is constant/demProperties as read (includes expanded), kept
    in the checkpoint as its note. On restart the case's demProperties is
    compared with it keyword by keyword, and each difference is either

    - refused: the particles' state depends on it, so the change would have
      no effect while the log echoed the new value, or would give a wrong
      state: materials (names, their order, E, nu, rho, rigid), contactModel,
      injections (sizes, counts, regions, rates, seeds), walls, outlets,
      gates, output/tracerLayers, and the liquid's waterContent, basis and
      liquidDensity (the films are in the state); or
    - applied from the restart on, with a line in the log: pairs (friction,
      restitution, rolling, ...), timeStep, skin, threads, maxOverlapRatio,
      the other output keywords, the liquid's force parameters
      (surfaceTension, viscosity, contact angles, capillary, minGap, ...)
      and contactNetwork.

SourceFiles
    caseRecord.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_caseRecord_H
#define wetDEM_caseRecord_H

#include "dictionary.H"
#include "DynamicList.H"

#include <string>

namespace Foam
{
namespace wetDEM
{

//- A keyword whose value differs between a checkpoint's record and the case
struct caseChange
{
    //- Its path in demProperties, e.g. materials/steel/rho
    std::string keyword;
    //- The values as text ("(absent)" where the keyword is missing)
    std::string was, now;
    //- Whether a restart applies it (else the state depends on it)
    bool applied;
};

//- The record of a case: its demProperties as text
std::string caseRecord(const dictionary& demProperties);

//- Whether a restart applies a change of the keyword (a path as in
//  caseChange) or must refuse it
bool appliedOnRestart(const std::string& keyword);

//- The differences of the case's demProperties from a record
DynamicList<caseChange> compareCaseRecord
(
    const std::string& record,
    const dictionary& demProperties
);

} // End namespace wetDEM
} // End namespace Foam

#endif
