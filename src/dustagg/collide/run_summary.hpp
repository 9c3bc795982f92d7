#pragma once
// The energetics series a collision records (one row per sample, code units) and what
// summary.json derives from it: the phase times, the three ratios of docs/physics.md 8.6 and the
// dissipated fractions of K_ini per phase and channel. Pure: tested on synthetic series
// (tests/unit/test_run_summary.cpp).
#include <array>
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/collide/phases.hpp"

namespace dustagg {

// Columns of a series row.
namespace col {
enum : std::size_t { T, DELTA, DDELTA, KAGG, UN, EKIN, EEL, EDIS, EDN, EDS, EDR, EDT, ECREATE, ETOT, NC, NCB, FGRO, COUNT };
}
using SeriesRow = std::array<double, col::COUNT>;

// The first row at or after t (the last row if none).
std::size_t row_at(const std::vector<SeriesRow>& rows, double t);

struct PhaseSummaryInput {
  double K_ini = 0;     // code energy
  double U0 = 0;        // normal elastic energy at t = 0 (the zero of Delta U)
  double E_break = 0;   // energy of one contact's breaking, code units (U_bind = contacts x E_break)
  double t_now = 0;     // the run's last time (t_return defaults to it)
  double E_unit_J = 1, t_c_s = 1;  // to SI
};

struct PhaseSummary {
  nlohmann::json phases = nlohmann::json::object(), ratios = nlohmann::json::object(),
                 fractions = nlohmann::json::object();
};

// Empty objects unless the tracker saw contact; rows must not be empty then.
PhaseSummary phase_summary(const std::vector<SeriesRow>& rows, const PhaseTracker& tr, const PhaseSummaryInput& in);

}  // namespace dustagg
