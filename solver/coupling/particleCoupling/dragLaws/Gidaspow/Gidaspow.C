#include "Gidaspow.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{
    defineTypeNameAndDebug(Gidaspow, 0);
    addToRunTimeSelectionTable(dragLaw, Gidaspow, word);
}
}
}

using Foam::scalar;
using Foam::constant::mathematical::pi;


scalar Foam::wetDEM::dragLaws::Gidaspow::beta
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
) const
{
    const scalar Vp = pi/6*d*d*d;
    const scalar phi = std::max(1 - eps, 1e-12);
    scalar betaV;
    if (eps < 0.8)
    {
        // Ergun (1952) per unit volume
        betaV = 150*phi*phi*mu/(eps*d*d) + 1.75*phi*rho*ur/d;
    }
    else
    {
        // Wen & Yu (1966): 3/4 Cd eps phi rho ur/d eps^-2.65, Re = eps rho ur d/mu
        const scalar Re = eps*rho*ur*d/mu;
        const scalar CdUr = Re < 1000
            ? 24*mu/(eps*rho*d)*(1 + 0.15*std::pow(Re, 0.687))
            : 0.44*ur;
        betaV = 0.75*CdUr*eps*phi*rho/d*std::pow(eps, -2.65);
    }
    return betaV*Vp/phi;
}
