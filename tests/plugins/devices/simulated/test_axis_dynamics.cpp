// The per-axis solver against closed-form mass-damper-friction motion.
#include <cmath>

#include <catch2/catch.hpp>

#include "axis_dynamics.hpp"

using haptic::plugins::simulated::AxisDynamics;
using haptic::plugins::simulated::AxisState;

TEST_CASE("axis: free mass-damper decays as x0 + v0*tau*(1 - exp(-t/tau))", "[simulated][axis]") {
  const double m = 0.075, b = 0.5, v0 = 0.2, tau = m / b;
  AxisDynamics axis(m, b, 0.0);
  axis.set_step(1e-4);
  AxisState s{0.01, v0};
  for (int i = 1; i <= 3000; ++i) {
    axis.advance(s, 0.0, 1e-4);
    if (i % 500 == 0) {
      const double t = i * 1e-4;
      CHECK(s.x_m == Approx(0.01 + v0 * tau * (1.0 - std::exp(-t / tau))).epsilon(1e-12));
      CHECK(s.v_m_per_s == Approx(v0 * std::exp(-t / tau)).epsilon(1e-12));
    }
  }
}

TEST_CASE("axis: constant force response does not depend on the step size", "[simulated][axis]") {
  const double m = 0.075, b = 0.5, F = 1.3, tau = m / b, t = 0.05;
  AxisDynamics axis(m, b, 0.0);
  AxisState one{0.0, 0.0}, many{0.0, 0.0};
  axis.advance(one, F, t);
  for (int i = 0; i < 1000; ++i) axis.advance(many, F, t / 1000);
  const double x = F / b * (t - tau * (1.0 - std::exp(-t / tau)));
  CHECK(one.x_m == Approx(x).epsilon(1e-12));
  CHECK(many.x_m == Approx(x).epsilon(1e-10));
  CHECK(one.v_m_per_s == Approx(F / b * (1.0 - std::exp(-t / tau))).epsilon(1e-12));
}

TEST_CASE("axis: no damping gives constant acceleration", "[simulated][axis]") {
  AxisDynamics axis(0.5, 0.0, 0.0);
  AxisState s{0.0, 0.1};
  axis.advance(s, 2.0, 0.3);
  CHECK(s.x_m == Approx(0.1 * 0.3 + 0.5 * 4.0 * 0.09).epsilon(1e-14));
  CHECK(s.v_m_per_s == Approx(0.1 + 4.0 * 0.3).epsilon(1e-14));
}

TEST_CASE("axis: Coulomb friction sticks below f_c and stops a slide exactly", "[simulated][axis]") {
  const double m = 0.1, fc = 0.05;
  AxisDynamics axis(m, 0.0, fc);
  SECTION("static: |F| <= f_c holds the axis") {
    AxisState s{0.002, 0.0};
    for (int i = 0; i < 100; ++i) axis.advance(s, 0.049, 1e-3);
    CHECK(s.x_m == 0.002);
    CHECK(s.v_m_per_s == 0.0);
  }
  SECTION("a slide stops after m*v0/f_c, having gone m*v0^2/(2 f_c), and stays") {
    const double v0 = 0.03;
    AxisState s{0.0, v0};
    double friction = 0.0;
    for (int i = 0; i < 200; ++i) friction += axis.advance(s, 0.0, 1e-3).friction_J;  // stop at 60 ms
    CHECK(s.v_m_per_s == 0.0);
    CHECK(s.x_m == Approx(m * v0 * v0 / (2 * fc)).epsilon(1e-12));
    CHECK(friction == Approx(0.5 * m * v0 * v0).epsilon(1e-12));
  }
  SECTION("with damping the stop time is tau*ln(1 + v0*b/f_c)") {
    const double b = 0.5, v0 = 0.1, tau = m / b;
    AxisDynamics damped(m, b, fc);
    AxisState s{0.0, v0};
    const double t_stop = tau * std::log(1.0 + v0 * b / fc);
    damped.advance(s, 0.0, t_stop * 0.999);
    CHECK(s.v_m_per_s > 0.0);
    AxisState t{0.0, v0};
    damped.advance(t, 0.0, t_stop * 1.5);
    CHECK(t.v_m_per_s == 0.0);
    // x(t_stop) = v_inf*t + tau*v0 with v_inf = -f_c/b.
    CHECK(t.x_m == Approx(-fc / b * t_stop + tau * v0).epsilon(1e-12));
  }
  SECTION("a force above f_c reverses the slide within the step") {
    AxisState s{0.0, 0.01};
    axis.advance(s, -0.15, 0.1);  // decelerates at 2 m/s^2, stops at 5 ms, then accelerates at 1 m/s^2
    CHECK(s.v_m_per_s == Approx(-(0.1 - 0.005) * 1.0).epsilon(1e-12));
    const double x_stop = 0.01 * 0.005 / 2.0;
    CHECK(s.x_m == Approx(x_stop - 0.5 * 1.0 * 0.095 * 0.095).epsilon(1e-12));
  }
}

TEST_CASE("axis: energy balance 1/2 m dv^2 = F dx - b int v^2 - friction", "[simulated][axis]") {
  const double m = 0.075, b = 0.5, fc = 0.04;
  AxisDynamics axis(m, b, fc);
  axis.set_step(1e-4);
  AxisState s{0.0, 0.05};
  double work = 0, damping = 0, friction = 0;
  for (int i = 0; i < 20000; ++i) {
    const double F = 0.3 * std::sin(i * 1e-4 * 40.0);
    const double x0 = s.x_m;
    const auto w = axis.advance(s, F, 1e-4);
    work += F * (s.x_m - x0);
    damping += b * w.v_squared_integral;
    friction += w.friction_J;
  }
  const double dke = 0.5 * m * (s.v_m_per_s * s.v_m_per_s - 0.05 * 0.05);
  CHECK(friction > 0.0);
  CHECK(dke == Approx(work - damping - friction).margin(1e-12));
}
