/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Application
    dragLawValue

Description
    Prints the drag coefficient beta [kg/s] (F = beta (U - u_p), Model A)
    of one of the coupling's drag laws (solver/coupling/particleCoupling/
    dragLaws/, selected as the solver selects them) for one sphere, so that tests can check each law against
    its published formula (tests/dragLaws.sh).

Usage
    \verbatim
    dragLawValue -law Beetstra -d 1e-3 -eps 0.4 -ur 0.05 -rho 1000 -mu 2e-3
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IOstreams.H"
#include "dragLaw.H"

#include <cstdio>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addNote("The drag coefficient beta [kg/s] of one sphere");
    argList::addOption("law", "word", "drag law");
    argList::addOption("d", "scalar", "particle diameter [m]");
    argList::addOption("eps", "scalar", "fluid fraction (0, 1]");
    argList::addOption("ur", "scalar", "slip speed |U - u_p| [m/s]");
    argList::addOption("rho", "scalar", "fluid density [kg/m3]");
    argList::addOption("mu", "scalar", "dynamic viscosity [Pa s]");
    argList args(argc, argv, false, false, false);

    for (const word opt : {"law", "d", "eps", "ur", "rho", "mu"})
    {
        if (!args.found(opt))
        {
            FatalErrorInFunction
                << "option -" << opt << " is missing (see -help)" << exit(FatalError);
        }
    }
    const word law(args.get<word>("law"));
    if (!wetDEM::dragLaw::names().found(law))
    {
        FatalErrorInFunction
            << "-law " << law << " is not valid. Valid drag laws are "
            << wetDEM::dragLaw::names() << exit(FatalError);
    }
    const autoPtr<wetDEM::dragLaw> f(wetDEM::dragLaw::New(law));
    const scalar d = args.get<scalar>("d");
    const scalar eps = args.get<scalar>("eps");
    const scalar ur = args.get<scalar>("ur");
    const scalar rho = args.get<scalar>("rho");
    const scalar mu = args.get<scalar>("mu");
    if (d <= 0 || eps <= 0 || eps > 1 || ur < 0 || rho <= 0 || mu <= 0)
    {
        FatalErrorInFunction
            << "out of range: need d > 0, 0 < eps <= 1, ur >= 0, rho > 0, mu > 0"
            << exit(FatalError);
    }
    std::printf("beta %.17g\n", f->beta(d, eps, ur, rho, mu));
    return 0;
}
