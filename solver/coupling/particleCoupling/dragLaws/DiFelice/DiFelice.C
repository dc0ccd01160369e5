#include "DiFelice.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragLaw, DiFelice, word);
}
}
}

using Foam::scalar;
using Foam::constant::mathematical::pi;


scalar Foam::wetDEM::dragLaws::DiFelice::beta
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
) const
{
    const scalar Re = std::max(eps*rho*ur*d/mu, 1e-12);
    const scalar chi = 3.7 - 0.65*std::exp(-0.5*Foam::sqr(1.5 - std::log10(Re)));
    // F = 1/2 rho Cd (pi d^2/4) eps^2 ur^2 eps^-chi = beta ur with
    // Cd ur = (0.63 sqrt(ur) + 4.8 sqrt(mu/(eps rho d)))^2: finite at ur = 0
    const scalar sqrtCdUr = 0.63*std::sqrt(ur) + 4.8*std::sqrt(mu/(eps*rho*d));
    return 0.125*pi*d*d*rho*Foam::sqr(sqrtCdUr)*std::pow(eps, 2 - chi);
}
