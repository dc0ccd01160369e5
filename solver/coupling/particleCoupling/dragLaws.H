/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    Drag laws for one sphere: each returns the coefficient beta [kg/s] of the
    drag force F = beta (U - u_p) on a particle of diameter d in fluid of
    fraction eps, density rho, dynamic viscosity mu, at slip speed ur.
    The force is the drag of Model A (Zhou et al. 2010): the pressure
    gradient of the flow is a separate force (-V_p grad p).

    SchillerNaumann  single sphere, eps ignored (Schiller & Naumann 1933):
        Cd = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above, Re = rho ur d/mu
    DiFelice         Di Felice (1994), Int. J. Multiphase Flow 20:153:
        F = 1/2 rho Cd A eps^2 ur^2 eps^-chi, Cd = (0.63 + 4.8 Re^-1/2)^2,
        Re = eps rho ur d/mu, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)
    Gidaspow         Gidaspow (1994): Ergun (1952) for eps < 0.8, Wen & Yu
        (1966) above; per unit volume beta_v, per particle beta_v V_p/(1-eps)
    KochHill         Koch & Hill (2001), J. Fluid Mech. 448:243, Benyahia et
        al. (2006) fit; Re = eps rho ur d/(2 mu), phi = 1 - eps
    Beetstra         Beetstra, van der Hoef & Kuipers (2007), AIChE J.
        53:489, eq. (9); Re = eps rho ur d/mu, phi = 1 - eps

    In a packed bed at Re -> 0 (eps 0.4) Ergun gives 12.5, Beetstra 15.1
    and Koch-Hill 15.0 times the Stokes drag 3 pi mu d ur: Beetstra and
    Koch-Hill follow Carman-Kozeny (180 in place of Ergun's 150).

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_dragLaws_H
#define wetDEM_dragLaws_H

#include "scalar.H"
#include "word.H"
#include "wordList.H"

namespace Foam
{
namespace wetDEM
{

typedef scalar (*dragLaw)
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
);

scalar SchillerNaumannDrag(scalar d, scalar eps, scalar ur, scalar rho, scalar mu);
scalar DiFeliceDrag(scalar d, scalar eps, scalar ur, scalar rho, scalar mu);
scalar GidaspowDrag(scalar d, scalar eps, scalar ur, scalar rho, scalar mu);
scalar KochHillDrag(scalar d, scalar eps, scalar ur, scalar rho, scalar mu);
scalar BeetstraDrag(scalar d, scalar eps, scalar ur, scalar rho, scalar mu);

//- The law for a keyword; nullptr if unknown (see dragLawNames)
dragLaw selectDragLaw(const word& name);
const wordList& dragLawNames();

} // End namespace wetDEM
} // End namespace Foam

#endif
