// Tracks: geometry queries, the random generator, the CSV format and its error reporting,
// the committed tracks in vectors/tracks/, and the SVG writers that plot them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "golden/svg_plot.hpp"
#include "golden/track.hpp"
#include "tests/common/scratch_dir.hpp"

namespace mppi {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& file) { return testing_support::scratch_file(file); }
std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

void write_raw(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  ASSERT_TRUE(out) << path;
  out << content;
}

std::string read_raw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

double wrap_pi(double a) { return std::remainder(a, kTwoPi); }

// Counter-clockwise circle of radius r about the origin: heading = polar angle + pi/2.
Track circle_track(int n, double r) {
  Track t;
  t.name = "circle";
  for (int i = 0; i < n; ++i) {
    const double th = kTwoPi * i / n;
    t.wp.emplace_back(r * std::cos(th), r * std::sin(th), std::fmod(th + kPi / 2, kTwoPi), 5.0);
  }
  t.spacing = t.length() / n;
  return t;
}

// Smallest distance between waypoints more than `arc` metres apart along the track: if this
// exceeds 4 m the +/-2 m corridors of distant parts of the track cannot overlap.
double clearance(const Track& t, double arc) {
  const int n = t.size(), k = static_cast<int>(arc / t.spacing);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    for (int j = i + k; j < n && n - (j - i) >= k; ++j)
      best = std::min(best, (t.wp[i].head<2>() - t.wp[j].head<2>()).norm());
  return best;
}

// The invariants every generated or committed track must satisfy.
void expect_valid_track(const Track& t, double min_radius, double spacing) {
  ASSERT_GE(t.size(), 16);
  const TrackStats st = track_stats(t);
  EXPECT_GE(st.min_radius, min_radius * (1.0 - 1e-3)) << t.name;  // discretisation tolerance
  EXPECT_GE(st.min_radius, 8.0) << t.name;
  EXPECT_NEAR(st.max_curvature, 1.0 / st.min_radius, 1e-12);
  EXPECT_FALSE(st.self_intersects) << t.name;
  EXPECT_NEAR(st.length, t.length(), 1e-9);
  EXPECT_NEAR(t.spacing, st.length / t.size(), 1e-12);
  double area2 = 0.0;  // shoelace: positive for counter-clockwise travel
  for (int i = 0; i < t.size(); ++i) {
    const auto& a = t.wp[i];
    const auto& b = t.wp[t.wrap(i + 1)];
    const double seg = (b.head<2>() - a.head<2>()).norm();
    ASSERT_GE(seg, 0.99 * spacing) << t.name << " segment " << i;
    ASSERT_LE(seg, 1.01 * spacing) << t.name << " segment " << i;
    ASSERT_GE(a[2], 0.0);
    ASSERT_LT(a[2], kTwoPi);
    ASSERT_GT(a[3], 0.0);
    // Stored yaw agrees with the direction of travel along the polyline.
    const double mid_yaw = a[2] + 0.5 * wrap_pi(b[2] - a[2]);
    ASSERT_LT(std::fabs(wrap_pi(std::atan2(b[1] - a[1], b[0] - a[0]) - mid_yaw)), 1e-3) << t.name << " " << i;
    area2 += a[0] * b[1] - b[0] * a[1];
  }
  EXPECT_GT(area2, 0.0) << t.name << " is not counter-clockwise";
  EXPECT_GT(clearance(t, 30.0), 4.0) << t.name;
}

// ---------------------------------------------------------------- geometry

