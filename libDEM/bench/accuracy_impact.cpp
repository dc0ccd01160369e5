// Speed against accuracy at the impact level (issue 8): one sphere of the paper's steel
// (d 2 mm, rho 7400, nu 0.3) hits a plane of the same material, no gravity, and the
// measured restitution, contact duration and largest overlap are compared with Hertz
// theory (Johnson 1985, sec. 11.4; ../../shared/VALIDATION.md section 1):
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.9416 delta_max / v (e = 1)
// (the contact's start and end interpolated between steps), and the oblique rebound with the rigid-body impulse result of the sliding regime
// (Chung & Ooi 2011, test 4): e_t = v_t'/v_t = 1 - mu (1+e)/tan(theta) when
// tan(theta) > 3.5 mu (1+e). One knob at a time, the others at the base setting
// (E 2.7e6 Pa, dt 0.2 of the Rayleigh time, 0.5 m/s, Hertz + incremental tangential):
//   E           2.7e6 ... 2e11 (steel) at dt = 0.2 t_R
//   dt, dt2     dt 0.05 ... 0.5 t_R at 0.5 m/s and at 2 m/s (5 m/s would overlap 0.75 R at E 2.7e6)
//   normal      Hertz and linear (k_n: Hertz secant stiffness at 0.5 m/s, as the tank's
//               normalModel linear) at 0.1, 0.5, 1 and 2 m/s
//   tangential  incremental (hertzMindlin) and Mindlin-Deresiewicz, e_t at 10-80 deg,
//               mu 0.3, e 0.5 (sliding above 57.6 deg), at 0.2 and 0.05 t_R
// The cost of an impact scene is its number of DEM steps per simulated second, 1/dt
// (exact; the cost of one step does not depend on E, and is measured on the hopper).
// Prints one CSV table on stdout (header first).
//
//   accuracy_impact [-knobs "E dt dt2 normal tangential"]
#include "dem/system.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using namespace dem;

