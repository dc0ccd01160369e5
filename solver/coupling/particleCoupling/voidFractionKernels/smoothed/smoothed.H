/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::voidFractionKernels::smoothed

Description
    The centre kernel, then one implicit diffusion step of length
    L = smoothLength x (mean particle diameter) of the cell fields:
        f - L^2 laplacian(f) = f_centre
    conservative (zero-gradient walls), and self-adjoint, so that the cell
    fields are mapped to the particles through the same diffusion that
    spreads the particles over the cells.

SourceFiles
    smoothed.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_smoothedKernel_H
#define wetDEM_smoothedKernel_H

#include "voidFractionKernel.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{

class smoothed
:
    public voidFractionKernel
{
    //- The diffusion length in mean particle diameters
    scalar smoothLength_;

    //- The diffusion length [m] from the particles at hand
    scalar length() const;

    template<class Type>
    void smoothField(GeometricField<Type, fvPatchField, volMesh>& f) const;

public:

    TypeName("smoothed");

    smoothed
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const demCloud& cloud
    );

    bool smooths() const override { return true; }
    void smooth(volScalarField& f) const override;
    void smooth(volVectorField& f) const override;
    void describe(Ostream& os) const override;
};

} // End namespace voidFractionKernels
} // End namespace wetDEM
} // End namespace Foam

#endif
