#include "voidFractionKernel.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
namespace wetDEM
{
    defineTypeNameAndDebug(voidFractionKernel, 0);
    defineRunTimeSelectionTable(voidFractionKernel, dictionary);
}
}


Foam::wetDEM::voidFractionKernel::voidFractionKernel
(
    const fvMesh& mesh,
    const demCloud& cloud
)
:
    mesh_(mesh),
    cloud_(cloud)
{}


Foam::autoPtr<Foam::wetDEM::voidFractionKernel>
Foam::wetDEM::voidFractionKernel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const demCloud& cloud
)
{
    const word k(dict.getOrDefault<word>("voidFraction", "centre"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(k);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Keyword voidFraction = " << k << " in " << dict.name()
            << " is not valid. Valid kernels are "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<voidFractionKernel>(cstrIter()(dict, mesh, cloud));
}


Foam::wordList Foam::wetDEM::voidFractionKernel::smoothPatchTypes
(
    const fvMesh& mesh
)
{
    wordList types(mesh.boundary().size());
    forAll(types, patchi)
    {
        const word& t = mesh.boundaryMesh()[patchi].type();
        types[patchi] = polyPatch::constraintType(t)
            ? t : zeroGradientFvPatchScalarField::typeName;
    }
    return types;
}


void Foam::wetDEM::voidFractionKernel::appendWeights
(
    label,
    label c,
    std::vector<label>& cells,
    std::vector<scalar>& weights
) const
{
    cells.push_back(c);
    weights.push_back(1);
}


void Foam::wetDEM::voidFractionKernel::describe(Ostream& os) const
{
    os  << type();
}
