#include "dustagg/collide/pair_collision.hpp"

#include <cmath>
#include <stdexcept>

namespace dustagg {

PairResult run_pair_collision(const PairOptions& opt, const ContactParams& params_in) {
  if (!std::isfinite(opt.v_in) || opt.v_in <= 0) throw std::invalid_argument("pair velocity must be positive and finite");
  if (!(opt.dt > 0) || !std::isfinite(opt.dt)) throw std::invalid_argument("pair time step must be positive");
  if (!(std::abs(opt.impact_parameter) < 2)) throw std::invalid_argument("impact parameter must be below 2 r1");
  ContactParams params = params_in;
  if (!opt.friction) params.without_friction();
  params.damping = 0;
  System sys(params, opt.dt);
  const double r1 = params.r1;
  const double b = opt.impact_parameter * r1;
  // Along x, separated so that the surfaces are `gap` apart at closest approach.
  const double x_touch = std::sqrt(4 * r1 * r1 - b * b);
  const double half = 0.5 * (x_touch + opt.gap);
  sys.particles().add({-half, -0.5 * b, 0}, {0.5 * opt.v_in, 0, 0}, {}, 1);
  sys.particles().add({+half, +0.5 * b, 0}, {-0.5 * opt.v_in, 0, 0}, {}, 2);
  sys.initialize();

  PairResult res;
  res.initial = sys.energy();
  bool touched = false;
  double t_contact = 0;
  const double t_max = opt.gap / opt.v_in + opt.stick_time + 10;
  while (sys.time() < t_max) {
    sys.step();
    const bool now = sys.contacts().size() > 0;
    if (now && !touched) { touched = true; t_contact = sys.time(); }
    if (touched && !now) {
      res.stuck = false;
      res.contact_time = sys.time() - t_contact;
      break;
    }
    if (touched && sys.time() - t_contact > opt.stick_time) {
      res.stuck = true;
      res.contact_time = sys.time() - t_contact;
      break;
    }
  }
  if (!touched) throw std::runtime_error("the monomers never touched (impact parameter too large?)");
  const auto& v = sys.particles().v;
  res.v_out = res.stuck ? 0.0 : norm(v[0] - v[1]);
  res.steps = sys.step_count();
  res.final = sys.energy();
  res.energy_error_rel = std::abs(res.final.total() - res.initial.total()) / res.initial.kinetic();
  return res;
}

}  // namespace dustagg
