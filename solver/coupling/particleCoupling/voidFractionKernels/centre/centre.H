/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::voidFractionKernels::centre

Description
    The whole volume of a particle in the cell of its centre. A particle
    that alone fills its cell beyond 1 - epsMin cannot be represented (the
    coupling stops at it): use divided or smoothed for particles as large
    as cells.

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_centreKernel_H
#define wetDEM_centreKernel_H

#include "voidFractionKernel.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{

class centre
:
    public voidFractionKernel
{
public:

    TypeName("centre");

    centre
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const demCloud& cloud
    );

    bool wholeInOneCell() const override { return true; }
};

} // End namespace voidFractionKernels
} // End namespace wetDEM
} // End namespace Foam

#endif