TEST(TrackGeometry, WrapAndLength) {
  const Track t = circle_track(64, 10.0);
  EXPECT_EQ(t.wrap(0), 0);
  EXPECT_EQ(t.wrap(63), 63);
  EXPECT_EQ(t.wrap(64), 0);
  EXPECT_EQ(t.wrap(-1), 63);
  EXPECT_EQ(t.wrap(-64 * 5 - 3), 61);
  EXPECT_EQ(t.wrap(64LL * 1'000'000'000LL + 7), 7);
  EXPECT_NEAR(t.length(), 64 * 2 * 10.0 * std::sin(kPi / 64), 1e-12);
  EXPECT_THROW(Track{}.wrap(3), std::out_of_range);
  EXPECT_EQ(Track{}.length(), 0.0);
}

TEST(TrackGeometry, StartPointsOnCircle) {
  const double r = 10.0;
  const Track t = circle_track(64, r);
  for (int j = 0; j < 11; ++j) {
    const StartPoint sp = start_point(t, j);
    EXPECT_EQ(sp.index, j * 64 / 11);
    EXPECT_NEAR(sp.offset, -1.0 + 0.2 * j, 1e-15);
    // Left of counter-clockwise travel on a circle is towards the centre.
    EXPECT_NEAR(sp.state.head<2>().norm(), r - sp.offset, 1e-12);
    EXPECT_EQ(sp.state[2], t.wp[sp.index][2]);
    EXPECT_EQ(sp.state[3], 0.0);
  }
  EXPECT_EQ(start_point(t, 0).offset, -1.0);
  EXPECT_EQ(start_point(t, 10).offset, 1.0);
  EXPECT_EQ(start_point(t, 5).offset, 0.0);
  EXPECT_EQ(start_point(t, 2, 3).index, 42);
  EXPECT_THROW(start_point(t, 11), std::invalid_argument);
  EXPECT_THROW(start_point(t, -1), std::invalid_argument);
  EXPECT_THROW(start_point(t, 0, 1), std::invalid_argument);
  EXPECT_THROW(start_point(Track{}, 0), std::invalid_argument);
}

TEST(TrackGeometry, StartPointsOnGeneratedTrack) {
  const Track t = generate_track({}, "gen");
  for (int j = 0; j < 11; ++j) {
    const StartPoint sp = start_point(t, j, 11);
    EXPECT_EQ(sp.index, static_cast<int>(static_cast<long long>(j) * t.size() / 11));
    const Eigen::Vector4d& w = t.wp[sp.index];
    const Eigen::Vector2d heading(std::cos(w[2]), std::sin(w[2]));
    const Eigen::Vector2d d = sp.state.head<2>() - w.head<2>();
    EXPECT_NEAR(heading.x() * d.y() - heading.y() * d.x(), sp.offset, 1e-12);  // signed left offset
    EXPECT_NEAR(heading.dot(d), 0.0, 1e-12);                                   // abeam the waypoint
    EXPECT_NEAR(cross_track_error(t, sp.state[0], sp.state[1], sp.index), std::fabs(sp.offset), 1e-3);
  }
}

TEST(TrackGeometry, NearestWaypointOnCircle) {
  const int n = 64;
  const double r = 10.0;
  const Track t = circle_track(n, r);
  auto at = [&](double idx, double radius) {
    const double th = kTwoPi * idx / n;
    return Eigen::Vector2d(radius * std::cos(th), radius * std::sin(th));
  };
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = at(k + 0.3, r * 1.2);
    EXPECT_EQ(nearest_waypoint(t, p.x(), p.y(), 0, n), k);
    EXPECT_EQ(nearest_waypoint(t, p.x(), p.y(), k - 3, 8), k);  // negative `from` wraps
  }
  // Window wraps past the end: [60, 70) covers 60..63, 0..5.
  Eigen::Vector2d p = at(2, r);
  EXPECT_EQ(nearest_waypoint(t, p.x(), p.y(), 60, 10), 2);
  // The true nearest (20) is outside the window [0, 10): the closest inside it wins.
  p = at(20, r);
  EXPECT_EQ(nearest_waypoint(t, p.x(), p.y(), 0, 10), 9);
  // A window longer than the track is the whole track.
  EXPECT_EQ(nearest_waypoint(t, p.x(), p.y(), 5, 10 * n), 20);
  EXPECT_THROW(nearest_waypoint(t, 0, 0, 0, 0), std::invalid_argument);
}

TEST(TrackGeometry, CrossTrackErrorOnCircle) {
  const int n = 64;
  const double r = 10.0, d = 0.7;
  const Track t = circle_track(n, r);
  const double apothem = r * std::cos(kPi / n);  // centre to the middle of a chord
  auto at = [&](double idx, double radius) {
    const double th = kTwoPi * idx / n;
    return Eigen::Vector2d(radius * std::cos(th), radius * std::sin(th));
  };
  for (int k : {0, 17, 63}) {  // k = 63 exercises the closing segment 63 -> 0
    Eigen::Vector2d p = at(k, r);
    EXPECT_NEAR(cross_track_error(t, p.x(), p.y(), k), 0.0, 1e-12);
    p = at(k + 0.5, r + d);  // outside, abeam the chord's midpoint
    EXPECT_NEAR(cross_track_error(t, p.x(), p.y(), k), r + d - apothem, 1e-12);
    p = at(k + 0.5, r - d);  // inside
    EXPECT_NEAR(cross_track_error(t, p.x(), p.y(), k), apothem - (r - d), 1e-12);
    p = at(k, r + d);  // radially outside a vertex: the vertex is nearest
    EXPECT_NEAR(cross_track_error(t, p.x(), p.y(), k), d, 1e-12);
  }
  // Only segments near `near` are searched: a point beside waypoint 32 seen from near = 0.
  const Eigen::Vector2d far = at(32, r);
  EXPECT_GT(cross_track_error(t, far.x(), far.y(), 0, 4), 10.0);
  EXPECT_NEAR(cross_track_error(t, far.x(), far.y(), 0, n), 0.0, 1e-12);   // window covers all
  EXPECT_NEAR(cross_track_error(t, far.x(), far.y(), 28, 4), 0.0, 1e-12);  // segment 31->32 in window
  EXPECT_GT(cross_track_error(t, far.x(), far.y(), 27, 4), 0.1);           // segments 23..30 only
}

TEST(TrackGeometry, StatsOnCircleAndFigureEight) {
  const int n = 200;
  const double r = 12.0;
  TrackStats st = track_stats(circle_track(n, r));
  // Discrete radius: chord length over heading change per step.
  EXPECT_NEAR(st.min_radius, 2 * r * std::sin(kPi / n) / (kTwoPi / n), 1e-9);
  EXPECT_FALSE(st.self_intersects);
  EXPECT_NEAR(st.length, n * 2 * r * std::sin(kPi / n), 1e-9);

  Track eight;  // lemniscate of Gerono: crosses itself at the origin
  for (int i = 0; i < n; ++i) {
    const double s = kTwoPi * (i + 0.25) / n;
    const double dx = -std::sin(s), dy = std::cos(2 * s);
    double yaw = std::atan2(dy, dx);
    if (yaw < 0) yaw += kTwoPi;
    eight.wp.emplace_back(20 * std::cos(s), 20 * std::sin(s) * std::cos(s), yaw, 5.0);
  }
  EXPECT_TRUE(track_stats(eight).self_intersects);
  EXPECT_THROW(track_stats(Track{}), std::invalid_argument);
}

// ---------------------------------------------------------------- generator

TEST(TrackGen, SatisfiesConstraints) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    TrackGenOptions opt;
    opt.seed = seed;
    const Track t = generate_track(opt, "s" + std::to_string(seed));
    EXPECT_EQ(t.name, "s" + std::to_string(seed));
    expect_valid_track(t, opt.min_radius, opt.spacing);
    EXPECT_EQ(t.size(), std::llround(t.length() / opt.spacing));
    for (const auto& w : t.wp) ASSERT_EQ(w[3], opt.v_ref);
  }
}

