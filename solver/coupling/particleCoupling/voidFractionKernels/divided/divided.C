#include "divided.H"
#include "addToRunTimeSelectionTable.H"
#include "findCellNear.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionKernel, divided, dictionary);
}
}
}


Foam::wetDEM::voidFractionKernels::divided::divided
(
    const dictionary&,
    const fvMesh& mesh,
    const demCloud& cloud
)
:
    voidFractionKernel(mesh, cloud)
{
    // the 19 points of a cubic lattice of spacing 2/3 inside the unit
    // sphere, each standing for 1/19 of the volume
    for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
    for (int l = -1; l <= 1; ++l)
    {
        if (i*i + j*j + l*l <= 2)
        {
            stencil_.emplace_back(dem::Vec3(i, j, l)*(2.0/3.0));
            stencilRadius_ = max(stencilRadius_, stencil_.back().norm());
        }
    }
}


Foam::scalar Foam::wetDEM::voidFractionKernels::divided::insideDistance
(
    const point& x,
    label c
) const
{
    // the smallest distance from x to the planes of the cell's faces,
    // positive inside (face area vectors point out of the owner)
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    scalar d = GREAT;
    for (const label f : mesh_.cells()[c])
    {
        const scalar s = ((Cf[f] - x) & Sf[f])/mag(Sf[f]);
        d = min(d, own[f] == c ? s : -s);
    }
    return d;
}


void Foam::wetDEM::voidFractionKernels::divided::appendWeights
(
    label i,
    label c,
    std::vector<label>& cells,
    std::vector<scalar>& weights
) const
{
    const dem::Particles& P = cloud_.system().particles();
    const point x(P.x[i].x(), P.x[i].y(), P.x[i].z());
    // a sphere whose sub-points all lie inside its (convex) cell needs no
    // sub-point search: every weight goes to c
    if (insideDistance(x, c) >= stencilRadius_*P.radius[i])
    {
        cells.push_back(c);
        weights.push_back(1);
        return;
    }
    const scalar w = 1.0/stencil_.size();
    for (const dem::Vec3& s : stencil_)
    {
        const dem::Vec3 y = P.x[i] + P.radius[i]*s;
        const label cs = findCellNear(mesh_, point(y.x(), y.y(), y.z()), c);
        cells.push_back(cs >= 0 ? cs : c);  // outside: own cell
        weights.push_back(w);
    }
}
