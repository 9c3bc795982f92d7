#include "dustagg/engine/aggregate.hpp"

#include <algorithm>
#include <numeric>

#include "dustagg/engine/spatial_sort.hpp"

namespace dustagg {

System make_system(Aggregate agg, const ContactParams& params, double dt) {
  System sys(params, dt, agg.box);
  sys.particles() = std::move(agg.particles);
  sys.contacts() = std::move(agg.contacts);
  sys.contacts().dissipated.assign(sys.contacts().size(), ChannelEnergy{});
  sys.initialize();
  return sys;
}

void sort_for_locality(Aggregate& agg, double r1) { sort_spatially(agg.particles, agg.contacts, 2 * r1); }

Aggregate extract_aggregate(const Stepper& sys) {
  Aggregate a;
  a.particles = sys.particles();
  a.contacts = sys.contacts();
  a.box = sys.box();
  return a;
}

Vec3 center_of_mass(const Particles& p) {
  Vec3 s;
  for (const Vec3& x : p.x) s += x;
  return p.size() ? s / static_cast<double>(p.size()) : s;
}

void rotate_rigidly(Aggregate& agg, const Vec3& rotation) {
  const Mat3 r = rotation_matrix(rotation);
  const Vec3 c = center_of_mass(agg.particles);
  Particles& p = agg.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = c + r * (p.x[i] - c);
    p.v[i] = r * p.v[i];
    p.omega[i] = r * p.omega[i];
    p.force[i] = r * p.force[i];
    p.torque[i] = r * p.torque[i];
  }
  for (ContactState& s : agg.contacts.state) {
    s.n1 = r * s.n1;
    s.n2 = r * s.n2;
    s.nc_prev = r * s.nc_prev;
  }
}

void translate(Aggregate& agg, const Vec3& offset) {
  for (Vec3& x : agg.particles.x) x += offset;
}

namespace {
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t a) {
  while (parent[a] != a) { parent[a] = parent[parent[a]]; a = parent[a]; }
  return a;
}
}  // namespace

std::vector<std::size_t> component_labels(std::size_t n, const ContactTable& contacts, std::size_t* count) {
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& pr : contacts.pair) {
    std::size_t a = find_root(parent, pr[0]), b = find_root(parent, pr[1]);
    if (a != b) { if (a < b) std::swap(a, b); parent[a] = b; }
  }
  // Labels numbered by first appearance, so they are deterministic.
  std::vector<std::size_t> label(n), root_label(n, SIZE_MAX);
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find_root(parent, i);
    if (root_label[r] == SIZE_MAX) root_label[r] = next++;
    label[i] = root_label[r];
  }
  if (count) *count = next;
  return label;
}

void keep_particles(Aggregate& agg, const std::vector<std::size_t>& keep) {
  Particles& p = agg.particles;
  std::vector<int64_t> new_index(p.size(), -1);
  Particles q;
  q.reserve(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) {
    const std::size_t i = keep[k];
    new_index[i] = static_cast<int64_t>(k);
    q.x.push_back(p.x[i]); q.v.push_back(p.v[i]); q.omega.push_back(p.omega[i]);
    q.force.push_back(p.force[i]); q.torque.push_back(p.torque[i]);
    q.id.push_back(p.id[i]); q.body.push_back(p.body[i]);
  }
  ContactTable c;
  for (std::size_t k = 0; k < agg.contacts.size(); ++k) {
    const auto [i, j] = agg.contacts.pair[k];
    if (new_index[i] < 0 || new_index[j] < 0) continue;
    c.add(static_cast<int32_t>(new_index[i]), static_cast<int32_t>(new_index[j]), agg.contacts.state[k],
          agg.contacts.shift[k]);
    c.dissipated.back() = agg.contacts.dissipated[k];
  }
  agg.particles = std::move(q);
  agg.contacts = std::move(c);
}

void keep_largest_component(Aggregate& agg) {
  std::size_t ncomp = 0;
  const auto label = component_labels(agg.size(), agg.contacts, &ncomp);
  if (ncomp <= 1) return;
  std::vector<std::size_t> size(ncomp, 0);
  for (std::size_t l : label) ++size[l];
  const std::size_t best = static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < label.size(); ++i) if (label[i] == best) keep.push_back(i);
  keep_particles(agg, keep);
}

}  // namespace dustagg
