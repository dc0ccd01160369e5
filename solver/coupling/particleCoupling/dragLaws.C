#include "dragLaws.H"
#include "mathematicalConstants.H"

#include <cmath>

using Foam::scalar;
using Foam::constant::mathematical::pi;

scalar Foam::wetDEM::SchillerNaumannDrag
(
    scalar d, scalar, scalar ur, scalar rho, scalar mu
)
{
    const scalar Re = rho*ur*d/mu;
    // beta = 1/2 rho Cd (pi d^2/4) ur, written so that Re -> 0 is finite
    const scalar f = Re < 1000 ? 1 + 0.15*std::pow(Re, 0.687) : 0.44*Re/24;
    return 3*pi*mu*d*f;
}


scalar Foam::wetDEM::DiFeliceDrag
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
)
{
    const scalar Re = std::max(eps*rho*ur*d/mu, 1e-12);
    const scalar chi = 3.7 - 0.65*std::exp(-0.5*Foam::sqr(1.5 - std::log10(Re)));
    // F = 1/2 rho Cd (pi d^2/4) eps^2 ur^2 eps^-chi = beta ur with
    // Cd ur = (0.63 sqrt(ur) + 4.8 sqrt(mu/(eps rho d)))^2: finite at ur = 0
    const scalar sqrtCdUr = 0.63*std::sqrt(ur) + 4.8*std::sqrt(mu/(eps*rho*d));
    return 0.125*pi*d*d*rho*Foam::sqr(sqrtCdUr)*std::pow(eps, 2 - chi);
}


scalar Foam::wetDEM::GidaspowDrag
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
)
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


scalar Foam::wetDEM::KochHillDrag
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
)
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


scalar Foam::wetDEM::BeetstraDrag
(
    scalar d, scalar eps, scalar ur, scalar rho, scalar mu
)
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


Foam::wetDEM::dragLaw Foam::wetDEM::selectDragLaw(const word& name)
{
    if (name == "SchillerNaumann") return &SchillerNaumannDrag;
    if (name == "DiFelice") return &DiFeliceDrag;
    if (name == "Gidaspow") return &GidaspowDrag;
    if (name == "KochHill") return &KochHillDrag;
    if (name == "Beetstra") return &BeetstraDrag;
    return nullptr;
}


const Foam::wordList& Foam::wetDEM::dragLawNames()
{
    static const wordList names({"SchillerNaumann", "DiFelice", "Gidaspow", "KochHill", "Beetstra"});
    return names;
}
