#include "demPropertiesReader.H"
#include "Tuple2.H"
#include "wordRe.H"
#include "dem/bridge/liquid.hpp"

#include <cmath>
#include <sstream>

namespace
{
    using namespace Foam;
    using Foam::wetDEM::checkKeywords;
    using Foam::wetDEM::getInRange;

    // A particle's diameter from 1 um to 1 m: beyond either the particle is
    // surely an input slip (a diameter of 1e-300 gave a zero mass and a
    // floating-point trap)
    const scalar smallestDiameter = 1e-6;
    const scalar largestDiameter = 1;

    dem::Vec3 toVec3(const vector& v)
    {
        return dem::Vec3(v.x(), v.y(), v.z());
    }

    vector getVector(const dictionary& dict, const word& key)
    {
        return dict.get<vector>(key);
    }

    dem::Vec3 getUnit(const dictionary& dict, const word& key)
    {
        const vector v(dict.get<vector>(key));
        if (mag(v) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Keyword " << key << " in " << dict.name()
                << " must be a non-zero vector" << exit(FatalIOError);
        }
        return toVec3(v/mag(v));
    }

    dem::Region readBoxRegion(const dictionary& dict)
    {
        checkKeywords(dict, {"type", "min", "max"});
        const vector lo(getVector(dict, "min")), hi(getVector(dict, "max"));
        if (lo.x() >= hi.x() || lo.y() >= hi.y() || lo.z() >= hi.z())
        {
            FatalIOErrorInFunction(dict)
                << "Region in " << dict.name() << ": min " << lo
                << " must lie below max " << hi << " in x, y and z"
                << exit(FatalIOError);
        }
        return dem::Region::box(toVec3(lo), toVec3(hi));
    }

    dem::Region readCylinderRegion(const dictionary& dict)
    {
        checkKeywords(dict, {"type", "base", "axis", "radius", "length"});
        return dem::Region::cylinder
        (
            toVec3(getVector(dict, "base")), getUnit(dict, "axis"),
            getInRange(dict, "radius", SMALL, GREAT),
            getInRange(dict, "length", SMALL, GREAT)
        );
    }

    dem::Region readConeRegion(const dictionary& dict)
    {
        checkKeywords(dict, {"type", "base", "axis", "r0", "r1", "length"});
        // one of the two radii may be zero (a pointed cone), not both
        const scalar r0 = getInRange(dict, "r0", 0, GREAT);
        const scalar r1 = getInRange(dict, "r1", r0 > 0 ? 0 : SMALL, GREAT);
        return dem::Region::cone
        (
            toVec3(getVector(dict, "base")), getUnit(dict, "axis"), r0, r1,
            getInRange(dict, "length", SMALL, GREAT)
        );
    }

    //- A region (injections, contactNetwork) by its type
    dem::Region readRegion(const dictionary& dict)
    {
        const word type(dict.get<word>("type"));
        if (type == "box")
        {
            return readBoxRegion(dict);
        }
        if (type == "cylinder")
        {
            return readCylinderRegion(dict);
        }
        if (type == "cone")
        {
            return readConeRegion(dict);
        }
        FatalIOErrorInFunction(dict)
            << "Region type " << type << " in " << dict.name()
            << " is not valid. Valid types are (box cylinder cone)"
            << exit(FatalIOError);
        return dem::Region();
    }

    dem::SizeDistribution readConstantDiameter(const dictionary& dict)
    {
        checkKeywords(dict, {"distribution", "d"});
        return dem::SizeDistribution::constant
        (
            getInRange(dict, "d", smallestDiameter, largestDiameter)
        );
    }

    dem::SizeDistribution readUniformDiameter(const dictionary& dict)
    {
        checkKeywords(dict, {"distribution", "dmin", "dmax"});
        const scalar lo = getInRange(dict, "dmin", smallestDiameter, largestDiameter);
        return dem::SizeDistribution::uniform
        (
            lo, getInRange(dict, "dmax", lo, largestDiameter)
        );
    }

    dem::SizeDistribution readNormalDiameter(const dictionary& dict)
    {
        checkKeywords(dict, {"distribution", "mean", "sd", "dmin", "dmax"});
        const scalar lo = getInRange(dict, "dmin", smallestDiameter, largestDiameter);
        const scalar hi = getInRange(dict, "dmax", lo, largestDiameter);
        return dem::SizeDistribution::normal
        (
            getInRange(dict, "mean", lo, hi),
            getInRange(dict, "sd", 0, largestDiameter),
            lo,
            hi
        );
    }

    dem::SizeDistribution readLogNormalDiameter(const dictionary& dict)
    {
        checkKeywords(dict, {"distribution", "mu", "sigma", "dmin", "dmax"});
        const scalar lo = getInRange(dict, "dmin", smallestDiameter, largestDiameter);
        const scalar hi = getInRange(dict, "dmax", lo, largestDiameter);
        // the median exp(mu) within 3 sigma of [dmin, dmax], so that a share
        // of the distribution lies inside the truncation (else every sample
        // was clamped to dmin or dmax)
        const scalar sigma = getInRange(dict, "sigma", 0, 10);
        const scalar mu = getInRange
        (
            dict, "mu", std::log(lo) - 3*sigma, std::log(hi) + 3*sigma
        );
        return dem::SizeDistribution::logNormal(mu, sigma, lo, hi);
    }

