#include "fmus/adapter/cvode_stepper.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <vector>

namespace mowersim::fmu {

struct CvodeStepper::Impl {
  const core::Model& model;
  int n;
  double rtol;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
  Eigen::VectorXd u0, du, u;  // u = u0 + du (t - t0), set by input_at
  double t0 = 0.0;
  Eigen::VectorXd xbuf;
  void input_at(double t) { u = du.size() ? Eigen::VectorXd(u0 + du * (t - t0)) : u0; }

  Impl(const core::Model& m, int num_states, double tol) : model(m), n(num_states), rtol(tol) {}
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (solver) SUNLinSolFree(solver);
    if (jac) SUNMatDestroy(jac);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }

  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      Eigen::Map<Eigen::VectorXd> ym(N_VGetArrayPointer(yv), self->n);
      self->xbuf = ym;
      Eigen::Map<Eigen::VectorXd> dm(N_VGetArrayPointer(ydot), self->n);
      Eigen::VectorXd dx(self->n);
      self->input_at(t);
      self->model.derivatives(t, self->xbuf, self->u, dx);
      dm = dx;
      return 0;
    } catch (...) {
      return -1;
    }
  }

  static int jacobian(realtype t, N_Vector yv, N_Vector, SUNMatrix j, void* data, N_Vector,
                      N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->xbuf = Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(yv), self->n);
      self->input_at(t);
      const Eigen::SparseMatrix<double> full = self->model.jacobian(t, self->xbuf, self->u);
      SUNMatZero(j);
      for (int c = 0; c < self->n; ++c) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(full, c); it; ++it) {
          if (it.row() < self->n) SM_ELEMENT_D(j, it.row(), c) = it.value();
        }
      }
      return 0;
    } catch (...) {
      return -1;
    }
  }

  static int roots(realtype t, N_Vector yv, realtype* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->xbuf = Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(yv), self->n);
      Eigen::VectorXd z(self->model.num_event_indicators());
      self->input_at(t);
      self->model.event_indicators(t, self->xbuf, self->u, z);
      for (int i = 0; i < z.size(); ++i) g[i] = z[i];
      return 0;
    } catch (...) {
      return -1;
    }
  }
};

namespace {
void check(int flag, const char* what) {
  if (flag < 0) {
    throw std::runtime_error(std::string("CVODE ") + what + " failed: " + CVodeGetReturnFlagName(flag));
  }
}
}  // namespace

CvodeStepper::CvodeStepper(const core::Model& model, int num_states, double relative_tolerance)
    : impl_(std::make_unique<Impl>(model, num_states, relative_tolerance)) {
  Impl& s = *impl_;
  if (SUNContext_Create(nullptr, &s.context) != 0) throw std::runtime_error("SUNContext_Create failed");
  s.y = N_VNew_Serial(s.n, s.context);
  s.jac = SUNDenseMatrix(s.n, s.n, s.context);
  s.solver = SUNLinSol_Dense(s.y, s.jac, s.context);
  s.mem = CVodeCreate(CV_BDF, s.context);
  if (!s.y || !s.jac || !s.solver || !s.mem) throw std::runtime_error("CVODE allocation failed");
  N_VConst(0.0, s.y);
  check(CVodeInit(s.mem, &Impl::rhs, 0.0, s.y), "CVodeInit");
  check(CVodeSetUserData(s.mem, &s), "CVodeSetUserData");
  check(CVodeSStolerances(s.mem, s.rtol, s.rtol * 1e-4), "CVodeSStolerances");
  check(CVodeSetLinearSolver(s.mem, s.solver, s.jac), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(s.mem, &Impl::jacobian), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(s.mem, 100000), "CVodeSetMaxNumSteps");
  check(CVodeSetErrHandlerFn(
            s.mem, [](int, const char*, const char*, char*, void*) {}, nullptr),
        "CVodeSetErrHandlerFn");
  if (model.num_event_indicators() > 0) {
    check(CVodeRootInit(s.mem, model.num_event_indicators(), &Impl::roots), "CVodeRootInit");
  }
}

CvodeStepper::~CvodeStepper() = default;

void CvodeStepper::step(double t, double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                        Eigen::VectorXd& x, const EventCallback& on_event) {
  Impl& s = *impl_;
  s.u0 = u;
  s.du = du;
  s.t0 = t;
  s.input_at(t);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.n) = x;
  // Inputs change at communication points: restart the multistep history there.
  check(CVodeReInit(s.mem, t, s.y), "CVodeReInit");
  const double t_end = t + h;
  check(CVodeSetStopTime(s.mem, t_end), "CVodeSetStopTime");
  double t_now = t;
  const int nz = s.model.num_event_indicators();
  std::vector<int> found(nz);
  while (t_now < t_end) {
    const int flag = CVode(s.mem, t_end, s.y, &t_now, CV_NORMAL);
    check(flag, "step");
    if (flag == CV_ROOT_RETURN) {
      check(CVodeGetRootInfo(s.mem, found.data()), "CVodeGetRootInfo");
      for (int i = 0; i < nz; ++i) {
        if (found[i] != 0 && on_event) on_event(i, found[i] > 0, t_now);
      }
    } else if (flag == CV_TSTOP_RETURN) {
      break;
    }
  }
  x = Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.n);
}

}  // namespace mowersim::fmu