TEST(TrackGen, HonoursOptions) {
  TrackGenOptions opt;
  opt.min_radius = 8.0;
  opt.mean_radius = 30.0;
  opt.spacing = 0.5;
  opt.v_ref = 3.5;
  for (uint32_t seed : {7u, 4000000000u}) {
    opt.seed = seed;
    const Track t = generate_track(opt, "opt");
    expect_valid_track(t, opt.min_radius, opt.spacing);
    EXPECT_EQ(t.wp[0][3], 3.5);
    double mean_r = 0.0;
    for (const auto& w : t.wp) mean_r += w.head<2>().norm();
    EXPECT_NEAR(mean_r / t.size(), 30.0, 6.0);
  }
}

TEST(TrackGen, DeterministicPerSeed) {
  TrackGenOptions opt;
  opt.seed = 3;
  const Track a = generate_track(opt, "a"), b = generate_track(opt, "a");
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) ASSERT_EQ(a.wp[i], b.wp[i]) << i;  // bit-exact
  opt.seed = 4;
  const Track c = generate_track(opt, "c");
  EXPECT_TRUE(c.size() != a.size() || c.wp[0] != a.wp[0]);
}

TEST(TrackGen, RejectsBadOptions) {
  auto gen = [](auto mutate) {
    TrackGenOptions o;
    mutate(o);
    return generate_track(o, "bad");
  };
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.mean_radius = 0; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.mean_radius = NAN; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.min_radius = -1; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.min_radius = 50; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.spacing = 0; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.spacing = 1e-9; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.v_ref = 0; }), std::invalid_argument);
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.harmonics = 1; }), std::invalid_argument);
  // Feasible options but no shape can meet them: bounded effort, then an error.
  EXPECT_THROW(gen([](TrackGenOptions& o) { o.min_radius = 39; }), std::runtime_error);
}

