/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::voidFractionKernels::divided

Description
    19 sub-points of equal volume per sphere, each in its cell: the points
    of a cubic lattice of spacing 2/3 radius inside the unit sphere. A
    sphere whose sub-points all lie inside its (convex) cell goes whole into
    it without a search; a sub-point outside the mesh counts to the
    centre's cell.

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_dividedKernel_H
#define wetDEM_dividedKernel_H

#include "voidFractionKernel.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{

class divided
:
    public voidFractionKernel
{
    //- Unit-sphere sub-points
    std::vector<dem::Vec3> stencil_;
    //- Largest distance of a sub-point from the centre, in radii
    scalar stencilRadius_ = 0;

    //- Smallest distance from x to the face planes of cell c (inside > 0)
    scalar insideDistance(const point& x, label c) const;

public:

    TypeName("divided");

    divided
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const demCloud& cloud
    );

    void appendWeights
    (
        label i,
        label c,
        std::vector<label>& cells,
        std::vector<scalar>& weights
    ) const override;
};

} // End namespace voidFractionKernels
} // End namespace wetDEM
} // End namespace Foam

#endif
