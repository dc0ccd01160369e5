/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaws::SchillerNaumann

Description
    A single sphere, eps ignored (Schiller & Naumann 1933):
        Cd = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above,
        Re = rho ur d/mu

SourceFiles
    SchillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_SchillerNaumannDragLaw_H
#define wetDEM_SchillerNaumannDragLaw_H

#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{

class SchillerNaumann
:
    public dragLaw
{
public:

    TypeName("SchillerNaumann");

    scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const override;
};

} // End namespace dragLaws
} // End namespace wetDEM
} // End namespace Foam

#endif
