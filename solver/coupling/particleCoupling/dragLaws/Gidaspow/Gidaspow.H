/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaws::Gidaspow

Description
    Gidaspow (1994): Ergun (1952) for eps < 0.8, Wen & Yu (1966) above;
    per unit volume beta_v, per particle beta_v V_p/(1-eps)

SourceFiles
    Gidaspow.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_GidaspowDragLaw_H
#define wetDEM_GidaspowDragLaw_H

#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{

class Gidaspow
:
    public dragLaw
{
public:

    TypeName("Gidaspow");

    scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const override;
};

} // End namespace dragLaws
} // End namespace wetDEM
} // End namespace Foam

#endif
