#include "openpost/vehicle/trim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "openpost/vehicle/trim_messages.hpp"

namespace openpost::vehicle {
namespace {

using Mat2 = Eigen::Matrix2d;

constexpr std::size_t kPitch = 0, kYaw = 1;
constexpr std::array<std::string_view, 3> kCgInputs{"XCG", "YCG", "ZCG"};
constexpr std::array<std::string_view, 3> kCgTableInputs{"XCGT", "YCGT", "ZCGT"};
// The central-difference step of the flap-trim derivatives: within one segment of a linear table
// the difference is exact; on a smooth table its error is ~(1e-6)^2 relative, far below Newton's needs.
constexpr double kFlapStep_rad = 1e-6;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::string_view plane_name(std::size_t plane) { return plane == kPitch ? "pitch" : "yaw"; }

// ---- building -------------------------------------------------------------------------------

class TrimCheck {
 public:
  TrimCheck(TrimPlanes planes, Diagnostics& out) : planes_(planes), out_(out) {}

  void add(Diagnostic d) {
    clean_ = clean_ && d.severity != Severity::error;
    out_.add(std::move(d));
  }
  void invalid(std::string_view setting, double value, std::string_view requirement) {
    Diagnostic d = make_diagnostic(trim_messages::setting_invalid, trim_planes_name(planes_), setting, value,
                                   requirement);
    d.key_path = std::string(setting);
    d.expected = std::string(requirement);
    add(std::move(d));
  }
  void fail() { clean_ = false; }
  [[nodiscard]] TrimPlanes planes() const { return planes_; }
  [[nodiscard]] bool clean() const { return clean_; }

