#include "KochHill.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{
    defineTypeNameAndDebug(KochHill, 0);
    addToRunTimeSelectionTable(dragLaw, KochHill, word);
}
}
}

using Foam::scalar;
using Foam::constant::mathematical::pi;


scalar Foam::wetDEM::dragLaws::KochHill::beta
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
) const
{
    // Koch & Hill (2001), J. Fluid Mech. 448:243, as fitted by Benyahia,
    // Syamlal & O'Brien (2006), Powder Technol. 162:166: the normalised
    // force F_KH(phi, Re) = F0 + F3 Re/2, Re = eps rho ur d/(2 mu), is the
    // total fluid force on a sphere over the Stokes drag at the superficial
    // slip eps ur (its dense limit 10 phi/eps^3 is Carman-Kozeny's bed);
    // the drag of Model A excludes the mean pressure gradient's share
    // (1 - eps), so F_d = eps F_total = 3 pi mu d eps^2 ur F_KH (Benyahia
    // et al. 2006: beta_V = 18 mu eps^2 phi F_KH/d^2 per unit volume)
    const scalar phi = std::min(std::max(1 - eps, 0.0), 0.64);
    const scalar Re = eps*rho*ur*d/(2*mu);
    scalar F0;
    if (phi < 0.4)
    {
        F0 = (1 + 3*std::sqrt(phi/2) + 135.0/64*phi*std::log(std::max(phi, 1e-12))
              + 16.14*phi)
            /(1 + 0.681*phi - 8.48*phi*phi + 8.16*phi*phi*phi);
    }
    else
    {
        F0 = 10*phi/std::pow(eps, 3);
    }
    const scalar F3 = 0.0673 + 0.212*phi + 0.0232/std::pow(eps, 5);
    const scalar F = F0 + 0.5*F3*Re;
    return 3*pi*mu*d*eps*eps*F;
}