    //- The diameters of a discrete distribution, each in the allowed range
    //  (getInRange checks single values only)
    void checkDiscreteDiameters(const dictionary& dict, const scalarList& d)
    {
        for (const scalar x : d)
        {
            if (!(x >= smallestDiameter && x <= largestDiameter))
            {
                FatalIOErrorInFunction(dict)
                    << "Diameter " << x << " in " << dict.name()
                    << " (values) is out of range: allowed is ["
                    << smallestDiameter << ", " << largestDiameter << "] m"
                    << exit(FatalIOError);
            }
        }
    }

    //- Number fractions: none negative and a positive sum (libDEM
    //  normalises them)
    void checkDiscreteFractions(const dictionary& dict, const scalarList& f)
    {
        scalar total = 0, smallest = 0;
        for (const scalar x : f)
        {
            total += x;
            smallest = Foam::min(smallest, x);
        }
        if (smallest < 0 || !(total > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Keyword fractions = " << f << " in " << dict.name()
                << ": the number fractions must be >= 0 with a positive"
                << " sum" << exit(FatalIOError);
        }
    }

    dem::SizeDistribution readDiscreteDiameter(const dictionary& dict)
    {
        checkKeywords(dict, {"distribution", "values", "fractions"});
        const scalarList d(dict.get<scalarList>("values"));
        const scalarList f(dict.get<scalarList>("fractions"));
        if (d.size() != f.size() || d.empty())
        {
            FatalIOErrorInFunction(dict)
                << "In " << dict.name() << " 'values' and 'fractions' must be"
                << " non-empty lists of equal length" << exit(FatalIOError);
        }
        checkDiscreteDiameters(dict, d);
        checkDiscreteFractions(dict, f);
        return dem::SizeDistribution::discrete
        (
            std::vector<double>(d.begin(), d.end()),
            std::vector<double>(f.begin(), f.end())
        );
    }

    //- An injection's diameter { distribution ...; } by its distribution
    dem::SizeDistribution readDiameter(const dictionary& dict)
    {
        const word kind(dict.get<word>("distribution"));
        if (kind == "constant")
        {
            return readConstantDiameter(dict);
        }
        if (kind == "uniform")
        {
            return readUniformDiameter(dict);
        }
        if (kind == "normal")
        {
            return readNormalDiameter(dict);
        }
        if (kind == "logNormal")
        {
            return readLogNormalDiameter(dict);
        }
        if (kind == "discrete")
        {
            return readDiscreteDiameter(dict);
        }
        FatalIOErrorInFunction(dict)
            << "Keyword distribution = " << kind << " in " << dict.name()
            << " is not valid. Valid distributions are"
            << " (constant uniform normal logNormal discrete)"
            << exit(FatalIOError);
        return dem::SizeDistribution();
    }

    //- coarseGraining { ratio l; } in dict (1 without it): a parcel of l
    //  times the particles' diameter stands for l^3 of them
    scalar readCoarseGraining(const dictionary& dict)
    {
        if (!dict.found("coarseGraining"))
        {
            return 1;
        }
        const dictionary& cg = dict.subDict("coarseGraining");
        checkKeywords(cg, {"ratio"});
        return getInRange(cg, "ratio", 1, 100);
    }

    //- A pair's damping: from a restitution coefficient, or the damping
    //  coefficients themselves
    void readPairDamping(const dictionary& dict, dem::PairProperties& p)
    {
        const word damping(dict.getOrDefault<word>("damping", "restitution"));
        if (damping == "restitution")
        {
            p.damping = dem::DampingMode::Restitution;
            p.restitution = getInRange(dict, "restitution", 1e-6, 1);
        }
        else if (damping == "coefficients")
        {
            p.damping = dem::DampingMode::Coefficients;
            p.cn = getInRange(dict, "cn", 0, GREAT);
            p.ct = getInRange(dict, "ct", 0, GREAT);
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Keyword damping = " << damping << " in " << dict.name()
                << " is not valid. Valid choices are (restitution coefficients)"
                << exit(FatalIOError);
        }
    }

    dem::PairProperties readPair(const dictionary& dict)
    {
        checkKeywords
        (
            dict,
            {
                "materials", "friction", "restitution", "damping", "cn", "ct",
                "tangentialDamping", "rollingFriction", "rollingDamping",
                "kn", "kt", "allowAttractiveDamping"
            }
        );
        dem::PairProperties p;
        p.friction = getInRange(dict, "friction", 0, 10);
        readPairDamping(dict, p);
        p.tangentialDamping = dict.getOrDefault<bool>("tangentialDamping", true);
        p.allowAttractiveDamping =
            dict.getOrDefault<bool>("allowAttractiveDamping", true);
        const scalar zero = 0, eta = 0.3;
        p.rollingFriction = getInRange(dict, "rollingFriction", 0, 10, &zero);
        p.rollingDamping = getInRange(dict, "rollingDamping", 0, 10, &eta);
        p.linearKn = getInRange(dict, "kn", 0, GREAT, &zero);
        p.linearKt = getInRange(dict, "kt", 0, GREAT, &zero);
        return p;
    }
}


void Foam::wetDEM::checkKeywords(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in "
                << dict.name() << nl << "Valid keywords are " << valid
                << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::wetDEM::getInRange
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi,
    const scalar* deflt
)
{
    if (deflt && !dict.found(key))
    {
        return *deflt;
    }
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " is missing in " << dict.name()
            << " (allowed range [" << lo << ", " << hi << "])"
            << exit(FatalIOError);
    }
    const scalar v = dict.get<scalar>(key);
    if (!(v >= lo && v <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " = " << v << " in " << dict.name()
            << " is out of range: allowed is [" << lo << ", " << hi << "]"
            << exit(FatalIOError);
    }
    return v;
}


Foam::label Foam::wetDEM::getLabelInRange
(
    const dictionary& dict,
    const word& key,
    label lo,
    label hi,
    const label* deflt
)
{
    if (deflt && !dict.found(key))
    {
        return *deflt;
    }
    const scalar dlo = lo;
    const scalar v = getInRange(dict, key, lo, hi, deflt ? &dlo : nullptr);
    if (v != std::round(v))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " = " << v << " in " << dict.name()
            << " must be a whole number in [" << lo << ", " << hi << "]"
            << exit(FatalIOError);
    }
    return label(v);
}


