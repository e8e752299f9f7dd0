// Design keys of a spec: parameter axes and `combine`, or `sampling`; every
// value checked against the vehicle's parameter ranges.
#include "design_spec.hpp"

#include <string>

namespace tailsweep::jobs::internal {
namespace {

/// Fails unless `value` is a valid file value of `p` (naming `key`).
void check_value(const model::Vehicle& base, const model::ParameterInfo& p, double value, const std::string& key) {
  model::Vehicle probe = base;
  model::set_file_value(probe, p, value, "spec: " + key);
}

std::vector<ParameterAxis> parameter_axes(const Json& axes, const model::Vehicle& base) {
  std::vector<ParameterAxis> out;
  for (const auto& [key, value] : axes.items()) {
    if (key == "airspeed" || key == "pitch") continue;
    ParameterAxis a{model::find_parameter(key), axis_values(value, "axes." + key)};
    for (double x : a.values) check_value(base, *a.parameter, x, "axes");
    out.push_back(std::move(a));
  }
  return out;
}

/// The names `sampling.method` accepts: the base samplers and "saltelli".
std::string sampling_methods() { return accepted_names<SamplingMethod>() + ", \"saltelli\""; }

/// A base sampler named by `j[key]` (a string), failing with `accepted`.
SamplingMethod sampler(const Json& j, const std::string& key, const std::string& where, const std::string& accepted) {
  const auto method = j.contains(key) && j[key].is_string() ? parse_enum<SamplingMethod>(j[key].get<std::string>())
                                                            : std::nullopt;
  if (!method) fail(where, (j.contains(key) ? j[key].dump() : std::string("missing")) + ": accepted: " + accepted);
  return *method;
}

/// `sampling`: a random design, or Saltelli's design for Sobol indices.
DesignGenerator random_designs(const Json& j, std::uint64_t seed, const model::Vehicle& base) {
  const std::string w = "sampling";
  if (!j.is_object()) fail(w, "must be {\"method\": \"latin_hypercube\", \"samples\": N, \"ranges\": {SYMBOL: [lo, hi]}}");
  const bool saltelli = j.contains("method") && j["method"] == "saltelli";
  if (saltelli) check_keys(j, w, {"method", "base", "samples", "ranges"});
  else check_keys(j, w, {"method", "samples", "ranges"});
  RandomDesigns r;
  r.seed = seed;
  r.method = saltelli ? (j.contains("base") ? sampler(j, "base", w + ".base", accepted_names<SamplingMethod>())
                                            : SamplingMethod::kSobol)
                      : sampler(j, "method", w + ".method", sampling_methods());
  if (!j.contains("samples"))
    fail(w + ".samples", saltelli ? "missing: N, the rows of A and B" : "missing: the number of designs");
  const long long n = integer(j["samples"], w + ".samples");
  const long long least = saltelli ? 2 : 1;  // a variance needs two rows
  if (n < least || n > 10'000'000)
    fail(w + ".samples", std::to_string(n) + ": must be in [" + std::to_string(least) + ", 10000000]");
  r.samples = static_cast<std::size_t>(n);
  if (!j.contains("ranges") || !j["ranges"].is_object() || j["ranges"].empty())
    fail(w + ".ranges", "give at least one parameter range {SYMBOL: [lo, hi]}");
  std::vector<std::string> symbols;
  for (const auto& p : model::parameter_table()) symbols.emplace_back(p.key);
  check_keys(j["ranges"], w + ".ranges", symbols);
  // Saltelli's A and B are one draw over twice the ranges.
  const std::size_t dimensions = j["ranges"].size() * (saltelli ? 2 : 1);
  if (r.method == SamplingMethod::kSobol && dimensions > kMaxSobolDimensions)
    fail(w + ".ranges", std::to_string(j["ranges"].size()) + " parameters: sobol takes at most " +
                            std::to_string(saltelli ? kMaxSobolDimensions / 2 : kMaxSobolDimensions) +
                            (saltelli ? " as the base of saltelli (A and B are one design over twice the ranges)" : ""));
  for (const auto& [key, range] : j["ranges"].items()) {
    const std::string k = w + ".ranges." + key;
    if (!range.is_array() || range.size() != 2) fail(k, "must be [lo, hi]");
    const ParameterRange p{model::find_parameter(key), number(range[0], k + "[0]"), number(range[1], k + "[1]")};
    if (!(p.lo < p.hi)) fail(k, "needs lo < hi");
    check_value(base, *p.parameter, p.lo, w + ".ranges");
    check_value(base, *p.parameter, p.hi, w + ".ranges");
    r.ranges.push_back(p);
  }
  if (saltelli) return SaltelliDesigns{std::move(r)};
  return r;
}

}  // namespace

DesignGenerator parse_designs(const Json& j, const model::Vehicle& base, std::uint64_t seed) {
  std::vector<ParameterAxis> axes = parameter_axes(j.contains("axes") ? j["axes"] : Json::object(), base);
  Combine combine = Combine::kProduct;
  if (j.contains("combine")) {
    const Json& c = j["combine"];
    const auto parsed = c.is_string() ? parse_enum<Combine>(c.get<std::string>()) : std::nullopt;
    if (!parsed) fail("combine", c.dump() + ": accepted: " + accepted_names<Combine>());
    combine = *parsed;
  }
  if (j.contains("sampling")) {
    if (!axes.empty() || j.contains("combine"))
      fail("sampling", "random designs replace the design axes: give either sampling or parameter axes/combine");
    return random_designs(j["sampling"], seed, base);
  }
  switch (combine) {
    case Combine::kZip:
      for (const ParameterAxis& a : axes)
        if (a.values.size() != axes.front().values.size())
          fail("axes." + std::string(a.parameter->key),
               std::to_string(a.values.size()) + " values, but zipped axes need equal lengths (axes." +
                   std::string(axes.front().parameter->key) + " has " +
                   std::to_string(axes.front().values.size()) + ")");
      return ZipDesigns{std::move(axes)};
    case Combine::kOneAtATime: return OneAtATimeDesigns{std::move(axes)};
    case Combine::kProduct: break;
  }
  return ProductDesigns{std::move(axes)};
}

}  // namespace tailsweep::jobs::internal
