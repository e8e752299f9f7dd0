// Job identities (job_identity.hpp): the canonical bytes of a job's inputs,
// hashed with FNV-1a 128. The bytes: for every visited field its name, then
// its value as 8-byte little-endian words (integers, enumerations and bools
// widened to 64 bits, doubles as their IEEE-754 bit patterns, arrays and
// vectors length first, optionals a presence word first), so that the
// identity is the same on every platform and for every spelling of the spec
// (axis order, key order, degrees or the same value in radians).
#include "tailsweep/jobs/job_identity.hpp"

#include <array>
#include <bit>
#include <cstdio>
#include <optional>
#include <string_view>
#include <type_traits>

#include "identity_fields.hpp"
#include "tailsweep/engine/result_version.hpp"

namespace tailsweep::jobs {
namespace {

/// The canonical bytes of visited fields.
struct Canonical {
  std::string bytes;
  void word(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((x >> (8 * i)) & 0xff));
  }
  void text(std::string_view s) {
    word(s.size());
    bytes.append(s);
  }
  template <class T>
  void value(const T& x) {
    if constexpr (std::is_same_v<T, double>) word(std::bit_cast<std::uint64_t>(x));
    else if constexpr (std::is_enum_v<T>) word(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
    else if constexpr (std::is_integral_v<T>) word(static_cast<std::uint64_t>(x));
    else if constexpr (requires { x.has_value(); }) {
      word(x.has_value() ? 1 : 0);
      if (x) value(*x);
    } else {
      word(x.size());
      for (const auto& e : x) value(e);
    }
  }
  template <class T>
  void operator()(std::string_view name, const T& x) {
    text(name);
    value(x);
  }
};

Canonical header(JobKind kind, const model::Vehicle& vehicle) {
  Canonical c;
  c("kind", static_cast<std::uint64_t>(kind));
  c("result_version", static_cast<std::uint64_t>(engine::kResultVersion));
  internal::visit_identity(vehicle, c);
  return c;
}

}  // namespace

std::string JobId::hex() const {
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(hi),
                static_cast<unsigned long long>(lo));
  return text;
}

JobId fnv1a_128(std::string_view bytes) {
  // 128-bit FNV: offset basis 0x6c62272e07bb014262b821756295c58d, prime
  // 2^88 + 0x13b, so h * prime = h * 0x13b + (h << 88) modulo 2^128, on
  // two 64-bit halves.
  std::uint64_t hi = 0x6c62272e07bb0142ULL, lo = 0x62b821756295c58dULL;
  constexpr std::uint64_t kLow = 0x13b;
  for (unsigned char b : bytes) {
    lo ^= b;
    const std::uint64_t carry = ((lo >> 32) * kLow + (((lo & 0xffffffffULL) * kLow) >> 32)) >> 32;  // high word of lo * kLow
    hi = hi * kLow + carry + (lo << 24);
    lo *= kLow;
  }
  return {hi, lo};
}

namespace {

/// The identity of case c's own inputs (its vehicle, options and target), without its group.
JobId own_case_id(const Spec& spec, const JobList& jobs, std::size_t c) {
  const CaseRow row = jobs.cases()[c];
  const TransitionCaseSpec& cs = spec.transitions[row.transition];
  Canonical h = header(JobKind::kTransition, spec.design_vehicle(row.design));
  internal::visit_identity(cs.options, h);
  h("target_value", cs.target_value);
  return fnv1a_128(h.bytes);
}

/// Case c's identity from the own identities of its group's members
/// (`own(c')` for every c' of the group): a case of a group of one is its own.
template <class Own>
JobId case_id(const Spec& spec, const JobList& jobs, std::size_t c, const Own& own) {
  const std::vector<std::size_t>& members = jobs.groups()[jobs.group_of(c)];
  if (members.size() == 1) return own(c);
  const CaseRow row = jobs.cases()[c];
  const TransitionCaseSpec& cs = spec.transitions[row.transition];
  const auto places = [&](const std::vector<std::size_t>& spec_cases) {
    std::vector<std::uint64_t> out;
    for (std::size_t k : spec_cases) out.push_back(jobs.place_in_group(jobs.case_of(row.design, k)));
    return out;
  };
  Canonical h;
  h("seeding", cs.seeding);
  std::vector<std::uint64_t> group;
  for (std::size_t m : members) {
    const JobId id = own(m);
    group.push_back(id.hi);
    group.push_back(id.lo);
  }
  h("group", group);
  h("position", static_cast<std::uint64_t>(jobs.place_in_group(c)));
  h("siblings", places(cs.siblings));
  h("neighbours", places(cs.neighbours));
  return fnv1a_128(h.bytes);
}

}  // namespace

JobId job_id(const Spec& spec, const JobList& jobs, std::size_t j) {
  const Job job = jobs[j];
  if (job.kind == JobKind::kTransition)
    return case_id(spec, jobs, job.index, [&](std::size_t c) { return own_case_id(spec, jobs, c); });
  const ColumnRow row = jobs.columns()[job.index];
  Canonical c = header(job.kind, spec.design_vehicle(row.design));
  c("airspeed", spec.airspeed_mps[row.airspeed]);
  c("pitch", spec.pitch_rad);
  internal::visit_identity(spec.trim, c);
  // The paper method's random searches are seeded by the point's index in
  // the grid (engine::trim_airspeed_column): there the column's place is an
  // input; the fast method is deterministic without it.
  if (spec.trim.method == engine::TrimMethod::kPaper)
    c("point_index0", static_cast<std::uint64_t>(job.index) * spec.pitch_rad.size());
  return fnv1a_128(c.bytes);
}

std::vector<JobId> job_ids(const Spec& spec, const JobList& jobs) {
  std::vector<JobId> own(jobs.cases().size());
  for (std::size_t c = 0; c < own.size(); ++c) own[c] = own_case_id(spec, jobs, c);
  std::vector<JobId> out(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j)
    out[j] = jobs[j].kind == JobKind::kTransition
                 ? case_id(spec, jobs, jobs[j].index, [&](std::size_t c) { return own[c]; })
                 : job_id(spec, jobs, j);
  return out;
}

}  // namespace tailsweep::jobs
