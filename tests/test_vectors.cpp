// The transaction format: exact round trip, and every malformed case rejected with file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "vectors/transaction_file.hpp"
#include "tests/common/scratch_dir.hpp"

using namespace mppi;
using namespace mppi::vectors;

namespace {

TransactionFile sample_file(int count) {
  TransactionFile f;
  f.profile = "ci";
  f.params = profile("ci");
  f.params.lambda = 37.5;
  f.track = "track9";
  f.start = 4;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-100, 100);
  const int N = f.params.N;
  for (int i = 0; i < count; ++i) {
    Transaction t;
    t.in.seed = 0xFFFFFFF0u + i;
    t.in.step = i;
    t.in.x0 = State(d(rng), d(rng), 1e-300, -0.0);
    t.in.u = ControlSeq::NullaryExpr(N, 2, [&] { return d(rng); });
    t.in.xref = RefSeq::NullaryExpr(N, 4, [&] { return d(rng) / 3.0; });
    t.out.u_next = ControlSeq::NullaryExpr(N, 2, [&] { return d(rng) * 1e-7; });
    t.out.u0 = Control(d(rng), 0.1);
    t.out.j_min = 123456.789;
    t.out.weight_sum = 1.0 / 3.0;
    t.out.health = t.out.weight_sum / N;
    f.transactions.push_back(t);
  }
  return f;
}

std::string path_of(const std::string& name) { return testing_support::scratch_file(name); }

