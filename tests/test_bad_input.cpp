// Bad input, parser by parser: malformed transaction files, track files and parameters each
// give one error line naming the file and line (or the parameter), never a crash or a silent
// success. The CLI-level twin is tests/bad_input/run_bad_input.cmake.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/text_input.hpp"
#include "golden/closed_loop.hpp"
#include "golden/mppi_solver.hpp"
#include "golden/params.hpp"
#include "golden/track.hpp"
#include "hls/kernel_params.hpp"
#include "vectors/transaction_file.hpp"
#include "tests/common/scratch_dir.hpp"

namespace mppi {
namespace {

namespace fs = std::filesystem;

std::string temp_dir() { return testing_support::scratch_files_dir().string(); }
std::string temp_path(const std::string& name) { return testing_support::scratch_file(name); }

void write_raw(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

std::string read_raw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    lines.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// The error of `fn` ("" when it did not throw). Anything but a std::exception fails the test.
template <class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A one-line message that starts with `prefix` and contains `reason`.
void expect_error(const std::string& msg, const std::string& prefix, const std::string& reason,
                  const std::string& label) {
  EXPECT_FALSE(msg.empty()) << label << ": no error";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << label << ": not one line: " << msg;
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << label << ": '" << msg << "' does not start with '" << prefix << "'";
  EXPECT_NE(msg.find(reason), std::string::npos) << label << ": '" << msg << "' lacks '" << reason << "'";
  EXPECT_LT(msg.size(), 400u) << label << ": message too long";
}

// ---------------------------------------------------------------- transaction files

// A valid file of `count` transactions (profile ci, N = 8), as text.
std::string valid_transactions(int count) {
  vectors::TransactionFile f;
  f.profile = "ci";
  f.params = profile("ci");
  f.track = "track2";
  f.start = 7;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-3, 3);
  const int N = f.params.N;
  for (int i = 0; i < count; ++i) {
    Transaction t;
    t.in.seed = 1000u + static_cast<uint32_t>(i);
    t.in.step = static_cast<uint32_t>(i);
    t.in.x0 = State(d(rng), d(rng), 1.0, 2.0);
    t.in.u = ControlSeq::NullaryExpr(N, 2, [&] { return d(rng); });
    t.in.xref = RefSeq::NullaryExpr(N, 4, [&] { return d(rng); });
    t.out.u_next = ControlSeq::NullaryExpr(N, 2, [&] { return d(rng); });
    t.out.u0 = Control(d(rng), d(rng));
    t.out.j_min = 12.5;
    t.out.weight_sum = 3.25;
    t.out.health = 3.25 / f.params.K;
    f.transactions.push_back(t);
  }
  const std::string p = temp_path("valid_transactions.txt");
  vectors::save_transactions(f, p);
  return read_raw(p);
}

// The 1-based number of the first line starting with "<key> ".
int line_of(const std::vector<std::string>& lines, const std::string& key) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(key + " ", 0) == 0 || lines[i] == key) return static_cast<int>(i) + 1;
  ADD_FAILURE() << "no line '" << key << "'";
  return 0;
}

std::string transactions_error(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  write_raw(path, text);
  return error_of([&] { vectors::load_transactions(path); });
}

TEST(BadTransactions, ValidBaseLoadsAndParsesAlikeFromMemory) {
  const std::string text = valid_transactions(3);
  const std::string path = temp_path("base.txt");
  write_raw(path, text);
  const vectors::TransactionFile a = vectors::load_transactions(path);
  const vectors::TransactionFile b = vectors::parse_transactions(text, path);
  ASSERT_EQ(a.transactions.size(), 3u);
  vectors::save_transactions(b, temp_path("again.txt"));
  EXPECT_EQ(read_raw(temp_path("again.txt")), text);
  EXPECT_EQ(to_assignments(a.params), to_assignments(b.params));
}

TEST(BadTransactions, RecordedVectorsStillRoundTripByteForByte) {
  const auto files = vectors::list_transaction_files(std::string(MPPI_SOURCE_DIR) + "/vectors/transactions");
  ASSERT_EQ(files.size(), 55u);
  for (const auto& path : files) {
    const std::string original = read_raw(path);
    vectors::save_transactions(vectors::parse_transactions(original, path), temp_path("recorded.txt"));
    ASSERT_EQ(read_raw(temp_path("recorded.txt")), original) << path;
  }
}

