#include "vectors/transaction_file.hpp"

#include "common/atomic_file.hpp"
#include "common/text_input.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace mppi::vectors {
namespace {

// Values beyond this are not physical for any field of the format; treat as corruption.
constexpr double kMaxMagnitude = 1e9;
// A recorded file is about 40 KB; the bound only keeps a wrong path (a device, a huge file)
// from exhausting memory.
constexpr std::size_t kMaxFileBytes = 256u << 20;

// Version 1's parameter block: exactly these keys, in this order (golden/params.hpp as of
// version 1, frozen). A parameter added since takes its profile's value when a version 1 file
// is read.
const std::vector<std::string>& v1_parameter_names() {
  static const std::vector<std::string> names = {
      "K",     "N",  "dt", "wheelbase", "steer_max",    "accel_max", "lambda",           "alpha",
      "sigma_var", "exp_clamp", "Q", "Qf", "R", "control_cost", "smoothing", "smoothing_window",
      "iterations", "ref_window", "v_ref", "seed"};
  return names;
}

std::string fmt(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Splits text into lines and turns every problem into "<path>:<line>: <reason>".
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& path) : path_(path), text_(text) {}

  // The next non-blank line split into words; false at end of text.
  bool next(std::vector<std::string>& words) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      const std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++lineno_;
      for (unsigned char c : line)
        if (c != '\t' && c != '\r' && (c < 0x20 || c > 0x7E)) fail("non-text byte in the file");
      words.clear();
      std::size_t at = 0;
      while ((at = line.find_first_not_of(" \t\r", at)) != std::string_view::npos) {
        const std::size_t stop = std::min(line.find_first_of(" \t\r", at), line.size());
        words.emplace_back(line.substr(at, stop - at));
        at = stop;
      }
      if (!words.empty()) return true;
    }
    return false;
  }

  std::vector<std::string> expect(const std::string& key, std::size_t values) {
    std::vector<std::string> w;
    if (!next(w)) fail("unexpected end of file, expected '" + key + "'");
    if (w[0] != key) fail("expected '" + key + "', found " + quoted_excerpt(w[0]));
    if (w.size() - 1 != values)
      fail("'" + key + "' has " + std::to_string(w.size() - 1) + " values, expected " + std::to_string(values));
    return w;
  }

  double number(const std::string& key, const std::string& text) {
    double v = 0.0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec == std::errc::result_out_of_range && res.ptr == text.data() + text.size())
      fail("'" + key + "': value out of range: " + quoted_excerpt(text));
    if (res.ec != std::errc() || res.ptr != text.data() + text.size())
      fail("'" + key + "': not a number: " + quoted_excerpt(text));
    if (!std::isfinite(v)) fail("'" + key + "': non-finite value " + quoted_excerpt(text));
    if (std::fabs(v) > kMaxMagnitude) fail("'" + key + "': value out of range: " + quoted_excerpt(text));
    return v;
  }

  long long integer(const std::string& key, const std::string& text, long long lo, long long hi) {
    long long v = 0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec != std::errc() || res.ptr != text.data() + text.size())
      fail("'" + key + "': not an integer: " + quoted_excerpt(text));
    if (v < lo || v > hi) fail("'" + key + "': " + text + " out of range [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
    return v;
  }

  template <class Matrix>
  void matrix(const std::string& key, Matrix& m, int rows, int cols) {
    const auto w = expect(key, static_cast<std::size_t>(rows) * cols);
    m.resize(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) m(r, c) = number(key, w[1 + static_cast<std::size_t>(r) * cols + c]);
  }

  double scalar(const std::string& key) { return number(key, expect(key, 1)[1]); }

  int line() const { return lineno_; }

  // An error before any line (empty text) is reported at line 1, where the header belongs.
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(path_ + ":" + std::to_string(std::max(lineno_, 1)) + ": " + why);
  }

 private:
  std::string path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int lineno_ = 0;
};

template <class Matrix>
void put(std::ostream& os, const std::string& key, const Matrix& m) {
  os << key;
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) os << ' ' << fmt(m(r, c));
  os << '\n';
}

}  // namespace

TransactionFile load_transactions(const std::string& path) {
  const TextRead file = read_text_file(path, kMaxFileBytes);
  if (!file.error.empty()) throw std::runtime_error(path + ": " + file.error + " (transaction file)");
  return parse_transactions(file.text, path);
}