namespace {

constexpr double kR = 1e-3, kRho = 7400, kNu = 0.3, kBaseE = 2.7e6, kBaseFraction = 0.2, kBaseV = 0.5;
constexpr double kMu = 0.3, kE = 0.5;

struct Setting {
    double E = kBaseE, fraction = kBaseFraction, v = kBaseV, thetaDeg = 0, restitution = kE;
    std::string normal = "hertz", tangential = "hertzMindlin";
};

double mass() { return kRho * 4.0 / 3.0 * pi * kR * kR * kR; }
double estar(double E) { return E / (2 * (1 - kNu * kNu)); }  // equal materials, sphere on plane
double hertzDmax(double E, double v) { return std::pow(15 * mass() * v * v / (16 * estar(E) * std::sqrt(kR)), 0.4); }
double hertzTc(double E, double v) { return 2.9416 * hertzDmax(E, v) / v; }
// Hertz's secant stiffness F_max / delta_max of a head-on impact at v (tankFeeding's linear k_n)
double secantKn(double E, double v) { return 4.0 / 3.0 * estar(E) * std::sqrt(kR) * std::sqrt(hertzDmax(E, v)); }

struct Outcome {
    double e = 0, tc = 0, dmax = 0, et = 0, dt = 0;
};

Outcome impact(const Setting& s) {
    SystemConfig cfg;
    cfg.gravity = Vec3::Zero();
    cfg.threads = 1;
    cfg.model.normal = s.normal;
    cfg.model.tangential = s.tangential;
    cfg.log = [](const std::string&) {};
    cfg.dt = s.fraction * System::rayleighTime(kR, kRho, s.E, kNu);
    cfg.timeStepFraction = 1.0;  // the sweep goes past the usual warning on purpose
    cfg.timeStepHardLimit = 1.0;
    System sys(cfg);
    const int steel = sys.materials().add({"steel", s.E, kNu, kRho});
    const int wall = sys.materials().add({"wall", s.E, kNu, kRho});
    PairProperties pp;
    pp.restitution = s.restitution;
    pp.friction = kMu;
    if (s.normal == "linear") pp.linearKn = secantKn(s.E, kBaseV);
    sys.materials().setDefaultPair(pp);
    sys.walls().addPlane(Vec3::Zero(), Vec3::UnitZ(), wall);
    const double th = s.thetaDeg * pi / 180, vt = s.v * std::sin(th), vn = s.v * std::cos(th);
    sys.addParticle(Vec3(0, 0, kR + 1e-12), kR, steel, Vec3(vt, 0, -vn));
    // step to separation; the contact's start and end are interpolated linearly between the
    // steps that bracket each change of sign of the overlap, so that t_c is the discrete
    // trajectory's own, not rounded to whole steps
    Particles& p = sys.particles();
    auto overlap = [&]() { return p.radius[0] - p.x[0].z(); };
    Outcome o;
    double prev = overlap(), tPrev = 0, tStart = NAN, tEnd = NAN;
    for (long k = 0; k < 100000000L; ++k) {
        sys.step(1);
        const double d = overlap(), t = sys.time();
        if (d > 0 && std::isnan(tStart)) tStart = tPrev + (t - tPrev) * (-prev) / (d - prev);
        if (d > 0) o.dmax = std::max(o.dmax, d);
        if (d <= 0 && !std::isnan(tStart)) {
            tEnd = tPrev + (t - tPrev) * prev / (prev - d);
            break;
        }
        prev = d;
        tPrev = t;
    }
    o.e = p.v[0].z() / vn;
    o.tc = tEnd - tStart;
    o.et = vt > 0 ? p.v[0].x() / vt : 0;
    o.dt = sys.dt();
    return o;
}

void row(const std::string& knob, const std::string& setting, bool reference, const Setting& s) {
    // elastic impact for the contact duration and overlap, damped one for e (and e_t)
    Setting el = s;
    el.restitution = 1.0;
    el.thetaDeg = 0;
    const Outcome oe = impact(el);
    const Outcome od = impact(s);
    const double tcH = hertzTc(s.E, s.v), dmH = hertzDmax(s.E, s.v);
    const double th = s.thetaDeg * pi / 180;
    const bool sliding = s.thetaDeg > 0 && std::tan(th) > 3.5 * kMu * (1 + kE);
    const double etRef = sliding ? 1 - kMu * (1 + kE) / std::tan(th) : NAN;
    const double baseDt = kBaseFraction * System::rayleighTime(kR, kRho, kBaseE, kNu);
    std::printf("%s,%s,%d,%.4g,%.3g,%s,%s,%.3g,%.3g,%.5e,%.3f,%.3f,%.6f,%.5e,%.5e,%.5e,%.5e,%.6f,%.6f,%.4g\n",
                knob.c_str(), setting.c_str(), reference ? 1 : 0, s.E, s.fraction, s.normal.c_str(),
                s.tangential.c_str(), s.v, s.thetaDeg, oe.dt, tcH / oe.dt, baseDt / oe.dt, od.e, oe.tc, tcH, oe.dmax,
                dmH, od.et, etRef, hertzTc(2e11, s.v));
}

std::string fmt(const char* f, double x) {
    char b[64];
    std::snprintf(b, sizeof b, f, x);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    std::string knobs = "E dt dt2 normal tangential";
    for (int a = 1; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        if (k == "-knobs") knobs = argv[a + 1];
        else {
            std::fprintf(stderr, "accuracy_impact: unknown option %s; valid: -knobs \"E dt dt2 normal tangential\"\n",
                         k.c_str());
            return 2;
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::printf("knob,setting,reference,E,fraction,normal,tangential,v,theta,dt,steps_per_contact,cost_ratio,"
                "e,tc,tc_hertz,dmax,dmax_hertz,et,et_sliding,tc_steel\n");
    std::istringstream in(knobs);
    std::string k;
    while (in >> k) {
        if (k == "E") {
            for (double E : {2.7e6, 2.7e7, 2.7e8, 2.7e9, 2.7e10, 2e11}) {
                Setting s;
                s.E = E;
                row("E", fmt("%.2g Pa", E), E == 2e11, s);
            }
        } else if (k == "dt" || k == "dt2") {
            for (double f : {0.05, 0.1, 0.2, 0.3, 0.4, 0.5}) {
                Setting s;
                s.fraction = f;
                if (k == "dt2") s.v = 2.0;
                row(k, fmt("%.2g t_R", f), f == 0.05, s);
            }
        } else if (k == "normal") {
            for (double v : {0.1, 0.5, 1.0, 2.0}) {
                for (const char* n : {"hertz", "linear"}) {
                    Setting s;
                    s.v = v;
                    s.normal = n;
                    row("normal", std::string(n) + fmt(" %.2g m/s", v), s.normal == "hertz", s);
                }
            }
            for (const char* n : {"hertz", "linear"}) {  // the same at 0.05 t_R: the step's share
                Setting s;
                s.normal = n;
                s.fraction = 0.05;
                row("normal", std::string(n) + " 0.5 m/s 0.05 t_R", false, s);
            }
        } else if (k == "tangential") {
            for (double f : {0.2, 0.05}) {
                for (double th : {10.0, 20.0, 30.0, 45.0, 60.0, 70.0, 80.0}) {
                    for (const char* t : {"hertzMindlin", "mindlinDeresiewicz"}) {
                        Setting s;
                        s.thetaDeg = th;
                        s.tangential = t;
                        s.fraction = f;
                        row("tangential", std::string(t) + fmt(" %.0f deg", th) + fmt(" %.2g t_R", f),
                            s.tangential == std::string("hertzMindlin") && f == 0.05, s);
                    }
                }
            }
        } else {
            std::fprintf(stderr, "accuracy_impact: unknown knob %s; valid: E dt dt2 normal tangential\n", k.c_str());
            return 2;
        }
    }
    std::fprintf(stderr, "accuracy_impact: %.2f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}