TEST(BadTransactions, MissingDirectoryEmptyAndDevice) {
  const std::string missing = temp_path("missing.txt");
  expect_error(error_of([&] { vectors::load_transactions(missing); }), missing + ": ", "cannot open", "missing");
  const std::string dir = temp_dir();
  expect_error(error_of([&] { vectors::load_transactions(dir); }), dir + ": ", "is a directory", "directory");
  expect_error(transactions_error("empty.txt", ""), temp_path("empty.txt") + ":1: ", "not an mppi-vectors file",
               "empty");
  expect_error(transactions_error("blank.txt", "\n\n  \n"), temp_path("blank.txt") + ":3: ",
               "not an mppi-vectors file", "blank lines only");
}

// Every proper prefix of a valid file (cut at every byte) fails, at the last line it contains:
// a truncated file can never pass for a shorter valid one.
TEST(BadTransactions, EveryTruncationFailsAtItsLastLine) {
  const std::string text = valid_transactions(2);
  const std::string name = "cut.txt";
  int checked = 0;
  for (std::size_t cut = 0; cut + 1 < text.size(); ++cut) {  // size - 1: only the final newline gone, valid
    const std::string prefix = text.substr(0, cut);
    const long newlines = std::count(prefix.begin(), prefix.end(), '\n');
    const long last = std::max(1L, prefix.empty() || prefix.back() == '\n' ? newlines : newlines + 1);
    const std::string msg = error_of([&] { vectors::parse_transactions(prefix, name); });
    ASSERT_FALSE(msg.empty()) << "prefix of " << cut << " bytes loaded";
    ASSERT_EQ(msg.rfind(name + ":" + std::to_string(last) + ": ", 0), 0u) << "cut " << cut << ": " << msg;
    ASSERT_EQ(msg.find('\n'), std::string::npos) << msg;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(BadTransactions, VersionAndHeader) {
  const auto lines = split_lines(valid_transactions(1));
  auto with = [&](int line, const std::string& text) {
    auto l = lines;
    l[static_cast<std::size_t>(line - 1)] = text;
    return join_lines(l);
  };
  const std::string p = temp_path("v.txt");
  expect_error(transactions_error("v.txt", with(1, "mppi-vectors 3")), p + ":1: ", "unsupported format version '3'",
               "version 3");
  expect_error(transactions_error("v.txt", with(1, "mppi-vectors 1")), p + ":3: ", "missing parameter 'K' before this line",
               "version 1 header on version 2 parameters");
  expect_error(transactions_error("v.txt", with(1, "mppi-vectors")), p + ":1: ", "unsupported format version",
               "no version");
  expect_error(transactions_error("v.txt", with(1, "mppi-vectors 1 1")), p + ":1: ", "unsupported format version",
               "two versions");
  expect_error(transactions_error("v.txt", with(1, "# mppi-track 1")), p + ":1: ", "not an mppi-vectors file",
               "a track file");
  expect_error(transactions_error("v.txt", with(2, "profile")), p + ":2: ", "'profile' has 0 values", "no profile");
  expect_error(transactions_error("v.txt", with(2, "profile turbo")), p + ":2: ", "unknown profile 'turbo'",
               "unknown profile");
}

// The same file in format version 1: "param key=value" lines in the fixed order.
std::string as_version1(const std::string& v2) {
  auto lines = split_lines(v2);
  EXPECT_EQ(lines[0], "mppi-vectors 2");
  lines[0] = "mppi-vectors 1";
  for (std::size_t i = 2; i < lines.size() && lines[i].rfind("test ", 0) != 0; ++i) lines[i] = "param " + lines[i];
  return join_lines(lines);
}

TEST(BadTransactions, ParameterBlockVersion2) {
  const auto lines = split_lines(valid_transactions(1));
  const int first = 3, test_line = line_of(lines, "test");  // line 3 is K, 4 is N
  ASSERT_EQ(lines[2].rfind("K=", 0), 0u);
  const std::string p = temp_path("p2.txt");
  auto replaced = [&](int line, const std::string& text) {
    auto l = lines;
    l[static_cast<std::size_t>(line - 1)] = text;
    return join_lines(l);
  };
  auto at = [&](int line) { return p + ":" + std::to_string(line) + ": "; };
  expect_error(transactions_error("p2.txt", replaced(first, "bogus=1")), at(first), "unknown parameter 'bogus'", "unknown");
  expect_error(transactions_error("p2.txt", replaced(first, "K")), at(first), "expected a key=value parameter line",
               "no value");
  expect_error(transactions_error("p2.txt", replaced(first, "=5")), at(first), "expected a key=value parameter line",
               "no key");
  expect_error(transactions_error("p2.txt", replaced(first, "K=1 N=2")), at(first), "one key=value word", "two words");
  expect_error(transactions_error("p2.txt", replaced(first, "param K=64")), at(first), "'param' lines are format version 1",
               "version 1 line");
  expect_error(transactions_error("p2.txt", replaced(first, "K=4294967360")), at(first),
               "parameter 'K': 4294967360 is out of range", "K wraps");
  expect_error(transactions_error("p2.txt", replaced(first + 1, "K=64")), at(first + 1),
               "parameter 'K' repeated (first on line 3)", "K twice");
  // Left out: the profile's value (here the file's own, ci); swapped: the same parameters.
  {
    auto l = lines;
    l.erase(l.begin() + first);  // N
    std::swap(l[static_cast<std::size_t>(first)], l[static_cast<std::size_t>(first + 1)]);
    const std::string path = temp_path("p2ok.txt");
    write_raw(path, join_lines(l));
    const vectors::TransactionFile a = vectors::load_transactions(path);
    write_raw(path, join_lines(lines));
    EXPECT_EQ(to_assignments(a.params), to_assignments(vectors::load_transactions(path).params));
  }
  auto value_case = [&](const std::string& key, const std::string& value, const std::string& reason) {
    int line = 0;
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].rfind(key + "=", 0) == 0) line = static_cast<int>(i) + 1;
    ASSERT_GT(line, 0) << key;
    expect_error(transactions_error("p2.txt", replaced(line, key + "=" + value)), at(test_line), reason, key + "=" + value);
  };
  value_case("K", "0", "parameter 'K'");
  value_case("N", "2000", "parameter 'N'");
  value_case("lambda", "-1", "parameter 'lambda': must be positive");
  value_case("sigma_var", "-0.1,2", "parameter 'sigma_var'");
}