 private:
  TrimPlanes planes_;
  Diagnostics& out_;
  bool clean_ = true;
};

void check_settings(const TrimSettings& s, TrimCheck& check) {
  for (const auto& [input, limit] : {std::pair{"TRIMLP", s.pitch_limit_rad}, std::pair{"TRIMLY", s.yaw_limit_rad}})
    if (!(limit > 0.0 && limit <= std::numbers::pi / 2.0)) check.invalid(input, limit * kDeg, "in (0, 90] deg");
  if (!(std::isfinite(s.tolerance) && s.tolerance > 0.0)) check.invalid("TRIMTL", s.tolerance, "a finite number > 0");
  if (s.max_iterations == 0) check.invalid("TRIMIT", 0.0, ">= 1");
  bool cg_given = false;
  for (std::size_t k = 0; k < 3; ++k) {
    cg_given = cg_given || s.cg_R_m[k] || s.cg_tables[k];
    if (s.cg_R_m[k] && s.cg_tables[k])
      check.invalid(kCgInputs[k], *s.cg_R_m[k], fmt::format("not given together with the table {}", kCgTableInputs[k]));
  }
  if (!cg_given) check.add(make_diagnostic(trim_messages::geometry_missing, trim_planes_name(s.planes)));
}

std::string table_name(const CoefficientTable& table) {
  return std::visit([](const auto& t) { return std::string(t.name()); }, table.table);
}

bool reads(const CoefficientSum& sum, VariableId v) {
  return std::ranges::any_of(sum.tables(), [&](const CoefficientTable& t) {
    return std::ranges::find(t.arguments, v) != t.arguments.end() || t.multiplier_variable == v;
  });
}

// A table may take no trim output, but the aerodynamic coefficient tables the flap deflections:
// the trim computes the rest from the tables themselves.
void check_reads(const CoefficientSum& sum, bool deflections_allowed, TrimCheck& check) {
  for (const CoefficientTable& table : sum.tables()) {
    std::vector<VariableId> taken = table.arguments;
    if (table.multiplier_variable) taken.push_back(*table.multiplier_variable);
    for (VariableId v : taken) {
      if (variable_info(v).category != "trim") continue;
      if (deflections_allowed && (v == kPitchFlap || v == kYawFlap)) continue;
      Diagnostic d = make_diagnostic(trim_messages::table_reads_trim, fmt::format("table '{}'", table_name(table)),
                                     variable_info(v).name);
      d.key_path = fmt::format("$TABLE '{}' / ARGS", table_name(table));
      check.add(std::move(d));
    }
  }
}

void check_controls(const TrimModel& model, const AerodynamicsModel& aero, const PropulsionModel& propulsion,
                    TrimCheck& check) {
  const std::string_view option = trim_planes_name(model.planes);
  if (model.mode == TrimMode::engines) {
    if (std::ranges::none_of(propulsion.engines, &Engine::trims))
      check.add(make_diagnostic(trim_messages::no_trimming_engine, option));
    return;
  }
  if (aero.form == AeroForm::none) {
    check.add(make_diagnostic(trim_messages::flaps_without_aerodynamics, option));
    return;
  }
  const auto deflection_read = [&](VariableId flap, const CoefficientSum& moment) {
    return reads(moment, flap) || reads(aero.drag_or_axial, flap) || reads(aero.lift_or_normal, flap) ||
           reads(aero.side, flap);
  };
  if (model.trims_pitch() && !deflection_read(kPitchFlap, model.pitch_moment))
    check.add(make_diagnostic(trim_messages::deflection_unused, "pitch", "DELFP", "CMT"));
  if (model.trims_yaw() && !deflection_read(kYawFlap, model.yaw_moment))
    check.add(make_diagnostic(trim_messages::deflection_unused, "yaw", "DELFY", "CLNT"));
}

std::optional<CoefficientSum> sum_of(std::string_view input, std::span<const math::TableSpec> specs,
                                     Diagnostics& out) {
  return make_coefficient_sum(input, specs, out);
}

// ---- solving --------------------------------------------------------------------------------

struct Controls {
  double pitch = 0.0;
  double yaw = 0.0;
  [[nodiscard]] double operator[](std::size_t plane) const { return plane == kPitch ? pitch : yaw; }
  double& operator[](std::size_t plane) { return plane == kPitch ? pitch : yaw; }
};

struct Evaluation {
  std::array<PlaneMoments, 2> planes;
  // The size the residual is compared with: the sum of the magnitudes of every term of Eqs. VI-19
  // to VI-25 (each engine's, and the aerodynamic moment's three), which a balance cancels.
  std::array<double, 2> scales{};
  double cm = 0.0;
  double cn = 0.0;
  [[nodiscard]] double residual(std::size_t plane) const { return planes[plane].total_N_m(); }
  [[nodiscard]] double scale(std::size_t plane) const { return scales[plane]; }
};

// The moment balance at one flight condition, as a function of the trim controls.
class TrimProblem {
 public:
  TrimProblem(const TrimModel& model, const AerodynamicsModel& aero, const PropulsionModel& propulsion,
              const TrimConditions& conditions, VariableValues& values)
      : model_(model), aero_(aero), propulsion_(propulsion), conditions_(conditions), values_(values) {
    for (std::size_t k = 0; k < 3; ++k)
      cg_R_m_[static_cast<Eigen::Index>(k)] =
          model.cg_tables[k].empty() ? model.cg_R_m[static_cast<Eigen::Index>(k)] : model.cg_tables[k].evaluate(values);
    const double eta = conditions.throttle.value_or(throttle_setting(propulsion, values));
    for (std::size_t i = 0; i < propulsion.engines.size(); ++i)
      thrust_N_[i] =
          evaluate_engine(propulsion.engines[i], values, eta, conditions.pressure_Pa, conditions.temperature_K).thrust_N;
  }

  [[nodiscard]] bool trims(std::size_t plane) const {
    return plane == kPitch ? model_.trims_pitch() : model_.trims_yaw();
  }
  [[nodiscard]] double limit(std::size_t plane) const {
    return plane == kPitch ? model_.pitch_limit_rad : model_.yaw_limit_rad;
  }
  [[nodiscard]] const Vec3& cg_R_m() const { return cg_R_m_; }

  [[nodiscard]] GimbalTrim gimbal(const Controls& u) const {
    if (model_.mode != TrimMode::engines) return {};
    return {trims(kPitch) ? std::optional(u.pitch) : std::nullopt, trims(kYaw) ? std::optional(u.yaw) : std::nullopt};
  }