// ---------------------------------------------------------------- CSV format

TEST(TrackCsv, SaveLoadRoundTripsBitExactly) {
  TrackGenOptions opt;
  opt.seed = 3;
  const Track t = generate_track(opt, "ignored");
  const std::string path = temp_path("roundtrip.csv");
  save_track(t, path, {"seed=3", "", "free text, with commas"});
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const std::string text = read_raw(path);
  EXPECT_EQ(text.rfind("# mppi-track 1\n# seed=3\n#\n# free text, with commas\nx,y,yaw,v_ref\n", 0), 0u);

  const Track u = load_track(path);
  EXPECT_EQ(u.name, stem(path));  // file stem
  ASSERT_EQ(u.size(), t.size());
  for (int i = 0; i < t.size(); ++i) ASSERT_EQ(u.wp[i], t.wp[i]) << "row " << i;
  EXPECT_EQ(u.spacing, u.length() / u.size());
  EXPECT_NEAR(u.spacing, t.spacing, 1e-15);

  // Saving the loaded track reproduces the file byte for byte.
  const std::string path2 = temp_path("roundtrip2.csv");
  save_track(u, path2, {"seed=3", "", "free text, with commas"});
  EXPECT_EQ(read_raw(path2), text);
  fs::remove(path);
  fs::remove(path2);
}