TEST(BadTransactions, ParameterBlockVersion1) {
  const auto lines = split_lines(as_version1(valid_transactions(1)));
  const int first = line_of(lines, "param"), test_line = line_of(lines, "test");
  const std::string p = temp_path("p.txt");
  auto replaced = [&](int line, const std::string& text) {
    auto l = lines;
    l[static_cast<std::size_t>(line - 1)] = text;
    return join_lines(l);
  };
  auto erased = [&](int line) {
    auto l = lines;
    l.erase(l.begin() + (line - 1));
    return join_lines(l);
  };
  auto duplicated = [&](int line) {
    auto l = lines;
    l.insert(l.begin() + line, l[static_cast<std::size_t>(line - 1)]);
    return join_lines(l);
  };
  // Line first is K, first + 1 is N (the order of to_assignments).
  expect_error(transactions_error("p.txt", replaced(first, "param bogus=1")), p + ":" + std::to_string(first) + ": ",
               "unknown parameter 'bogus'", "unknown");
  expect_error(transactions_error("p.txt", replaced(first, "param K")), p + ":" + std::to_string(first) + ": ",
               "expected key=value", "no value");
  expect_error(transactions_error("p.txt", replaced(first, "param K=1 N=2")), p + ":" + std::to_string(first) + ": ",
               "takes one key=value word", "two words");
  expect_error(transactions_error("p.txt", replaced(first, "param K=4294967360")),
               p + ":" + std::to_string(first) + ": ", "parameter 'K': 4294967360 is out of range", "K wraps");
  expect_error(transactions_error("p.txt", replaced(first, "param K=nan")), p + ":" + std::to_string(first) + ": ",
               "parameter 'K': not an integer", "K nan");
  expect_error(transactions_error("p.txt", erased(first + 1)), p + ":" + std::to_string(first + 1) + ": ",
               "missing parameter 'N' before 'dt'", "N missing");
  expect_error(transactions_error("p.txt", erased(test_line - 1)), p + ":" + std::to_string(test_line - 1) + ": ",
               "missing parameter 'seed'", "last missing");
  expect_error(transactions_error("p.txt", duplicated(first)), p + ":" + std::to_string(first + 1) + ": ",
               "parameter 'K' repeated or out of order, expected 'N'", "K twice");
  expect_error(transactions_error("p.txt", duplicated(test_line - 1)), p + ":" + std::to_string(test_line) + ": ",
               "parameter 'seed' repeated or out of order", "seed twice");
  {
    auto l = lines;
    std::swap(l[static_cast<std::size_t>(first - 1)], l[static_cast<std::size_t>(first)]);
    expect_error(transactions_error("p.txt", join_lines(l)), p + ":" + std::to_string(first) + ": ",
                 "missing parameter 'K' before 'N'", "swapped");
  }
  // Values that parse but fail validation: named, at the line that closes the block.
  auto value_case = [&](const std::string& key, const std::string& value, const std::string& reason) {
    int at = 0;
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].rfind("param " + key + "=", 0) == 0) at = static_cast<int>(i) + 1;
    ASSERT_GT(at, 0) << key;
    expect_error(transactions_error("p.txt", replaced(at, "param " + key + "=" + value)),
                 p + ":" + std::to_string(test_line) + ": ", reason, key + "=" + value);
  };
  value_case("K", "0", "parameter 'K'");
  value_case("N", "0", "parameter 'N'");
  value_case("N", "2000", "parameter 'N'");
  value_case("lambda", "0", "parameter 'lambda': must be positive");
  value_case("lambda", "-1", "parameter 'lambda': must be positive");
  value_case("dt", "0", "parameter 'dt'");
  value_case("dt", "-0.04", "parameter 'dt'");
  value_case("sigma_var", "-0.1,2", "parameter 'sigma_var'");
  value_case("alpha", "1.5", "parameter 'alpha'");
  value_case("iterations", "0", "parameter 'iterations'");
}

