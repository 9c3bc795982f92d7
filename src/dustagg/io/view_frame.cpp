#include "dustagg/io/view_frame.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

namespace {

const ViewField* find(const std::vector<ViewField>& fields, const std::string& name) {
  for (const ViewField& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

ViewField scalar(std::string name, std::vector<double> v, bool integer = false) {
  return {std::move(name), 1, integer, std::move(v)};
}

// `to_si` converts one component (a product or a quotient: the bits differ).
template <class F>
ViewField vector3(std::string name, std::span<const Vec3> v, F&& to_si) {
  ViewField f{std::move(name), 3, false, {}};
  f.values.reserve(3 * v.size());
  for (const Vec3& a : v) { f.values.push_back(to_si(a.x)); f.values.push_back(to_si(a.y)); f.values.push_back(to_si(a.z)); }
  return f;
}

// |x| / limit; 0 for a channel switched off (an infinite limit).
double load_fraction(double x, double limit) { return std::isfinite(limit) && limit > 0 ? x / limit : 0.0; }

}  // namespace

ContactPairs sorted_pairs(const ContactTable& contacts) {
  ContactPairs out;
  out.reserve(contacts.size());
  for (const auto& p : contacts.pair) out.push_back(pair_order_key(p));
  std::sort(out.begin(), out.end());
  return out;
}

const ViewField* ViewFrame::point_field(const std::string& name) const { return find(point_fields, name); }
const ViewField* ViewFrame::contact_field(const std::string& name) const { return find(contact_fields, name); }

std::vector<double> coordination_numbers(const Aggregate& agg) {
  std::vector<double> z(agg.size(), 0.0);
  for (const auto& p : agg.contacts.pair) { z[p[0]] += 1; z[p[1]] += 1; }
  return z;
}

ViewFrame view_of(const Aggregate& agg, const MaterialConstants& c, const std::vector<ScalarArray>& extra,
                  const ContactPairs* initial) {
  const std::size_t n = agg.size(), m = agg.contacts.size();
  const Particles& p = agg.particles;
  ViewFrame f;
  f.periodic = agg.box.periodic;
  f.box_m = agg.box.L * c.delta_c_m;
  f.position_m = vector3("", p.x, [&](double x) { return x * c.delta_c_m; }).values;
  std::size_t ncomp = 0;
  const auto comp = component_labels(n, agg.contacts, &ncomp);
  f.point_fields.push_back(scalar("id", {p.id.begin(), p.id.end()}, true));
  f.point_fields.push_back(scalar("radius", std::vector<double>(n, c.r1 * c.delta_c_m)));
  f.point_fields.push_back(scalar("type", {p.body.begin(), p.body.end()}, true));
  f.point_fields.push_back(scalar("aggregate_id", {comp.begin(), comp.end()}, true));
  f.point_fields.push_back(scalar("coordination", coordination_numbers(agg), true));
  f.point_fields.push_back(vector3("v", p.v, [&](double v) { return v * c.v_unit_m_s; }));
  f.point_fields.push_back(vector3("omega", p.omega, [&](double w) { return w / c.t_c_s; }));
  for (const ScalarArray& e : extra) f.point_fields.push_back(scalar(e.name, e.values));

  const ContactParams params = ContactParams::from(c);
  ViewField mode = scalar("contact_state", {}, true), slide = scalar("slide_load", {}), roll = scalar("roll_load", {}),
            twist = scalar("twist_load", {}), dis = scalar("dissipated_J", {});
  f.contacts.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    const auto [i, j] = agg.contacts.pair[k];
    f.contacts.push_back({i, j});
    const ContactState& s = agg.contacts.state[k];
    const ContactGeometry g = contact_geometry(agg.box.minimum_image(p.x[i], p.x[j]), params.r1);
    const double fs = load_fraction(norm(sliding::displacement(sliding::w_vector(s.n1, s.n2, params.r1), g.nc)), params.xi_s_crit);
    const double fr = load_fraction(norm(rolling::displacement(s.n1, s.n2, params.R)), params.xi_crit);
    const double ft = load_fraction(std::abs(s.phi), params.phi_crit);
    ContactMode cm = ContactMode::Elastic;
    if (fs >= kAtLimit) cm = ContactMode::Sliding;
    else if (fr >= kAtLimit) cm = ContactMode::Rolling;
    else if (ft >= kAtLimit) cm = ContactMode::Twisting;
    else if (initial && !std::binary_search(initial->begin(), initial->end(), pair_order_key(agg.contacts.pair[k])))
      cm = ContactMode::New;
    mode.values.push_back(static_cast<double>(cm));
    slide.values.push_back(fs); roll.values.push_back(fr); twist.values.push_back(ft);
    dis.values.push_back(agg.contacts.dissipated[k].total() * c.E_unit_J);
  }
  f.contact_fields = {mode, slide, roll, twist, dis};
  return f;
}

}  // namespace dustagg
