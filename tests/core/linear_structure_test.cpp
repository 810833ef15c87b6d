// The exact modal co-simulation step of LinearStructureModel against an independent reference:
// the matrix exponential of the whole first-order system (Eigen's expm of the augmented matrix).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "components/core/linear_structure.hpp"

namespace mowersim::core {
namespace {

// Three masses in a chain on springs to ground and between them, Rayleigh damping, one port
// at the middle mass. Enough to exercise coupled modes and a proportional C.
class Chain : public LinearStructureModel {
 public:
  Chain(double alpha, double beta, bool proportional) : alpha_(alpha), beta_(beta), prop_(proportional) {
    ports_.resize(1);
    ports_[0].name = "p";
  }
  void declare(VariableTable& t) override {
    declare_structure(t, {"a", "b", "c"}, {"m", "m", "m"}, ports_, {"the middle mass"}, true);
  }
  void setup(const ModelContext&) override {
    Eigen::Matrix3d m = Eigen::Vector3d(2.0, 1.0, 3.0).asDiagonal();
    Eigen::Matrix3d k;
    k << 3e3, -1e3, 0, -1e3, 2e3, -1e3, 0, -1e3, 1.5e3;
    Eigen::Matrix3d c = alpha_ * m + beta_ * k;
    if (!prop_) c(0, 0) += 5.0;  // breaks proportionality
    StructuralModel s;
    s.mass = m.sparseView();
    s.stiffness = k.sparseView();
    s.damping = c.sparseView();
    SparseMatrix t(6, 3);
    t.insert(2, 1) = 1.0;  // port z follows DOF b
    assemble(std::move(s), {t}, 9.81);
  }
  std::vector<Port> ports_;
  double alpha_, beta_;
  bool prop_;
};

Eigen::VectorXd expm_reference(const Model& model, int nx, int nu, const Eigen::VectorXd& x0,
                               const Eigen::VectorXd& u, double h) {
  const Eigen::SparseMatrix<double> j = model.jacobian(0, x0, u);
  const Eigen::MatrixXd a = Eigen::MatrixXd(j).topLeftCorner(nx, nx);
  Eigen::VectorXd f0(nx);
  model.derivatives(0, Eigen::VectorXd::Zero(nx), u, f0);  // B u + gravity
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(nx + 1, nx + 1);
  aug.topLeftCorner(nx, nx) = a;
  aug.topRightCorner(nx, 1) = f0;
  const Eigen::MatrixXd e = (aug * h).exp();
  return e.topLeftCorner(nx, nx) * x0 + e.topRightCorner(nx, 1);
}

TEST(LinearStructureModel, ExactStepEqualsMatrixExponentialOfTheWholeSystem) {
  Chain chain(0.5, 2e-4, true);
  VariableTable t;
  chain.declare(t);
  chain.setup({});
  chain.set_modal_cutoff(1e30);  // resolve every mode, also at h = 0.7 s (w h up to 38)
  Eigen::VectorXd x(6);
  x << 1e-3, -2e-3, 5e-4, 0.01, 0.0, -0.02;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u[2] = 40.0;
  for (double h : {1e-3, 0.05, 0.7}) {
    Eigen::VectorXd xe = x;
    ASSERT_TRUE(chain.advance_exact(h, u, Eigen::VectorXd::Zero(6), xe));
    const Eigen::VectorXd ref = expm_reference(chain, 6, 6, x, u, h);
    // Both are exact; the difference is rounding in the eigen-decomposition and expm.
    EXPECT_LE((xe - ref).cwiseAbs().maxCoeff(), 1e-11 * ref.cwiseAbs().maxCoeff()) << "h = " << h;
  }
}

TEST(LinearStructureModel, ExactStepWithLinearlyVaryingLoadEqualsMatrixExponential) {
  // Reference: the whole system with the input as two extra states [u; du], u' = du, du' = 0.
  Chain chain(0.5, 2e-4, true);
  VariableTable t;
  chain.declare(t);
  chain.setup({});
  Eigen::VectorXd x(6);
  x << 1e-3, -2e-3, 5e-4, 0.01, 0.0, -0.02;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
  u[2] = 40.0;
  du[2] = -3000.0;  // N/s
  const Eigen::MatrixXd j = Eigen::MatrixXd(chain.jacobian(0, x, u));
  const Eigen::MatrixXd a = j.topLeftCorner(6, 6), b = j.topRightCorner(6, 6);
  Eigen::VectorXd f0(6);
  chain.derivatives(0, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), f0);  // gravity
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(19, 19);
  aug.block(0, 0, 6, 6) = a;
  aug.block(0, 6, 6, 6) = b;
  aug.block(6, 12, 6, 6) = Eigen::MatrixXd::Identity(6, 6);
  aug.block(0, 18, 6, 1) = f0;
  Eigen::VectorXd z0(19);
  z0 << x, u, du, 1.0;
  for (double h : {1e-3, 0.05}) {
    const Eigen::VectorXd ref = ((aug * h).exp() * z0).head(6);
    Eigen::VectorXd xe = x;
    ASSERT_TRUE(chain.advance_exact(h, u, du, xe));
    EXPECT_LE((xe - ref).cwiseAbs().maxCoeff(), 1e-11 * ref.cwiseAbs().maxCoeff()) << "h = " << h;
  }
}

// Modes above the cutoff drop their inertia and keep their damping. With every mode above it,
// one step long against the modes' lag (c_i / w_i^2 <= 2.2 ms here) from any state must land
// on the steady response of C q' + K q = f to the ramp f(t) = T^T (u + du t) at the step's end:
// q = K^-1 (f(h) - C K^-1 T^T du), v = K^-1 T^T du (the chain has no nodes, so no gravity): dense
// solves, independent of the modal code. The damping term is 0.7 % of q here; without it the
// co-simulated frame modes of the MTR 122 lost most of their damping (docs/coupling.md).
void expect_inertia_free_steady_ramp(double alpha) {
  SCOPED_TRACE("alpha " + std::to_string(alpha));
  Chain chain(alpha, 2e-4, true);
  VariableTable t;
  chain.declare(t);
  chain.setup({});
  const Eigen::MatrixXd k = Eigen::MatrixXd(chain.structure().stiffness);
  const Eigen::MatrixXd c = Eigen::MatrixXd(chain.structure().damping);
  Eigen::VectorXd x(6);
  x << 1e-3, -2e-3, 5e-4, 0.01, 0.0, -0.02;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
  u[2] = 40.0;
  du[2] = -300.0;  // N/s
  const double h = 0.25;
  Eigen::Vector3d f_now = Eigen::Vector3d::Zero(), rate = Eigen::Vector3d::Zero();
  f_now[1] += u[2] + du[2] * h;  // the port's z drives DOF b
  rate[1] = du[2];
  const Eigen::Vector3d v_ref = k.ldlt().solve(rate);
  const Eigen::Vector3d q_ref = k.ldlt().solve(f_now - c * v_ref);
  const Eigen::Vector3d q_undamped = k.ldlt().solve(f_now);
  ASSERT_GT((q_ref - q_undamped).norm(), 1e-3 * q_ref.norm());  // the damping term matters
  for (double cutoff : {1e-6, 0.0}) {  // Hz; 0: Nyquist 1/(2h) = 2 Hz, below every mode (2.53, 5.37, 8.13 Hz)
    chain.set_modal_cutoff(cutoff);
    Eigen::VectorXd xe = x;
    ASSERT_TRUE(chain.advance_exact(h, u, du, xe));
    EXPECT_LE((xe.head(3) - q_ref).cwiseAbs().maxCoeff(), 1e-12 * q_ref.cwiseAbs().maxCoeff())
        << "cutoff " << cutoff;
    EXPECT_LE((xe.tail(3) - v_ref).cwiseAbs().maxCoeff(), 1e-12 * v_ref.cwiseAbs().maxCoeff())
        << "cutoff " << cutoff;
  }
  // With the cutoff above every mode the step is dynamic again.
  chain.set_modal_cutoff(100.0);
  Eigen::VectorXd xe = x;
  ASSERT_TRUE(chain.advance_exact(h, u, du, xe));
  EXPECT_GT((xe.head(3) - q_ref).cwiseAbs().maxCoeff(), 1e-2 * q_ref.cwiseAbs().maxCoeff());
}

// alpha = 0.5: every mode its own lag (stepped one by one); alpha = 0: one lag beta for all
// (stepped together).
TEST(LinearStructureModel, ModesAboveTheCutoffLoseTheirInertiaButKeepTheirDamping) {
  expect_inertia_free_steady_ramp(0.5);
  expect_inertia_free_steady_ramp(0.0);
}

// What that means for a coupled response: a harmonic port force, stepped at 1 kHz with linear
// ramps between samples, every mode above the cutoff. The port's steady response must be the
// inertia-free receptance T (K + j w C)^-1 T^T, loss angle included (heavier stiffness damping,
// beta = 0.01 s: C = beta K, so atan(w beta) = 7.2 degrees at 2 Hz), within the ramps' O((w h)^2) error.
TEST(LinearStructureModel, QuasiStaticModesKeepTheirLossAngleUnderHarmonicLoad) {
  Chain chain(0.0, 0.01, true);
  VariableTable t;
  chain.declare(t);
  chain.setup({});
  chain.set_modal_cutoff(1e-6);
  const Eigen::MatrixXcd k = Eigen::MatrixXd(chain.structure().stiffness).cast<std::complex<double>>();
  const Eigen::MatrixXcd c = Eigen::MatrixXd(chain.structure().damping).cast<std::complex<double>>();
  const double f_hz = 2.0, w = 2 * std::numbers::pi * f_hz, h = 1e-3, amplitude = 50.0;
  Eigen::VectorXcd load = Eigen::VectorXcd::Zero(3);
  load[1] = 1.0;
  const std::complex<double> receptance =
      (k + std::complex<double>(0.0, w) * c).partialPivLu().solve(load)[1];  // m/N at DOF b
  // Step two seconds (the lags are 10 ms), then fit z = a cos(w t) + b sin(w t) over the third.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  const int steps = 3000;
  Eigen::MatrixXd fit(1000, 2);
  Eigen::VectorXd z(1000);
  for (int i = 0; i < steps; ++i) {
    const double t0 = i * h;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
    u[2] = amplitude * std::sin(w * t0);
    du[2] = (amplitude * std::sin(w * (t0 + h)) - u[2]) / h;
    ASSERT_TRUE(chain.advance_exact(h, u, du, x));
    if (i >= steps - 1000) {
      const double t1 = t0 + h;
      fit.row(i - (steps - 1000)) << std::cos(w * t1), std::sin(w * t1);
      z[i - (steps - 1000)] = x[1];
    }
  }
  const Eigen::Vector2d ab = fit.colPivHouseholderQr().solve(z);
  // u = A sin(w t) = Re(-j A e^{jwt}), z = Re(-j A H e^{jwt}) = a cos(w t) + b sin(w t):
  // H = (b + j a) / A.
  const std::complex<double> simulated(ab[1] / amplitude, ab[0] / amplitude);
  const double loss_deg = -std::arg(receptance) * 180.0 / std::numbers::pi;
  ASSERT_GT(loss_deg, 3.0);  // the case tests something
  EXPECT_NEAR(std::abs(simulated) / std::abs(receptance), 1.0, 1e-3);
  EXPECT_NEAR(std::arg(simulated / receptance) * 180.0 / std::numbers::pi, 0.0, 0.05);
}

// With C = beta K every inertia-free mode lags by beta, and they are stepped together (the
// collective form, LinearStructureModel::prepare_step): it must give the per-mode step's result
// to rounding, with some modes dynamic and some not (cut-off 4 Hz: 2.53 Hz dynamic, 5.37 and
// 8.13 Hz inertia-free) and with none dynamic, over a run of ramped harmonic loads.
TEST(LinearStructureModel, InertiaFreeModesSteppedTogetherEqualThePerModeStep) {
  for (double cutoff : {4.0, 1e-6}) {
    Chain together(0.0, 2e-3, true), apart(0.0, 2e-3, true);
    VariableTable t1, t2;
    together.declare(t1);
    together.setup({});
    apart.declare(t2);
    apart.setup({});
    apart.set_collective_quasi_static(false);
    together.set_modal_cutoff(cutoff);
    apart.set_modal_cutoff(cutoff);
    Eigen::VectorXd xa(6), xb(6);
    xa << 1e-3, -2e-3, 5e-4, 0.01, 0.0, -0.02;
    xb = xa;
    const double h = 1e-3;
    double scale = 0.0, worst = 0.0;
    for (int i = 0; i < 500; ++i) {
      Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
      u[2] = 30.0 * std::sin(20.0 * i * h);
      du[2] = (30.0 * std::sin(20.0 * (i + 1) * h) - u[2]) / h;
      ASSERT_TRUE(together.advance_exact(h, u, du, xa));
      ASSERT_TRUE(apart.advance_exact(h, u, du, xb));
      scale = std::max(scale, xb.cwiseAbs().maxCoeff());
      worst = std::max(worst, (xa - xb).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-12 * scale) << "cutoff " << cutoff << " Hz";
  }
}

TEST(LinearStructureModel, NonProportionalDampingHasNoExactStep) {
  Chain chain(0.5, 2e-4, false);
  VariableTable t;
  chain.declare(t);
  chain.setup({});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  EXPECT_FALSE(chain.advance_exact(1e-3, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), x));
}

}  // namespace
}  // namespace mowersim::core
