#include "uvm_lite/coverage.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace mppi::uvm {
namespace {

double percent(std::size_t covered, std::size_t total) {
  return total == 0 ? 100.0 : 100.0 * static_cast<double>(covered) / static_cast<double>(total);
}

std::string fmt_percent(double p) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f%%", p);
  return buf;
}

}  // namespace

Bin Bin::at_least(std::string name, std::int64_t lo) {
  return {std::move(name), lo, std::numeric_limits<std::int64_t>::max()};
}

std::string Bin::bounds() const {
  constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
  constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
  std::string s;
  if (lo == hi) {
    s += '[';
    s += std::to_string(lo);
    s += ']';
    return s;
  }
  if (lo == kMin) {
    s += "(-inf";
  } else {
    s += '[';
    s += std::to_string(lo);
  }
  s += ", ";
  if (hi == kMax) {
    s += "+inf)";
  } else {
    s += std::to_string(hi);
    s += ']';
  }
  return s;
}

std::vector<Bin> uniform_bins(const std::string& prefix, std::int64_t lo, std::int64_t hi,
                              unsigned count) {
  std::vector<Bin> bins;
  const __int128 span = static_cast<__int128>(hi) - lo + 1;
  for (unsigned i = 0; i < count; ++i) {
    const auto a = static_cast<std::int64_t>(lo + span * i / count);
    const auto b = static_cast<std::int64_t>(lo + span * (i + 1) / count - 1);
    if (b < a) continue;
    bins.push_back(Bin::range(prefix + "[" + std::to_string(a) + ":" + std::to_string(b) + "]",
                              a, b));
  }
  return bins;
}

double Coverpoint::coverage() const {
  std::size_t covered = 0, legal = 0;
  for (const auto& b : bins) {
    if (b.illegal) continue;
    ++legal;
    covered += b.hits >= options.at_least;
  }
  return percent(covered, legal);
}

std::uint64_t Coverpoint::illegal_hits() const {
  std::uint64_t n = 0;
  for (const auto& b : bins) n += b.illegal ? b.hits : 0;
  return n;
}

double Cross::coverage() const {
  std::size_t covered = 0;
  for (auto h : hits) covered += h >= options.at_least;
  return percent(covered, hits.size());
}

void CoverageCollector::coverpoint(std::string name, std::vector<Bin> bins,
                                   CoverOptions options) {
  if (!crosses_.empty()) throw std::logic_error("coverpoint added after a cross");
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (bins[i].lo > bins[i].hi)
      throw std::invalid_argument(name + ": bin " + bins[i].name + " is empty (lo > hi)");
    for (std::size_t j = 0; j < i; ++j)
      if (bins[i].lo <= bins[j].hi && bins[j].lo <= bins[i].hi)
        throw std::invalid_argument(name + ": bins " + bins[j].name + " " + bins[j].bounds() + " and " + bins[i].name +
                                    " " + bins[i].bounds() + " overlap");
  }
  points_.push_back({std::move(name), std::move(bins), options, {}});
}

void CoverageCollector::cross(std::string name, const std::vector<std::string>& coverpoints,
                              CoverOptions options) {
  Cross c{std::move(name), {}, {}, options};
  std::size_t combinations = 1;
  for (const auto& p : coverpoints) {
    std::size_t i = 0;
    while (i < points_.size() && points_[i].name != p) ++i;
    if (i == points_.size()) throw std::invalid_argument("cross of unknown coverpoint " + p);
    if (std::any_of(points_[i].bins.begin(), points_[i].bins.end(), [](const Bin& b) { return b.illegal; }))
      throw std::invalid_argument("cross " + c.name + " of coverpoint " + p + ", which has illegal bins");
    c.of.push_back(i);
    combinations *= points_[i].bins.size();
  }
  c.hits.assign(combinations, 0);
  crosses_.push_back(std::move(c));
}

void CoverageCollector::sample(std::initializer_list<std::int64_t> values) {
  sample(std::vector<std::int64_t>(values));
}

void CoverageCollector::sample(const std::vector<std::int64_t>& values) {
  if (values.size() != points_.size())
    throw std::invalid_argument(name_ + ": sample needs one value per coverpoint");
  ++samples_;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    Coverpoint& cp = points_[p];
    cp.last.clear();
    for (std::size_t b = 0; b < cp.bins.size(); ++b) {
      if (cp.bins[b].contains(values[p])) {
        ++cp.bins[b].hits;
        cp.last.push_back(b);
      }
    }
  }
  // Every combination of matched bins (one combination unless bins overlap).
  for (Cross& c : crosses_) {
    std::vector<std::size_t> pos(c.of.size(), 0);
    bool any = true;
    for (auto p : c.of) any = any && !points_[p].last.empty();
    while (any) {
      std::size_t index = 0;
      std::size_t stride = 1;
      for (std::size_t k = 0; k < c.of.size(); ++k) {
        const Coverpoint& cp = points_[c.of[k]];
        index += cp.last[pos[k]] * stride;
        stride *= cp.bins.size();
      }
      ++c.hits[index];
      std::size_t k = 0;
      while (k < pos.size() && ++pos[k] == points_[c.of[k]].last.size()) pos[k++] = 0;
      any = k < pos.size();
    }
  }
}

