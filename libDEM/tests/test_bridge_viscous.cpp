// Viscous (lubrication) forces of the bridge, the paper's eqs. (5)-(6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "dem/bridge/capillary.hpp"
#include "dem/bridge/viscous.hpp"

using namespace dem;
using namespace dem::bridge;

TEST(BridgeViscous, MatchesPaperEquations5And6AsPrinted)
{
    const double R0 = 1e-3, eta = 0.002, v = 0.1;
    const double Rstar = reduced_radius(R0, R0);
    for (double h : {1e-6, 1e-5, 5e-5}) {
        // eq. (5): f_vn = 6 pi eta V_n R0^2 / (4 h)
        EXPECT_NEAR(viscous_normal_coefficient(Rstar, h, eta, 1e-9) * v, 6.0 * pi * eta * v * R0 * R0 / (4.0 * h),
                    1e-12 * 6.0 * pi * eta * v * R0 * R0 / (4.0 * h));
        // eq. (6): f_vt = (24/15 ln(R0/(2h)) + 2.8764) pi eta R0 V_t
        const double paper = (24.0 / 15.0 * std::log(R0 / (2.0 * h)) + 2.8764) * pi * eta * R0 * v;
        EXPECT_NEAR(viscous_tangential_coefficient(Rstar, h, eta, 1e-9) * v, paper, 1e-12 * paper);
    }
}

TEST(BridgeViscous, MinimumGapRegularisation)
{
    const double Rs = 0.5e-3, eta = 0.002, hmin = 1e-6;
    EXPECT_DOUBLE_EQ(viscous_normal_coefficient(Rs, 0.0, eta, hmin), viscous_normal_coefficient(Rs, hmin, eta, hmin));
    EXPECT_DOUBLE_EQ(viscous_normal_coefficient(Rs, -1e-5, eta, hmin), viscous_normal_coefficient(Rs, hmin, eta, hmin));
    EXPECT_TRUE(std::isfinite(viscous_tangential_coefficient(Rs, 0.0, eta, hmin)));
    // The tangential bracket is clipped at zero beyond h = R* exp(0.9588*15/8) = 6.04 R*.
    const double h0 = Rs * std::exp(0.9588 * 15.0 / 8.0);
    EXPECT_NEAR(h0 / Rs, 6.04, 0.01);
    EXPECT_NEAR(viscous_tangential_coefficient(Rs, 0.999 * h0, eta, hmin), 0.0, 1e-3 * 6 * pi * eta * Rs);
    EXPECT_EQ(viscous_tangential_coefficient(Rs, 2.0 * h0, eta, hmin), 0.0);
    ViscousParams bad{eta, 0.0, true, true};
    EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(BridgeViscous, OpposesRelativeMotionAndThirdLaw)
{
    const ViscousParams p{0.002, 1e-6, true, true};
    const Vec3 n = Vec3(0.3, -1.0, 0.2).normalized();
    for (const Vec3& u : {Vec3(1, 0, 0), Vec3(-0.2, 0.5, 0.1), Vec3(0, 0, -3)}) {
        const Vec3 fi = viscous_force_on_i(p, 0.5e-3, 2e-5, n, u);
        const Vec3 fj = viscous_force_on_i(p, 0.5e-3, 2e-5, -n, -u);
        EXPECT_LT((fi + fj).norm(), 1e-15 * fi.norm());
        EXPECT_GT(fi.dot(u), 0.0);  // i is dragged along with j: the pair's relative motion is resisted
    }
}

// Two equal spheres pressed together by a constant force F, resisted only by eq. (5):
// 6 pi eta R*^2 (dh/dt)/h = -F  =>  h(t) = h0 exp(-F t / (6 pi eta R*^2)).
// The ODE dh/dt = -F / c_n(h) is integrated with the kernel's own coefficient (RK4).
TEST(BridgeViscous, LubricationApproachUnderConstantForce)
{
    const double R = 1e-3, eta = 0.002, F = 1e-6, h0 = 1e-4, hmin = 1e-12;
    const double Rs = reduced_radius(R, R);
    const double tau = 6.0 * pi * eta * Rs * Rs / F;
    const double T = 5.0 * tau;  // h falls by e^5
    auto rate = [&](double h) { return -F / viscous_normal_coefficient(Rs, h, eta, hmin); };
    const int N = 2000;
    const double dt = T / N;
    double h = h0, max_err = 0.0;
    for (int k = 1; k <= N; ++k) {
        const double k1 = rate(h), k2 = rate(h + 0.5 * dt * k1), k3 = rate(h + 0.5 * dt * k2), k4 = rate(h + dt * k3);
        h += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        const double exact = h0 * std::exp(-F * k * dt / (6.0 * pi * eta * Rs * Rs));
        max_err = std::max(max_err, std::fabs(h / exact - 1.0));
    }
    std::printf("lubrication approach: tau = %.4e s, max rel. error of h(t) over 5 tau (RK4, %d steps): %.2e\n",
                tau, N, max_err);
    EXPECT_LT(max_err, 1e-9);

    // With h_min the approach becomes linear below h_min: contact is reached in finite time,
    // which is the intended effect of the regularisation (roughness contact).
    const double hm = 1e-6;
    const double v_at_min = F / viscous_normal_coefficient(Rs, 0.0, eta, hm);
    EXPECT_NEAR(v_at_min, F * hm / (6.0 * pi * eta * Rs * Rs), 1e-15);
}

// The lubrication logarithm of eq. (6) without library calls (vectorised in the contact loop)
// against std::log: within 1 ulp over the doubles' normal range, densely where the contact loop
// uses it (R*/h_eff from ~1e-3 to ~1e6) and around x = 1 (the series' worst case, m -> sqrt(2)).
TEST(BridgeViscous, LubricationLogMatchesStdLog)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    auto check = [&](double x) {
        const double a = lubrication_log(x), b = std::log(x);
        const double ulp = std::nextafter(std::abs(b), INFINITY) - std::abs(b);
        const double e = b == 0.0 ? std::abs(a) : std::abs(a - b) / ulp;
        worst = std::max(worst, e);
        ASSERT_LE(e, 1.0) << "x = " << x << ": " << a << " vs " << b;
    };
    for (int k = 0; k < 400000; ++k) check(std::exp(-690.0 + 1380.0 * u(rng)));  // 1e-300 .. 1e300
    for (int k = 0; k < 400000; ++k) check(std::exp(-7.0 + 21.0 * u(rng)));      // 1e-3 .. 1.3e6
    for (int k = 0; k < 200000; ++k) check(1.0 + 1e-6 * (u(rng) - 0.5));
    for (int k = 0; k < 200000; ++k) check(std::sqrt(2.0) * (1.0 + 1e-9 * (u(rng) - 0.5)));
    check(1.0);
    check(2.0);
    check(0.5);
    std::printf("lubrication_log vs std::log: worst %.2f ulp over 1.2e6 arguments\n", worst);
}
