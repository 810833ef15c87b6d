#include "tests/fmus/fmu_test_support.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>

namespace mowersim::testing {

std::string fmu_path(const std::string& name) {
  return std::string(MOWERSIM_FMU_DIR) + "/" + name + ".fmu";
}

std::vector<std::string> all_fmus() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(MOWERSIM_FMU_DIR)) {
    if (e.path().extension() == ".fmu") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void set_operating_point(import::FmuInstance& f, unsigned seed, bool states) {
  const Roles r = roles_of(f.fmu().description());
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<double> u(r.inputs.size());
  for (double& v : u) v = 10.0 * d(gen);
  f.set_reals(r.inputs, u);
  if (!states) return;
  std::vector<double> x(r.states.size());
  for (double& v : x) v = 1e-3 * d(gen);
  const auto& md = f.fmu().description();
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    for (const auto& v : md.variables) {
      if (v.value_reference == r.states[i] && v.name == "z") x[i] = -5e-3;
    }
  }
  f.set_reals(r.states, x);
}

Roles roles_of(const import::ModelDescription& md) {
  Roles r;
  for (const auto& d : md.derivatives) {
    const auto& dv = md.variables[d.index - 1];
    r.derivatives.push_back(dv.value_reference);
    r.states.push_back(md.variables[dv.derivative_of - 1].value_reference);
  }
  for (const auto& v : md.variables) {
    if (v.causality == "input") r.inputs.push_back(v.value_reference);
    if (v.causality == "output") r.outputs.push_back(v.value_reference);
  }
  return r;
}

namespace {
struct MeData {
  import::FmuInstance* fmu;
  int n;
  Roles roles;
};
int me_rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* d = static_cast<MeData*>(data);
  try {
    d->fmu->set_time(t);
    d->fmu->set_states(std::vector<double>(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + d->n));
    const std::vector<double> dx = d->fmu->derivatives();
    std::copy(dx.begin(), dx.end(), N_VGetArrayPointer(ydot));
    return 0;
  } catch (...) {
    return -1;
  }
}
// Newton matrix from the FMU's directional derivatives (the solution's accuracy does not depend
// on it, only the cost of reaching it).
int me_jacobian(realtype t, N_Vector y, N_Vector, SUNMatrix j, void* data, N_Vector, N_Vector,
                N_Vector) {
  auto* d = static_cast<MeData*>(data);
  try {
    d->fmu->set_time(t);
    d->fmu->set_states(std::vector<double>(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + d->n));
    for (int c = 0; c < d->n; ++c) {
      const auto col = d->fmu->directional_derivative(d->roles.derivatives, {d->roles.states[c]}, {1.0});
      for (int r = 0; r < d->n; ++r) SM_ELEMENT_D(j, r, c) = col[r];
    }
    return 0;
  } catch (...) {
    return -1;
  }
}
}  // namespace

std::vector<double> integrate_me(import::FmuInstance& me, double t0, double t1, double rtol) {
  const int n = me.num_states();
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  N_Vector y = N_VNew_Serial(n, ctx);
  const std::vector<double> x0 = me.states();
  std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(y));
  SUNMatrix a = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(y, a, ctx);
  void* mem = CVodeCreate(CV_BDF, ctx);
  MeData data{&me, n, roles_of(me.fmu().description())};
  CVodeInit(mem, me_rhs, t0, y);
  CVodeSetUserData(mem, &data);
  CVodeSStolerances(mem, rtol, rtol * 1e-4);
  CVodeSetLinearSolver(mem, ls, a);
  CVodeSetJacFn(mem, me_jacobian);
  CVodeSetMaxNumSteps(mem, 1000000);
  CVodeSetStopTime(mem, t1);
  double t = t0;
  const int flag = CVode(mem, t1, y, &t, CV_NORMAL);
  std::vector<double> x(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + n);
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  if (flag < 0) throw std::runtime_error("CVODE failed in the test integrator");
  me.set_time(t1);
  me.set_states(x);
  return x;
}

StateIndex state_index(const import::ModelDescription& md, const Roles& r,
                       const std::vector<std::string>& dofs) {
  std::map<std::string, int> position;
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    for (const auto& v : md.variables) {
      if (v.type == import::VariableType::real && v.value_reference == r.states[i]) {
        position[v.name] = static_cast<int>(i);
      }
    }
  }
  StateIndex s;
  for (const auto& d : dofs) {
    s.q.push_back(position.at("q." + d));
    s.v.push_back(position.at("v." + d));
  }
  return s;
}

Eigen::MatrixXd jacobian_from_fmu(const import::FmuInstance& fmu, const Roles& r) {
  std::vector<fmi2ValueReference> unknowns = r.derivatives;
  unknowns.insert(unknowns.end(), r.outputs.begin(), r.outputs.end());
  std::vector<fmi2ValueReference> knowns = r.states;
  knowns.insert(knowns.end(), r.inputs.begin(), r.inputs.end());
  Eigen::MatrixXd j(unknowns.size(), knowns.size());
  for (std::size_t c = 0; c < knowns.size(); ++c) {
    const auto col = fmu.directional_derivative(unknowns, {knowns[c]}, {1.0});
    for (std::size_t i = 0; i < unknowns.size(); ++i) j(i, c) = col[i];
  }
  return j;
}

}  // namespace mowersim::testing