TransactionFile parse_transactions(std::string_view text, const std::string& path) {
  LineReader rd(text, path);
  TransactionFile f;
  std::vector<std::string> w;
  if (!rd.next(w) || w[0] != "mppi-vectors")
    rd.fail("not an mppi-vectors file (first line must be 'mppi-vectors " + std::to_string(kFormatVersion) + "')");
  const std::string version = w.size() == 2 ? w[1] : std::string();
  if (w.size() != 2 || (version != "1" && version != std::to_string(kFormatVersion)))
    rd.fail("unsupported format version " + quoted_excerpt(w.size() > 1 ? w[1] : std::string()) +
            ", this reader knows 1 and " + std::to_string(kFormatVersion));
  f.profile = rd.expect("profile", 1)[1];
  try {
    f.params = profile(f.profile);
  } catch (const std::invalid_argument& e) {
    rd.fail(e.what());
  }
  auto apply = [&](const std::string& assignment) {
    try {
      apply_override(f.params, assignment);
    } catch (const std::invalid_argument& e) {
      rd.fail(e.what());
    }
  };
  if (version == "1") {
    // "param key=value" lines until "test": every version 1 parameter once, in the fixed order,
    // so a file can neither fall back silently on a profile default nor set a value twice.
    const std::vector<std::string>& names = v1_parameter_names();
    std::size_t next_name = 0;
    for (;;) {
      if (!rd.next(w)) rd.fail("unexpected end of file in the parameter block");
      if (w[0] != "param") break;
      if (w.size() != 2) rd.fail("'param' takes one key=value word");
      apply(w[1]);
      const std::string key = w[1].substr(0, w[1].find('='));
      const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), key) - names.begin());
      if (at == names.size()) rd.fail("parameter '" + key + "' is not part of format version 1");
      if (at > next_name) rd.fail("missing parameter '" + names[next_name] + "' before '" + key + "'");
      if (at < next_name)
        rd.fail("parameter '" + key + "' repeated or out of order" +
                (next_name < names.size() ? ", expected '" + names[next_name] + "'" : std::string()));
      ++next_name;
    }
    if (next_name < names.size()) rd.fail("missing parameter '" + names[next_name] + "' before this line");
  } else {
    // key=value lines until "test", by name: any order, each key at most once, an unknown key
    // rejected; a parameter not given keeps its profile's value (so a parameter added later,
    // with its default in the profiles, leaves every recorded file valid).
    std::map<std::string, int> seen;  // key -> line
    for (;;) {
      if (!rd.next(w)) rd.fail("unexpected end of file in the parameter block");
      if (w[0] == "test") break;
      if (w[0] == "param") rd.fail("'param' lines are format version 1; version 2 has key=value lines");
      const std::size_t eq = w[0].find('=');
      if (eq == std::string::npos || eq == 0)
        rd.fail("expected a key=value parameter line or 'test <track> <start>', found " + quoted_excerpt(w[0]));
      if (w.size() != 1) rd.fail("a parameter line is one key=value word, found " + std::to_string(w.size()));
      const std::string key = w[0].substr(0, eq);
      if (const auto it = seen.find(key); it != seen.end())
        rd.fail("parameter '" + key + "' repeated (first on line " + std::to_string(it->second) + ")");
      apply(w[0]);
      seen[key] = rd.line();
    }
  }
  try {
    f.params.validate();
  } catch (const std::invalid_argument& e) {
    rd.fail(e.what());
  }
  if (w[0] != "test" || w.size() != 3) rd.fail("expected 'test <track> <start>', found " + quoted_excerpt(w[0]));
  f.track = w[1];
  f.start = static_cast<int>(rd.integer("test", w[2], 0, 1000000));
  const long long count = rd.integer("transactions", rd.expect("transactions", 1)[1], 0, 1000000);
  const int N = f.params.N;
  for (long long i = 0; i < count; ++i) {
    if (rd.integer("txn", rd.expect("txn", 1)[1], 0, 1000000) != i)
      rd.fail("transaction index out of sequence, expected " + std::to_string(i));
    Transaction t;
    t.in.seed = static_cast<uint32_t>(rd.integer("seed", rd.expect("seed", 1)[1], 0, 0xFFFFFFFFll));
    t.in.step = static_cast<uint32_t>(rd.integer("step", rd.expect("step", 1)[1], 0, 0xFFFFFFFFll));
    Eigen::Matrix<double, 1, 4> x0;
    rd.matrix("x0", x0, 1, 4);
    t.in.x0 = x0.transpose();
    rd.matrix("u", t.in.u, N, 2);
    rd.matrix("xref", t.in.xref, N, 4);
    rd.matrix("out_u", t.out.u_next, N, 2);
    Eigen::Matrix<double, 1, 2> u0;
    rd.matrix("out_u0", u0, 1, 2);
    t.out.u0 = u0.transpose();
    t.out.j_min = rd.scalar("out_jmin");
    t.out.weight_sum = rd.scalar("out_wsum");
    t.out.health = rd.scalar("out_health");
    rd.expect("end", 0);
    f.transactions.push_back(std::move(t));
  }
  if (rd.next(w)) rd.fail("unexpected content after the last transaction: " + quoted_excerpt(w[0]));
  return f;
}

void save_transactions(const TransactionFile& f, const std::string& path) {
  write_file_atomic(path, format_transactions(f));
}

std::string format_transactions(const TransactionFile& f) {
  std::ostringstream os;
  os << "mppi-vectors " << kFormatVersion << '\n';
  os << "profile " << f.profile << '\n';
  for (const auto& a : to_assignments(f.params)) os << a << '\n';
  os << "test " << f.track << ' ' << f.start << '\n';
  os << "transactions " << f.transactions.size() << '\n';
  for (std::size_t i = 0; i < f.transactions.size(); ++i) {
    const Transaction& t = f.transactions[i];
    os << "txn " << i << '\n' << "seed " << t.in.seed << '\n' << "step " << t.in.step << '\n';
    put(os, "x0", t.in.x0.transpose());
    put(os, "u", t.in.u);
    put(os, "xref", t.in.xref);
    put(os, "out_u", t.out.u_next);
    put(os, "out_u0", t.out.u0.transpose());
    os << "out_jmin " << fmt(t.out.j_min) << '\n';
    os << "out_wsum " << fmt(t.out.weight_sum) << '\n';
    os << "out_health " << fmt(t.out.health) << '\n';
    os << "end\n";
  }
  return os.str();
}

std::vector<std::string> list_transaction_files(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".txt") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir + ": no transaction files (*.txt)");
  return files;
}

void require_params(const TransactionFile& file, const Params& expected, const std::string& path) {
  const auto a = to_assignments(file.params);
  const auto b = to_assignments(expected);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i])
      throw std::runtime_error(path + ": parameter mismatch: file has " + a[i] + ", expected " + b[i]);
}

}  // namespace mppi::vectors