TEST(TrackCsv, SaveRejectsBadInput) {
  Track t = circle_track(32, 10.0);
  const std::string path = temp_path("save_bad.csv");
  EXPECT_THROW(save_track(t, path, {"two\nlines"}), std::invalid_argument);
  EXPECT_THROW(save_track(Track{}, path), std::invalid_argument);
  t.wp[5][2] = kTwoPi;  // would not load back
  EXPECT_THROW(save_track(t, path), std::invalid_argument);
  t.wp[5][2] = 1.0;
  t.wp[6][0] = NAN;
  EXPECT_THROW(save_track(t, path), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(save_track(circle_track(32, 10.0), temp_path("no_such_dir/x.csv")), std::runtime_error);
}

TEST(TrackCsv, LoadAcceptsCrlfBlankLinesAndSpaces) {
  const Track t = circle_track(20, 5.0);
  std::string text = "# mppi-track 1\r\n# a comment\r\n\r\n  x,y,yaw,v_ref \r\n";
  for (const auto& w : t.wp)
    text += shortest(w[0]) + ", " + shortest(w[1]) + " ,\t" + shortest(w[2]) + "," + shortest(w[3]) + "\r\n";
  text += "\r\n";
  const std::string path = temp_path("crlf.csv");
  write_raw(path, text);
  const Track u = load_track(path);
  ASSERT_EQ(u.size(), 20);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(u.wp[i], t.wp[i]);
  fs::remove(path);
}

// A valid 64-row circle CSV as lines: line 1 version, 2 comment, 3 header, rows from line 4.
std::vector<std::string> valid_lines() {
  std::vector<std::string> lines{"# mppi-track 1", "# seed=0", "x,y,yaw,v_ref"};
  for (const auto& w : circle_track(64, 10.0).wp)
    lines.push_back(shortest(w[0]) + "," + shortest(w[1]) + "," + shortest(w[2]) + "," + shortest(w[3]));
  return lines;
}
constexpr int kRow0 = 4;  // line number of the first data row

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

struct BadCase {
  std::string name;
  std::string content;
  int line;
  std::string reason;  // substring of the message
};

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> c;
  auto with_row = [](int row, const std::string& text) {
    auto l = valid_lines();
    l[kRow0 - 1 + row] = text;
    return join(l);
  };
  c.push_back({"empty", "", 1, "missing version line"});
  c.push_back({"wrong_version", "# mppi-track 2\nx,y,yaw,v_ref\n", 1, "missing version line"});
  {
    auto l = valid_lines();
    l.erase(l.begin());
    c.push_back({"no_version", join(l), 1, "missing version line"});
  }
  {
    auto l = valid_lines();
    l.erase(l.begin() + 2);
    c.push_back({"no_header", join(l), 3, "missing header"});
  }
  c.push_back({"header_misspelt", "# mppi-track 1\nx,y,yaw,vref\n1,2,3,4\n", 2, "missing header"});
  c.push_back({"only_comments", "# mppi-track 1\n# nothing else\n", 2, "missing header"});
  c.push_back({"three_columns", with_row(5, "1,2,3"), kRow0 + 5, "expected 4 columns, got 3"});
  c.push_back({"five_columns", with_row(6, "1,2,3,4,5"), kRow0 + 6, "expected 4 columns, got 5"});
  c.push_back({"non_numeric", with_row(7, "10,abc,1,5"), kRow0 + 7, "non-numeric field 'abc' in column y"});
  c.push_back({"trailing_junk", with_row(7, "10,0,1.5x,5"), kRow0 + 7, "non-numeric field '1.5x' in column yaw"});
  c.push_back({"empty_field", with_row(8, "10,,1,5"), kRow0 + 8, "non-numeric field '' in column y"});
  c.push_back({"nan", with_row(9, "nan,0,1,5"), kRow0 + 9, "non-finite value in column x"});
  c.push_back({"inf", with_row(9, "10,inf,1,5"), kRow0 + 9, "non-finite"});
  c.push_back({"huge", with_row(10, "1e7,0,1,5"), kRow0 + 10, "exceeds 1e6 in magnitude"});
  c.push_back({"overflow", with_row(10, "1e400,0,1,5"), kRow0 + 10, "out of range"});
  c.push_back({"yaw_2pi", with_row(11, "10,0," + shortest(kTwoPi) + ",5"), kRow0 + 11, "outside [0, 2pi)"});
  c.push_back({"yaw_negative", with_row(11, "10,0,-0.01,5"), kRow0 + 11, "outside [0, 2pi)"});
  c.push_back({"v_ref_zero", with_row(12, "10,0,1,0"), kRow0 + 12, "v_ref 0 must be > 0"});
  c.push_back({"v_ref_negative", with_row(12, "10,0,1,-5"), kRow0 + 12, "must be > 0"});
  {
    auto l = valid_lines();
    l.resize(kRow0 - 1 + 15);
    c.push_back({"fifteen_rows", join(l), kRow0 + 14, "only 15 waypoints, need at least 16"});
  }
  {
    auto l = valid_lines();
    l.insert(l.begin() + (kRow0 - 1 + 11), l[kRow0 - 1 + 10]);  // duplicated row 10 -> zero-length step
    c.push_back({"duplicate_row", join(l), kRow0 + 11, "outside 0.5x..2x the median spacing"});
  }
  {
    auto l = valid_lines();
    l.erase(l.begin() + (kRow0 - 1 + 20), l.begin() + (kRow0 - 1 + 22));  // rows 20, 21 missing
    c.push_back({"missing_rows", join(l), kRow0 + 20, "outside 0.5x..2x the median spacing"});
  }
  {
    auto l = valid_lines();
    l.erase(l.end() - 3, l.end());  // the loop no longer closes with a normal step
    c.push_back({"open_loop", join(l), kRow0 + 60, "closing segment"});
  }
  c.push_back({"binary",
               std::string("\x7f"
                           "ELF\x02\x01\x01\0\0\0",
                           10),
               1, "non-text byte 0x7f"});
  c.push_back({"binary_in_row", with_row(3, std::string("10,0,\x01,5")), kRow0 + 3, "non-text byte 0x01"});
  c.push_back({"utf8_bom", "\xef\xbb\xbf# mppi-track 1\n", 1, "non-text byte 0xef"});
  return c;
}