Foam::label Foam::wetDEM::coarseGrainedMaterial
(
    demSetup& s,
    label material,
    scalar ratio
)
{
    const dem::Material& m = s.materials[material];
    if (ratio == m.coarseGraining)
    {
        return material;
    }
    // the material of the parcels: the particles' with the ratio, and every
    // pair of the particles' material given for it too
    std::ostringstream name;
    name << m.name << "_l" << ratio;
    const int found = s.materials.find(name.str());
    if (found >= 0)
    {
        return found;
    }
    dem::Material parcel(m);
    parcel.name = name.str();
    parcel.coarseGraining = ratio;
    const label n = s.materials.size();
    const label c = s.materials.add(parcel);
    List<bool> given((n + 1)*(n + 1), false);
    for (label a = 0; a < n; ++a)
    {
        for (label b = 0; b < n; ++b)
        {
            given[a*(n + 1) + b] = s.pairGiven[a*n + b];
        }
    }
    for (label b = 0; b < n; ++b)
    {
        s.materials.setPair(c, b, s.materials.pair(material, b));
        given[c*(n + 1) + b] = given[b*(n + 1) + c] = s.pairGiven[material*n + b];
    }
    s.materials.setPair(c, c, s.materials.pair(material, material));
    given[c*(n + 1) + c] = s.pairGiven[material*n + material];
    s.pairGiven.transfer(given);
    s.config.wet.materialContactAngle.push_back
    (
        s.config.wet.materialContactAngle[material]
    );
    return c;
}


namespace
{
    using namespace Foam;
    using namespace Foam::wetDEM;

    //- contactModel: the slots by name (checked by libDEM, which lists the
    //  valid ones)
    void readContactModel(const dictionary& m, dem::SystemConfig& cfg)
    {
        checkKeywords(m, {"normal", "tangential", "rolling", "adhesion"});
        cfg.model.normal = m.getOrDefault<word>("normal", "hertz");
        cfg.model.tangential = m.getOrDefault<word>("tangential", "hertzMindlin");
        cfg.model.rolling = m.getOrDefault<word>("rolling", "none");
        cfg.model.adhesion = m.getOrDefault<word>("adhesion", "none");
    }

    void readTimeStep(const dictionary& t, dem::SystemConfig& cfg)
    {
        checkKeywords(t, {"dt", "rayleighFraction", "hardLimit"});
        const scalar zero = 0, frac = 0.2, hard = 1.0;
        cfg.dt = getInRange(t, "dt", 0, 1, &zero);
        cfg.timeStepFraction = getInRange(t, "rayleighFraction", 1e-4, 1, &frac);
        cfg.timeStepHardLimit = getInRange(t, "hardLimit", cfg.timeStepFraction, 10, &hard);
    }

    //- The top-level scalars: the neighbour list's skin, the overlap guard
    //  and the thread count
    void readSkinOverlapThreads(const dictionary& dict, dem::SystemConfig& cfg)
    {
        const scalar zero = 0, half = 0.5;
        const label none = 0;
        cfg.skin = getInRange(dict, "skin", 0, 1, &zero);
        cfg.maxOverlapRatio = getInRange(dict, "maxOverlapRatio", 1e-3, 1, &half);
        cfg.threads = getLabelInRange(dict, "threads", 0, 1024, &none);
    }

