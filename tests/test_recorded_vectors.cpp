// The committed transactions: all 55 files load, carry profile `paper`, and the golden model
// replays every one of the 1,100 transactions to the same bits (same libm as the recording:
// Debian 12's glibc; a different libm may differ in the last bits of log/sin/cos/tan).
#include <gtest/gtest.h>

#include "golden/mppi_solver.hpp"
#include "vectors/transaction_file.hpp"

using namespace mppi;

TEST(RecordedVectors, GoldenReplaysEveryTransactionExactly) {
  const auto files = vectors::list_transaction_files(std::string(MPPI_SOURCE_DIR) + "/vectors/transactions");
  ASSERT_EQ(files.size(), 55u);
  const Params paper = profile("paper");
  MppiSolver solver(paper);
  std::size_t count = 0;
  for (const auto& path : files) {
    const vectors::TransactionFile f = vectors::load_transactions(path);
    vectors::require_params(f, paper, path);
    ASSERT_EQ(f.transactions.size(), 20u) << path;
    for (std::size_t i = 0; i < f.transactions.size(); ++i) {
      const Transaction& t = f.transactions[i];
      const StepOutput out = solver.solve(t.in);
      ASSERT_EQ(out.u_next, t.out.u_next) << path << " txn " << i;
      ASSERT_EQ(out.u0, t.out.u0) << path << " txn " << i;
      ASSERT_EQ(out.j_min, t.out.j_min) << path << " txn " << i;
      ASSERT_EQ(out.weight_sum, t.out.weight_sum) << path << " txn " << i;
      ASSERT_EQ(out.health, t.out.health) << path << " txn " << i;
      if (i > 0) {
        ASSERT_EQ(t.in.u, f.transactions[i - 1].out.u_next) << path << " txn " << i << ": warm start";
      }
      ++count;
    }
  }
  EXPECT_EQ(count, 1100u);
}
