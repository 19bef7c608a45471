#include "uvm_lite/coverage.hpp"

#include <cstdio>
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
  std::size_t covered = 0;
  for (const auto& b : bins) covered += b.hits >= options.at_least;
  return percent(covered, bins.size());
}

double Cross::coverage() const {
  std::size_t covered = 0;
  for (auto h : hits) covered += h >= options.at_least;
  return percent(covered, hits.size());
}

void CoverageCollector::coverpoint(std::string name, std::vector<Bin> bins,
                                   CoverOptions options) {
  if (!crosses_.empty()) throw std::logic_error("coverpoint added after a cross");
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
      if (values[p] >= cp.bins[b].lo && values[p] <= cp.bins[b].hi) {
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
  for (const auto& p : points_)
    if (p.coverage() < p.options.goal) return false;
  for (const auto& c : crosses_)
    if (c.coverage() < c.options.goal) return false;
  return true;
}

std::string CoverageCollector::text() const {
  std::ostringstream s;
  s << "Coverage " << name_ << ": " << fmt_percent(coverage()) << " over " << samples_
    << " samples, goals " << (goals_met() ? "met" : "NOT met") << "\n";
  for (const auto& p : points_) {
    s << "  coverpoint " << p.name << ": " << fmt_percent(p.coverage()) << " (goal "
      << fmt_percent(p.options.goal) << ", at_least " << p.options.at_least << ")\n";
    for (const auto& b : p.bins)
      s << "    " << (b.hits >= p.options.at_least ? "   " : "-- ") << b.name << " [" << b.lo
        << ", " << b.hi << "]: " << b.hits << "\n";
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
  json j{{"name", name_}, {"samples", samples_}, {"coverage", coverage()},
         {"goals_met", goals_met()}, {"coverpoints", json::array()}, {"crosses", json::array()}};
  for (const auto& p : points_) {
    json bins = json::array();
    for (const auto& b : p.bins)
      bins.push_back({{"name", b.name}, {"lo", b.lo}, {"hi", b.hi}, {"hits", b.hits}});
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

void CoverageCollector::write(const std::string& text_path, const std::string& json_path) const {
  write_file_atomic(text_path, text());
  write_file_atomic(json_path, json());
}

}  // namespace mppi::uvm
