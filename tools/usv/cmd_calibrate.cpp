// usv calibrate: identify the vessel's damping and actuator parameters from trial data, and
// cross-validate the identification (docs/maneuvering.md#cross-validation).
#include "cli_support.hpp"
#include "commands.hpp"

#include "usv/error.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace usv::cli {
namespace {

std::string percent(double relative) {
  char text[32];
  if (!std::isfinite(relative) || std::fabs(relative) > 9.99) return "undetermined";
  std::snprintf(text, sizeof text, "%.1f %%", 100 * relative);
  return text;
}

std::string sigma_text(const ParameterEstimate& e, double sigma) {
  if (e.relative) return percent(sigma);
  char text[32];
  if (!std::isfinite(sigma) || sigma > 1e6) return "undetermined";
  std::snprintf(text, sizeof text, "%.3g", sigma);
  return text;
}

nlohmann::json parameters_json(const CalibrationResult& r) {
  nlohmann::json out = nlohmann::json::array();
  const auto finite = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  };
  for (const ParameterEstimate& e : r.parameters) {
    nlohmann::json row = {{"name", e.name},
                          {"value", e.value},
                          {"relative_sigma", e.relative},
                          {"data_sigma", finite(e.data_sigma)},
                          {"posterior_sigma", finite(e.posterior_sigma)},
                          {"prior_dominated", e.prior_dominated()}};
    if (e.has_prior) row["prior"] = {{"value", e.prior}, {"sigma", e.prior_sigma}};
    out.push_back(row);
  }
  return out;
}

nlohmann::json fit_json(const CalibrationResult& r) {
  const auto finite = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  };
  return {{"law", braking_law_name(r.law)},
          {"cost", r.cost},
          {"prior_cost", r.prior_cost},
          {"evaluations", r.evaluations},
          {"push_intercept", r.push_intercept},
          {"push_per_yaw_rate", r.push_per_yaw_rate},
          {"condition_number_data", finite(r.condition_data)},
          {"condition_number_posterior", finite(r.condition_posterior)},
          {"parameters", parameters_json(r)}};
}

nlohmann::json cv_json(const CrossValidationResult& cv) {
  nlohmann::json predictions = nlohmann::json::array(), folds = nlohmann::json::array();
  const auto finite = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  };
  for (const HeldOutPrediction& p : cv.predictions) {
    nlohmann::json row = {{"kind", p.kind},
                          {"metric", p.metric},
                          {"actual_m", p.actual},
                          {"held_out_m", finite(p.predicted)},
                          {"held_out_rel_err", p.error()},
                          {"in_sample_m", finite(p.in_sample)},
                          {"in_sample_rel_err", p.in_sample_error()}};
    p.kind == "braking" ? (row["speed_mps"] = p.speed) : (row["scenario"] = p.scenario);
    predictions.push_back(row);
  }
  for (const CrossValidationFold& f : cv.folds) {
    nlohmann::json values;
    for (const ParameterEstimate& e : f.fit.parameters) values[e.name] = e.value;
    folds.push_back({{"held_out", f.held_out}, {"cost", f.fit.cost}, {"parameters", values}});
  }
  return {
      {"law", braking_law_name(cv.law)},
      {"full", fit_json(cv.full)},
      {"predictions", predictions},
      {"folds", folds},
      {"held_out_braking", {{"mean_rel_err", cv.braking_mean}, {"max_rel_err", cv.braking_max}}},
      {"held_out_turning", {{"mean_rel_err", cv.turning_mean}, {"max_rel_err", cv.turning_max}}}};
}

// Mean and largest |in-sample error| of one kind.
void in_sample(const CrossValidationResult& cv, const std::string& kind, double& mean,
               double& max) {
  mean = max = 0;
  int n = 0;
  for (const HeldOutPrediction& p : cv.predictions) {
    if (p.kind != kind) continue;
    const double e = std::fabs(p.in_sample_error());
    mean += e, max = std::max(max, e), ++n;
  }
  if (n > 0) mean /= n;
}

void print_laws(const std::vector<CrossValidationResult>& laws, int selected) {
  std::printf(
      "| braking law | free parameters | braking in-sample mean / max | braking held-out "
      "mean / max | turning in-sample mean / max | turning held-out mean / max |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const CrossValidationResult& cv = laws[i];
    double bm, bx, tm, tx;
    in_sample(cv, "braking", bm, bx);
    in_sample(cv, "turning", tm, tx);
    std::printf(
        "| %s%s | %zu | %.2f / %.2f %% | %.2f / %.2f %% | %.2f / %.2f %% | %.2f / %.2f %% |\n",
        braking_law_name(cv.law), static_cast<int>(i) == selected ? " (selected)" : "",
        cv.full.parameters.size(), 100 * bm, 100 * bx, 100 * cv.braking_mean, 100 * cv.braking_max,
        100 * tm, 100 * tx, 100 * cv.turning_mean, 100 * cv.turning_max);
  }
}

