#include "antisway/control/rope_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace antisway {

ConfigStatus check_rope_range(const char* owner, const Vec2& range) {
  if (!has_rope_range(range)) return {};
  const double min_length = range[0], max_length = range[1];
  if (!(min_length > 0.0) || !std::isfinite(min_length))
    return ConfigStatus::violation(owner, "rope_range[0]", min_length,
                                   "> 0 and finite (the shortest rope [m]), or rope_range = [0, 0] (no rope range)");
  if (!(max_length > min_length) || !std::isfinite(max_length))
    return ConfigStatus::violation(owner, "rope_range[1]", max_length,
                                   "> rope_range[0] (" + format_value(min_length) +
                                       " m) and finite, or rope_range = [0, 0] (no rope range)");
  const double intervals = std::ceil(std::log(max_length / min_length) / (2.0 * std::log1p(kRopeFrequencyStep)));
  if (!(intervals + 1.0 <= kMaxRopeNodes))
    return ConfigStatus::violation(owner, "rope_range[1]", max_length,
                                   "<= " + format_value(min_length * std::pow(1.0 + kRopeFrequencyStep, 2.0 * (kMaxRopeNodes - 1))) +
                                       " m: at most " + std::to_string(kMaxRopeNodes) + " grid nodes from rope_range[0]");
  return {};
}

std::vector<double> rope_grid(double min_length, double max_length) {
  throw_if(check_rope_range("rope_grid", Vec2(min_length, max_length)));
  const double span = std::log(max_length / min_length);
  const int intervals = std::max(1, static_cast<int>(std::ceil(span / (2.0 * std::log1p(kRopeFrequencyStep)))));
  std::vector<double> nodes(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) nodes[static_cast<std::size_t>(k)] = min_length * std::exp(span * k / intervals);
  nodes.front() = min_length;  // the ends exactly, whatever exp's rounding
  nodes.back() = max_length;
  return nodes;
}

RopeGridPoint locate_rope_length(const std::vector<double>& nodes, double length) noexcept {
  const int last = static_cast<int>(nodes.size()) - 1;
  if (last < 1 || !(length > nodes.front())) return {0, 0.0};
  if (!(length < nodes.back())) return {last - 1, 1.0};
  // The first node above the length (the nodes increase), then the weight within its interval.
  const int above = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), length) - nodes.begin());
  const int i = std::clamp(above - 1, 0, last - 1);
  const double w = (length - nodes[static_cast<std::size_t>(i)]) /
                   (nodes[static_cast<std::size_t>(i) + 1] - nodes[static_cast<std::size_t>(i)]);
  return {i, std::clamp(w, 0.0, 1.0)};
}

}  // namespace antisway