    //- One entry of materials, added to the table
    void readMaterial(const dictionary& mats, const entry& e, demSetup& s)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(mats)
                << "Entry " << e.keyword() << " in " << mats.name()
                << " must be a dictionary { E; nu; rho; }" << exit(FatalIOError);
        }
        const dictionary& m = e.dict();
        checkKeywords(m, {"E", "nu", "rho", "rigid", "contactAngle", "coarseGraining"});
        dem::Material mat;
        mat.name = e.keyword();
        mat.rigid = m.getOrDefault<bool>("rigid", false);
        const scalar zero = 0;
        mat.youngsModulus = mat.rigid
            ? getInRange(m, "E", 0, GREAT, &zero)
            : getInRange(m, "E", 1, 1e13);
        // libDEM's range, [0, 0.5) (MaterialTable::add)
        mat.poissonRatio = getInRange(m, "nu", 0, 0.4999);
        mat.density = getInRange(m, "rho", 1e-3, 1e5);
        mat.coarseGraining = readCoarseGraining(m);
        const scalar noAngle = -1;
        const scalar angle = getInRange(m, "contactAngle", 0, 89, &noAngle);
        // [deg] in the input, [rad] in libDEM; < 0: the liquid's contactAngle
        s.config.wet.materialContactAngle.push_back
        (
            angle < 0 ? -1.0 : angle*dem::pi/180
        );
        try
        {
            s.materials.add(mat);
        }
        catch (const std::exception& ex)
        {
            FatalIOErrorInFunction(m)
                << "Material " << e.keyword() << " in " << m.name() << ": "
                << ex.what() << exit(FatalIOError);
        }
    }

    void readMaterials(const dictionary& mats, demSetup& s)
    {
        for (const entry& e : mats)
        {
            readMaterial(mats, e, s);
        }
        if (s.materials.size() == 0)
        {
            FatalIOErrorInFunction(mats)
                << "No material in " << mats.name() << exit(FatalIOError);
        }
    }

    //- The index of a material named in d; stops naming the defined ones
    int materialIndex(const demSetup& s, const dictionary& d, const word& name)
    {
        const int i = s.materials.find(name);
        if (i < 0)
        {
            wordList names;
            for (int k = 0; k < s.materials.size(); ++k)
            {
                names.append(word(s.materials[k].name));
            }
            FatalIOErrorInFunction(d)
                << "Material " << name << " used in " << d.name()
                << " is not defined in materials. Defined are " << names
                << exit(FatalIOError);
        }
        return i;
    }

    //- pairs: each pair that can meet must be given (checked in demCloud)
    void readPairs(const dictionary& pairs, demSetup& s)
    {
        const label nMat = s.materials.size();
        s.pairGiven.setSize(nMat*nMat, false);
        for (const entry& e : pairs)
        {
            const dictionary& pd = e.dict();
            const wordList names(pd.get<wordList>("materials"));
            if (names.size() != 2)
            {
                FatalIOErrorInFunction(pd)
                    << "Keyword materials in " << pd.name()
                    << " must name two materials, e.g. (steel wall)"
                    << exit(FatalIOError);
            }
            const int a = materialIndex(s, pd, names[0]);
            const int b = materialIndex(s, pd, names[1]);
            s.materials.setPair(a, b, readPair(pd));
            s.pairGiven[a*nMat + b] = s.pairGiven[b*nMat + a] = true;
        }
    }

    //- walls/stl: triangle walls from STL files (read and checked by demCloud)
    void readStlWalls(const dictionary& w, demSetup& s)
    {
        for (const entry& e : w.subDict("stl"))
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(w)
                    << "Entry " << e.keyword() << " in " << w.name()
                    << "/stl must be a dictionary { file; material; }"
                    << exit(FatalIOError);
            }
            const dictionary& sd = e.dict();
            checkKeywords(sd, {"file", "material", "scale"});
            demStlWall sw;
            sw.name = e.keyword();
            sw.file = sd.get<fileName>("file");
            sw.material = sd.get<word>("material");
            materialIndex(s, sd, sw.material);
            const scalar one = 1;
            sw.scale = getInRange(sd, "scale", SMALL, GREAT, &one);
            s.stlWalls.append(sw);
        }
    }

    void readPlaneWall(const dictionary& ad, demAnalyticWall& aw)
    {
        checkKeywords(ad, {"type", "material", "point", "normal"});
        aw.point = toVec3(getVector(ad, "point"));
        aw.axis = getUnit(ad, "normal");
    }

    void readDiscWall(const dictionary& ad, demAnalyticWall& aw)
    {
        checkKeywords(ad, {"type", "material", "centre", "normal", "radius", "rInner"});
        aw.point = toVec3(getVector(ad, "centre"));
        aw.axis = getUnit(ad, "normal");
        aw.radius = getInRange(ad, "radius", SMALL, GREAT);
        const scalar zero = 0;
        aw.rInner = getInRange(ad, "rInner", 0, aw.radius, &zero);
        if (aw.rInner >= aw.radius)
        {
            // libDEM: 0 <= rInner < radius (an annulus of no width)
            FatalIOErrorInFunction(ad)
                << "Keyword rInner = " << aw.rInner << " in " << ad.name()
                << " is out of range: allowed is [0, radius = "
                << aw.radius << ")" << exit(FatalIOError);
        }
    }

    //- A cylinder (radius) or a cone (r0 at the base, r1 at base + length
    //  axis), inner: the particles inside
    void readCylinderOrConeWall(const dictionary& ad, demAnalyticWall& aw)
    {
        const bool cyl = aw.type == "cylinder";
        checkKeywords
        (
            ad,
            cyl
          ? wordList({"type", "material", "base", "axis", "radius", "length", "inner"})
          : wordList({"type", "material", "base", "axis", "r0", "r1", "length", "inner"})
        );
        aw.point = toVec3(getVector(ad, "base"));
        aw.axis = getUnit(ad, "axis");
        aw.length = getInRange(ad, "length", SMALL, GREAT);
        // libDEM: a cylinder's radius > 0, a cone's r0 + r1 > 0
        aw.r0 = getInRange(ad, cyl ? "radius" : "r0", cyl ? SMALL : 0, GREAT);
        aw.r1 = cyl ? aw.r0 : getInRange(ad, "r1", aw.r0 > 0 ? 0 : SMALL, GREAT);
        aw.inner = ad.getOrDefault<bool>("inner", true);
    }

    //- One entry of walls/analytic, by its type
    demAnalyticWall readAnalyticWall(const entry& e, const demSetup& s)
    {
        const dictionary& ad = e.dict();
        demAnalyticWall aw;
        aw.name = e.keyword();
        aw.type = ad.get<word>("type");
        aw.material = ad.get<word>("material");
        materialIndex(s, ad, aw.material);
        if (aw.type == "plane")
        {
            readPlaneWall(ad, aw);
        }
        else if (aw.type == "disc")
        {
            readDiscWall(ad, aw);
        }
        else if (aw.type == "cylinder" || aw.type == "cone")
        {
            readCylinderOrConeWall(ad, aw);
        }
        else
        {
            FatalIOErrorInFunction(ad)
                << "Wall type " << aw.type << " in " << ad.name()
                << " is not valid. Valid types are (plane disc cylinder cone)"
                << exit(FatalIOError);
        }
        return aw;
    }

    //- walls/patches: the material of the mesh's wall patches, by name
    //  (a regular expression)
    void readWallPatches(const dictionary& p, demSetup& s)
    {
        for (const entry& e : p)
        {
            const dictionary& pd = e.dict();
            checkKeywords(pd, {"material"});
            const word mat(pd.get<word>("material"));
            materialIndex(s, pd, mat);
            s.wallPatchMaterials.append
            (
                Tuple2<wordRe, word>(wordRe(e.keyword(), wordRe::REGEX), mat)
            );
        }
    }

    void readWalls(const dictionary& w, demSetup& s)
    {
        checkKeywords(w, {"patches", "analytic", "stl"});
        if (w.found("stl"))
        {
            readStlWalls(w, s);
        }
        if (w.found("analytic"))
        {
            for (const entry& e : w.subDict("analytic"))
            {
                s.analyticWalls.append(readAnalyticWall(e, s));
            }
        }
        readWallPatches(w.subOrEmptyDict("patches"), s);
    }

    //- An injection's mode: pack (all at its start) or pour (at a rate)
    bool readInjectionPacks(const dictionary& d)
    {
        const word mode(d.getOrDefault<word>("mode", "pack"));
        if (mode != "pack" && mode != "pour")
        {
            FatalIOErrorInFunction(d)
                << "Keyword mode = " << mode << " in " << d.name()
                << " is not valid. Valid modes are (pack pour)"
                << exit(FatalIOError);
        }
        return mode == "pack";
    }

    //- Coarse graining: count, rate and diameter are the particles' (the
    //  scene as it is); the injection places count/l^3 parcels of l x their
    //  diameter (the same solid volume and mass), at rate/l^3
    void coarseGrainInjection(const dictionary& d, demSetup& s, demInjection& in)
    {
        dem::InsertionSpec& sp = in.spec;
        in.particles = sp.count;
        in.particleDiameter = sp.diameter;
        if (d.found("coarseGraining"))
        {
            sp.material = coarseGrainedMaterial(s, sp.material, readCoarseGraining(d));
        }
        in.ratio = s.materials[sp.material].coarseGraining;
        if (in.ratio != 1)
        {
            const scalar l3 = pow3(in.ratio);
            sp.count = max(label(1), label(std::lround(sp.count/l3)));
            sp.rate /= l3;
            sp.diameter = sp.diameter.scaled(in.ratio);
        }
    }

    //- A rigid material has no stiffness or mass to give a particle
    void checkInjectionMaterial
    (
        const dictionary& d,
        const demSetup& s,
        const demInjection& in
    )
    {
        if (s.materials[in.spec.material].rigid)
        {
            FatalIOErrorInFunction(d)
                << "Injection " << in.name << " in " << d.name() << ": material "
                << d.get<word>("material") << " is rigid (a wall material):"
                << " particles need a material with E, nu and rho"
                << exit(FatalIOError);
        }
    }

    //- More particles than fit: random close packing is 0.64 of the
    //  region's volume; a random insertion reaches about 0.3-0.55 (a pour
    //  places a batch at a time, checked by demCloud)
    void checkInjectionFits(const dictionary& d, const demInjection& in)
    {
        const dem::InsertionSpec& sp = in.spec;
        const scalar dmean = 0.5*(sp.diameter.smallest() + sp.diameter.largest());
        const scalar solid = sp.count*dem::pi/6*pow3(dmean);
        const scalar fraction = solid/sp.region.volume();
        if (in.pack && fraction > 0.55)
        {
            FatalIOErrorInFunction(d)
                << "Injection " << in.name << " in " << d.name() << ": "
                << sp.count << " particles of mean diameter " << dmean
                << " m fill " << 100*fraction << " % of the region's volume;"
                << " a random insertion reaches at most about 55 %"
                << " (random close packing 64 %). Use a larger region or"
                << " fewer particles." << exit(FatalIOError);
        }
    }

    demInjection readInjection(const entry& e, demSetup& s)
    {
        const dictionary& d = e.dict();
        checkKeywords
        (
            d,
            {
                "material", "diameter", "count", "region", "mode", "rate",
                "start", "velocity", "tag", "seed", "maxAttempts", "coarseGraining"
            }
        );
        demInjection in;
        in.name = e.keyword();
        dem::InsertionSpec& sp = in.spec;
        sp.name = e.keyword();
        sp.material = materialIndex(s, d, d.get<word>("material"));
        sp.diameter = readDiameter(d.subDict("diameter"));
        sp.count = getLabelInRange(d, "count", 1, 1000000000);
        sp.region = readRegion(d.subDict("region"));
        in.pack = readInjectionPacks(d);
        const scalar zero = 0;
        sp.rate = in.pack ? 0 : getInRange(d, "rate", SMALL, GREAT);
        sp.start = getInRange(d, "start", 0, GREAT, &zero);
        sp.velocity = toVec3(d.getOrDefault<vector>("velocity", Zero));
        sp.tag = d.getOrDefault<label>("tag", 0);
        sp.seed = d.getOrDefault<label>("seed", 12345);
        // random trial positions per particle before the region counts as full
        const label attempts = sp.maxAttempts;
        sp.maxAttempts = getLabelInRange(d, "maxAttempts", 1, 10000000, &attempts);
        coarseGrainInjection(d, s, in);
        checkInjectionMaterial(d, s, in);
        checkInjectionFits(d, in);
        return in;
    }

    //- gates: discs that close an opening until openAt
    demGate readGate(const entry& e, const demSetup& s)
    {
        const dictionary& d = e.dict();
        checkKeywords(d, {"type", "centre", "normal", "radius", "material", "openAt"});
        const word type(d.getOrDefault<word>("type", "disc"));
        if (type != "disc")
        {
            FatalIOErrorInFunction(d)
                << "Gate type " << type << " in " << d.name()
                << " is not valid. Valid types are (disc)" << exit(FatalIOError);
        }
        demGate gt;
        gt.name = e.keyword();
        gt.centre = toVec3(getVector(d, "centre"));
        gt.normal = getUnit(d, "normal");
        gt.radius = getInRange(d, "radius", SMALL, GREAT);
        gt.material = d.get<word>("material");
        materialIndex(s, d, gt.material);
        gt.openAt = getInRange(d, "openAt", 0, GREAT);
        return gt;
    }

    void readOutput(const dictionary& o, demSetup& s)
    {
        checkKeywords
        (
            o,
            {
                "massFlowWindow", "particleWriteEvery", "stallWindow", "tracerLayers",
                "lagrangian"
            }
        );
        s.lagrangian = o.getOrDefault<bool>("lagrangian", true);
        const scalar w = 0.1;
        s.massFlowWindow = getInRange(o, "massFlowWindow", SMALL, GREAT, &w);
        const label every = 1, none = 0;
        s.particleWriteEvery =
            getLabelInRange(o, "particleWriteEvery", 1, 1000000000, &every);
        const scalar zero = 0;
        s.stallWindow = getInRange(o, "stallWindow", 0, GREAT, &zero);
        s.tracerLayers = getLabelInRange(o, "tracerLayers", 0, 20, &none);
    }

    //- contactNetwork/flowDisc: the disc the flow is counted through
    void readFlowDisc(const dictionary& d, demContactNetwork& n)
    {
        checkKeywords(d, {"centre", "normal", "radius"});
        n.discCentre = toVec3(getVector(d, "centre"));
        n.discNormal = getUnit(d, "normal");
        n.discRadius = getInRange(d, "radius", SMALL, GREAT);
    }

    void readContactNetwork(const dictionary& c, demContactNetwork& n)
    {
        checkKeywords
        (
            c,
            {
                "region", "flowDisc", "archFactor", "rateWindow", "minCrossings",
                "maxEvents"
            }
        );
        n.enabled = true;
        n.region = readRegion(c.subDict("region"));
        readFlowDisc(c.subDict("flowDisc"), n);
        const scalar f = 10, w = 0.05;
        const label m = 10, e = 200;
        n.archFactor = getInRange(c, "archFactor", 1, 1e6, &f);
        n.rateWindow = getInRange(c, "rateWindow", SMALL, GREAT, &w);
        n.minCrossings = getLabelInRange(c, "minCrossings", 2, 1000000000, &m);
        n.maxEvents = getLabelInRange(c, "maxEvents", 0, 1000000000, &e);
    }

    //- liquid/basis: what waterContent is a fraction of
    dem::bridge::WaterContentBasis readWaterContentBasis(const dictionary& l)
    {
        const word basis(l.get<word>("basis"));
        if (basis == "volume")
        {
            return dem::bridge::WaterContentBasis::VolumePerSolidVolume;
        }
        if (basis != "mass")
        {
            FatalIOErrorInFunction(l)
                << "Keyword basis = " << basis << " in " << l.name() << " is not valid."
                << " Valid choices are (volume mass): liquid volume per solid volume,"
                << " or liquid mass per solid mass" << exit(FatalIOError);
        }
        return dem::bridge::WaterContentBasis::MassPerSolidMass;
    }

    //- The liquid and the bridge's forces: capillary and viscous
    void readBridgeForces(const dictionary& l, dem::WetConfig& w)
    {
        const scalar rhoL = 1000, sigma = 0.072, eta = 1e-3, hmin = 1e-6, zero = 0;
        w.liquidDensity = getInRange(l, "liquidDensity", 1, 1e5, &rhoL);
        w.surfaceTension = getInRange(l, "surfaceTension", 0, 1, &sigma);
        w.viscosity = getInRange(l, "viscosity", 0, 1e4, &eta);
        w.contactAngle = getInRange(l, "contactAngle", 0, 89, &zero)*dem::pi/180;
        w.capillary = l.getOrDefault<word>("capillary", "toroidal");
        w.viscousNormal = l.getOrDefault<bool>("viscousNormal", true);
        w.viscousTangential = l.getOrDefault<bool>("viscousTangential", true);
        w.minGap = getInRange(l, "minGap", 1e-12, 1e-2, &hmin);
    }

    //- The films, how a bridge takes liquid from them and gives it back at
    //  rupture, and whether walls take bridges
    void readFilmTransfer(const dictionary& l, dem::WetConfig& w)
    {
        const scalar zero = 0, frac = 0.05;
        w.minFilmThickness = getInRange(l, "minFilmThickness", 0, 1e-2, &zero);
        w.minFilmVolume = getInRange(l, "minFilmVolume", 0, 1, &zero);
        w.filmTransfer = l.getOrDefault<word>("filmTransfer", "capFraction");
        w.transferFraction = getInRange(l, "transferFraction", 1e-6, 0.5, &frac);
        w.ruptureSplit = l.getOrDefault<word>("ruptureSplit", "asContributed");
        w.wallBridges = l.getOrDefault<bool>("wallBridges", true);
    }

    //- The friction of wet contacts (lubrication)
    void readWetFriction(const dictionary& l, dem::WetConfig& w)
    {
        const scalar zero = 0;
        w.lubrication = l.getOrDefault<word>("lubrication", "none");
        w.muWet = getInRange(l, "muWet", 0, 10, &zero);
        w.wetFrictionWithBridge = l.getOrDefault<bool>("wetFrictionWithBridge", false);
    }

    void readPendularLimit(const dictionary& l, dem::WetConfig& w)
    {
        const scalar por = 0.4, sat = 0.3;
        w.pendular.porosity = getInRange(l, "pendularPorosity", 0.2, 0.7, &por);
        w.pendular.max_saturation = getInRange(l, "pendularSaturation", 0.01, 1, &sat);
    }

    //- The pendular regime, for every particle material (libDEM's check
    //  says why): beyond it the pairwise bridge model does not hold
    void checkPendular(const dictionary& l, const demSetup& s)
    {
        const dem::WetConfig& w = s.config.wet;
        const word basis(l.get<word>("basis"));
        for (const demInjection& in : s.injections)
        {
            const dem::Material& m = s.materials[in.spec.material];
            try
            {
                dem::bridge::check_pendular
                (
                    dem::bridge::WaterContent{w.waterContent, w.basis},
                    m.density, w.liquidDensity, w.pendular
                );
            }
            catch (const std::exception& e)
            {
                FatalIOErrorInFunction(l)
                    << "Keyword waterContent = " << w.waterContent << " (basis "
                    << basis << ") in " << l.name() << " is out of the model's"
                    << " range for material " << m.name.c_str() << ": " << e.what()
                    << nl << "The pendular limit is set by pendularPorosity and"
                    << " pendularSaturation (defaults 0.4 and 0.3); raise it only"
                    << " knowingly: beyond it the bridges merge (funicular regime)"
                    << " and the pairwise bridge model no longer holds."
                    << exit(FatalIOError);
            }
        }
    }
}


