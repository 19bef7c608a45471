// CoverageCollector: functional coverage in C++ (Verilator has no covergroup). Coverpoints
// with value-range bins, illegal bins (a value that must never occur: its sample is an error for
// the caller to report, SystemVerilog's illegal_bins), crosses of coverpoints, per-bin hit goals
// (at_least) and a coverage goal in percent, as in SystemVerilog; text and JSON reports.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace mppi::uvm {

struct Bin {
  std::string name;
  std::int64_t lo;  // inclusive; INT64_MIN: unbounded below ("-inf" in reports, null in JSON)
  std::int64_t hi;  // inclusive; INT64_MAX: unbounded above ("+inf", null)
  std::uint64_t hits = 0;
  bool illegal = false;  // not coverage: a hit is an error (illegal_of), and goals_met() fails

  static Bin value(std::string name, std::int64_t v) { return {std::move(name), v, v}; }
  static Bin range(std::string name, std::int64_t lo, std::int64_t hi) {
    return {std::move(name), lo, hi};
  }
  static Bin at_least(std::string name, std::int64_t lo);  // [lo, +inf)
  static Bin illegal_range(std::string name, std::int64_t lo, std::int64_t hi) {
    return {std::move(name), lo, hi, 0, true};
  }
  std::string bounds() const;  // "[2, 8]", "[1, +inf)", "[5]"
  bool contains(std::int64_t v) const { return v >= lo && v <= hi; }
};
// count bins of (nearly) equal width over [lo, hi], named prefix[a:b].
std::vector<Bin> uniform_bins(const std::string& prefix, std::int64_t lo, std::int64_t hi,
                              unsigned count);

struct CoverOptions {
  std::uint64_t at_least = 1;  // hits for a bin to count as covered
  double goal = 100.0;         // percent of bins covered
};

struct Coverpoint {
  std::string name;
  std::vector<Bin> bins;
  CoverOptions options;
  std::vector<std::size_t> last;  // bins matched by the latest sample (bins may overlap)

  double coverage() const;  // over the legal bins (100% when there are none)
  std::uint64_t illegal_hits() const;
};

struct Cross {
  std::string name;
  std::vector<std::size_t> of;     // coverpoint indices
  std::vector<std::uint64_t> hits;  // one per bin combination, first coverpoint fastest
  CoverOptions options;

  double coverage() const;
};

class CoverageCollector {
 public:
  explicit CoverageCollector(std::string name) : name_(std::move(name)) {}

  // Coverpoints are sampled in the order they are added. Bins must not overlap (a value counts
  // in one bin at most) nor be empty; std::invalid_argument names the two that do. A crossed
  // coverpoint may not have illegal bins (an illegal value is no combination to cover).
  void coverpoint(std::string name, std::vector<Bin> bins, CoverOptions options = {});
  void cross(std::string name, const std::vector<std::string>& coverpoints,
             CoverOptions options = {});
  // One value per coverpoint; a value outside every bin is not counted (nor its crosses).
  void sample(std::initializer_list<std::int64_t> values);
  void sample(const std::vector<std::int64_t>& values);
  // The illegal bins ("coverpoint.bin") these values fall in, without sampling them: the check
  // a caller runs per item, where it can name the item in its error.
  std::vector<std::string> illegal_of(const std::vector<std::int64_t>& values) const;

  const Coverpoint& point(const std::string& name) const;
  const std::vector<Coverpoint>& points() const { return points_; }
  const std::vector<Cross>& crosses() const { return crosses_; }
  const Cross& cross_of(const std::string& name) const;
  std::uint64_t samples() const { return samples_; }
  double coverage() const;  // mean over coverpoints and crosses
  bool goals_met() const;  // every goal met and no illegal bin hit
  std::uint64_t illegal_hits() const;

  std::string text() const;
  std::string json() const;  // format_version 3 (uvm_lite/README.md)
  void write(const std::string& text_path, const std::string& json_path) const;  // atomically

  // A collector from json() text (its hits included), and the hits of another collector of the
  // same coverpoints, bins and crosses (e.g. another shard's) added to these; throws
  // std::invalid_argument naming the first difference.
  static CoverageCollector from_json(const std::string& text);
  void merge(const CoverageCollector& other);

 private:
  std::string name_;
  std::vector<Coverpoint> points_;
  std::vector<Cross> crosses_;
  std::uint64_t samples_ = 0;
};

}  // namespace mppi::uvm
