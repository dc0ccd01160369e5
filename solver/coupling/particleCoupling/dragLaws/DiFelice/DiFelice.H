/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaws::DiFelice

Description
    Di Felice (1994), Int. J. Multiphase Flow 20:153:
        F = 1/2 rho Cd A eps^2 ur^2 eps^-chi, Cd = (0.63 + 4.8 Re^-1/2)^2,
        Re = eps rho ur d/mu, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_DiFeliceDragLaw_H
#define wetDEM_DiFeliceDragLaw_H

#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{

class DiFelice
:
    public dragLaw
{
public:

    TypeName("DiFelice");

    scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const override;
};

} // End namespace dragLaws
} // End namespace wetDEM
} // End namespace Foam

#endif