TEST(BadTransactions, ValuesNaNInfHugeAndJunk) {
  const auto lines = split_lines(valid_transactions(2));
  const std::string p = temp_path("n.txt");
  const std::vector<std::string> keys = {"x0", "u", "xref", "out_u", "out_u0", "out_jmin", "out_wsum", "out_health"};
  const std::vector<std::pair<std::string, std::string>> values = {
      {"nan", "non-finite value"}, {"inf", "non-finite value"},   {"-inf", "non-finite value"},
      {"1e10", "value out of range"}, {"-1e400", "value out of range"}, {"1e-400", "value out of range"},
      {"0x10", "not a number"},     {"1,5", "not a number"},       {"+1", "not a number"},
      {"1.0.0", "not a number"},    {"--1", "not a number"}};
  for (const auto& key : keys) {
    const int at = line_of(lines, key);
    for (const auto& [value, reason] : values) {
      auto l = lines;
      std::string& line = l[static_cast<std::size_t>(at - 1)];
      const auto sp = line.find(' ', key.size() + 1);  // replace the first number of the row
      line = key + " " + value + (sp == std::string::npos ? "" : line.substr(sp));
      expect_error(transactions_error("n.txt", join_lines(l)), p + ":" + std::to_string(at) + ": ",
                   "'" + key + "': " + reason, key + " " + value);
    }
  }
}

TEST(BadTransactions, WrongSizesAndIntegers) {
  const auto lines = split_lines(valid_transactions(2));
  const std::string p = temp_path("s.txt");
  auto edit = [&](const std::string& key, auto&& change) {
    auto l = lines;
    const int at = line_of(lines, key);
    change(l[static_cast<std::size_t>(at - 1)]);
    return std::make_pair(at, join_lines(l));
  };
  const std::vector<std::pair<std::string, int>> sizes = {{"x0", 4}, {"u", 16}, {"xref", 32}, {"out_u", 16},
                                                          {"out_u0", 2}, {"out_jmin", 1}};
  for (const auto& [key, count] : sizes) {
    const auto [at1, fewer] = edit(key, [](std::string& l) { l = l.substr(0, l.rfind(' ')); });
    expect_error(transactions_error("s.txt", fewer), p + ":" + std::to_string(at1) + ": ",
                 "'" + key + "' has " + std::to_string(count - 1) + " values, expected " + std::to_string(count),
                 key + " short");
    const auto [at2, more] = edit(key, [](std::string& l) { l += " 0.5"; });
    expect_error(transactions_error("s.txt", more), p + ":" + std::to_string(at2) + ": ",
                 "'" + key + "' has " + std::to_string(count + 1) + " values", key + " long");
  }
  auto set_line = [&](const std::string& key, const std::string& text) { return edit(key, [&](std::string& l) { l = text; }); };
  const std::vector<std::tuple<std::string, std::string, std::string>> ints = {
      {"seed", "seed 4294967296", "'seed': 4294967296 out of range"},
      {"seed", "seed -1", "'seed': -1 out of range"},
      {"seed", "seed 1.5", "'seed': not an integer"},
      {"step", "step 99999999999999999999", "'step': not an integer"},
      {"txn", "txn 1", "transaction index out of sequence, expected 0"},
      {"transactions", "transactions 1000001", "'transactions': 1000001 out of range"},
      {"transactions", "transactions -2", "out of range"},
      {"test", "test track2", "expected 'test <track> <start>'"},
      {"test", "test track2 x", "'test': not an integer"},
      {"end", "end now", "'end' has 1 values, expected 0"},
      {"out_u0", "outu0 1 2", "expected 'out_u0', found 'outu0'"},
  };
  for (const auto& [key, text, reason] : ints) {
    const auto [at, bad] = set_line(key, text);
    expect_error(transactions_error("s.txt", bad), p + ":" + std::to_string(at) + ": ", reason, text);
  }
  // More transactions announced than present: the file ends early.
  const auto [at, more] = set_line("transactions", "transactions 3");
  (void)at;
  expect_error(transactions_error("s.txt", more), p + ":" + std::to_string(static_cast<int>(lines.size())) + ": ",
               "unexpected end of file, expected 'txn'", "count too high");
  const auto [at0, fewer] = set_line("transactions", "transactions 1");
  expect_error(transactions_error("s.txt", fewer), p + ":" + std::to_string(line_of(lines, "end") + 1) + ": ",
               "unexpected content after the last transaction: 'txn'", "count too low");
  (void)at0;
}

