// ScoreboardCheck: the outputs of each finished transaction against its expected item, in order,
// with a comparator: exact (the C simulation's outputs, field by field, bit for bit) or
// GoldenCheck (within the kernel tolerance of the recorded golden outputs).
#pragma once

#include <string>
#include <utility>

#include "apps/testbench/checks/transaction_check.hpp"
#include "uvm_lite/scoreboard.hpp"

namespace mppi::tb {

class ScoreboardCheck : public TransactionCheck {
 public:
  using Board = uvm::Scoreboard<AccelTransaction>;
  ScoreboardCheck(const std::string& name, uvm::ReportServer& reports)
      : TransactionCheck(name, reports), board_(name, reports) {}
  ScoreboardCheck(const std::string& name, uvm::ReportServer& reports, Board::Compare compare)
      : TransactionCheck(name, reports), board_(name, reports, std::move(compare)) {}

  void expect(const AccelTransaction& e) override { board_.expect(e); }
  void write(const FinishedTransaction& f) override { board_.actual(f.actual); }
  void check() override { board_.check(); }
  const Board& board() const { return board_; }

 private:
  Board board_;
};

}  // namespace mppi::tb
