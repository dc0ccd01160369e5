/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaws::KochHill

Description
    Koch & Hill (2001), J. Fluid Mech. 448:243, as fitted by Benyahia,
    Syamlal & O'Brien (2006), Powder Technol. 162:166;
    Re = eps rho ur d/(2 mu), phi = 1 - eps

SourceFiles
    KochHill.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_KochHillDragLaw_H
#define wetDEM_KochHillDragLaw_H

#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{

class KochHill
:
    public dragLaw
{
public:

    TypeName("KochHill");

    scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const override;
};

} // End namespace dragLaws
} // End namespace wetDEM
} // End namespace Foam

#endif