TEST(BadTransactions, BinaryGarbageAndLongWords) {
  const std::string text = valid_transactions(1);
  const std::string p = temp_path("b.txt");
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::string junk(256, '\0');
    for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
    junk[0] = '\x01';  // certainly a non-text byte on line 1
    expect_error(transactions_error("b.txt", junk), p + ":1: ", "non-text byte", "garbage");
  }
  std::string nul = text;
  const auto lines = split_lines(text);
  const int at = line_of(lines, "xref");
  nul[nul.find("\nxref ") + 8] = '\0';
  expect_error(transactions_error("b.txt", nul), p + ":" + std::to_string(at) + ": ", "non-text byte", "NUL");
  std::string utf8 = text;
  utf8.insert(utf8.find("\nout_jmin ") + 10, "\xc2\xb5");
  expect_error(transactions_error("b.txt", utf8), p + ":" + std::to_string(line_of(lines, "out_jmin")) + ": ",
               "non-text byte", "UTF-8");
  // A megabyte-long word is quoted in part: the message stays one short line.
  std::string longword = text;
  longword.replace(longword.find("\nout_jmin ") + 10, 4, std::string(1 << 20, '7') + "x");
  expect_error(transactions_error("b.txt", longword), p + ":" + std::to_string(line_of(lines, "out_jmin")) + ": ",
               "not a number: '7777", "long word");
}

// ---------------------------------------------------------------- track files

std::string shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// A valid 32-point circle: line 1 version, 2 header, rows from line 3.
std::vector<std::string> valid_track_lines() {
  std::vector<std::string> l{"# mppi-track 1", "x,y,yaw,v_ref"};
  for (int i = 0; i < 32; ++i) {
    const double th = kTwoPi * i / 32;
    l.push_back(shortest(8 * std::cos(th)) + "," + shortest(8 * std::sin(th)) + "," +
                shortest(std::fmod(th + kPi / 2, kTwoPi)) + ",5");
  }
  return l;
}

std::string track_error(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  write_raw(path, text);
  return error_of([&] { load_track(path); });
}

TEST(BadTrack, ValidBaseLoadsAndParsesAlikeFromMemory) {
  const std::string text = join_lines(valid_track_lines());
  const std::string path = temp_path("circle.csv");
  write_raw(path, text);
  const Track a = load_track(path);
  const Track b = parse_track(text, path);
  ASSERT_EQ(a.size(), 32);
  EXPECT_EQ(a.wp, b.wp);
  EXPECT_EQ(a.name, "circle");
  EXPECT_EQ(b.name, "circle");
}

