#include "SchillerNaumann.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace Foam
{
namespace wetDEM
{
namespace dragLaws
{
    defineTypeNameAndDebug(SchillerNaumann, 0);
    addToRunTimeSelectionTable(dragLaw, SchillerNaumann, word);
}
}
}

using Foam::scalar;
using Foam::constant::mathematical::pi;


scalar Foam::wetDEM::dragLaws::SchillerNaumann::beta
(
    scalar d, scalar, scalar ur, scalar rho, scalar mu
) const
{
    const scalar Re = rho*ur*d/mu;
    // beta = 1/2 rho Cd (pi d^2/4) ur, written so that Re -> 0 is finite
    const scalar f = Re < 1000 ? 1 + 0.15*std::pow(Re, 0.687) : 0.44*Re/24;
    return 3*pi*mu*d*f;
}
