/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::dragLaw

Description
    A drag law for one sphere: beta() returns the coefficient beta [kg/s]
    of the drag force F = beta (U - u_p) on a particle of diameter d in
    fluid of fraction eps, density rho, dynamic viscosity mu, at slip speed
    ur. The force is the drag of Model A (Zhou et al. 2010): the pressure
    gradient of the flow is a separate force (-V_p grad p).

    Selected by the keyword 'drag' in couplingProperties/momentumExchange
    (type particles); an unknown name lists the valid ones. The laws (each
    with its formula and source in its header):

        SchillerNaumann  a single sphere (eps ignored)
        DiFelice         Di Felice (1994), a suspension
        Gidaspow         Ergun (1952) below eps 0.8, Wen & Yu (1966) above
        KochHill         Koch & Hill (2001), Benyahia et al. (2006) fit
        Beetstra         Beetstra, van der Hoef & Kuipers (2007)

    In a packed bed at Re -> 0 (eps 0.4) Ergun gives 12.5, Beetstra 15.1
    and Koch-Hill 15.0 times the Stokes drag 3 pi mu d ur: Beetstra and
    Koch-Hill follow Carman-Kozeny (180 in place of Ergun's 150).

    A law has no parameters and no state: the coupling calls beta() once
    per particle and step (one virtual call), at the particle's diameter
    (a coarse-grained parcel: its particles' diameter, see particleCoupling).

Usage
    \verbatim
    momentumExchange
    {
        type    particles;
        drag    Beetstra;   // SchillerNaumann | DiFelice | Gidaspow | KochHill | Beetstra
    }
    \endverbatim

SourceFiles
    dragLaw.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_dragLaw_H
#define wetDEM_dragLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace wetDEM
{

class dragLaw
{
public:

    TypeName("dragLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragLaw,
        word,
        (),
        ()
    );

    dragLaw() = default;

    //- The law named by the keyword drag of dict (default DiFelice)
    static autoPtr<dragLaw> New(const dictionary& dict);

    //- The law of that name (for tools: dragLawValue)
    static autoPtr<dragLaw> New(const word& name);

    //- The names of the laws, sorted
    static wordList names();

    virtual ~dragLaw() = default;

    //- The drag coefficient beta [kg/s] of one sphere
    virtual scalar beta
    (
        scalar d, scalar eps, scalar ur, scalar rho, scalar mu
    ) const = 0;
};

} // End namespace wetDEM
} // End namespace Foam

#endif
