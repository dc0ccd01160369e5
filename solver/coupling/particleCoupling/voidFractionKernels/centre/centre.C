#include "centre.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionKernel, centre, dictionary);
}
}
}


Foam::wetDEM::voidFractionKernels::centre::centre
(
    const dictionary&,
    const fvMesh& mesh,
    const demCloud& cloud
)
:
    voidFractionKernel(mesh, cloud)
{}
