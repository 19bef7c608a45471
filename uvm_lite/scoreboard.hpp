// Scoreboard<Item>: expected items in, actual items in, compared in order by a user comparator.
// Each failing transaction is one error naming its first mismatch; first_mismatch() keeps the
// first of the whole run (transaction, cycle, field, index, both values in hex and real).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/sequence_item.hpp"

namespace mppi::uvm {

struct Mismatch {
  std::string field;
  std::size_t index = 0;
  std::uint64_t expected = 0;
  std::uint64_t actual = 0;
  FieldFormat format;
  std::string note;  // e.g. a length or field-count difference
};

struct MismatchReport {
  std::uint64_t txn = 0;
  std::uint64_t cycle = 0;
  Mismatch mismatch;
};

std::string describe(const MismatchReport& r);

// Field by field, word by word; |expected - actual| <= tolerance (in LSBs) passes.
std::optional<Mismatch> compare_fields(const std::vector<Field>& expected,
                                       const std::vector<Field>& actual,
                                       std::uint64_t tolerance = 0);

template <class Item>
class Scoreboard : public Component {
 public:
  using Compare = std::function<std::optional<Mismatch>(const Item& expected, const Item& actual)>;

  // Default comparator: exact, over Item::fields().
  Scoreboard(std::string name, ReportServer& reports)
      : Scoreboard(std::move(name), reports, [](const Item& e, const Item& a) {
          return compare_fields(e.fields(), a.fields());
        }) {}
  Scoreboard(std::string name, ReportServer& reports, Compare compare)
      : Component(std::move(name)), reports_(reports), compare_(std::move(compare)) {}

  void expect(const Item& item) { expected_.push_back(item); }

  void actual(const Item& item) {
    if (expected_.empty()) {
      reports_.error(name(), "actual item with nothing expected", item.id);
      return;
    }
    const Item exp = std::move(expected_.front());
    expected_.pop_front();
    if (exp.id != item.id)
      reports_.warning(name(), "actual item " + std::to_string(item.id) +
                                   " compared with expected " + std::to_string(exp.id), exp.id);
    if (auto m = compare_(exp, item)) {
      MismatchReport r{exp.id, reports_.cycle(), std::move(*m)};
      reports_.error(name(), describe(r), exp.id);
      if (!first_) first_ = std::move(r);
      ++mismatched_;
    } else {
      ++matched_;
    }
  }

  void check() override {
    if (!expected_.empty())
      reports_.error(name(), std::to_string(expected_.size()) +
                                 " expected item(s) never arrived, first " +
                                 std::to_string(expected_.front().id), expected_.front().id);
  }

  std::size_t matched() const { return matched_; }
  std::size_t mismatched() const { return mismatched_; }
  std::size_t outstanding() const { return expected_.size(); }
  const std::optional<MismatchReport>& first_mismatch() const { return first_; }

 private:
  ReportServer& reports_;
  Compare compare_;
  std::deque<Item> expected_;
  std::size_t matched_ = 0;
  std::size_t mismatched_ = 0;
  std::optional<MismatchReport> first_;
};

}  // namespace mppi::uvm
