/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    Translates constant/demProperties (OpenFOAM dictionary syntax) into
    libDEM's plain config structs, once, at start-up. Every keyword is
    checked: an unknown one lists the valid ones, a missing one names the
    file and the keyword, an out-of-range value says the allowed range.

    Layout of constant/demProperties
    \verbatim
    materials       { steel { E 2.7e6; nu 0.3; rho 7400; } wall { ... } }
    pairs           // every pair of materials that can meet
    {
        particleParticle { materials (steel steel); friction 0.3; restitution 0.5; }
        particleWall     { materials (steel wall);  friction 0.3; restitution 0.5; }
    }
    contactModel    { normal hertz; tangential hertzMindlin; rolling none; adhesion none; }
    timeStep        { dt 0; rayleighFraction 0.2; hardLimit 1; }   // dt 0: fraction x Rayleigh
    skin            0.4e-3;                                        // optional [m]
    walls                                                          // mesh wall patches
    {                                                              // and analytic walls
        patches  { ".*" { material wall; } }
        analytic { bottom { type plane; point (0 0 0); normal (0 0 1); material wall; } }
        stl      { hopper { file "constant/triSurface/hopper.stl"; material wall; scale 1; } }
    }   // analytic types: plane (point normal), disc (centre normal radius [rInner]),
        // cylinder/cone (base axis radius|r0 r1 length inner); stl: a triangle
        // wall from an STL file (ASCII or binary, path relative to the case,
        // coordinates x scale [m]); patches is optional
    outlets         (outlet);                                      // patches that remove particles
    injections      { bed { material steel; diameter { distribution constant; d 2e-3; }
                            count 5000; region { type cylinder; ... } mode pack;
                            maxAttempts 200; } }   // trial positions per particle
    gates           { hole { type disc; centre (0 0 0); normal (0 0 1); radius 0.01;
                             material wall; openAt 0.5; } }
    output          { massFlowWindow 0.1; particleWriteEvery 1; lagrangian yes; }
    liquid          // with contactModel adhesion liquidBridge
    {
        waterContent 0.1; basis volume;   // volume: V_liquid/V_solid; mass: m_liquid/m_solid
        surfaceTension 0.06; viscosity 0.002; contactAngle 0;   // [N/m] [Pa s] [deg]
        capillary toroidal;               // toroidal | willett | willettAccurate | rabinovich | none
        viscousNormal yes; viscousTangential yes; minGap 1e-6;   // eqs. (5)-(6), h_min [m]
        minFilmThickness 0; lubrication none; muWet 0.1;        // lubrication: none | wetFriction
        pendularPorosity 0.4; pendularSaturation 0.3;            // the model's range
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_demPropertiesReader_H
#define wetDEM_demPropertiesReader_H

#include "dictionary.H"
#include "Tuple2.H"
#include "wordRe.H"
#include "vector.H"
#include "scalarList.H"
#include "dem/system.hpp"

namespace Foam
{
namespace wetDEM
{

//- A gate: an analytic wall that closes an opening until openAt [s]
struct demGate
{
    word name;
    dem::Vec3 centre, normal;
    scalar radius;
    word material;
    scalar openAt;
};

//- An analytic wall given in walls/analytic
struct demAnalyticWall
{
    word name, type, material;
    dem::Vec3 point, axis;
    scalar radius = 0, r0 = 0, r1 = 0, length = 0, rInner = 0;
    bool inner = true;
};

//- A triangle wall read from an STL file (walls/stl)
struct demStlWall
{
    word name;
    //- As given (relative to the case directory unless absolute)
    fileName file;
    word material;
    scalar scale = 1;
};

//- An injection, with the region's bounds for the checks against the mesh
struct demInjection
{
    word name;
    //- What libDEM inserts: with coarse graining the parcels (count/l^3 of
    //  l x the particles' diameter)
    dem::InsertionSpec spec;
    bool pack;
    //- The coarse graining ratio l of its material, and the particles it
    //  stands for (count and diameters as given)
    scalar ratio = 1;
    label particles = 0;
    dem::SizeDistribution particleDiameter;
};

//- The contact network above an outlet and its arch events
//  (demProperties contactNetwork; see archMonitor.H)
struct demContactNetwork
{
    bool enabled = false;
    //- Contacts whose contact point lies here are written
    dem::Region region;
    //- The flow is counted through this disc (centre, unit normal along
    //  the flow's opposite - upwards for a hole below the bed - and radius)
    dem::Vec3 discCentre = dem::Vec3::Zero(), discNormal = dem::Vec3::UnitZ();
    scalar discRadius = 0;
    //- An arch event: no particle through the disc for archFactor mean
    //  intervals (the mean over the preceding rateWindow)
    scalar archFactor = 10;
    scalar rateWindow = 0.05;
    //- Crossings within rateWindow needed before events are looked for
    label minCrossings = 10;
    //- Networks written at most (statistics are written for every event)
    label maxEvents = 200;
};

//- Everything read from demProperties
struct demSetup
{
    dem::SystemConfig config;
    dem::MaterialTable materials;
    List<demInjection> injections;
    List<demGate> gates;
    wordList outletPatches;
    //- patch-name regex -> material name
    List<Tuple2<wordRe, word>> wallPatchMaterials;
    List<demAnalyticWall> analyticWalls;
    List<demStlWall> stlWalls;
    //- Which material pairs were given (nMat x nMat, symmetric)
    List<bool> pairGiven;
    scalar massFlowWindow = 0.1;
    //- Write the particles (.vtp, and the lagrangian cloud) at every n-th
    //  write time
    label particleWriteEvery = 1;
    //- Also write them as the OpenFOAM cloud <time>/lagrangian/particles
    //  (paraFoam, foamToVTK)
    bool lagrangian = true;
    //- Stop and report when no particle leaves for this long [s] while the
    //  gates are open and particles remain (0: never)
    scalar stallWindow = 0;
    //- Tracer layers (the paper's Fig. 3): when the first gate opens, the
    //  particles in n horizontal bands one mean diameter thick, at equal
    //  spacing through the bed's height, get the tags 1..n (0: none)
    label tracerLayers = 0;
    demContactNetwork network;
};

//- Valid-keyword check: stop naming the unknown keyword and the valid ones
void checkKeywords(const dictionary& dict, const wordList& valid);

//- A scalar with a range check [lo, hi]
scalar getInRange
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi,
    const scalar* deflt = nullptr
);

//- A whole number with a range check [lo, hi] (50.7 is refused, not
//  truncated)
label getLabelInRange
(
    const dictionary& dict,
    const word& key,
    label lo,
    label hi,
    const label* deflt = nullptr
);

//- The material of the parcels of ratio l of a particle material (created,
//  with the material's pairs, when it does not exist: "<name>_l<l>")
label coarseGrainedMaterial(demSetup& s, label material, scalar ratio);

//- Read demProperties into libDEM's config; gravity from constant/g
demSetup readDemProperties(const dictionary& dict, const vector& g);

//- The liquid sub-dictionary (needed with adhesion liquidBridge)
void readLiquid(const dictionary& dict, demSetup& s);

//- Echo the resolved configuration
void reportDemSetup(const demSetup& setup, Ostream& os);

} // End namespace wetDEM
} // End namespace Foam

#endif
