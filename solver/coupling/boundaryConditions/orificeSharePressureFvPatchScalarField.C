/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
\*---------------------------------------------------------------------------*/

#include "orificeSharePressureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "fvPatchFieldMapper.H"
#include "surfaceFields.H"
#include "volFields.H"
#include "mathematicalConstants.H"

Foam::orificeSharePressureFvPatchScalarField::
orificeSharePressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    totalPressureFvPatchScalarField(p, iF),
    tankInlet_(),
    mainLineFlow_(0),
    orificeDiameter_(0),
    Cd_(1)
{}


Foam::orificeSharePressureFvPatchScalarField::
orificeSharePressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    totalPressureFvPatchScalarField(p, iF, dict),
    tankInlet_(dict.get<word>("tankInlet")),
    mainLineFlow_(dict.get<scalar>("mainLineFlow")),
    orificeDiameter_(dict.get<scalar>("orificeDiameter")),
    Cd_(dict.get<scalar>("Cd"))
{
    checkInput(dict);
}


Foam::orificeSharePressureFvPatchScalarField::
orificeSharePressureFvPatchScalarField
(
    const orificeSharePressureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    totalPressureFvPatchScalarField(ptf, p, iF, mapper),
    tankInlet_(ptf.tankInlet_),
    mainLineFlow_(ptf.mainLineFlow_),
    orificeDiameter_(ptf.orificeDiameter_),
    Cd_(ptf.Cd_)
{}


Foam::orificeSharePressureFvPatchScalarField::
orificeSharePressureFvPatchScalarField
(
    const orificeSharePressureFvPatchScalarField& ptf
)
:
    totalPressureFvPatchScalarField(ptf),
    tankInlet_(ptf.tankInlet_),
    mainLineFlow_(ptf.mainLineFlow_),
    orificeDiameter_(ptf.orificeDiameter_),
    Cd_(ptf.Cd_)
{}


Foam::orificeSharePressureFvPatchScalarField::
orificeSharePressureFvPatchScalarField
(
    const orificeSharePressureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    totalPressureFvPatchScalarField(ptf, iF),
    tankInlet_(ptf.tankInlet_),
    mainLineFlow_(ptf.mainLineFlow_),
    orificeDiameter_(ptf.orificeDiameter_),
    Cd_(ptf.Cd_)
{}


void Foam::orificeSharePressureFvPatchScalarField::checkInput
(
    const dictionary& dict
) const
{
    const auto bad = [&dict](const char* key, const scalar v, const char* allowed)
    {
        FatalIOErrorInFunction(dict)
            << "orificeSharePressure: " << key << " " << v
            << " is not allowed: it must be " << allowed
            << exit(FatalIOError);
    };
    if (!(mainLineFlow_ > 0)) bad("mainLineFlow", mainLineFlow_, "> 0 [m3/s]");
    if (!(orificeDiameter_ > 0)) bad("orificeDiameter", orificeDiameter_, "> 0 [m]");
    if (!(Cd_ > 0 && Cd_ <= 1)) bad("Cd", Cd_, "in (0, 1]");
    if (patch().boundaryMesh().findPatchID(tankInlet_) < 0)
    {
        FatalIOErrorInFunction(dict)
            << "orificeSharePressure: tankInlet " << tankInlet_
            << " is not a patch of the mesh; the patches are "
            << patch().boundaryMesh().mesh().boundaryMesh().names()
            << exit(FatalIOError);
    }
    if (tankInlet_ == patch().name())
    {
        FatalIOErrorInFunction(dict)
            << "orificeSharePressure: tankInlet " << tankInlet_
            << " is this patch itself: it must be the patch the balance"
            << " pipe feeds (the tank's other opening)"
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::orificeSharePressureFvPatchScalarField::tankInflow() const
{
    const label inletI = patch().boundaryMesh().findPatchID(tankInlet_);
    const surfaceScalarField& phi =
        db().lookupObject<surfaceScalarField>(phiName());
    // outward flux positive: inflow is minus the patch's net flux
    return -gSum(phi.boundaryField()[inletI]);
}


Foam::scalar Foam::orificeSharePressureFvPatchScalarField::orificeDrop
(
    const scalar qIn
) const
{
    const scalar area =
        Cd_*constant::mathematical::pi/4*sqr(orificeDiameter_);
    const scalar qOrifice = mainLineFlow_ - qIn;
    return 0.5*qOrifice*mag(qOrifice)/sqr(area);
}


void Foam::orificeSharePressureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }
    const scalarField pMixer(p0() - orificeDrop(tankInflow()));
    totalPressureFvPatchScalarField::updateCoeffs
    (
        pMixer,
        patch().lookupPatchField<volVectorField, vector>(UName())
    );
}


void Foam::orificeSharePressureFvPatchScalarField::write(Ostream& os) const
{
    totalPressureFvPatchScalarField::write(os);
    os.writeEntry("tankInlet", tankInlet_);
    os.writeEntry("mainLineFlow", mainLineFlow_);
    os.writeEntry("orificeDiameter", orificeDiameter_);
    os.writeEntry("Cd", Cd_);
}


namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        orificeSharePressureFvPatchScalarField
    );
}