Foam::wetDEM::demSetup Foam::wetDEM::readDemProperties
(
    const dictionary& dict,
    const vector& g
)
{
    checkKeywords
    (
        dict,
        {
            "materials", "pairs", "contactModel", "timeStep", "skin", "walls",
            "outlets", "injections", "gates", "output", "threads", "maxOverlapRatio",
            "liquid", "contactNetwork"
        }
    );

    // in the order the original single function read them, so that the
    // first of several mistakes reported stays the same
    demSetup s;
    s.config.gravity = toVec3(g);
    readContactModel(dict.subDict("contactModel"), s.config);
    readTimeStep(dict.subDict("timeStep"), s.config);
    readSkinOverlapThreads(dict, s.config);
    readMaterials(dict.subDict("materials"), s);
    readPairs(dict.subDict("pairs"), s);
    if (dict.found("walls"))
    {
        readWalls(dict.subDict("walls"), s);
    }
    s.outletPatches = dict.getOrDefault<wordList>("outlets", wordList());
    if (dict.found("injections"))
    {
        for (const entry& e : dict.subDict("injections"))
        {
            s.injections.append(readInjection(e, s));
        }
    }
    if (dict.found("gates"))
    {
        for (const entry& e : dict.subDict("gates"))
        {
            s.gates.append(readGate(e, s));
        }
    }
    if (dict.found("output"))
    {
        readOutput(dict.subDict("output"), s);
    }
    if (dict.found("contactNetwork"))
    {
        readContactNetwork(dict.subDict("contactNetwork"), s.network);
    }
    // last: the pendular check needs the injections' materials
    readLiquid(dict, s);
    return s;
}


