#include "antisway/core/config.hpp"

#include "antisway/core/fields.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace antisway {

bool Range::contains(double v) const noexcept {
  if (std::isnan(v)) return allow_nan;
  if (std::isinf(v) && !allow_inf) return false;
  const bool above = lo_closed ? v >= lo : v > lo;
  const bool below = hi_closed ? v <= hi : v < hi;
  return above && below;
}

std::string Range::describe() const {
  std::ostringstream os;
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) {
    os << "finite";
    return os.str();
  }
  if (hi_inf) {
    os << (lo_closed ? ">= " : "> ") << format_value(lo);
  } else if (lo_inf) {
    os << (hi_closed ? "<= " : "< ") << format_value(hi);
  } else {
    os << "in " << (lo_closed ? '[' : '(') << format_value(lo) << ", " << format_value(hi) << (hi_closed ? ']' : ')');
  }
  os << (allow_inf ? " (inf allowed)" : " and finite");
  if (allow_nan) os << ", or NaN (not given)";
  return os.str();
}

ConfigStatus ConfigStatus::violation(const std::string& owner, const std::string& field, double value,
                                     const std::string& rule) {
  ConfigStatus s;
  s.owner = owner;
  s.field = field;
  s.rule = rule;
  s.value = value;
  s.message = owner + "." + field + " must be " + rule + " (got " + format_value(value) + ")";
  return s;
}

ConfigStatus ConfigStatus::sentence(const std::string& owner, const std::string& field, const std::string& rule) {
  ConfigStatus s;
  s.owner = owner;
  s.field = field;
  s.rule = rule;
  s.message = owner + "." + field + " " + rule;
  return s;
}

ConfigError::ConfigError(ConfigStatus status) : std::invalid_argument(status.message), status_(std::move(status)) {}

std::string format_value(double value) {
  // The shortest decimal that reads back as the same double: -0.7, not -0.69999999999999996.
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value || std::isnan(value)) break;
  }
  return buf;
}

template <>
const FieldTable<State>& fields<State>() {
  static const FieldTable<State> table{
      "State",
      "The state of the plant: coordinates [x, y, th1, th2, th3, th4] and their rates.",
      {
          real_field<&State::q>("q", "m, m, rad x 4", Range::finite(), "coordinates [x, y, th1, th2, th3, th4]"),
          real_field<&State::qd>("qd", "m/s, m/s, rad/s x 4", Range::finite(), "rates of the coordinates"),
      }};
  return table;
}

ConfigStatus path_status(const std::string& root, const std::string& path, const std::string& reason, double value,
                         const std::string& rule) {
  ConfigStatus s;
  s.owner = root;
  s.field = path;
  s.value = value;
  s.rule = rule.empty() ? reason : rule;
  s.message = path + ": " + reason;
  return s;
}

ConfigStatus moved_status(const std::string& root, const std::string& path, const ConfigStatus& s) {
  const std::string head = s.owner + "." + s.field + " ";
  const std::string reason = s.message.rfind(head, 0) == 0 ? s.message.substr(head.size()) : s.message;
  return path_status(root, joined_path(path, s.field), reason, s.value, s.rule);
}

namespace {

// UTF-8 to code points (difflib compares characters, not bytes).
std::u32string code_points(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// difflib.SequenceMatcher(None, a, b).ratio(): 2 M / (|a| + |b|), M the characters of the
// matching blocks found by longest match and recursion on both sides; b's characters that
// occur more than |b| / 100 + 1 times are not match starts when |b| >= 200 (autojunk).
double match_ratio(const std::u32string& a, const std::u32string& b) {
  if (a.empty() && b.empty()) return 1.0;
  std::unordered_map<char32_t, std::vector<std::size_t>> b2j;
  for (std::size_t j = 0; j < b.size(); ++j) b2j[b[j]].push_back(j);
  if (b.size() >= 200)
    for (auto it = b2j.begin(); it != b2j.end();)
      it = it->second.size() > b.size() / 100 + 1 ? b2j.erase(it) : std::next(it);
  std::size_t matched = 0;
  std::vector<std::array<std::size_t, 4>> queue{{0, a.size(), 0, b.size()}};
  while (!queue.empty()) {
    const auto [alo, ahi, blo, bhi] = queue.back();
    queue.pop_back();
    std::size_t besti = alo, bestj = blo, best = 0;
    std::unordered_map<std::size_t, std::size_t> len, next;
    for (std::size_t i = alo; i < ahi; ++i, len.swap(next)) {
      next.clear();
      const auto found = b2j.find(a[i]);
      if (found == b2j.end()) continue;
      for (const std::size_t j : found->second) {
        if (j < blo) continue;
        if (j >= bhi) break;
        const auto prev = j > 0 ? len.find(j - 1) : len.end();
        const std::size_t k = next[j] = (prev == len.end() ? 0 : prev->second) + 1;
        if (k > best) besti = i - k + 1, bestj = j - k + 1, best = k;
      }
    }
    while (besti > alo && bestj > blo && a[besti - 1] == b[bestj - 1]) --besti, --bestj, ++best;
    while (besti + best < ahi && bestj + best < bhi && a[besti + best] == b[bestj + best]) ++best;
    if (best == 0) continue;
    matched += best;
    if (alo < besti && blo < bestj) queue.push_back({alo, besti, blo, bestj});
    if (besti + best < ahi && bestj + best < bhi) queue.push_back({besti + best, ahi, bestj + best, bhi});
  }
  return 2.0 * static_cast<double>(matched) / static_cast<double>(a.size() + b.size());
}

}  // namespace

std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  const std::u32string b = code_points(key);
  double best = 0.6;  // difflib's default cutoff
  std::string out;
  for (const std::string& k : known) {
    const double r = match_ratio(code_points(k), b);
    if (r > best || (r == best && (out.empty() ? r >= 0.6 : k > out))) best = r, out = k;
  }
  return out;
}

}  // namespace antisway
