#include "Beetstra.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{
    defineTypeNameAndDebug(Beetstra, 0);
    addToRunTimeSelectionTable(dragLaw, Beetstra, word);
}
}
}

using Foam::scalar;
using Foam::constant::mathematical::pi;


scalar Foam::wetDEM::dragLaws::Beetstra::beta
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
) const
{
    // Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53:489, eq. (9)
    // for monodisperse arrays (lattice-Boltzmann fit, 0.1 <= phi <= 0.6,
    // Re <= 1000): the drag (the force less the mean pressure gradient's
    // share) over the Stokes drag at the superficial slip eps ur,
    //   F = 10 phi/eps^2 + eps^2 (1 + 1.5 phi^1/2)
    //     + 0.413 Re/(24 eps^2) (1/eps + 3 phi eps + 8.4 Re^-0.343)
    //                           /(1 + 10^(3 phi) Re^-(1 + 4 phi)/2),
    // Re = eps rho ur d/mu; F_d = 3 pi mu d eps ur F
    const scalar phi = std::max(1 - eps, 0.0);
    const scalar Re = eps*rho*ur*d/mu;
    const scalar F0 = 10*phi/(eps*eps) + eps*eps*(1 + 1.5*std::sqrt(phi));
    scalar F1 = 0;
    if (Re > 1e-12)
    {
        F1 = 0.413*Re/(24*eps*eps)
            *(1/eps + 3*phi*eps + 8.4*std::pow(Re, -0.343))
            /(1 + std::pow(10.0, 3*phi)*std::pow(Re, -0.5*(1 + 4*phi)));
    }
    return 3*pi*mu*d*eps*(F0 + F1);
}
