// dustagg._core's statistics: the study's estimators (study/logistic.hpp, study/thresholds.hpp,
// study/analysis.hpp) bound as they are, so that Python fits with the code `dustagg study collect`
// runs: the same rows, spec and seed give the same numbers, bit for bit. The Pythonic side (rows
// from a results table, a study directory's spec) is python/dustagg/stats.py.
#include "stats_bindings.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dustagg/study/analysis.hpp"
#include "dustagg/study/logistic.hpp"
#include "dustagg/study/study_file.hpp"
#include "dustagg/study/thresholds.hpp"

namespace py = pybind11;

namespace dustagg {

namespace {

std::vector<study::Outcome> outcomes(const std::vector<double>& x, const std::vector<bool>& bounce) {
  if (x.size() != bounce.size())
    throw py::value_error(fmt::format("x and bounce differ in length ({} and {})", x.size(), bounce.size()));
  std::vector<study::Outcome> d;
  d.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d.push_back({x[i], bounce[i]});
  return d;
}

study::LogisticOptions logistic_options(double delta_loglik, double w_min) {
  study::LogisticOptions o;
  o.delta_loglik = delta_loglik;
  o.w_min = w_min;
  return o;
}

// JSON crosses as text: nlohmann's dump round-trips doubles (17 significant digits), and NaN is
// already null there (analysis.cpp finite_or_null).
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }
nlohmann::json from_python(const py::object& o) {
  return nlohmann::json::parse(py::module_::import("json").attr("dumps")(o).cast<std::string>());
}

std::string repr_fit(const study::LogisticFit& f) {
  if (!f.ok)
    return fmt::format("LogisticFit(ok=False, n={}, n_bounce={}, all_stick={}, all_bounce={}, no_trend={})", f.n, f.n_bounce,
                       f.all_stick, f.all_bounce, f.no_trend);
  return fmt::format("LogisticFit(mu={:.6g} [{:.6g}, {:.6g}], w={:.4g}, n={}, n_bounce={}{})", f.mu, f.mu_lo, f.mu_hi, f.w, f.n,
                     f.n_bounce, f.separable ? ", separable" : "");
}

}  // namespace

