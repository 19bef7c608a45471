#include "golden/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

#include "common/text.hpp"
#include "common/text_input.hpp"

namespace mppi {
namespace {

double parse_double(const std::string& key, const std::string& text) {
  const std::string t{trim(text)};
  double v = 0.0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v))
    throw std::invalid_argument("parameter '" + key + "': not a finite number: " + quoted_excerpt(t));
  return v;
}

long long parse_int(const std::string& key, const std::string& text) {
  const std::string t{trim(text)};
  long long v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size())
    throw std::invalid_argument("parameter '" + key + "': not an integer: " + quoted_excerpt(t));
  return v;
}

// parse_int narrowed to the field's type: a value that does not fit is an error, never a
// silent wrap (K=4294967360 must not become K=64).
template <class Int>
Int parse_int_as(const std::string& key, const std::string& text) {
  const long long v = parse_int(key, text);
  if (v < std::numeric_limits<Int>::min() || v > std::numeric_limits<Int>::max())
    throw std::invalid_argument("parameter '" + key + "': " + std::to_string(v) + " is out of range [" +
                                std::to_string(std::numeric_limits<Int>::min()) + ", " +
                                std::to_string(std::numeric_limits<Int>::max()) + "]");
  return static_cast<Int>(v);
}

template <std::size_t M>
std::array<double, M> parse_vec(const std::string& key, const std::string& text) {
  // Split by hand: std::getline drops a trailing empty item, which would accept "1,2,3,4,".
  std::vector<std::string> items;
  std::size_t from = 0;
  for (std::size_t comma; (comma = text.find(',', from)) != std::string::npos; from = comma + 1)
    items.push_back(text.substr(from, comma - from));
  items.push_back(text.substr(from));
  if (items.size() != M)
    throw std::invalid_argument("parameter '" + key + "': expected " + std::to_string(M) +
                                " comma-separated numbers, got " + quoted_excerpt(text));
  std::array<double, M> out{};
  for (std::size_t i = 0; i < M; ++i) out[i] = parse_double(key, items[i]);
  return out;
}

std::string fmt(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, res.ptr);
}

template <std::size_t M>
std::string fmt(const std::array<double, M>& a) {
  std::string s;
  for (std::size_t i = 0; i < M; ++i) {
    if (i) s += ',';
    s += fmt(a[i]);
  }
  return s;
}

// One row per field: the single mechanism behind overrides, files and dumps.
struct Field {
  const char* name;
  std::function<void(Params&, const std::string&)> set;
  std::function<std::string(const Params&)> get;
};

#define MPPI_INT_FIELD(f)                                                                  \
  Field{#f, [](Params& p, const std::string& v) { p.f = parse_int_as<decltype(p.f)>(#f, v); }, \
        [](const Params& p) { return std::to_string(p.f); }}
#define MPPI_DBL_FIELD(f)                                                              \
  Field{#f, [](Params& p, const std::string& v) { p.f = parse_double(#f, v); }, \
        [](const Params& p) { return fmt(p.f); }}
#define MPPI_VEC_FIELD(f)                                                                      \
  Field{#f, [](Params& p, const std::string& v) { p.f = parse_vec<std::tuple_size_v<decltype(p.f)>>(#f, v); }, \
        [](const Params& p) { return fmt(p.f); }}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      MPPI_INT_FIELD(K),
      MPPI_INT_FIELD(N),
      MPPI_DBL_FIELD(dt),
      MPPI_DBL_FIELD(wheelbase),
      MPPI_DBL_FIELD(steer_max),
      MPPI_DBL_FIELD(accel_max),
      MPPI_DBL_FIELD(lambda),
      MPPI_DBL_FIELD(alpha),
      MPPI_VEC_FIELD(sigma_var),
      MPPI_DBL_FIELD(exp_clamp),
      MPPI_VEC_FIELD(Q),
      MPPI_VEC_FIELD(Qf),
      MPPI_VEC_FIELD(R),
      Field{"control_cost",
            [](Params& p, const std::string& v) {
              const std::string t{trim(v)};
              if (t == "gamma") p.control_cost = ControlCost::kReferenceGamma;
              else if (t == "R") p.control_cost = ControlCost::kPaperR;
              else throw std::invalid_argument("parameter 'control_cost': expected gamma or R, got " + quoted_excerpt(t));
            },
            [](const Params& p) { return to_string(p.control_cost); }},
      Field{"smoothing",
            [](Params& p, const std::string& v) {
              const std::string t{trim(v)};
              if (t == "none") p.smoothing = Smoothing::kNone;
              else if (t == "ma") p.smoothing = Smoothing::kMovingAverage;
              else if (t == "sg") p.smoothing = Smoothing::kSavitzkyGolay;
              else throw std::invalid_argument("parameter 'smoothing': expected none, ma or sg, got " + quoted_excerpt(t));
            },
            [](const Params& p) { return to_string(p.smoothing); }},
      MPPI_INT_FIELD(smoothing_window),
      MPPI_INT_FIELD(iterations),
      MPPI_INT_FIELD(ref_window),
      MPPI_DBL_FIELD(v_ref),
      Field{"seed",
            [](Params& p, const std::string& v) {
              const long long s = parse_int("seed", v);
              if (s < 0 || s > 0xFFFFFFFFll)
                throw std::invalid_argument("parameter 'seed': must fit in 32 bits unsigned");
              p.seed = static_cast<uint32_t>(s);
            },
            [](const Params& p) { return std::to_string(p.seed); }},
  };
  return table;
}

