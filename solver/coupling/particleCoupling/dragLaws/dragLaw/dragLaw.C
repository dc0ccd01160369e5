#include "dragLaw.H"

namespace Foam
{
namespace wetDEM
{
    defineTypeNameAndDebug(dragLaw, 0);
    defineRunTimeSelectionTable(dragLaw, word);
}
}


Foam::autoPtr<Foam::wetDEM::dragLaw> Foam::wetDEM::dragLaw::New
(
    const dictionary& dict
)
{
    const word name(dict.getOrDefault<word>("drag", "DiFelice"));
    auto cstrIter = wordConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Keyword drag = " << name << " in " << dict.name()
            << " is not valid. Valid drag laws are " << names()
            << exit(FatalIOError);
    }
    return autoPtr<dragLaw>(cstrIter()());
}


Foam::autoPtr<Foam::wetDEM::dragLaw> Foam::wetDEM::dragLaw::New
(
    const word& name
)
{
    auto cstrIter = wordConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalErrorInFunction
            << "Unknown drag law " << name << ". Valid drag laws are "
            << names() << exit(FatalError);
    }
    return autoPtr<dragLaw>(cstrIter()());
}


Foam::wordList Foam::wetDEM::dragLaw::names()
{
    return wordConstructorTablePtr_->sortedToc();
}