void bind_stats(py::module_& m) {
  using study::LogisticFit;
  py::class_<LogisticFit>(m, "LogisticFit",
                          "maximum-likelihood logistic fit P(bounce | x) = 1 / (1 + exp(-(x - mu) / w)) with profile-likelihood "
                          "intervals (study/logistic.hpp); NaN where undefined")
      .def_readonly("n", &LogisticFit::n)
      .def_readonly("n_bounce", &LogisticFit::n_bounce)
      .def_readonly("ok", &LogisticFit::ok)
      .def_readonly("all_stick", &LogisticFit::all_stick)
      .def_readonly("all_bounce", &LogisticFit::all_bounce)
      .def_readonly("no_trend", &LogisticFit::no_trend)
      .def_readonly("separable", &LogisticFit::separable)
      .def_readonly("mu", &LogisticFit::mu)
      .def_readonly("w", &LogisticFit::w)
      .def_readonly("mu_lo", &LogisticFit::mu_lo)
      .def_readonly("mu_hi", &LogisticFit::mu_hi)
      .def_readonly("w_lo", &LogisticFit::w_lo)
      .def_readonly("w_hi", &LogisticFit::w_hi)
      .def_readonly("loglik", &LogisticFit::loglik)
      .def_readonly("x_min", &LogisticFit::x_min)
      .def_readonly("x_max", &LogisticFit::x_max)
      .def_readonly("x_stick_max", &LogisticFit::x_stick_max)
      .def_readonly("x_bounce_min", &LogisticFit::x_bounce_min)
      .def("__repr__", &repr_fit);
  m.def(
      "fit_logistic",
      [](const std::vector<double>& x, const std::vector<bool>& bounce, double delta_loglik, double w_min) {
        return study::fit_logistic(outcomes(x, bounce), logistic_options(delta_loglik, w_min));
      },
      py::arg("x"), py::arg("bounce"), py::arg("delta_loglik") = study::LogisticOptions{}.delta_loglik,
      py::arg("w_min") = study::LogisticOptions{}.w_min,
      "Logistic fit of single outcomes (x: ln m per velocity, or ln m + (4/3) ln v for the joint fit whose mu is ln m_v1) "
      "with profile intervals at a log-likelihood drop of delta_loglik (0.5: 68.3%).");
  m.def(
      "fit_logistic_point",
      [](const std::vector<double>& x, const std::vector<bool>& bounce, double delta_loglik, double w_min) {
        return study::fit_logistic_point(outcomes(x, bounce), logistic_options(delta_loglik, w_min));
      },
      py::arg("x"), py::arg("bounce"), py::arg("delta_loglik") = study::LogisticOptions{}.delta_loglik,
      py::arg("w_min") = study::LogisticOptions{}.w_min, "The point estimates only (as the bootstrap replicates use).");
  m.def(
      "logistic_loglik",
      [](const std::vector<double>& x, const std::vector<bool>& bounce, double mu, double w) {
        return study::logistic_loglik(outcomes(x, bounce), mu, w);
      },
      py::arg("x"), py::arg("bounce"), py::arg("mu"), py::arg("w"), "Log-likelihood of the outcomes under (mu, w).");
  m.def("percentile", &study::percentile, py::arg("values"), py::arg("p"),
        "Percentile p in [0, 100], linear between order statistics, as every interval of the study (NaN if empty).");
  m.attr("BOUNCE_SLOPE") = study::kBounceSlope;

  using study::ThresholdResult;
  py::class_<ThresholdResult>(m, "ThresholdResult", "the paper's threshold mass of one velocity column (docs/physics.md 8.2)")
      .def_readonly("m_crit_kg", &ThresholdResult::m_crit_kg)
      .def_readonly("above_grid", &ThresholdResult::above_grid)
      .def_readonly("below_grid", &ThresholdResult::below_grid)
      .def_readonly("m_min_kg", &ThresholdResult::m_min_kg)
      .def_readonly("m_max_kg", &ThresholdResult::m_max_kg)
      .def_property_readonly("defined", &ThresholdResult::defined)
      .def("__repr__", [](const ThresholdResult& t) {
        return fmt::format("ThresholdResult(m_crit_kg={:.6g}, above_grid={}, below_grid={})", t.m_crit_kg, t.above_grid, t.below_grid);
      });
  m.def(
      "critical_mass",
      [](const std::vector<double>& mass_kg, const std::vector<double>& f_mean, double f_threshold) {
        if (mass_kg.size() != f_mean.size()) throw py::value_error("mass_kg and f_mean differ in length");
        std::vector<study::GridPoint> p;
        for (std::size_t i = 0; i < mass_kg.size(); ++i) p.push_back({mass_kg[i], f_mean[i]});
        try {
          return study::critical_mass(p, f_threshold);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("mass_kg"), py::arg("f_mean"), py::arg("f_threshold") = 0.5,
      "First downward crossing of f = f_threshold along one velocity column (masses strictly increasing).");

  py::class_<StudySpec>(m, "StudySpec",
                        "a study's resolved settings (study/study_file.hpp); the analysis keys may be changed before analyse_study")
      .def(py::init<>())
      .def_readonly("name", &StudySpec::name)
      .def_readwrite("seed", &StudySpec::seed)
      .def_readwrite("samples", &StudySpec::samples)
      .def_readwrite("cuts_per_cell", &StudySpec::cuts_per_cell)
      .def_readwrite("threshold", &StudySpec::threshold)
      .def_readwrite("fit_v_max_m_s", &StudySpec::fit_v_max_m_s)
      .def_readwrite("bootstrap", &StudySpec::bootstrap)
      .def_property_readonly("material", [](const StudySpec& s) { return s.material.name; })
      .def_property_readonly("m1_kg", [](const StudySpec& s) { return derive_constants(s.material).m1_kg; })
      .def_property_readonly("pressure_scale_Pa", [](const StudySpec& s) { return study::pressure_scale_Pa(s.material); });
  m.def("read_study_file", &read_study_file, py::arg("path"), "A study TOML file, parsed and validated as `dustagg study` does.");

  py::class_<CollisionRecord>(m, "CollisionRecord", "one collision of a study, as collect gathers it (study/analysis.hpp)")
      .def(py::init([](double phi, double radius_r1, double v_m_s, int sample, int cut, double mass_g, double f_gro,
                       double monomers, double particle_steps) {
             CollisionRecord r;
             r.phi = phi; r.radius_r1 = radius_r1; r.v_m_s = v_m_s; r.sample = sample; r.cut = cut;
             r.mass_g = mass_g; r.f_gro = f_gro; r.monomers = monomers; r.particle_steps = particle_steps;
             return r;
           }),
           py::arg("phi"), py::arg("radius_r1"), py::arg("v_m_s"), py::arg("sample"), py::arg("cut") = 1, py::arg("mass_g"),
           py::arg("f_gro"), py::arg("monomers") = 0.0, py::arg("particle_steps") = 0.0)
      .def_readonly("phi", &CollisionRecord::phi)
      .def_readonly("radius_r1", &CollisionRecord::radius_r1)
      .def_readonly("v_m_s", &CollisionRecord::v_m_s)
      .def_readonly("sample", &CollisionRecord::sample)
      .def_readonly("cut", &CollisionRecord::cut)
      .def_readonly("mass_g", &CollisionRecord::mass_g)
      .def_readonly("f_gro", &CollisionRecord::f_gro)
      .def_readonly("monomers", &CollisionRecord::monomers)
      .def_readonly("particle_steps", &CollisionRecord::particle_steps);
  m.def(
      "analyse_study",
      [](const StudySpec& spec, const std::vector<CollisionRecord>& records, double spheres_particle_steps, std::size_t spheres,
         double compression_per_cell) {
        StudyCosts costs;
        costs.spheres_particle_steps = spheres_particle_steps;
        costs.spheres = spheres;
        costs.compression_per_cell = compression_per_cell;
        return to_python(analyse_study(spec, records, costs));
      },
      py::arg("spec"), py::arg("records"), py::arg("spheres_particle_steps") = 0.0, py::arg("spheres") = 0,
      py::arg("compression_per_cell") = 0.0,
      "The analyses results.json holds (the paper's estimator with its bootstrap over samples, the logistic m_v1 per "
      "filling factor with its profile interval and bootstrap over cells, the cell variance), as a dict. Records in "
      "collect's order (results.sqlite's rowid order) give its numbers bit for bit.");
  m.def(
      "precision_table", [](const py::object& results) { return precision_table(from_python(results)); }, py::arg("results"),
      "The lines `dustagg study collect` prints for a results dict's precision_per_cost.");
}

}  // namespace dustagg