constexpr long long kMaxSamples = 1LL << 24;

void require(bool ok, const char* field, const std::string& why) {
  if (!ok) throw std::invalid_argument(std::string("parameter '") + field + "': " + why);
}

}  // namespace

double Params::sigma(int i) const { return std::sqrt(sigma_var[static_cast<std::size_t>(i)]); }

void Params::validate() const {
  require(K >= 1 && K <= (1 << 20), "K", "must be in [1, 2^20], got " + std::to_string(K));
  require(N >= 1 && N <= 1024, "N", "must be in [1, 1024], got " + std::to_string(N));
  // Each control step holds K x N noise samples; beyond this the run exhausts memory or never ends.
  require(static_cast<long long>(K) * N <= kMaxSamples, "K",
          "K * N = " + std::to_string(static_cast<long long>(K) * N) + " exceeds " + std::to_string(kMaxSamples) +
              " samples per step");
  // The text parsers only admit finite numbers; this catches values set in code.
  const double scalars[] = {dt, wheelbase, steer_max, accel_max, lambda, alpha, exp_clamp, v_ref};
  const char* scalar_names[] = {"dt", "wheelbase", "steer_max", "accel_max", "lambda", "alpha", "exp_clamp", "v_ref"};
  for (std::size_t i = 0; i < std::size(scalars); ++i) require(std::isfinite(scalars[i]), scalar_names[i], "must be finite");
  for (double v : sigma_var) require(std::isfinite(v), "sigma_var", "must be finite");
  for (double v : Q) require(std::isfinite(v), "Q", "must be finite");
  for (double v : Qf) require(std::isfinite(v), "Qf", "must be finite");
  for (double v : R) require(std::isfinite(v), "R", "must be finite");
  require(dt > 0 && dt <= 1, "dt", "must be in (0, 1] s, got " + fmt(dt));
  require(wheelbase > 0, "wheelbase", "must be positive");
  require(steer_max > 0 && steer_max < 1.5, "steer_max", "must be in (0, 1.5) rad");
  require(accel_max > 0, "accel_max", "must be positive");
  require(lambda > 0, "lambda", "must be positive, got " + fmt(lambda));
  require(alpha >= 0 && alpha <= 1, "alpha", "must be in [0, 1]");
  require(sigma_var[0] >= 0 && sigma_var[1] >= 0, "sigma_var", "variances must be non-negative");
  require(exp_clamp > 0, "exp_clamp", "must be positive");
  for (double q : Q) require(q >= 0, "Q", "weights must be non-negative");
  for (double q : Qf) require(q >= 0, "Qf", "weights must be non-negative");
  for (double r : R) require(r >= 0, "R", "weights must be non-negative");
  require(control_cost != ControlCost::kReferenceGamma || (sigma_var[0] > 0 && sigma_var[1] > 0),
          "sigma_var", "the gamma control cost divides by Sigma: variances must be positive");
  require(smoothing_window >= 1, "smoothing_window", "must be at least 1");
  require(iterations >= 1 && iterations <= 64, "iterations", "must be in [1, 64]");
  require(ref_window >= 1, "ref_window", "must be at least 1");
  require(v_ref > 0, "v_ref", "must be positive");
}

Params profile(const std::string& name) {
  Params p;  // the defaults are profile "paper"
  if (name == "paper") return p;
  if (name == "large") {
    p.K = 2048;
    p.N = 32;
    return p;
  }
  if (name == "ci") {
    p.K = 64;
    p.N = 8;
    return p;
  }
  throw std::invalid_argument("unknown profile " + quoted_excerpt(name) + " (known: paper, large, ci)");
}

std::vector<std::string> profile_names() { return {"paper", "large", "ci"}; }

void apply_override(Params& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument("parameter override " + quoted_excerpt(assignment) + ": expected key=value");
  const std::string key{trim(assignment.substr(0, eq))};
  const std::string value = assignment.substr(eq + 1);
  for (const Field& f : fields()) {
    if (key == f.name) {
      f.set(p, value);
      return;
    }
  }
  throw std::invalid_argument("unknown parameter " + quoted_excerpt(key));
}

void apply_override_file(Params& p, const std::string& path) {
  constexpr std::size_t kMaxBytes = 1 << 20;  // a parameter file is a few dozen lines
  const TextRead file = read_text_file(path, kMaxBytes);
  if (!file.error.empty()) throw std::invalid_argument(path + ": " + file.error + " (parameter file)");
  const std::string& text = file.text;
  int lineno = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno) + ": ";
    for (const unsigned char c : line)
      if (c != '\t' && c != '\r' && (c < 0x20 || c > 0x7E)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(c));
        throw std::invalid_argument(where + "non-text byte " + hex + " (not a parameter file?)");
      }
    const std::string t{trim(line)};
    if (t.empty() || t[0] == '#') continue;
    try {
      apply_override(p, t);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
  }
}

std::vector<std::string> to_assignments(const Params& p) {
  std::vector<std::string> out;
  for (const Field& f : fields()) out.push_back(std::string(f.name) + "=" + f.get(p));
  return out;
}

std::string to_string(ControlCost c) { return c == ControlCost::kPaperR ? "R" : "gamma"; }

std::string to_string(Smoothing s) {
  switch (s) {
    case Smoothing::kNone: return "none";
    case Smoothing::kMovingAverage: return "ma";
    case Smoothing::kSavitzkyGolay: return "sg";
  }
  return "ma";
}

}  // namespace mppi