  // Eqs. VI-19 to VI-25 at the controls `u`; under flap trim, with DELFP, DELFY = u in `values`.
  Evaluation evaluate(const Controls& u) {
    Evaluation e;
    if (model_.mode == TrimMode::flaps) {
      values_[kPitchFlap] = trims(kPitch) ? u.pitch : 0.0;
      values_[kYawFlap] = trims(kYaw) ? u.yaw : 0.0;
    }
    const AeroCoefficients c = aerodynamic_forces(aero_, values_, conditions_.dynamic_pressure_Pa, conditions_.alpha_rad)
                                   .coefficients;
    e.cm = model_.pitch_moment.evaluate(values_);
    e.cn = model_.yaw_moment.evaluate(values_);
    const double qS = conditions_.dynamic_pressure_Pa * aero_.reference_area_m2;
    const double l = aero_.reference_length_m;
    const Vec3 d = cg_R_m_ - model_.aero_reference_R_m;  // Delta x_R, Delta y_R, Delta z_R
    e.planes[kPitch].aero_N_m = qS * (e.cm * l + c.cn * d.x() - c.ca * d.z());  // Eq. VI-19
    e.planes[kYaw].aero_N_m = qS * (e.cn * l + c.cy * d.x() - c.ca * d.y());    // Eq. VI-23
    e.scales[kPitch] = std::abs(qS) * (std::abs(e.cm * l) + std::abs(c.cn * d.x()) + std::abs(c.ca * d.z()));
    e.scales[kYaw] = std::abs(qS) * (std::abs(e.cn * l) + std::abs(c.cy * d.x()) + std::abs(c.ca * d.y()));
    const GimbalTrim trim = gimbal(u);
    for (std::size_t i = 0; i < propulsion_.engines.size(); ++i) {
      const Engine& engine = propulsion_.engines[i];
      const EngineAngles a = engine_angles(engine, trim);
      const Vec3 dp = cg_R_m_ - engine.gimbal_point_R_m;  // Delta x_p, Delta y_p, Delta z_p
      const double T = thrust_N_[i];
      const double ci_p = std::cos(a.pitch_rad), si_p = std::sin(a.pitch_rad);
      const double ci_y = std::cos(a.yaw_rad), si_y = std::sin(a.yaw_rad);
      const double pitch = T * ci_y * (ci_p * dp.z() - si_p * dp.x());  // Eqs. VI-20, VI-21
      const double yaw = T * (ci_p * ci_y * dp.y() + si_y * dp.x());    // Eqs. VI-24, VI-25
      const bool trimming = engine.trims && model_.mode == TrimMode::engines;
      (trimming ? e.planes[kPitch].trimming_N_m : e.planes[kPitch].nontrimming_N_m) += pitch;
      (trimming ? e.planes[kYaw].trimming_N_m : e.planes[kYaw].nontrimming_N_m) += yaw;
      e.scales[kPitch] += std::abs(pitch);
      e.scales[kYaw] += std::abs(yaw);
    }
    return e;
  }