std::vector<std::string> CoverageCollector::illegal_of(const std::vector<std::int64_t>& values) const {
  if (values.size() != points_.size())
    throw std::invalid_argument(name_ + ": illegal_of needs one value per coverpoint");
  std::vector<std::string> hit;
  for (std::size_t p = 0; p < points_.size(); ++p)
    for (const Bin& b : points_[p].bins)
      if (b.illegal && b.contains(values[p])) hit.push_back(points_[p].name + "." + b.name);
  return hit;
}

const Coverpoint& CoverageCollector::point(const std::string& name) const {
  for (const auto& p : points_)
    if (p.name == name) return p;
  throw std::invalid_argument("no coverpoint " + name);
}

const Cross& CoverageCollector::cross_of(const std::string& name) const {
  for (const auto& c : crosses_)
    if (c.name == name) return c;
  throw std::invalid_argument("no cross " + name);
}

double CoverageCollector::coverage() const {
  double sum = 0;
  for (const auto& p : points_) sum += p.coverage();
  for (const auto& c : crosses_) sum += c.coverage();
  const std::size_t n = points_.size() + crosses_.size();
  return n == 0 ? 100.0 : sum / static_cast<double>(n);
}

bool CoverageCollector::goals_met() const {
  if (illegal_hits() > 0) return false;
  for (const auto& p : points_)
    if (p.coverage() < p.options.goal) return false;
  for (const auto& c : crosses_)
    if (c.coverage() < c.options.goal) return false;
  return true;
}

std::uint64_t CoverageCollector::illegal_hits() const {
  std::uint64_t n = 0;
  for (const auto& p : points_) n += p.illegal_hits();
  return n;
}

std::string CoverageCollector::text() const {
  std::ostringstream s;
  s << "Coverage " << name_ << ": " << fmt_percent(coverage()) << " over " << samples_
    << " samples, goals " << (goals_met() ? "met" : "NOT met");
  if (illegal_hits() > 0) s << ", " << illegal_hits() << " illegal bin hit(s)";
  s << "\n";
  for (const auto& p : points_) {
    s << "  coverpoint " << p.name << ": " << fmt_percent(p.coverage()) << " (goal "
      << fmt_percent(p.options.goal) << ", at_least " << p.options.at_least << ")\n";
    for (const auto& b : p.bins) {
      const char* mark = b.illegal ? (b.hits > 0 ? "!! illegal " : "   illegal ") : b.hits >= p.options.at_least ? "   " : "-- ";
      s << "    " << mark << b.name << " " << b.bounds() << ": " << b.hits << "\n";
    }
  }
  for (const auto& c : crosses_) {
    s << "  cross " << c.name << ": " << fmt_percent(c.coverage()) << " (goal "
      << fmt_percent(c.options.goal) << ", at_least " << c.options.at_least << ")\n";
    std::size_t uncovered = 0;
    for (auto h : c.hits) uncovered += h < c.options.at_least;
    s << "    " << c.hits.size() - uncovered << " of " << c.hits.size() << " combinations hit\n";
  }
  return s.str();
}

std::string CoverageCollector::json() const {
  using nlohmann::json;
  const auto bound = [](std::int64_t v) {
    return v == std::numeric_limits<std::int64_t>::min() || v == std::numeric_limits<std::int64_t>::max() ? json(nullptr)
                                                                                                       : json(v);
  };
  json j{{"format_version", 3}, {"name", name_}, {"samples", samples_}, {"coverage", coverage()},
         {"goals_met", goals_met()}, {"coverpoints", json::array()}, {"crosses", json::array()}};
  for (const auto& p : points_) {
    json bins = json::array();
    for (const auto& b : p.bins)
      bins.push_back({{"name", b.name}, {"lo", bound(b.lo)}, {"hi", bound(b.hi)}, {"hits", b.hits}, {"illegal", b.illegal}});
    j["coverpoints"].push_back({{"name", p.name}, {"coverage", p.coverage()},
                                {"goal", p.options.goal}, {"at_least", p.options.at_least},
                                {"bins", bins}});
  }
  for (const auto& c : crosses_) {
    json of = json::array();
    for (auto i : c.of) of.push_back(points_[i].name);
    json bins = json::array();
    for (std::size_t index = 0; index < c.hits.size(); ++index) {
      json names = json::array();
      std::size_t rest = index;
      for (auto i : c.of) {
        names.push_back(points_[i].bins[rest % points_[i].bins.size()].name);
        rest /= points_[i].bins.size();
      }
      bins.push_back({{"bins", names}, {"hits", c.hits[index]}});
    }
    j["crosses"].push_back({{"name", c.name}, {"of", of}, {"coverage", c.coverage()},
                            {"goal", c.options.goal}, {"at_least", c.options.at_least},
                            {"bins", bins}});
  }
  return j.dump(2) + "\n";
}

