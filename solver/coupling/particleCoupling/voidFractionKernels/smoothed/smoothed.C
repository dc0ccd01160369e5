#include "smoothed.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "demPropertiesReader.H"

namespace Foam
{
namespace wetDEM
{
namespace voidFractionKernels
{
    defineTypeNameAndDebug(smoothed, 0);
    addToRunTimeSelectionTable(voidFractionKernel, smoothed, dictionary);
}
}
}


Foam::wetDEM::voidFractionKernels::smoothed::smoothed
(
    const dictionary& dict,
    const fvMesh& mesh,
    const demCloud& cloud
)
:
    voidFractionKernel(mesh, cloud),
    smoothLength_(getInRange(dict, "smoothLength", 0.1, 100))
{}


Foam::scalar Foam::wetDEM::voidFractionKernels::smoothed::length() const
{
    // the mean diameter of the particles now (the cloud grows and shrinks
    // with insertions and outlets)
    const auto& r = cloud_.system().particles().radius;
    if (r.empty())
    {
        return 0;
    }
    scalar s = 0;
    for (const double ri : r) s += 2*ri;
    return smoothLength_*(s/r.size());
}


template<class Type>
void Foam::wetDEM::voidFractionKernels::smoothed::smoothField
(
    GeometricField<Type, fvPatchField, volMesh>& f
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    const scalar L = length();
    fieldType f0
    (
        IOobject(f.name() + "Unsmoothed", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensioned<Type>(f.dimensions(), Zero),
        smoothPatchTypes(mesh_)
    );
    f0.primitiveFieldRef() = f.primitiveField();
    f0.correctBoundaryConditions();
    fieldType fs("smooth" + f.name(), f0);
    fvMatrix<Type> eq
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), fs)
      - fvm::laplacian(dimensionedScalar("L2", dimArea, L*L), fs)
     ==
        f0
    );
    dictionary solver;
    solver.add("solver", "PCG");
    solver.add("preconditioner", "DIC");
    solver.add("tolerance", 1e-14);
    solver.add("relTol", 0.0);
    solver.add("maxIter", 1000);
    eq.solve(solver);
    f.primitiveFieldRef() = fs.primitiveField();
    f.correctBoundaryConditions();
}


void Foam::wetDEM::voidFractionKernels::smoothed::smooth
(
    volScalarField& f
) const
{
    smoothField(f);
}


void Foam::wetDEM::voidFractionKernels::smoothed::smooth
(
    volVectorField& f
) const
{
    smoothField(f);
}


void Foam::wetDEM::voidFractionKernels::smoothed::describe(Ostream& os) const
{
    os  << type() << " (length " << smoothLength_ << " diameters)";
}