TEST(BadTrack, MissingDirectoryEmptyBinary) {
  const std::string missing = temp_path("missing.csv");
  expect_error(error_of([&] { load_track(missing); }), missing + ":0: ", "cannot open", "missing");
  expect_error(error_of([&] { load_track(temp_dir()); }), temp_dir() + ":0: ", "is a directory", "directory");
  const std::string p = temp_path("t.csv");
  expect_error(track_error("t.csv", ""), p + ":1: ", "missing version line", "empty");
  std::string elf("\x7f" "ELF\x02\x01\x01\0\0\0", 10);
  expect_error(track_error("t.csv", elf), p + ":1: ", "non-text byte 0x7f", "binary");
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    std::string junk(512, '\0');
    for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
    junk[3] = '\x02';
    expect_error(track_error("t.csv", junk), p + ":1: ", "", "garbage");
  }
}

TEST(BadTrack, RowsNaNInfHugeWrongColumnsAndTruncation) {
  const auto lines = valid_track_lines();
  const std::string p = temp_path("r.csv");
  auto with_row = [&](int line, const std::string& text) {
    auto l = lines;
    l[static_cast<std::size_t>(line - 1)] = text;
    return join_lines(l);
  };
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"nan,0,1,5", "non-finite value in column x"},
      {"1,inf,1,5", "non-finite value in column y"},
      {"1,0,-inf,5", "non-finite value in column yaw"},
      {"1,0,1,nan", "non-finite value in column v_ref"},
      {"1e300,0,1,5", "exceeds 1e6 in magnitude"},
      {"1,1e999,1,5", "value '1e999' in column y out of range"},
      {"1,0,7,5", "outside [0, 2pi)"},
      {"1,0,1,-5", "must be > 0"},
      {"1,0,1", "expected 4 columns, got 3"},
      {"1,0,1,5,", "expected 4 columns, got 5"},
      {"1;0;1;5", "expected 4 columns, got 1"},
      {"0x1,0,1,5", "non-numeric field '0x1' in column x"},
      {"1,0,1,5 5", "non-numeric field '5 5' in column v_ref"},
  };
  for (const auto& [row, reason] : rows)
    expect_error(track_error("r.csv", with_row(10, row)), p + ":10: ", reason, row);
  // A megabyte-long field is quoted in part.
  expect_error(track_error("r.csv", with_row(12, std::string(1 << 20, 'z') + ",0,1,5")), p + ":12: ",
               "non-numeric field 'zzzz", "long field");
  expect_error(track_error("r.csv", with_row(12, std::string(1 << 20, '9') + ",0,1,5")), p + ":12: ",
               "value '9999", "long number");
  // Truncated: too few rows, a partial last row, a loop that no longer closes.
  auto first = [&](std::size_t n) { return join_lines(std::vector<std::string>(lines.begin(), lines.begin() + static_cast<long>(n))); };
  expect_error(track_error("r.csv", first(2)), p + ":2: ", "only 0 waypoints", "header only");
  expect_error(track_error("r.csv", first(12)), p + ":12: ", "only 10 waypoints, need at least 16", "10 rows");
  expect_error(track_error("r.csv", first(30)), p + ":30: ", "closing segment", "open loop");
  std::string partial = join_lines(lines);
  partial.resize(partial.size() - 6);
  expect_error(track_error("r.csv", partial), p + ":34: ", "expected 4 columns, got 3", "partial last row");
  expect_error(track_error("r.csv", with_row(1, "# mppi-track 2")), p + ":1: ", "missing version line", "version 2");
}

// ---------------------------------------------------------------- parameters

std::string override_error(const std::string& assignment) {
  Params p = profile("paper");
  return error_of([&] {
    apply_override(p, assignment);
    p.validate();
  });
}