TEST(TrackCsv, LoadErrorsNameFileAndLine) {
  for (const BadCase& bc : bad_cases()) {
    const std::string path = temp_path("bad_" + bc.name + ".csv");
    write_raw(path, bc.content);
    const std::string prefix = path + ":" + std::to_string(bc.line) + ": ";
    try {
      load_track(path);
      ADD_FAILURE() << bc.name << ": no exception";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(prefix, 0), 0u) << bc.name << ": '" << msg << "' does not start with '" << prefix << "'";
      EXPECT_NE(msg.find(bc.reason), std::string::npos) << bc.name << ": '" << msg << "' lacks '" << bc.reason << "'";
    }
    fs::remove(path);
  }
}

TEST(TrackCsv, LoadMissingFile) {
  const std::string path = temp_path("does_not_exist.csv");
  try {
    load_track(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":0: cannot open");
  }
  // A directory is not a track file either.
  try {
    load_track(testing_support::scratch_files_dir().string());
    ADD_FAILURE() << "no exception for a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":0: cannot open"), std::string::npos) << e.what();
  }
}

TEST(TrackCsv, ValidBaseCaseLoads) {  // guards the error cases above: only the mutation is wrong
  const std::string path = temp_path("valid.csv");
  write_raw(path, join(valid_lines()));
  const Track t = load_track(path);
  EXPECT_EQ(t.size(), 64);
  EXPECT_EQ(t.name, stem(path));
  fs::remove(path);
}

// ---------------------------------------------------------------- committed tracks

TEST(CommittedTracks, LoadAndSatisfyConstraints) {
  for (int k = 1; k <= 5; ++k) {
    const std::string path = std::string(MPPI_SOURCE_DIR) + "/vectors/tracks/track" + std::to_string(k) + ".csv";
    SCOPED_TRACE(path);
    const Track t = load_track(path);
    EXPECT_EQ(t.name, "track" + std::to_string(k));
    EXPECT_GE(t.size(), 1000);
    EXPECT_LE(t.size(), 1600);
    expect_valid_track(t, 9.0, 0.25);
    // The file is what `mppi track-gen --seed k` produces (tolerance: libm may differ in the last ulp).
    TrackGenOptions opt;
    opt.seed = static_cast<uint32_t>(k);
    const Track g = generate_track(opt, t.name);
    ASSERT_EQ(g.size(), t.size());
    for (int i = 0; i < t.size(); ++i) ASSERT_LT((g.wp[i] - t.wp[i]).cwiseAbs().maxCoeff(), 1e-9) << "row " << i;
  }
}

