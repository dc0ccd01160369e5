// Random, non-overlapping insertion of a size distribution into a region, as a
// pack (all at once) or a pour (at a rate over time).
#pragma once

#include "dem/region.hpp"
#include "dem/types.hpp"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace dem {

// Distribution of particle *diameters* [m], truncated to [dmin, dmax].
struct SizeDistribution {
    enum class Kind { Constant, Uniform, Normal, LogNormal, Discrete };
    Kind kind = Kind::Constant;
    double p1 = 0, p2 = 0;          // constant: d; uniform: dmin,dmax; normal: mean,sd; logNormal: mu,sigma of ln d
    double dmin = 0, dmax = 0;      // truncation (set by the factories)
    std::vector<double> values;     // discrete diameters
    std::vector<double> weights;    // discrete number fractions (normalised internally)

    static SizeDistribution constant(double d);
    static SizeDistribution uniform(double dmin, double dmax);
    static SizeDistribution normal(double mean, double sd, double dmin, double dmax);
    static SizeDistribution logNormal(double mu, double sigma, double dmin, double dmax);  // of ln(d)
    static SizeDistribution discrete(const std::vector<double>& d, const std::vector<double>& numberFraction);

    // The distribution of the diameters times l (coarse graining: the parcels of l x the particles'
    // diameters); l = 1 returns it unchanged.
    SizeDistribution scaled(double l) const;

    double sample(std::mt19937_64& rng) const;
    double largest() const { return dmax; }
    double smallest() const { return dmin; }
    void check() const;  // throws InputError
};

struct InsertionSpec {
    std::string name = "inserter";
    Region region;
    SizeDistribution diameter = SizeDistribution::constant(1e-3);
    int material = 0;
    long count = 0;              // particles to insert in total
    double rate = 0.0;           // particles per second; 0: pack all at start
    double start = 0.0;          // time of the first insertion [s]
    double interval = 0.0;       // time between pour insertions; 0: every 100 steps
    Vec3 velocity = Vec3::Zero();
    int tag = 0;
    std::uint64_t seed = 12345;
    int maxAttempts = 200;       // per particle, before giving up for this insertion
};

// One outlet (removal region): each particle whose centre enters it leaves
// the simulation; its exit is recorded.
struct OutletRecord {
    double time;
    GlobalId id;
    double mass;
    double diameter;
    int outlet;
    std::int32_t padding = 0;  // the layout's padding, named so that checkpoints hold no stray bytes
    double liquid = 0.0;  // film liquid [m^3] that left with the particle (its bridges ruptured first)
};

}  // namespace dem
