/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::voidFractionKernel

Description
    How the coupling spreads a particle's volume over the cells: each
    particle's cells and weights (summing to 1), and a smoothing of the cell
    fields the particles make or see. The coupling uses the same weights and
    the same smoothing both ways (eps and K from the particles, the fluid at
    the particles), so that the momentum the fluid loses equals the drag the
    particles gain, to round-off.

    Selected by the keyword 'voidFraction' in couplingProperties/
    momentumExchange (type particles; default centre); an unknown name lists
    the valid ones:

        centre      the whole volume of a particle in the cell of its centre
        divided     19 sub-points of equal volume per sphere, each in its cell
        smoothed    centre, then one implicit diffusion step of length
                    smoothLength x (mean particle diameter)

Usage
    \verbatim
    momentumExchange
    {
        type            particles;
        voidFraction    smoothed;   // centre | divided | smoothed
        smoothLength    3;          // smoothed: in particle diameters
    }
    \endverbatim

SourceFiles
    voidFractionKernel.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_voidFractionKernel_H
#define wetDEM_voidFractionKernel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "demCloud.H"

#include <vector>

namespace Foam
{
namespace wetDEM
{

class voidFractionKernel
{
protected:

    const fvMesh& mesh_;
    const demCloud& cloud_;

public:

    TypeName("voidFractionKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionKernel,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const demCloud& cloud
        ),
        (dict, mesh, cloud)
    );

    voidFractionKernel(const fvMesh& mesh, const demCloud& cloud);

    //- The kernel named by the keyword voidFraction of dict (default centre)
    static autoPtr<voidFractionKernel> New
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const demCloud& cloud
    );

    //- Patch types for a field a kernel may smooth: zero gradient,
    //  constraints kept (a fixed value would pin the smoothed particles'
    //  volume at walls)
    static wordList smoothPatchTypes(const fvMesh& mesh);

    virtual ~voidFractionKernel() = default;

    //- Append the cells and weights of particle i, whose centre is in
    //  cell c (default: all of it in c)
    virtual void appendWeights
    (
        label i,
        label c,
        std::vector<label>& cells,
        std::vector<scalar>& weights
    ) const;

    //- Whether a particle goes whole into the cell of its centre (then one
    //  that alone fills its cell beyond 1 - epsMin cannot be represented)
    virtual bool wholeInOneCell() const { return false; }

    //- Whether smooth() changes a field (else it is the identity)
    virtual bool smooths() const { return false; }

    //- Spread a cell field (made of or seen by the particles); default:
    //  leave it
    virtual void smooth(volScalarField&) const {}
    virtual void smooth(volVectorField&) const {}

    //- The name and parameters, for the log's configuration line
    virtual void describe(Ostream& os) const;
};

} // End namespace wetDEM
} // End namespace Foam

#endif