  // d(moment of plane r)/d(control of plane c): the trimming engines' terms differentiated
  // (the small-angle solution about the current angles), or central differences of the flap tables.
  Mat2 jacobian(const Controls& u) {
    Mat2 J = Mat2::Zero();
    if (model_.mode == TrimMode::flaps) {
      for (std::size_t c : {kPitch, kYaw}) {
        if (!trims(c)) continue;
        Controls up = u, down = u;
        up[c] += kFlapStep_rad;
        down[c] -= kFlapStep_rad;
        const Evaluation plus = evaluate(up), minus = evaluate(down);
        for (std::size_t r : {kPitch, kYaw})
          J(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
              (plus.residual(r) - minus.residual(r)) / (2.0 * kFlapStep_rad);
      }
      return J;
    }
    const GimbalTrim trim = gimbal(u);
    for (std::size_t i = 0; i < propulsion_.engines.size(); ++i) {
      const Engine& engine = propulsion_.engines[i];
      if (!engine.trims) continue;
      const EngineAngles a = engine_angles(engine, trim);
      const Vec3 dp = cg_R_m_ - engine.gimbal_point_R_m;
      const double T = thrust_N_[i];
      const double ci_p = std::cos(a.pitch_rad), si_p = std::sin(a.pitch_rad);
      const double ci_y = std::cos(a.yaw_rad), si_y = std::sin(a.yaw_rad);
      J(0, 0) += T * ci_y * (-si_p * dp.z() - ci_p * dp.x());
      J(0, 1) += -T * si_y * (ci_p * dp.z() - si_p * dp.x());
      J(1, 0) += -T * si_p * ci_y * dp.y();
      J(1, 1) += T * (-ci_p * si_y * dp.y() + ci_y * dp.x());
    }
    return J;
  }

  [[nodiscard]] std::string control_name(std::size_t plane) const {
    if (model_.mode == TrimMode::engines) return fmt::format("trimming engines' {} gimbal angle", plane_name(plane));
    return fmt::format("flap deflection {}", plane == kPitch ? "DELFP" : "DELFY");
  }

  [[noreturn]] void fail(const MessageSpec& spec, std::size_t plane, const Evaluation& e, const Controls& u,
                         std::size_t iterations) const {
    throw DiagnosticError(make_diagnostic(spec, plane_name(plane), fmt::format("{:.6g}", e.residual(plane)),
                                          control_name(plane), fmt::format("{:.6g}", u[plane] * kDeg),
                                          fmt::format("{:.6g}", limit(plane) * kDeg), iterations));
  }

 private:
  const TrimModel& model_;
  const AerodynamicsModel& aero_;
  const PropulsionModel& propulsion_;
  const TrimConditions& conditions_;
  VariableValues& values_;
  Vec3 cg_R_m_ = Vec3::Zero();
  std::array<double, kMaxEngines> thrust_N_{};
};

}  // namespace

std::string_view trim_planes_name(TrimPlanes planes) {
  switch (planes) {
    case TrimPlanes::pitch: return "PITCH";
    case TrimPlanes::yaw: return "YAW";
    case TrimPlanes::both: return "BOTH";
    case TrimPlanes::none: break;
  }
  return "NONE";
}

std::string_view trim_mode_name(TrimMode mode) { return mode == TrimMode::flaps ? "FLAPS" : "ENGINES"; }

std::vector<VariableId> TrimModel::table_reads() const {
  std::vector<VariableId> taken;
  for (const CoefficientSum* sum : {&cg_tables[0], &cg_tables[1], &cg_tables[2], &pitch_moment, &yaw_moment})
    for (const CoefficientTable& table : sum->tables()) {
      taken.insert(taken.end(), table.arguments.begin(), table.arguments.end());
      if (table.multiplier_variable) taken.push_back(*table.multiplier_variable);
    }
  return taken;
}

std::optional<TrimModel> make_trim(const TrimSettings& settings, const AerodynamicsModel& aero,
                                   const PropulsionModel& propulsion, Diagnostics& out) {
  TrimModel model;
  if (settings.planes == TrimPlanes::none) return model;
  TrimCheck check(settings.planes, out);
  check_settings(settings, check);
  model.planes = settings.planes;
  model.mode = settings.mode;
  model.aero_reference_R_m = settings.aero_reference_R_m;
  model.pitch_limit_rad = settings.pitch_limit_rad;
  model.yaw_limit_rad = settings.yaw_limit_rad;
  model.tolerance = settings.tolerance;
  model.max_iterations = settings.max_iterations;
  for (std::size_t k = 0; k < 3; ++k) {
    model.cg_R_m[static_cast<Eigen::Index>(k)] = settings.cg_R_m[k].value_or(0.0);
    if (!settings.cg_tables[k]) continue;
    std::optional<CoefficientSum> table = sum_of(kCgTableInputs[k], std::span(&*settings.cg_tables[k], 1), out);
    if (!table) check.fail();
    else model.cg_tables[k] = std::move(*table);
  }
  std::optional<CoefficientSum> cm = sum_of("CMT", settings.pitch_moment_tables, out);
  std::optional<CoefficientSum> cn = sum_of("CLNT", settings.yaw_moment_tables, out);
  if (!cm || !cn) return std::nullopt;
  model.pitch_moment = std::move(*cm);
  model.yaw_moment = std::move(*cn);
  if (!check.clean()) return std::nullopt;

  check_controls(model, aero, propulsion, check);
  for (const CoefficientSum& table : model.cg_tables) check_reads(table, false, check);
  for (const CoefficientSum* sum : std::initializer_list<const CoefficientSum*>{
           &model.pitch_moment, &model.yaw_moment, &aero.drag_or_axial, &aero.lift_or_normal, &aero.side})
    check_reads(*sum, true, check);
  check_reads(propulsion.throttle_table, false, check);
  for (const Engine& engine : propulsion.engines) {
    check_reads(engine.vacuum_thrust_table, false, check);
    check_reads(engine.flow_rate_table, false, check);
  }
  if (!check.clean()) return std::nullopt;
  return model;
}

GimbalTrim TrimResult::gimbal(const TrimModel& model) const {
  if (model.mode != TrimMode::engines) return {};
  return {model.trims_pitch() ? std::optional(pitch_rad) : std::nullopt,
          model.trims_yaw() ? std::optional(yaw_rad) : std::nullopt};
}

TrimResult solve_trim(const TrimModel& model, const AerodynamicsModel& aero, const PropulsionModel& propulsion,
                      const TrimConditions& conditions, VariableValues& values) {
  TrimProblem problem(model, aero, propulsion, conditions, values);
  const bool both = model.planes == TrimPlanes::both;
  const std::size_t single = model.trims_pitch() ? kPitch : kYaw;
  Controls u;  // from zero: the first Newton step is the manual's small-angle solution
  for (std::size_t iteration = 0;; ++iteration) {
    const Evaluation e = problem.evaluate(u);
    // The trimmed plane furthest from its tolerance, if any.
    std::optional<std::size_t> worst;
    double worst_ratio = 0.0;
    for (std::size_t plane : {kPitch, kYaw}) {
      const double allowed = model.tolerance * e.scale(plane);
      if (!problem.trims(plane) || std::abs(e.residual(plane)) <= allowed) continue;
      const double ratio = std::abs(e.residual(plane)) / allowed;  // NaN for a NaN moment: worst of all
      if (!worst || !(ratio <= worst_ratio)) {
        worst = plane;
        worst_ratio = std::isnan(ratio) ? std::numeric_limits<double>::infinity() : ratio;
      }
    }
    if (!worst) {
      TrimResult result;
      result.pitch_rad = model.trims_pitch() ? u.pitch : 0.0;
      result.yaw_rad = model.trims_yaw() ? u.yaw : 0.0;
      result.cg_R_m = problem.cg_R_m();
      result.pitch = e.planes[kPitch];
      result.yaw = e.planes[kYaw];
      result.cm = e.cm;
      result.cn = e.cn;
      result.iterations = iteration;
      return result;
    }
    if (iteration == model.max_iterations) problem.fail(trim_messages::not_converged, *worst, e, u, iteration);

    // The linearised balance about u: residual + J step = 0.
    const Mat2 J = problem.jacobian(u);
    Controls step;
    if (both) {
      const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);  // Cramer's rule on the 2 x 2 balance
      step = {(-e.residual(kPitch) * J(1, 1) + e.residual(kYaw) * J(0, 1)) / det,
              (-e.residual(kYaw) * J(0, 0) + e.residual(kPitch) * J(1, 0)) / det};
      if (!(std::abs(det) > 0.0) || !std::isfinite(step.pitch) || !std::isfinite(step.yaw))
        problem.fail(trim_messages::no_authority, *worst, e, u, iteration);
    } else {
      const auto k = static_cast<Eigen::Index>(single);
      if (!(std::abs(J(k, k)) > 0.0)) problem.fail(trim_messages::no_authority, single, e, u, iteration);
      step[single] = -e.residual(single) / J(k, k);
    }
    Controls next = u;
    for (std::size_t plane : {kPitch, kYaw}) {
      if (!problem.trims(plane)) continue;
      next[plane] = std::clamp(u[plane] + step[plane], -problem.limit(plane), problem.limit(plane));
      // Back at the limit it stood on: the balance lies beyond it.
      if (std::abs(next[plane]) == problem.limit(plane) && next[plane] == u[plane])
        problem.fail(trim_messages::limit_reached, plane, e, u, iteration);
    }
    u = next;
  }
}

}  // namespace openpost::vehicle