std::string read(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Loads `text` from a file and returns the error message ("" when it loaded).
std::string load_error(const std::string& name, const std::string& text) {
  const std::string p = path_of(name);
  write(p, text);
  try {
    load_transactions(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string good_text() {
  const std::string p = path_of("good.txt");
  save_transactions(sample_file(3), p);
  return read(p);
}

std::string replace_line(const std::string& text, const std::string& key, const std::string& with) {
  const auto at = text.find("\n" + key + " ");
  const auto end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + with + text.substr(end);
}

// The parameter line "key=..." replaced by `with`.
std::string replace_key(const std::string& text, const std::string& key, const std::string& with) {
  const auto at = text.find("\n" + key + "=");
  const auto end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + with + text.substr(end);
}

int line_of(const std::string& text, const std::string& key) {
  auto at = text.find("\n" + key + " ");
  if (at == std::string::npos) at = text.find("\n" + key + "=");
  return 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

}  // namespace

TEST(Vectors, RoundTripIsExact) {
  const TransactionFile f = sample_file(5);
  const std::string p = path_of("rt.txt");
  save_transactions(f, p);
  const TransactionFile g = load_transactions(p);
  EXPECT_EQ(g.profile, f.profile);
  EXPECT_EQ(to_assignments(g.params), to_assignments(f.params));
  EXPECT_EQ(g.track, f.track);
  EXPECT_EQ(g.start, f.start);
  ASSERT_EQ(g.transactions.size(), f.transactions.size());
  for (std::size_t i = 0; i < f.transactions.size(); ++i) {
    const auto &a = f.transactions[i], &b = g.transactions[i];
    EXPECT_EQ(a.in.seed, b.in.seed);
    EXPECT_EQ(a.in.step, b.in.step);
    EXPECT_EQ(a.in.x0, b.in.x0);
    EXPECT_EQ(a.in.u, b.in.u);
    EXPECT_EQ(a.in.xref, b.in.xref);
    EXPECT_EQ(a.out.u_next, b.out.u_next);
    EXPECT_EQ(a.out.u0, b.out.u0);
    EXPECT_EQ(a.out.j_min, b.out.j_min);
    EXPECT_EQ(a.out.weight_sum, b.out.weight_sum);
    EXPECT_EQ(a.out.health, b.out.health);
  }
  // Saving what was loaded gives the same bytes.
  save_transactions(g, path_of("rt2.txt"));
  EXPECT_EQ(read(p), read(path_of("rt2.txt")));
}

TEST(Vectors, MissingFile) {
  try {
    load_transactions(path_of("does_not_exist.txt"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.txt"), std::string::npos);
  }
}

TEST(Vectors, MalformedFilesNameFileLineAndReason) {
  const std::string good = good_text();
  ASSERT_EQ(load_error("ok.txt", good), "");
  struct Case {
    std::string name, text, line_key, reason;
  };

  const std::vector<Case> cases = {
      {"version.txt", replace_line("x\n" + good.substr(good.find('\n') + 1), "x", "mppi-vectors 3"), "", "version"},
      {"notours.txt", "hello world\n", "", "not an mppi-vectors file"},
      {"nan.txt", replace_line(good, "out_jmin", "out_jmin nan"), "out_jmin", "non-finite"},
      {"inf.txt", replace_line(good, "out_wsum", "out_wsum -inf"), "out_wsum", "non-finite"},
      {"huge.txt", replace_line(good, "out_jmin", "out_jmin 1e300"), "out_jmin", "out of range"},
      {"text.txt", replace_line(good, "out_jmin", "out_jmin twelve"), "out_jmin", "not a number"},
      {"count.txt", replace_line(good, "x0", "x0 1 2 3"), "x0", "has 3 values, expected 4"},
      {"order.txt", replace_line(good, "seed", "step 0"), "step", "expected 'seed'"},
      {"param.txt", replace_key(good, "K", "bogus=1"), "bogus", "unknown parameter 'bogus'"},
      {"badparam.txt", replace_key(good, "K", "K=0"), "", "'K'"},
      {"profile.txt", replace_line(good, "profile", "profile turbo"), "profile", "unknown profile"},
  };
  for (const Case& c : cases) {
    const std::string err = load_error(c.name, c.text);
    EXPECT_NE(err.find(c.name), std::string::npos) << c.name << ": " << err;
    EXPECT_NE(err.find(c.reason), std::string::npos) << c.name << ": " << err;
    if (!c.line_key.empty()) {
      const std::string at = ":" + std::to_string(line_of(c.text, c.line_key)) + ":";
      EXPECT_NE(err.find(at), std::string::npos) << c.name << ": " << err << " (expected " << at << ")";
    }
  }
}

TEST(Vectors, TruncatedAndTrailingAndGarbage) {
  const std::string good = good_text();
  const std::string trunc_err = load_error("trunc.txt", good.substr(0, good.size() / 2));
  EXPECT_NE(trunc_err.find("trunc.txt:"), std::string::npos) << trunc_err;
  const std::string short_err = load_error("short.txt", good.substr(0, good.rfind("txn 2")));
  EXPECT_NE(short_err.find("unexpected end of file"), std::string::npos) << short_err;
  EXPECT_NE(load_error("trail.txt", good + "txn 3\n").find("after the last transaction"), std::string::npos);
  std::string bin = good;
  bin[bin.size() / 3] = '\x01';
  bin[bin.size() / 3 + 1] = '\xff';
  EXPECT_NE(load_error("bin.txt", bin).find("non-text byte"), std::string::npos);
  EXPECT_NE(load_error("empty.txt", "").find("empty.txt:"), std::string::npos);
  std::string seq = good;
  const auto at = seq.find("txn 1\n");
  seq.replace(at, 6, "txn 7\n");
  EXPECT_NE(load_error("seq.txt", seq).find("out of sequence"), std::string::npos);
}

TEST(Vectors, ProfileMismatchIsReported) {
  const TransactionFile f = sample_file(1);
  Params expected = profile("ci");
  try {
    require_params(f, expected, "x.txt");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lambda=37.5"), std::string::npos) << e.what();
  }
  expected.lambda = 37.5;
  EXPECT_NO_THROW(require_params(f, expected, "x.txt"));
}

TEST(Vectors, SizeMismatchWithTheProfile) {
  // A file whose N says 8 but whose rows carry 16 steps fails on the first such row.
  std::string text = good_text();
  const auto at = text.find("\nN=8\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 5, "\nN=16\n");
  const std::string err = load_error("size.txt", text);
  EXPECT_NE(err.find("'u' has 16 values, expected 32"), std::string::npos) << err;
}

// Version 2 (parameters by name): any order, a parameter left out keeps its profile's value, and
// the same file in version 1 form ("param" lines in the fixed order) reads to the same content.
TEST(Vectors, ParametersByNameAndVersionOne) {
  const TransactionFile f = sample_file(2);
  const std::string v2 = format_transactions(f);
  ASSERT_EQ(v2.rfind("mppi-vectors 2\nprofile ci\nK=64\nN=8\n", 0), 0u) << v2.substr(0, 80);
  // The version 1 form of the same file.
  std::string v1 = "mppi-vectors 1\n";
  std::istringstream in(v2.substr(v2.find('\n') + 1));
  for (std::string line; std::getline(in, line);) {
    const bool param = line.find('=') != std::string::npos && line.find(' ') == std::string::npos;
    v1 += (param ? "param " : "") + line + "\n";
  }
  const TransactionFile a = parse_transactions(v1, "v1.txt");
  EXPECT_EQ(to_assignments(a.params), to_assignments(f.params));
  EXPECT_EQ(format_transactions(a), v2);  // read as version 1, written as version 2
  // Reordered and with the defaults left out: the same parameters.
  std::string shuffled = v2;
  for (const std::string key : {"dt", "wheelbase", "seed", "Q"}) {  // at the ci profile's values
    const auto at = shuffled.find("\n" + key + "=");
    shuffled.erase(at + 1, shuffled.find('\n', at + 1) - at);
  }
  const auto k = shuffled.find("\nK=64\n");
  shuffled.erase(k + 1, 5);
  shuffled.insert(shuffled.find("\ntest ") + 1, "K=64\n");
  EXPECT_EQ(to_assignments(parse_transactions(shuffled, "s.txt").params), to_assignments(f.params));
  // A parameter named twice, a version 1 line in a version 2 file, two on one line.
  EXPECT_NE(load_error("twice.txt", replace_key(v2, "dt", "lambda=1")).find("parameter 'lambda' repeated (first on line"),
            std::string::npos);
  EXPECT_NE(load_error("p1.txt", replace_key(v2, "dt", "param dt=0.04")).find("'param' lines are format version 1"),
            std::string::npos);
  EXPECT_NE(load_error("two.txt", replace_key(v2, "dt", "dt=0.04 N=8")).find("one key=value word"), std::string::npos);
  EXPECT_NE(load_error("junk.txt", replace_key(v2, "dt", "dt")).find("expected a key=value parameter line"),
            std::string::npos);
}