TEST(BadParams, OverridesAndValidationNameTheParameter) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"K=0", "parameter 'K'"},
      {"K=-512", "parameter 'K'"},
      {"K=4294967360", "parameter 'K': 4294967360 is out of range"},  // used to wrap silently to 64
      {"K=99999999999999999999", "parameter 'K': not an integer"},
      {"N=0", "parameter 'N'"},
      {"N=1025", "parameter 'N'"},
      {"smoothing_window=4294967306", "parameter 'smoothing_window'"},
      {"lambda=0", "parameter 'lambda': must be positive"},
      {"lambda=-100", "parameter 'lambda': must be positive"},
      {"lambda=inf", "parameter 'lambda': not a finite number"},
      {"dt=0", "parameter 'dt': must be in (0, 1] s, got 0"},
      {"dt=-0.04", "parameter 'dt'"},
      {"dt=1.5", "parameter 'dt'"},
      {"dt=nan", "parameter 'dt': not a finite number"},
      {"dt=1e400", "parameter 'dt': not a finite number"},
      {"sigma_var=-0.075,2", "parameter 'sigma_var'"},
      {"sigma_var=0.075", "parameter 'sigma_var': expected 2"},
      {"Q=1,2,3,4,", "parameter 'Q': expected 4 comma-separated numbers"},  // used to be accepted
      {"Q=1,2,,4", "parameter 'Q': not a finite number"},
      {"Q=-1,2,3,4", "parameter 'Q'"},
      {"alpha=2", "parameter 'alpha'"},
      {"steer_max=0", "parameter 'steer_max'"},
      {"accel_max=-1", "parameter 'accel_max'"},
      {"wheelbase=0", "parameter 'wheelbase'"},
      {"exp_clamp=0", "parameter 'exp_clamp'"},
      {"iterations=65", "parameter 'iterations'"},
      {"ref_window=0", "parameter 'ref_window'"},
      {"v_ref=0", "parameter 'v_ref'"},
      {"seed=4294967296", "parameter 'seed'"},
      {"smoothing=fast", "parameter 'smoothing'"},
      {"bogus=1", "unknown parameter 'bogus'"},
      {"K", "expected key=value"},
  };
  for (const auto& [assignment, reason] : cases) expect_error(override_error(assignment), "", reason, assignment);
  // K * N beyond 2^24 samples per step would exhaust memory or never end.
  Params big = profile("paper");
  big.K = 1 << 20;
  big.N = 1024;
  expect_error(error_of([&] { big.validate(); }), "parameter 'K': ", "K * N = 1073741824 exceeds", "K * N");
  big.N = 16;
  EXPECT_EQ(error_of([&] { big.validate(); }), "");  // 2^24 exactly is allowed
  Params q_inf = profile("paper");
  q_inf.Q[0] = std::numeric_limits<double>::infinity();
  expect_error(error_of([&] { q_inf.validate(); }), "parameter 'Q': ", "finite", "Q inf set in code");
}

// A dt or v_ref so small that the lap limit is astronomically many steps: refused up front
// instead of running for ever (and overflowing the step counter).
TEST(BadParams, ClosedLoopRefusesAnEndlessLap) {
  Track circle;
  circle.name = "circle";
  for (int i = 0; i < 64; ++i) {
    const double th = kTwoPi * i / 64;
    circle.wp.emplace_back(10 * std::cos(th), 10 * std::sin(th), std::fmod(th + kPi / 2, kTwoPi), 5.0);
  }
  for (const char* a : {"dt=1e-300", "v_ref=1e-300", "dt=1e-7"}) {
    Params p = profile("ci");
    apply_override(p, a);
    p.validate();
    MppiSolver solver(p);
    expect_error(error_of([&] { run_closed_loop(solver, circle, 0, p, ClosedLoopOptions{}); }),
                 "closed loop: a lap limit of ", "(parameter 'dt' or 'v_ref' too small)", a);
  }
  // A bounded run (as `mppi record` does) is fine whatever the lap limit.
  Params p = profile("ci");
  apply_override(p, "dt=1e-300");
  MppiSolver solver(p);
  ClosedLoopOptions bounded;
  bounded.max_steps = 3;
  EXPECT_EQ(run_closed_loop(solver, circle, 0, p, bounded).steps, 3);
}

TEST(BadParams, ParameterFiles) {
  Params p = profile("paper");
  const std::string f = temp_path("params.txt");
  auto file_error = [&](const std::string& text) {
    write_raw(f, text);
    Params q = profile("paper");
    return error_of([&] { apply_override_file(q, f); });
  };
  expect_error(file_error("# ok\nK = 256\n\ndt = fast\n"), f + ":4: ", "parameter 'dt': not a finite number", "dt");
  expect_error(file_error("K=256\nQ=1,2,3\n"), f + ":2: ", "parameter 'Q'", "Q");
  expect_error(file_error("K=256\n\x01\x02\x03\n"), f + ":2: ", "non-text byte 0x01", "binary");
  expect_error(file_error("K=25\xff" "6\n"), f + ":1: ", "non-text byte 0xff", "binary in value");
  expect_error(file_error("lambda\n"), f + ":1: ", "expected key=value", "no value");
  expect_error(file_error(std::string(1 << 20, 'K') + "\n"), f + ": ", "file too large", "1 MiB line");
  const std::string missing = temp_path("missing_params.txt");
  expect_error(error_of([&] { apply_override_file(p, missing); }), missing + ": ", "cannot open", "missing");
  expect_error(error_of([&] { apply_override_file(p, temp_dir()); }), temp_dir() + ": ", "is a directory",
               "directory");  // used to be read as an empty file
  // A device never ends: the bounded read refuses it instead of reading forever.
  if (fs::exists("/dev/zero"))
    expect_error(error_of([&] { apply_override_file(p, "/dev/zero"); }), "/dev/zero: ", "file too large", "/dev/zero");
  EXPECT_EQ(to_assignments(p), to_assignments(profile("paper")));  // failed files changed nothing here
}