void Foam::wetDEM::readLiquid(const dictionary& dict, demSetup& s)
{
    const bool bridges = s.config.model.adhesion == "liquidBridge";
    if (!dict.found("liquid"))
    {
        if (bridges)
        {
            FatalIOErrorInFunction(dict)
                << "contactModel adhesion liquidBridge in " << dict.name()
                << " needs the sub-dictionary 'liquid' (waterContent, basis,"
                << " surfaceTension, viscosity, ...)" << exit(FatalIOError);
        }
        return;
    }
    const dictionary& l = dict.subDict("liquid");
    if (!bridges)
    {
        FatalIOErrorInFunction(l)
            << "The sub-dictionary liquid in " << dict.name() << " has no effect"
            << " with contactModel adhesion " << s.config.model.adhesion
            << ": set adhesion liquidBridge, or remove liquid" << exit(FatalIOError);
    }
    checkKeywords
    (
        l,
        {
            "waterContent", "basis", "liquidDensity", "surfaceTension",
            "viscosity", "contactAngle", "capillary", "viscousNormal",
            "viscousTangential", "minGap", "minFilmThickness", "minFilmVolume",
            "filmTransfer", "transferFraction", "ruptureSplit", "wallBridges",
            "lubrication", "muWet", "wetFrictionWithBridge", "pendularPorosity",
            "pendularSaturation"
        }
    );
    dem::WetConfig& w = s.config.wet;
    w.basis = readWaterContentBasis(l);
    w.waterContent = getInRange(l, "waterContent", 0, 10);
    readBridgeForces(l, w);
    readFilmTransfer(l, w);
    readWetFriction(l, w);
    readPendularLimit(l, w);
    checkPendular(l, s);
}