CoverageCollector CoverageCollector::from_json(const std::string& text) {
  using nlohmann::json;
  const json j = json::parse(text);
  // Format 2 is format 3 without illegal bins.
  const int version = j.value("format_version", 0);
  if (version != 2 && version != 3)
    throw std::invalid_argument("coverage JSON: format_version " + std::to_string(version) + ", expected 3 (or 2)");
  CoverageCollector c(j.at("name").get<std::string>());
  const auto bound = [](const json& v, std::int64_t unbounded) { return v.is_null() ? unbounded : v.get<std::int64_t>(); };
  for (const auto& p : j.at("coverpoints")) {
    std::vector<Bin> bins;
    for (const auto& b : p.at("bins"))
      bins.push_back({b.at("name").get<std::string>(), bound(b.at("lo"), std::numeric_limits<std::int64_t>::min()),
                      bound(b.at("hi"), std::numeric_limits<std::int64_t>::max()), b.at("hits").get<std::uint64_t>(),
                      b.value("illegal", false)});
    c.coverpoint(p.at("name").get<std::string>(), std::move(bins),
                 {p.at("at_least").get<std::uint64_t>(), p.at("goal").get<double>()});
  }
  for (const auto& x : j.at("crosses")) {
    c.cross(x.at("name").get<std::string>(), x.at("of").get<std::vector<std::string>>(),
            {x.at("at_least").get<std::uint64_t>(), x.at("goal").get<double>()});
    Cross& cr = c.crosses_.back();
    const auto& bins = x.at("bins");
    if (bins.size() != cr.hits.size()) throw std::invalid_argument("coverage JSON: cross " + cr.name + " has the wrong bin count");
    for (std::size_t i = 0; i < cr.hits.size(); ++i) cr.hits[i] = bins[i].at("hits").get<std::uint64_t>();
  }
  c.samples_ = j.at("samples").get<std::uint64_t>();
  return c;
}

void CoverageCollector::merge(const CoverageCollector& o) {
  const auto differ = [&](const std::string& what) {
    throw std::invalid_argument("coverage " + name_ + ": cannot merge " + o.name_ + ", " + what + " differ");
  };
  if (o.name_ != name_) differ("the names");
  if (o.points_.size() != points_.size() || o.crosses_.size() != crosses_.size()) differ("the coverpoints");
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const Coverpoint &a = points_[p], &b = o.points_[p];
    if (a.name != b.name || a.bins.size() != b.bins.size()) differ("coverpoints " + a.name + " and " + b.name);
    for (std::size_t i = 0; i < a.bins.size(); ++i)
      if (a.bins[i].name != b.bins[i].name || a.bins[i].lo != b.bins[i].lo || a.bins[i].hi != b.bins[i].hi ||
          a.bins[i].illegal != b.bins[i].illegal)
        differ("the bins of " + a.name + " (" + a.bins[i].name + " " + a.bins[i].bounds() + " vs " + b.bins[i].name +
               " " + b.bins[i].bounds() + ")");
  }
  for (std::size_t x = 0; x < crosses_.size(); ++x)
    if (crosses_[x].name != o.crosses_[x].name || crosses_[x].hits.size() != o.crosses_[x].hits.size())
      differ("crosses " + crosses_[x].name + " and " + o.crosses_[x].name);
  for (std::size_t p = 0; p < points_.size(); ++p)
    for (std::size_t i = 0; i < points_[p].bins.size(); ++i) points_[p].bins[i].hits += o.points_[p].bins[i].hits;
  for (std::size_t x = 0; x < crosses_.size(); ++x)
    for (std::size_t i = 0; i < crosses_[x].hits.size(); ++i) crosses_[x].hits[i] += o.crosses_[x].hits[i];
  samples_ += o.samples_;
}

void CoverageCollector::write(const std::string& text_path, const std::string& json_path) const {
  write_file_atomic(text_path, text());
  write_file_atomic(json_path, json());
}

}  // namespace mppi::uvm