void print_cv(const CrossValidationResult& cv) {
  std::printf(
      "\nLeave-one-trial-out, law %s: each row's held-out value is predicted by the fit "
      "without its trial (a braking speed, or a whole turning scenario)\n\n",
      braking_law_name(cv.law));
  std::printf(
      "| trial | metric | actual m | in-sample m | in-sample err | held-out m | held-out "
      "err |\n| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const HeldOutPrediction& p : cv.predictions) {
    char trial[32];
    p.kind == "braking" ? std::snprintf(trial, sizeof trial, "braking %.1f m/s", p.speed)
                        : std::snprintf(trial, sizeof trial, "turning %d", p.scenario);
    std::printf("| %s | %s | %.2f | %.3f | %+.2f %% | %.3f | %+.2f %% |\n", trial, p.metric.c_str(),
                p.actual, p.in_sample, 100 * p.in_sample_error(), p.predicted, 100 * p.error());
  }
  std::printf(
      "\nheld-out |error|: braking mean %.2f %%, max %.2f %%; turning mean %.2f %%, max "
      "%.2f %%\n\nParameters across the folds (full fit, then the fit without each trial)\n\n",
      100 * cv.braking_mean, 100 * cv.braking_max, 100 * cv.turning_mean, 100 * cv.turning_max);
  std::printf("| parameter | all trials |");
  for (const CrossValidationFold& f : cv.folds) std::printf(" w/o %s |", f.held_out.c_str());
  std::printf(" spread |\n| --- | --- |");
  for (std::size_t i = 0; i <= cv.folds.size(); ++i) std::printf(" --- |");
  std::printf("\n");
  for (std::size_t j = 0; j < cv.full.parameters.size(); ++j) {
    const double full = cv.full.parameters[j].value;
    double lo = full, hi = full;
    std::printf("| %s | %.4g |", cv.full.parameters[j].name.c_str(), full);
    for (const CrossValidationFold& f : cv.folds) {
      const double v = f.fit.parameters[j].value;
      lo = std::min(lo, v), hi = std::max(hi, v);
      std::printf(" %.4g |", v);
    }
    if (cv.full.parameters[j].relative) {
      std::printf(" %s |\n", percent((hi - lo) / std::fabs(full)).c_str());
    } else {
      std::printf(" %.3g |\n", hi - lo);
    }
  }
}

void print_identifiability(const CalibrationResult& r) {
  std::printf(
      "\nIdentifiability at the fit on every trial (Gauss-Newton Hessian, trial scatter "
      "%.0f %%; relative sigmas for positive parameters): condition number %.3g from the "
      "trials alone, %.3g with the priors\n\n",
      100 * kTrialScatter, r.condition_data, r.condition_posterior);
  std::printf(
      "| parameter | value | prior | sigma, trials alone | sigma, with priors | set by "
      "|\n| --- | --- | --- | --- | --- | --- |\n");
  for (const ParameterEstimate& e : r.parameters) {
    char prior[48] = "-";
    if (e.has_prior) {
      e.relative
          ? std::snprintf(prior, sizeof prior, "%.3g x/ %.2f", e.prior, std::exp(e.prior_sigma))
          : std::snprintf(prior, sizeof prior, "%.3g +/- %.3g", e.prior, e.prior_sigma);
    }
    std::printf("| %s | %.4g | %s | %s | %s | %s |\n", e.name.c_str(), e.value, prior,
                sigma_text(e, e.data_sigma).c_str(), sigma_text(e, e.posterior_sigma).c_str(),
                e.prior_dominated() ? "prior" : "trials");
  }
}

struct CalibrateOptions {
  std::string trials = "paper";
  std::string initial;
  std::string out;
  std::string law;
  bool json = false;
  bool cross_validate = false;
  bool no_priors = false;
};

// Leave-one-trial-out under every braking law (only --law's when given), with a progress line
// on stderr outside CI.
std::vector<CrossValidationResult> cross_validate_laws(const VesselSpec& initial,
                                                       const TrialData& data,
                                                       CalibrationOptions calibration,
                                                       const CalibrateOptions& o) {
  std::vector<BrakingLaw> laws(std::begin(kBrakingLaws), std::end(kBrakingLaws));
  if (!o.law.empty()) laws = {calibration.law};
  const bool quiet = std::getenv("CI") != nullptr;
  const auto started = std::chrono::steady_clock::now();
  std::vector<CrossValidationResult> results;
  for (std::size_t l = 0; l < laws.size(); ++l) {
    calibration.law = laws[l];
    results.push_back(
        cross_validate(initial, WaterSpec{}, data, calibration, {}, [&](int done, int total) {
          if (quiet) return;
          const double spent =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          const double fraction = (l + double(done) / total) / laws.size();
          std::fprintf(stderr, "\rcross-validating %s: fit %d/%d, ETA %.0f s   ",
                       braking_law_name(laws[l]), done, total, spent / fraction - spent);
        }));
  }
  if (!quiet) std::fprintf(stderr, "\n");
  return results;
}