void Foam::wetDEM::reportDemSetup(const demSetup& s, Ostream& os)
{
    const dem::SystemConfig& c = s.config;
    os  << "demProperties (resolved):" << nl
        << "    contactModel  normal " << c.model.normal.c_str()
        << ", tangential " << c.model.tangential.c_str()
        << ", rolling " << c.model.rolling.c_str()
        << ", adhesion " << c.model.adhesion.c_str() << nl
        << "    timeStep      dt " << c.dt << " (0: fraction of Rayleigh), "
        << "rayleighFraction " << c.timeStepFraction
        << ", hardLimit " << c.timeStepHardLimit << nl
        << "    skin          " << c.skin << " m (0: 0.4 x smallest radius)" << nl
        << "    gravity       (" << c.gravity.x() << " " << c.gravity.y()
        << " " << c.gravity.z() << ")" << nl;
    if (c.model.adhesion == "liquidBridge")
    {
        const dem::WetConfig& w = c.wet;
        os  << "    liquid        waterContent " << w.waterContent << " ("
            << (w.basis == dem::bridge::WaterContentBasis::VolumePerSolidVolume
                ? "liquid volume per solid volume" : "liquid mass per solid mass")
            << "), capillary " << w.capillary.c_str() << ", sigma "
            << w.surfaceTension << " N/m, eta " << w.viscosity << " Pa s, viscous "
            << (w.viscousNormal ? "normal " : "") << (w.viscousTangential ? "tangential" : "")
            << ", h_min " << w.minGap << " m, contact angle "
            << w.contactAngle*180/dem::pi << " deg, lubrication "
            << w.lubrication.c_str() << ", pendular limit: saturation "
            << w.pendular.max_saturation << " at porosity " << w.pendular.porosity << nl;
    }
    if (s.network.enabled)
    {
        const demContactNetwork& n = s.network;
        os  << "    contactNetwork flow disc radius " << n.discRadius
            << " m, arch event after archFactor " << n.archFactor
            << " mean intervals (rateWindow " << n.rateWindow << " s, minCrossings "
            << n.minCrossings << "), at most " << n.maxEvents << " networks written" << nl;
    }
    for (int i = 0; i < s.materials.size(); ++i)
    {
        const dem::Material& m = s.materials[i];
        os  << "    material      " << m.name.c_str() << ": E " << m.youngsModulus
            << " Pa, nu " << m.poissonRatio << ", rho " << m.density << " kg/m3"
            << (m.rigid ? ", rigid" : "");
        if (m.coarseGraining != 1)
        {
            os  << ", coarse graining: parcels of l = " << m.coarseGraining
                << " (each " << pow3(m.coarseGraining) << " particles)";
        }
        os  << nl;
    }
    for (int a = 0; a < s.materials.size(); ++a)
    {
        for (int b = a; b < s.materials.size(); ++b)
        {
            const dem::PairProperties& p = s.materials.pair(a, b);
            os  << "    pair          " << s.materials[a].name.c_str() << "-"
                << s.materials[b].name.c_str() << ": friction " << p.friction
                << ", restitution " << p.restitution
                << ", rollingFriction " << p.rollingFriction << nl;
        }
    }
    for (const demInjection& in : s.injections)
    {
        os  << "    injection     " << in.name << ": " << in.spec.count
            << " particles, d " << in.spec.diameter.smallest() << "-"
            << in.spec.diameter.largest() << " m, "
            << (in.pack ? "pack" : "pour") << " from t = " << in.spec.start;
        if (in.ratio != 1)
        {
            os  << " - parcels of l = " << in.ratio << " for " << in.particles
                << " particles of d " << in.particleDiameter.smallest() << "-"
                << in.particleDiameter.largest() << " m";
        }
        os  << nl;
    }
    for (const demGate& g : s.gates)
    {
        os  << "    gate          " << g.name << ": disc radius " << g.radius
            << ", opens at " << g.openAt << " s" << nl;
    }
    for (const demStlWall& w : s.stlWalls)
    {
        os  << "    stl wall      " << w.name << ": " << w.file << " x " << w.scale
            << ", material " << w.material << nl;
    }
    os  << "    outlets       " << s.outletPatches << nl
        << "    massFlowWindow " << s.massFlowWindow << " s" << nl;
    if (s.tracerLayers > 0)
    {
        os  << "    tracerLayers  " << s.tracerLayers
            << " (tagged 1.." << s.tracerLayers << " when the first gate opens)" << nl;
    }
}
