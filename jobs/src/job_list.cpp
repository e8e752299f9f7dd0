// The job list (job_list.hpp).
#include "tailsweep/jobs/job_list.hpp"

#include <algorithm>

namespace tailsweep::jobs {

JobList::JobList(const Spec& spec) : n_transitions_(spec.transitions.size()), n_airspeed_(spec.airspeed_mps.size()) {
  // Case design * transitions.size() + k is spec case k of that design.
  // Seed groups are numbered in spec order, so design d's group g is d * n_group + g.
  const std::size_t n_group = spec.transitions.empty() ? 0 : spec.transitions.back().seed_group + 1;
  groups_.resize(spec.design_count() * n_group);
  for (std::size_t d = 0; d < spec.design_count(); ++d)
    for (std::size_t k = 0; k < spec.transitions.size(); ++k) {
      const std::size_t g = d * n_group + spec.transitions[k].seed_group;
      group_of_.push_back(g);
      groups_[g].push_back(cases_.size());
      cases_.push_back({d, k});
    }
  if (spec.has_static())
    for (std::size_t d = 0; d < spec.design_count(); ++d)
      for (std::size_t a = 0; a < n_airspeed_; ++a) columns_.push_back({d, a});
}

std::size_t JobList::place_in_group(std::size_t c) const {
  const std::vector<std::size_t>& members = groups_[group_of_[c]];
  return static_cast<std::size_t>(std::lower_bound(members.begin(), members.end(), c) - members.begin());
}

Job JobList::operator[](std::size_t j) const {
  return j < cases_.size() ? Job{JobKind::kTransition, j} : Job{JobKind::kStaticColumn, j - cases_.size()};
}

}  // namespace tailsweep::jobs
