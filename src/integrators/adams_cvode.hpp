#pragma once
// CVODE's handles and callbacks for the ADAMS stepper (adams.hpp): the context, vectors, fixed-point
// solver and memory, freed in reverse order of creation, and the right-hand side, root and error
// callbacks that carry a call's failures back to Adams::advance. Private to adams.cpp.

#include <cstdlib>
#include <exception>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "openpost/integrators/adams.hpp"
#include "openpost/integrators/step_result.hpp"

namespace openpost::integrators {

namespace detail {

struct AdamsCharFree {
  void operator()(char* p) const { std::free(p); }
};

// CVODE's name for a return flag ("CV_TOO_MUCH_WORK"); SUNDIALS 6 mallocs it.
inline std::string adams_flag_name(int flag) {
  const std::unique_ptr<char, AdamsCharFree> p(CVodeGetReturnFlagName(flag));
  return p ? std::string(p.get()) : fmt::format("CVODE flag {}", flag);
}

// Throws for a CVODE set-up call that failed: a bug or an allocation failure, not a run condition.
inline void adams_check(int flag, const char* call) {
  if (flag != CV_SUCCESS)
    throw std::runtime_error(fmt::format("ADAMS stepper: {} returned {}", call, adams_flag_name(flag)));
}

}  // namespace detail


struct Adams::Cvode {
  // RAII for CVODE's handles (the members below are freed in reverse order of creation).
  struct ContextFree {
    void operator()(SUNContext c) const { SUNContext_Free(&c); }
  };
  struct VectorFree {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  struct SolverFree {
    void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
  };
  struct MemoryFree {
    void operator()(void* m) const { CVodeFree(&m); }
  };

  using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
  using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
  using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, SolverFree>;
  using MemoryPtr = std::unique_ptr<void, MemoryFree>;

  ContextPtr context;
  VectorPtr y;    // the state handed to CVODE and returned by it
  VectorPtr dky;  // CVODE's derivative at the end of a call
  SolverPtr solver;
  MemoryPtr memory;
  sunindextype n = 0;
  bool initialized = false;  // CVodeInit was called
  // CVODE's root finding: the number of functions it has (0: off), whether it has been on with
  // them since the last (re)initialization (only then is CVODE's memory of g at the last point,
  // its glo and tlo, valid for a continued call), the directions (CVodeSetRootDirection's array)
  // and CVodeGetRootInfo's.
  std::size_t n_events = 0;
  bool roots_continuous = false;
  std::vector<int> directions;
  std::vector<int> root_info;

  // Set for the duration of one call of step().
  detail::AdamsRhs rhs = nullptr;
  void* system = nullptr;
  detail::AdamsEvents events = nullptr;
  void* event_object = nullptr;
  double* capture_f0 = nullptr;  // the first evaluation after a (re)initialization is f(t0, x0)
  std::exception_ptr exception;
  // The evaluations that failed in this call: the count of recoverable ones, whether one was
  // fatal (or not finite, or threw), and the last one's time.
  int recoverable_failures = 0;
  bool fatal = false;
  bool not_finite = false;
  bool event_failed = false;  // the event functions failed (returned false, threw, not finite)
  bool event_not_finite = false;
  double eval_t = 0.0;
  std::size_t eval_component = 0;
  double eval_value = 0.0;
  std::string message;  // CVODE's last error message

  void begin_call(detail::AdamsRhs f, void* s, detail::AdamsEvents e, void* eo) {
    rhs = f;
    system = s;
    events = e;
    event_object = eo;
    capture_f0 = nullptr;
    exception = nullptr;
    recoverable_failures = 0;
    fatal = false;
    not_finite = false;
    event_failed = false;
    event_not_finite = false;
    message.clear();
  }

  void end_call() {
    rhs = nullptr;
    system = nullptr;
    events = nullptr;
    event_object = nullptr;
    capture_f0 = nullptr;
  }

