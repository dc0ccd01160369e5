// The models that can be chosen at run time for each slot. The force loop is
// instantiated for every combination (2 x 3 x 3 x |adhesion| laws), generated
// from these lists - no hand-written instantiation list. To add a model: write
// its slot struct and append it to the list here.
#pragma once

#include "dem/contact/contact_law.hpp"
#include "dem/contact/liquid_bridge.hpp"

namespace dem {

template <class... Ts>
struct TypeList {};

using NormalModels = TypeList<NormalHertz, NormalLinear>;
using TangentialModels = TypeList<TangentialHertzMindlin, TangentialMindlinDeresiewicz, TangentialNone>;
using RollingModels = TypeList<RollingNone, RollingConstantTorque, RollingEPSD>;
#ifndef LIBDEM_WITHOUT_WET_SLOT
using AdhesionModels = TypeList<AdhesionNone, AdhesionLiquidBridge>;
#else
// a build without the liquid-bridge slot (compile with -DLIBDEM_WITHOUT_WET_SLOT): only for
// measuring what the compiled-in wet slot costs a dry scene (bench/wet_slot_cost.sh); the wet
// tests need the slot
using AdhesionModels = TypeList<AdhesionNone>;
#endif

template <class... Ts>
inline std::string namesOf(TypeList<Ts...>) {
    std::string s;
    ((s += (s.empty() ? "" : ", ") + std::string(Ts::name)), ...);
    return s;
}

}  // namespace dem
