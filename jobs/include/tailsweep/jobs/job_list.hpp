// The job list of a spec, built once: the case table (one transition case
// per design and spec case) and the static columns (one per design and
// airspeed), in the order the runner takes them: every transition first
// (the long jobs start first), then the columns. Job j is the journal's
// record key; nothing else computes job indices. The cases of one seed
// group of one design (docs/model.md section 6) are computed together, by
// the job of the group's first case: only that job and the columns are
// scheduled.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/model/enum_names.hpp"

namespace tailsweep::jobs {

enum class JobKind : std::uint8_t { kTransition = 0, kStaticColumn = 1 };

/// A transition case of the sweep: the spec case `transition` run on design `design`.
struct CaseRow {
  std::size_t design;
  std::size_t transition;  ///< index into Spec::transitions
};

/// A static column: every pitch of design `design` at airspeed index `airspeed`.
struct ColumnRow {
  std::size_t design;
  std::size_t airspeed;
};

/// One job: `index` is its case (kTransition) or its column (kStaticColumn).
struct Job {
  JobKind kind;
  std::size_t index;
};

class JobList {
 public:
  explicit JobList(const Spec& spec);

  std::size_t size() const { return cases_.size() + columns_.size(); }
  const std::vector<CaseRow>& cases() const { return cases_; }
  const std::vector<ColumnRow>& columns() const { return columns_; }
  /// Job j (< size()).
  Job operator[](std::size_t j) const;
  /// The job of case c, of column k.
  std::size_t case_job(std::size_t c) const { return c; }
  std::size_t column_job(std::size_t k) const { return cases_.size() + k; }
  /// The column of design d at airspeed index a.
  std::size_t column_of(std::size_t design, std::size_t airspeed) const { return design * n_airspeed_ + airspeed; }
  /// The seed groups of every design: each its cases in increasing order.
  const std::vector<std::vector<std::size_t>>& groups() const { return groups_; }
  /// The group of case c.
  std::size_t group_of(std::size_t c) const { return group_of_[c]; }
  /// The case of spec case `transition` on design `design`.
  std::size_t case_of(std::size_t design, std::size_t transition) const {
    return design * n_transitions_ + transition;
  }
  /// The place of case c in its group (groups()[group_of(c)][place] == c).
  std::size_t place_in_group(std::size_t c) const;
  /// Whether job j is scheduled: a column or the first case of its group
  /// (which computes the whole group).
  bool scheduled(std::size_t j) const {
    return j >= cases_.size() || groups_[group_of_[j]].front() == j;
  }

 private:
  std::vector<CaseRow> cases_;
  std::vector<std::vector<std::size_t>> groups_;
  std::vector<std::size_t> group_of_;
  std::size_t n_transitions_;
  std::vector<ColumnRow> columns_;
  std::size_t n_airspeed_;
};

}  // namespace tailsweep::jobs

template <>
struct tailsweep::EnumNames<tailsweep::jobs::JobKind> {
  static constexpr std::array<std::string_view, 2> names{"transition", "static_column"};
};
