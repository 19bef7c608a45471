// Track geometry queries and the track CSV format (see vectors/tracks/README.md).
#include "golden/track.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "common/atomic_file.hpp"
#include "common/text.hpp"
#include "common/text_input.hpp"

namespace mppi {
namespace {

constexpr std::string_view kVersionLine = "# mppi-track 1";
constexpr std::string_view kHeaderLine = "x,y,yaw,v_ref";
constexpr const char* kColumnNames[4] = {"x", "y", "yaw", "v_ref"};
constexpr double kMaxAbsValue = 1e6;  // a 1000 km track means wrong units or a corrupt file
constexpr int kMinWaypoints = 16;     // below this a "track" is a polygon, not a centreline
constexpr double kSpacingLow = 0.5;   // allowed segment length, as a fraction of the median
constexpr double kSpacingHigh = 2.0;
constexpr std::size_t kMaxFileBytes = 256u << 20;  // 256 MiB: millions of rows, still bounded memory

void require_nonempty(const Track& track, const char* what) {
  if (track.wp.empty()) throw std::invalid_argument(std::string(what) + ": track has no waypoints");
}

// Printable ASCII plus tab: the format is plain text, so anything else means a wrong or corrupt file.
bool is_text_byte(unsigned char c) { return c == '\t' || (c >= 0x20 && c < 0x7f); }

std::string fmt(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that round-trips
  return std::string(buf, res.ptr);
}

// Per-value rules shared by the loader and the writer, so whatever save_track writes loads back.
// Returns an empty string when the value is acceptable, else the reason.
std::string check_value(int column, double v) {
  if (!std::isfinite(v)) return std::string("non-finite value in column ") + kColumnNames[column];
  if (std::fabs(v) > kMaxAbsValue)
    return std::string("value ") + fmt(v) + " in column " + kColumnNames[column] + " exceeds 1e6 in magnitude";
  if (column == 2 && !(v >= 0.0 && v < kTwoPi)) return "yaw " + fmt(v) + " outside [0, 2pi)";
  if (column == 3 && !(v > 0.0)) return "v_ref " + fmt(v) + " must be > 0";
  return {};
}

[[noreturn]] void fail(const std::string& path, long line, const std::string& reason) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + reason);
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;  // degenerate segment: distance to its point
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

int Track::wrap(long long i) const {
  const long long n = static_cast<long long>(wp.size());
  if (n == 0) throw std::out_of_range("Track::wrap: track has no waypoints");
  const long long r = i % n;
  return static_cast<int>(r < 0 ? r + n : r);
}

double Track::length() const {
  double sum = 0.0;
  const std::size_t n = wp.size();
  for (std::size_t i = 0; i < n; ++i) sum += (wp[(i + 1) % n].head<2>() - wp[i].head<2>()).norm();
  return sum;
}

StartPoint start_point(const Track& track, int j, int count) {
  require_nonempty(track, "start_point");
  if (count < 2) throw std::invalid_argument("start_point: count must be >= 2, got " + std::to_string(count));
  if (j < 0 || j >= count)
    throw std::invalid_argument("start_point: j = " + std::to_string(j) + " outside [0, " + std::to_string(count) +
                                ")");
  StartPoint sp;
  // 64-bit product: j * size overflows int for large tracks.
  sp.index = static_cast<int>(static_cast<long long>(j) * track.size() / count);
  sp.offset = -1.0 + 2.0 * j / (count - 1);
  const Eigen::Vector4d& w = track.wp[static_cast<std::size_t>(sp.index)];
  const double yaw = w[2];
  sp.state << w[0] - std::sin(yaw) * sp.offset, w[1] + std::cos(yaw) * sp.offset, yaw, 0.0;
  return sp;
}

int nearest_waypoint(const Track& track, double x, double y, int from, int window) {
  require_nonempty(track, "nearest_waypoint");
  if (window < 1) throw std::invalid_argument("nearest_waypoint: window must be >= 1");
  const int n = track.size();
  const int count = std::min(window, n);  // a window longer than the track would revisit points
  int best = track.wrap(from);
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const int i = track.wrap(static_cast<long long>(from) + k);
    const double dx = track.wp[static_cast<std::size_t>(i)][0] - x;
    const double dy = track.wp[static_cast<std::size_t>(i)][1] - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {  // strict: ties keep the earliest index in travel order
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

double cross_track_error(const Track& track, double x, double y, int near, int half_window) {
  require_nonempty(track, "cross_track_error");
  if (half_window < 0) throw std::invalid_argument("cross_track_error: half_window must be >= 0");
  const int n = track.size();
  const Eigen::Vector2d p(x, y);
  if (n == 1) return (p - track.wp[0].head<2>()).norm();
  // Segment k joins waypoints k and k+1; segments [near - hw, near + hw) span waypoints
  // near - hw .. near + hw. A window covering the whole loop just scans every segment once.
  const long long first = 2LL * half_window >= n ? 0 : static_cast<long long>(near) - half_window;
  const long long count = 2LL * half_window >= n ? n : 2LL * half_window;
  if (count == 0) return (p - track.wp[static_cast<std::size_t>(track.wrap(near))].head<2>()).norm();
  double best = std::numeric_limits<double>::infinity();
  for (long long k = 0; k < count; ++k) {
    const int a = track.wrap(first + k);
    const int b = track.wrap(first + k + 1);
    best = std::min(best, point_segment_distance(p, track.wp[static_cast<std::size_t>(a)].head<2>(),
                                                 track.wp[static_cast<std::size_t>(b)].head<2>()));
  }
  return best;
}

Track load_track(const std::string& path) {
  const TextRead file = read_text_file(path, kMaxFileBytes);
  if (!file.error.empty()) fail(path, 0, file.error);
  return parse_track(file.text, path);
}

Track parse_track(std::string_view text, const std::string& path) {
  Track track;
  track.name = std::filesystem::path(path).stem().string();
  std::vector<long> row_line;  // source line of each waypoint, for spacing errors

  enum class Expect { kVersion, kHeader, kRows } expect = Expect::kVersion;
  long line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // tolerate CRLF files
    for (const char c : line)
      if (!is_text_byte(static_cast<unsigned char>(c))) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        fail(path, line_no, std::string("non-text byte ") + hex + " (not a track CSV file?)");
      }

    if (expect == Expect::kVersion) {
      if (trim(line) != kVersionLine) fail(path, line_no, "missing version line '" + std::string(kVersionLine) + "'");
      expect = Expect::kHeader;
      continue;
    }
    const std::string_view t = trim(line);
    if (t.empty()) continue;  // blank lines carry nothing
    if (expect == Expect::kHeader) {
      if (t.front() == '#') continue;
      if (t != kHeaderLine) fail(path, line_no, "missing header '" + std::string(kHeaderLine) + "'");
      expect = Expect::kRows;
      continue;
    }

    const long cols = 1 + std::count(t.begin(), t.end(), ',');
    if (cols != 4) fail(path, line_no, "expected 4 columns, got " + std::to_string(cols));
    Eigen::Vector4d w;
    std::size_t fpos = 0;
    for (int col = 0; col < 4; ++col) {
      const std::size_t comma = std::min(t.find(',', fpos), t.size());
      const std::string_view f = trim(t.substr(fpos, comma - fpos));
      fpos = comma + 1;
      double v = 0.0;
      const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (res.ec == std::errc::result_out_of_range)
        fail(path, line_no, "value " + quoted_excerpt(f) + " in column " + kColumnNames[col] + " out of range");
      if (f.empty() || res.ec != std::errc() || res.ptr != f.data() + f.size())
        fail(path, line_no, "non-numeric field " + quoted_excerpt(f) + " in column " + kColumnNames[col]);
      const std::string why = check_value(col, v);
      if (!why.empty()) fail(path, line_no, why);
      w[col] = v;
    }
    track.wp.push_back(w);
    row_line.push_back(line_no);
  }
  const long last = std::max(line_no, 1L);
  if (expect == Expect::kVersion) fail(path, 1, "missing version line '" + std::string(kVersionLine) + "'");
  if (expect == Expect::kHeader) fail(path, last, "missing header '" + std::string(kHeaderLine) + "'");
  const int n = track.size();
  if (n < kMinWaypoints)
    fail(path, last, "only " + std::to_string(n) + " waypoints, need at least " + std::to_string(kMinWaypoints));

  // Uniform spacing is what the reference-point logic assumes; a jump means a missing or
  // duplicated row. Segment i runs from waypoint i to i+1 (the last one closes the loop).
  std::vector<double> seg(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    seg[static_cast<std::size_t>(i)] =
        (track.wp[static_cast<std::size_t>((i + 1) % n)].head<2>() - track.wp[static_cast<std::size_t>(i)].head<2>())
            .norm();
  std::vector<double> sorted = seg;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double median = sorted[static_cast<std::size_t>(n / 2)];
  if (!(median > 0.0)) fail(path, row_line.back(), "degenerate track: median waypoint spacing is 0");
  for (int i = 0; i < n; ++i) {
    const double s = seg[static_cast<std::size_t>(i)];
    if (s >= kSpacingLow * median && s <= kSpacingHigh * median) continue;
    const bool closing = i == n - 1;
    const long at = closing ? row_line.back() : row_line[static_cast<std::size_t>(i + 1)];
    fail(path, at,
         std::string(closing ? "closing segment (last to first waypoint)" : "distance from the previous waypoint") +
             " " + fmt(s) + " m is outside 0.5x..2x the median spacing " + fmt(median) + " m");
  }
  track.spacing = track.length() / n;
  return track;
}

void save_track(const Track& track, const std::string& path, const std::vector<std::string>& comments) {
  write_file_atomic(path, format_track(track, comments));
}

std::string format_track(const Track& track, const std::vector<std::string>& comments) {
  require_nonempty(track, "save_track");
  std::string out;
  out.reserve(64 * track.wp.size() + 256);
  out += kVersionLine;
  out += '\n';
  for (const auto& c : comments) {
    for (const char ch : c)
      if (!is_text_byte(static_cast<unsigned char>(ch)))
        throw std::invalid_argument("save_track: comment contains a newline or non-text byte: '" + c + "'");
    out += c.empty() ? "#" : "# " + c;
    out += '\n';
  }
  out += kHeaderLine;
  out += '\n';
  for (std::size_t i = 0; i < track.wp.size(); ++i) {
    for (int col = 0; col < 4; ++col) {
      const double v = track.wp[i][col];
      const std::string why = check_value(col, v);
      if (!why.empty()) throw std::invalid_argument("save_track: waypoint " + std::to_string(i) + ": " + why);
      if (col) out += ',';
      out += fmt(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace mppi