// ---------------------------------------------------------------- SVG

TEST(SvgPlot, TrackPlot) {
  const Track t = generate_track({}, "gen");
  PlotSeries driven{"run <1> & more", "#d62728", {}};
  for (int i = 0; i < t.size(); i += 3) driven.pts.push_back(t.wp[i].head<2>() * 1.01);
  driven.pts.insert(driven.pts.begin() + 50, Eigen::Vector2d(NAN, 0.0));  // a gap, not garbage
  PlotSeries diverged{"diverged", "", {Eigen::Vector2d(0, 0), Eigen::Vector2d(1e9, -1e9)}};
  const std::string path = temp_path("track.svg");
  write_track_svg(path, t, {driven, diverged}, "title <x>");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const std::string svg = read_raw(path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("title &lt;x&gt;"), std::string::npos);
  EXPECT_NE(svg.find("run &lt;1&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#1f77b4\""), std::string::npos);  // default colour avoids the explicit red
  EXPECT_LT(svg.size(), 300'000u);
  int circles = 0;
  for (std::size_t p = 0; (p = svg.find("<circle", p)) != std::string::npos; ++p) ++circles;
  EXPECT_EQ(circles, 11 + 1);  // start points + legend marker
  EXPECT_THROW(write_track_svg(temp_path("no_such_dir/t.svg"), t, {}, "x"), std::runtime_error);
  fs::remove(path);
}

TEST(SvgPlot, LinePlotsLinearAndLog) {
  PlotSeries big{"big", "#1f77b4", {}};
  for (int i = 0; i < 100000; ++i) big.pts.emplace_back(i * 1e-3, std::sin(i * 1e-3));
  PlotSeries pts{"few", "", {{0.0, 0.5}, {50.0, -0.25}, {100.0, 0.75}}};
  const std::string path = temp_path("line.svg");
  write_line_plot_svg(path, "t", "x [s]", "y [m]", {big, pts});
  std::string svg = read_raw(path);
  EXPECT_NE(svg.find("x [s]"), std::string::npos);
  EXPECT_LT(svg.size(), 200'000u);  // decimated
  const std::size_t a = svg.find("<polyline points=\""), b = svg.find('"', a + 18);
  ASSERT_NE(a, std::string::npos);
  const std::string first = svg.substr(a + 18, b - (a + 18));
  EXPECT_LE(std::count(first.begin(), first.end(), ' ') + 1, 4000);
  EXPECT_GE(std::count(first.begin(), first.end(), ' ') + 1, 3000);

  PlotSeries err{"error", "#2ca02c", {{8, 1e-1}, {12, 3e-3}, {16, 2e-5}, {20, 0.0}}};  // 0 is unplottable on log
  write_line_plot_svg(path, "error vs width", "bits", "max |err|", {err}, true);
  svg = read_raw(path);
  EXPECT_NE(svg.find(">0.1<"), std::string::npos);
  EXPECT_NE(svg.find(">1e-5<"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);

  // Extreme ranges must neither hang (tick loops) nor print non-numbers.
  write_line_plot_svg(path, "extreme", "x", "y", {{"e", "", {{-1e308, 0.0}, {1e308, 1e-300}}}});
  svg = read_raw(path);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  write_line_plot_svg(path, "flat", "x", "y", {{"c", "", {{1.0, 2.0}, {1.0, 2.0}}}});
  EXPECT_NE(read_raw(path).find("</svg>"), std::string::npos);

  write_line_plot_svg(path, "empty", "x", "y", {});  // still a valid (empty) plot
  EXPECT_NE(read_raw(path).find("</svg>"), std::string::npos);
  EXPECT_THROW(write_line_plot_svg(temp_path("no_such_dir/l.svg"), "t", "x", "y", {pts}), std::runtime_error);
  fs::remove(path);
}

}  // namespace
}  // namespace mppi