// The law of the lowest mean held-out braking error (the first of a tie).
int selected_law(const std::vector<CrossValidationResult>& results) {
  int selected = 0;
  for (std::size_t l = 1; l < results.size(); ++l) {
    if (results[l].braking_mean < results[selected].braking_mean) selected = static_cast<int>(l);
  }
  return selected;
}

// Writes the fitted vessel file, then its trials as JSON or tables.
void write_calibrated(CalibrationResult& result, const std::string& command,
                      const nlohmann::json& cv_report, const TrialData& data,
                      const CalibrateOptions& o) {
  result.vessel.provenance = command + " (law " + braking_law_name(result.law) +
                             "): Levenberg-Marquardt on the relative errors of every trial "
                             "metric and the top speed, with literature priors "
                             "(docs/maneuvering.md)";
  write_vessel_file(result.vessel, o.out);
  const Model model = calm_model(result.vessel);
  const nlohmann::json braking = braking_report(model, data);
  const nlohmann::json turning = turning_report(model, data, result.approach_speeds);
  if (o.json) {
    nlohmann::json out = {{"out", o.out},
                          {"cost", result.cost},
                          {"evaluations", result.evaluations},
                          {"top_speed_mps", model.top_speed},
                          {"fit", fit_json(result)},
                          {"braking", braking},
                          {"turning", turning}};
    if (!cv_report.is_null()) out["laws"] = cv_report;
    print_json(out);
    return;
  }
  std::printf("\n%s\nwrote %s\n\n", result.report.c_str(), o.out.c_str());
  std::printf("top speed at full push: %.3f m/s (reference %.2f m/s)\n\n", model.top_speed,
              data.top_speed);
  if (!data.braking.empty()) print_braking_table(braking);
  std::printf("\n");
  if (!data.turning.empty()) print_turning_table(turning);
  if (!o.cross_validate) print_identifiability(result);
}

void run_calibrate(const CalibrateOptions& o) {
  if (o.out.empty() && !o.cross_validate) {
    throw InputError("calibrate: --out is required (unless --cross-validate)");
  }
  const TrialData data = load_trials(o.trials);
  const VesselSpec initial = o.initial.empty() ? VesselSpec{} : load_vessel_file(o.initial);
  CalibrationOptions calibration;
  calibration.priors = !o.no_priors;
  if (!o.law.empty()) calibration.law = parse_braking_law(o.law);
  std::string command =
      "usv calibrate --trials " + o.trials + (o.initial.empty() ? "" : " --initial " + o.initial);
  if (!o.law.empty()) command += " --law " + o.law;
  if (o.no_priors) command += " --no-priors";
  CalibrationResult result;
  nlohmann::json cv_report;
  if (o.cross_validate) {
    const std::vector<CrossValidationResult> results =
        cross_validate_laws(initial, data, calibration, o);
    const int selected = selected_law(results);
    result = results[selected].full;
    if (o.law.empty()) command += " --cross-validate";
    cv_report = nlohmann::json::array();
    for (const auto& r : results) cv_report.push_back(cv_json(r));
    if (!o.json) {
      print_laws(results, selected);
      print_cv(results[selected]);
      print_identifiability(result);
    }
    if (o.json && o.out.empty()) {
      print_json({{"laws", cv_report}, {"selected", braking_law_name(results[selected].law)}});
      return;
    }
    if (o.out.empty()) return;
  } else {
    result = calibrate_vessel(initial, WaterSpec{}, data, calibration);
  }
  write_calibrated(result, command, cv_report, data, o);
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "least-squares identification of damping, jet thrust and nozzle parameters from braking "
      "and turning trials; writes a vessel parameter file, or cross-validates the identification");
  calibrate
      ->add_option("--trials", options->trials,
                   "reference data: 'paper' (Tables 1, 2) or a trial CSV (docs/maneuvering.md)")
      ->capture_default_str();
  calibrate->add_option("--initial", options->initial,
                        "vessel file with the fixed geometry and inertia and the starting values "
                        "(default: the built-in USV100 priors, docs/vessel-format.md)");
  calibrate->add_option("--out", options->out,
                        "vessel parameter file to write (required unless --cross-validate)");
  calibrate->add_option(
      "--law", options->law,
      "braking law: lin-quad-tail, linear-tail, linear-tail-spin-down or "
      "lin-quad-stop (default linear-tail-spin-down; with --cross-validate: all four, "
      "the lowest mean held-out braking error is selected)");
  calibrate->add_flag("--cross-validate", options->cross_validate,
                      "leave-one-trial-out identification: held-out errors, parameter spread "
                      "across folds, identifiability (docs/maneuvering.md#cross-validation)");
  calibrate->add_flag("--no-priors", options->no_priors,
                      "plain least squares, without the literature priors' rows");
  calibrate->add_flag("--json", options->json, "print JSON instead of tables");
  calibrate->callback([options] { run_calibrate(*options); });
}

}  // namespace usv::cli
