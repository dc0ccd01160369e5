/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaws::Beetstra

Description
    Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53:489, eq. (9),
    for monodisperse arrays (lattice-Boltzmann fit, 0.1 <= phi <= 0.6,
    Re <= 1000); Re = eps rho ur d/mu, phi = 1 - eps

SourceFiles
    Beetstra.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_BeetstraDragLaw_H
#define wetDEM_BeetstraDragLaw_H

#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{

class Beetstra
:
    public dragLaw
{
public:

    TypeName("Beetstra");

    scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const override;
};

} // End namespace dragLaws
} // End namespace wetDEM
} // End namespace Foam

#endif
