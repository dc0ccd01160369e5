/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    The mixer's pressure below a differential-pressure feeding tank whose
    main line and orifice are not meshed (tutorials/tankFeeding, geometry
    quick). The balance pipe (the patch tankInlet, e.g. the lid) and the
    orifice are parallel branches from the tee on the main line to the
    mixer, so the orifice carries what the tank takes in:

        Q_o = Q - Q_in,     dp = 1/2 Q_o |Q_o| / (Cd A_o)^2   (kinematic)

    Q the main-line flow, Q_in the water entering through tankInlet (in a
    full tank it replaces both the water that leaves through the hole and
    the volume of the particles that leave), A_o = pi d_o^2/4, Cd the
    orifice's discharge coefficient (the orifice equation, e.g. ISO 5167-2).
    Q_in > Q reverses the orifice's flow and dp turns negative. The patch
    imposes p0 - dp as a total pressure (totalPressure: on faces where water
    enters from the mixer p + |U|^2/2 = p0 - dp, the mixer's water starting
    from rest), p0 the tank's hydrostatic head at the patch.

Usage
    outlet
    {
        type            orificeSharePressure;
        tankInlet       lid;        // the patch the balance pipe feeds
        mainLineFlow    4.3e-5;     // Q [m3/s], > 0
        orificeDiameter 0.0095;     // d_o [m], > 0
        Cd              0.61;       // (0, 1]
        phi             epsPhi;     // the water's volume flux
        p0              uniform 0.35;
        value           uniform 0.35;
    }

SourceFiles
    orificeSharePressureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_orificeSharePressureFvPatchScalarField_H
#define wetDEM_orificeSharePressureFvPatchScalarField_H

#include "totalPressureFvPatchScalarField.H"

namespace Foam
{

class orificeSharePressureFvPatchScalarField
:
    public totalPressureFvPatchScalarField
{
    //- The patch through which the balance pipe feeds the tank
    word tankInlet_;

    //- Main-line flow Q [m3/s]
    scalar mainLineFlow_;

    //- Orifice diameter [m]
    scalar orificeDiameter_;

    //- Orifice discharge coefficient
    scalar Cd_;

    //- Check the coefficients (named in the case's file) after reading
    void checkInput(const dictionary& dict) const;

public:

    TypeName("orificeSharePressure");

    orificeSharePressureFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&
    );

    orificeSharePressureFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const dictionary&
    );

    orificeSharePressureFvPatchScalarField
    (
        const orificeSharePressureFvPatchScalarField&,
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const fvPatchFieldMapper&
    );

    orificeSharePressureFvPatchScalarField
    (
        const orificeSharePressureFvPatchScalarField&
    );

    orificeSharePressureFvPatchScalarField
    (
        const orificeSharePressureFvPatchScalarField&,
        const DimensionedField<scalar, volMesh>&
    );

    virtual tmp<fvPatchScalarField> clone() const
    {
        return tmp<fvPatchScalarField>
        (
            new orificeSharePressureFvPatchScalarField(*this)
        );
    }

    virtual tmp<fvPatchScalarField> clone
    (
        const DimensionedField<scalar, volMesh>& iF
    ) const
    {
        return tmp<fvPatchScalarField>
        (
            new orificeSharePressureFvPatchScalarField(*this, iF)
        );
    }

    //- The water entering the tank through tankInlet now [m3/s]
    scalar tankInflow() const;

    //- The orifice's drop dp/rho for the tank's inflow qIn [m2/s2]
    scalar orificeDrop(const scalar qIn) const;

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
