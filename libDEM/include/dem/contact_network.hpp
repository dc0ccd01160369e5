// The contact network (force chains): every particle-particle and particle-wall contact of a
// region with its forces, as System::contactNetwork returns it, its summary statistics and its
// output as VTK XML PolyData lines (one line per contact, between the two centres, or from the
// centre to the contact point on a wall) for ParaView.
//
// The forces are those of the current configuration: each pair is evaluated by the scene's
// contact law on a copy of its history (nothing in the scene changes), with the positions and
// velocities the scene has now - the ones written next to them by System::writeVTP.
#pragma once

#include "dem/region.hpp"
#include "dem/types.hpp"

#include <string>
#include <vector>

namespace dem {

struct NetworkContact {
    GlobalId id1 = -1;      // the particle i (the force below acts on it)
    GlobalId id2 = -1;      // the particle j; -1 for a wall
    int wall = -1;          // the wall's index for a wall contact, else -1
    Vec3 x1 = Vec3::Zero(); // centre of i
    Vec3 x2 = Vec3::Zero(); // centre of j, or the foot of i's centre on the wall
    Vec3 point = Vec3::Zero();   // contact point: the middle of the overlap along n
    Vec3 normal = Vec3::UnitZ(); // unit normal, j (or the wall) -> i
    double overlap = 0;     // delta [m] (< 0: a liquid bridge across a gap)
    double normalForce = 0;      // the contact's normal force along n (elastic + damping) [N], 0 across a gap
    double tangentialForce = 0;  // |tangential contact force| (friction) [N]
    double bridgeForce = 0;      // the liquid bridge's force along n [N] (capillary + viscous; < 0 attractive), 0 dry
    bool bridge = false;         // the pair holds a liquid bridge
};

// Summary of a network (NetworkContact list), forces made dimensionless by `weight` (e.g. the
// weight of a mean particle in the fluid, or in air).
struct NetworkStatistics {
    long contacts = 0;          // touching contacts (overlap > 0), particle-particle and wall
    long wallContacts = 0;      // of which with a wall
    long bridges = 0;           // contacts or gaps holding a liquid bridge
    double meanNormal = 0;      // mean of max(normalForce, 0) over the touching contacts / weight
    double maxNormal = 0;       // largest normalForce / weight
    // Share of the summed normal force carried by the strong network: the contacts whose normal
    // force exceeds the mean (Radjai, Wolf, Jean & Moreau 1998, Phys. Rev. Lett. 80, 61: the
    // strong sub-network, f > <f>, carries the deviatoric load as chains).
    double strongShare = 0;
    double strongFraction = 0;  // fraction of the touching contacts in the strong network
    // |bridge force| / (|bridge force| + contact normal force), summed over the network: the
    // share of the interparticle normal force that the liquid carries (0 dry)
    double bridgeShare = 0;
};

NetworkStatistics networkStatistics(const std::vector<NetworkContact>& contacts, double weight);

// One line per contact; cell data: normalForce, tangentialForce, bridgeForce, overlap (Float64),
// id1, id2 (Int64; id2 -1 for a wall), wall (Int32), contactPoint, normal (Float64 x 3). Points
// are the line ends (two per contact). binary: inline base64 as System::writeVTP; written
// atomically (path.tmp, then renamed).
void writeContactNetworkVTP(const std::string& path, const std::vector<NetworkContact>& contacts,
                            bool binary = true);

}  // namespace dem