TEST(BadParams, BoundedReadOfDevicesAndFiles) {
  if (fs::exists("/dev/zero")) {
    const TextRead r = read_text_file("/dev/zero", 1000);
    EXPECT_NE(r.error.find("file too large"), std::string::npos) << r.error;
    EXPECT_TRUE(r.text.empty());
  }
  const std::string f = temp_path("exact.txt");
  write_raw(f, std::string(1000, 'a'));
  EXPECT_EQ(read_text_file(f, 1000).text.size(), 1000u);
  EXPECT_NE(read_text_file(f, 999).error.find("file too large"), std::string::npos);
  EXPECT_EQ(quoted_excerpt("abc"), "'abc'");
  EXPECT_EQ(quoted_excerpt(std::string(50, 'x'), 4), "'xxxx...'");
}

// ---------------------------------------------------------------- the kernel's parameters

std::string kernel_error(const std::function<void(hls::KernelParams&)>& change) {
  hls::KernelParams kp;
  change(kp);
  return error_of([&] { kp.validate(); });
}

TEST(BadKernelParams, ValidateNamesTheParameter) {
  EXPECT_EQ(kernel_error([](hls::KernelParams&) {}), "");
  const std::vector<std::tuple<std::string, std::function<void(hls::KernelParams&)>, std::string>> cases = {
      {"K % P", [](auto& k) { k.K = 510; }, "kernel parameter 'K': 510 is not a multiple of the lane count P = 4"},
      {"P = 3", [](auto& k) { k.P = 3; }, "kernel parameter 'K': 512 is not a multiple of the lane count P = 3"},
      {"P = 0", [](auto& k) { k.P = 0; }, "kernel parameter 'P'"},
      {"N = 0", [](auto& k) { k.N = 0; }, "kernel parameter 'N'"},
      {"K = 0", [](auto& k) { k.K = 0; }, "kernel parameter 'K'"},
      {"lambda = 0", [](auto& k) { k.lambda = 0; }, "kernel parameter 'lambda'"},
      {"lambda < 0", [](auto& k) { k.lambda = -1; }, "kernel parameter 'lambda'"},
      {"lambda nan", [](auto& k) { k.lambda = std::nan(""); }, "kernel parameter 'lambda'"},
      {"dt = 0", [](auto& k) { k.dt = 0; }, "kernel parameter 'dt'"},
      {"sigma < 0", [](auto& k) { k.sigma[1] = -1.4; }, "kernel parameter 'sigma'"},
      {"sigma nan", [](auto& k) { k.sigma[0] = std::nan(""); }, "kernel parameter 'sigma'"},
      {"exp_clamp = 0", [](auto& k) { k.exp_clamp = 0; }, "kernel parameter 'exp_clamp'"},
      {"Q < 0", [](auto& k) { k.Q[2] = -1; }, "kernel parameter 'Q'"},
      {"Qf inf", [](auto& k) { k.Qf[0] = std::numeric_limits<double>::infinity(); }, "kernel parameter 'Qf'"},
      {"R < 0", [](auto& k) { k.R[1] = -0.1; }, "kernel parameter 'R'"},
      {"gamma / 0", [](auto& k) { k.gamma_over_var[0] = std::numeric_limits<double>::infinity(); },
       "kernel parameter 'gamma_over_var'"},
      {"window 0", [](auto& k) { k.smoothing_window = 0; }, "kernel parameter 'smoothing_window'"},
      {"steer_max 2", [](auto& k) { k.steer_max = 2; }, "kernel parameter 'steer_max'"},
      {"cost 40 bits", [](auto& k) { k.fmt = hls::make_formats({8, 14, 40, 12, 8}); },
       "kernel parameter 'fmt.cost': format s64.40 has a width outside 1..63"},
      {"K too large", [](auto& k) { k.K = 1 << 20; }, "kernel parameter 'K'"},
  };
  for (const auto& [label, change, reason] : cases) expect_error(kernel_error(change), reason, "", label);
}

}  // namespace
}  // namespace mppi