  // SUNDIALS 6's fixed-point solver turns every failure of the derivative inside its iteration
  // into a convergence failure (SUN_NLS_CONV_RECVR: `if (retval != SUN_NLS_SUCCESS) break;`),
  // so CVODE would shrink its step and creep on. To stop it, a fatal failure (and a recoverable
  // one after max_recoverable_failures in one call) sticks: every later evaluation of the call
  // fails at once without calling the system, and CVODE gives up within its 10 convergence
  // failures (CV_CONV_FAILURE), or at once where it calls f itself (CV_RHSFUNC_FAIL).
  static int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    Cvode& c = *static_cast<Cvode*>(user_data);
    if (c.fatal) return -1;
    if (c.recoverable_failures >= max_recoverable_failures) return 1;
    const auto n = static_cast<std::size_t>(c.n);
    const std::span<const double> x(N_VGetArrayPointer(y), n);
    const std::span<double> dxdt(N_VGetArrayPointer(ydot), n);
    DerivativeStatus s = DerivativeStatus::fatal;
    try {
      s = c.rhs(c.system, t, x, dxdt);
    } catch (...) {
      c.exception = std::current_exception();
      c.fatal = true;
      return -1;
    }
    if (s != DerivativeStatus::ok) {
      c.eval_t = t;
      if (s == DerivativeStatus::recoverable) {
        ++c.recoverable_failures;
        return 1;
      }
      c.fatal = true;
      return -1;
    }
    if (const std::size_t bad = first_non_finite(dxdt); bad < n) {
      c.fatal = true;
      c.not_finite = true;
      c.eval_t = t;
      c.eval_component = bad;
      c.eval_value = dxdt[bad];
      return -1;
    }
    if (c.capture_f0 != nullptr) {
      std::ranges::copy(dxdt, c.capture_f0);
      c.capture_f0 = nullptr;
    }
    return 0;
  }

  // CVODE's root function (CVRootFn). A failure, an exception or a value that is not finite makes
  // CVODE return CV_RTFUNC_FAIL at once (CVODE's behaviour with a NaN g is undefined: its sign
  // tests would silently miss or invent roots).
  static int root_callback(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
    Cvode& c = *static_cast<Cvode*>(user_data);
    if (c.event_failed || c.events == nullptr) return -1;
    const std::span<const double> x(N_VGetArrayPointer(y), static_cast<std::size_t>(c.n));
    const std::span<double> g(gout, c.n_events);
    bool ok = false;
    try {
      ok = c.events(c.event_object, t, x, g);
    } catch (...) {
      c.exception = std::current_exception();
      c.event_failed = true;
      return -1;
    }
    c.eval_t = t;
    if (!ok) {
      c.event_failed = true;
      return -1;
    }
    if (const std::size_t bad = first_non_finite(g); bad < c.n_events) {
      c.event_failed = true;
      c.event_not_finite = true;
      c.eval_component = bad;
      c.eval_value = g[bad];
      return -1;
    }
    return 0;
  }

  // Keeps CVODE's message for the diagnostic instead of printing it.
  static void error_callback(int error_code, const char*, const char*, char* msg, void* eh_data) {
    if (error_code < 0 && msg != nullptr) static_cast<Cvode*>(eh_data)->message = msg;
  }

  explicit Cvode(std::size_t dimension) : n(static_cast<sunindextype>(dimension)) {
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0 || ctx == nullptr) throw std::bad_alloc();
    context.reset(ctx);
    y.reset(N_VNew_Serial(n, ctx));
    dky.reset(N_VNew_Serial(n, ctx));
    solver.reset(y ? SUNNonlinSol_FixedPoint(y.get(), 0, ctx) : nullptr);
    memory.reset(CVodeCreate(CV_ADAMS, ctx));
    if (!y || !dky || !solver || !memory) throw std::bad_alloc();
    detail::adams_check(CVodeSetErrHandlerFn(memory.get(), &error_callback, this), "CVodeSetErrHandlerFn");
    detail::adams_check(CVodeSetUserData(memory.get(), this), "CVodeSetUserData");
  }

  // CVodeInit at (t, y) and the options, which CVodeReInit keeps.
  void init(double t, const AdamsTolerances& tol) {
    void* m = memory.get();
    detail::adams_check(CVodeInit(m, &rhs_callback, t, y.get()), "CVodeInit");
    detail::adams_check(CVodeSStolerances(m, tol.relative, tol.absolute), "CVodeSStolerances");
    detail::adams_check(CVodeSetMaxOrd(m, static_cast<int>(tol.max_order)), "CVodeSetMaxOrd");
    detail::adams_check(CVodeSetNonlinearSolver(m, solver.get()), "CVodeSetNonlinearSolver");
    detail::adams_check(CVodeSetMaxNumSteps(m, Adams::max_internal_steps), "CVodeSetMaxNumSteps");
    if (tol.max_step_s > 0.0) detail::adams_check(CVodeSetMaxStep(m, tol.max_step_s), "CVodeSetMaxStep");
    initialized = true;
  }

  [[nodiscard]] std::size_t evaluations() const {
    long count = 0;
    if (initialized) CVodeGetNumRhsEvals(memory.get(), &count);
    return static_cast<std::size_t>(count);
  }
  [[nodiscard]] std::size_t event_evaluations() const {
    long count = 0;
    if (initialized) CVodeGetNumGEvals(memory.get(), &count);
    return static_cast<std::size_t>(count);
  }
  [[nodiscard]] std::size_t steps() const {
    long count = 0;
    if (initialized) CVodeGetNumSteps(memory.get(), &count);
    return static_cast<std::size_t>(count);
  }
};

}  // namespace openpost::integrators
