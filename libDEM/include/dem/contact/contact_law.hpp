// A contact law composed of four slots: Normal x Tangential x Rolling x Adhesion.
//
// Each slot is a struct of stateless inline functions (normal.hpp,
// tangential.hpp, rolling.hpp, adhesion.hpp). ContactLaw glues them for one
// pair; the force loop is a template on the law, instantiated for every
// combination of the lists in model_list.hpp and chosen once at set-up, so the
// hot loop holds no virtual call and empty slots (history size 0, `None`)
// compile away.
//
// Per-contact history: historySize doubles per pair, laid out as
// [tangential | rolling | adhesion].
#pragma once

#include "dem/contact/adhesion.hpp"
#include "dem/contact/geometry.hpp"
#include "dem/contact/normal.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/tangential.hpp"

namespace dem {

template <class N, class T, class R, class A>
struct ContactLaw {
    using Normal = N;
    using Tangential = T;
    using Rolling = R;
    using Adhesion = A;
    static constexpr int historyT = T::historySize;
    static constexpr int historyR = R::historySize;
    static constexpr int historyA = A::historySize;
    static constexpr int historySize = historyT + historyR + historyA;

    // Evaluate one pair. Returns true while the pair must keep its history
    // (touching, or an adhesion slot still alive). fe returns the elastic
    // normal force (0 when not touching).
    // g.dampScale is filled here (N::dampingScale).
    DEM_INLINE static bool evaluate(ContactGeometry& g, const PairCoeffs& c, double* h, ContactForce& out,
                                double& fe) {
        if (g.delta > 0.0) {
            g.dampScale = N::dampingScale(g);
            evaluateTouching(g, c, h, out, fe);
            return true;
        }
        fe = 0.0;
        if constexpr (A::enabled) {
            // not touching, kept for the adhesion slot (a liquid bridge): the tangential and rolling
            // springs belong to a contact area (Mindlin & Deresiewicz 1953), so they restart at zero;
            // a contact that re-forms within the bridge is a new contact
            clearContactSprings(h);
            out = ContactForce{};
            return A::apply(g, c, h + historyT + historyR, out);
        }
        return false;
    }

    // The tangential and rolling parts of a pair's history, zeroed (a pair beyond contact).
    DEM_INLINE static void clearContactSprings(double* h) {
        for (int q = 0; q < historyT + historyR; ++q) h[q] = 0.0;
    }

    // The touching branch of evaluate (g.delta > 0), with g.dampScale already set
    // (N::dampingScaleOf(g.meff, g.a)): the batched force loop computes the square roots of many
    // contacts at once.
    DEM_INLINE static void evaluateTouching(const ContactGeometry& g, const PairCoeffs& c, double* h, ContactForce& out,
                                        double& fe) {
        out.fn = N::force(g, c, fe);
        if constexpr (A::enabled) {
            // the adhesion slot may change the sliding friction (wet-friction lubrication model)
            const double mu = A::friction(g, c, h + historyT + historyR);
            if (mu != c.mu) {
                PairCoeffs cw = c;
                cw.mu = mu;
                out.ft = T::template force<N>(g, cw, out.fn, h);
            } else {
                out.ft = T::template force<N>(g, c, out.fn, h);
            }
        } else {
            out.ft = T::template force<N>(g, c, out.fn, h);
        }
        out.mroll = R::torque(g, c, out.fn, fe, h + historyT);
        if constexpr (A::enabled) A::apply(g, c, h + historyT + historyR, out);
    }

    static double elasticEnergy(const ContactGeometry& g, const PairCoeffs& c, const double* h) {
        if (g.delta <= 0.0) return 0.0;
        double e = N::energy(N::elastic(g, c), g.delta);
        if constexpr (historyT > 0) e += T::template energy<N>(g, c, h);
        return e;
    }
};

}  // namespace dem
