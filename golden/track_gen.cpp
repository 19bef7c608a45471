// Random closed tracks from a star-shaped polar curve, and curvature / self-intersection stats.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "golden/dynamics.hpp"
#include "golden/track.hpp"

namespace mppi {
namespace {

constexpr int kCheckPoints = 20000;             // theta grid for the analytic curvature / radius checks
constexpr int kMaxDraws = 20000;                // give up (bad options) rather than spin forever
constexpr double kMinRadiusRatio = 1.3;         // max r / min r: below this the track is nearly a circle
constexpr double kAmplitude = 0.35;             // harmonic j has relative amplitude U(-1, 1) * kAmplitude / j
constexpr int kDenseFactor = 64;                // dense polyline points per output waypoint (resampling)
constexpr long long kMaxWaypoints = 1'000'000;  // 250 km at 0.25 m: far beyond any real use

// Uniform [0, 1) with 53 random bits built from two raw mt19937 words (the reference
// genrand_res53). mt19937's output sequence is fixed by the standard, unlike the
// distributions, so tracks are identical across standard libraries.
double uniform01(std::mt19937& g) {
  const uint32_t a = static_cast<uint32_t>(g()) >> 5;  // 27 bits
  const uint32_t b = static_cast<uint32_t>(g()) >> 6;  // 26 bits
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

// r(theta) = R0 * (1 + sum_j a_j cos(j theta + phi_j)) and its first two derivatives.
struct Polar {
  double r0 = 1.0;
  std::vector<double> a, phi;  // index j - 2

  void eval(double th, double& r, double& dr, double& ddr) const {
    double s0 = 1.0, s1 = 0.0, s2 = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double j = static_cast<double>(k + 2);
      const double c = std::cos(j * th + phi[k]);
      const double s = std::sin(j * th + phi[k]);
      s0 += a[k] * c;
      s1 -= j * a[k] * s;
      s2 -= j * j * a[k] * c;
    }
    r = r0 * s0;
    dr = r0 * s1;
    ddr = r0 * s2;
  }
  Eigen::Vector2d point(double th) const {
    double r, dr, ddr;
    eval(th, r, dr, ddr);
    return {r * std::cos(th), r * std::sin(th)};
  }
  // d/dtheta of the point: the counter-clockwise tangent (theta increases along travel).
  Eigen::Vector2d tangent(double th) const {
    double r, dr, ddr;
    eval(th, r, dr, ddr);
    return {dr * std::cos(th) - r * std::sin(th), dr * std::sin(th) + r * std::cos(th)};
  }
};

// Radius, curvature and shape checks on a fine grid; true when the draw is usable.
bool admissible(const Polar& c, double min_radius) {
  double rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
  for (int i = 0; i < kCheckPoints; ++i) {
    const double th = kTwoPi * i / kCheckPoints;
    double r, dr, ddr;
    c.eval(th, r, dr, ddr);
    if (!(r > 0.0)) return false;
    const double q = r * r + dr * dr;
    const double kappa = (r * r + 2.0 * dr * dr - r * ddr) / (q * std::sqrt(q));
    if (std::fabs(kappa) * min_radius > 1.0) return false;  // radius of curvature < min_radius
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  return rmax >= kMinRadiusRatio * rmin;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// q lies within the bounding box of segment p-r (used only when p, q, r are collinear).
bool on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  return std::min(p.x(), r.x()) <= q.x() && q.x() <= std::max(p.x(), r.x()) && std::min(p.y(), r.y()) <= q.y() &&
         q.y() <= std::max(p.y(), r.y());
}

// Closed segments p1-p2 and p3-p4 share at least one point (touching counts).
bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& p3,
                        const Eigen::Vector2d& p4) {
  const double d1 = cross(p4 - p3, p1 - p3), d2 = cross(p4 - p3, p2 - p3);
  const double d3 = cross(p2 - p1, p3 - p1), d4 = cross(p2 - p1, p4 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(p3, p1, p4)) || (d2 == 0 && on_segment(p3, p2, p4)) ||
         (d3 == 0 && on_segment(p1, p3, p2)) || (d4 == 0 && on_segment(p1, p4, p2));
}

// Any two non-adjacent segments of the closed polyline intersect. Sweep over x: only segments
// whose x-ranges overlap are tested, near-linear for a track (a vertical line meets it a few times).
bool self_intersects(const std::vector<Eigen::Vector2d>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> xlo(static_cast<std::size_t>(n)), xhi(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto& a = p[static_cast<std::size_t>(i)];
    const auto& b = p[static_cast<std::size_t>((i + 1) % n)];
    xlo[static_cast<std::size_t>(i)] = std::min(a.x(), b.x());
    xhi[static_cast<std::size_t>(i)] = std::max(a.x(), b.x());
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return xlo[static_cast<std::size_t>(a)] < xlo[static_cast<std::size_t>(b)]; });
  for (std::size_t u = 0; u < order.size(); ++u) {
    const int i = order[u];
    const auto& a1 = p[static_cast<std::size_t>(i)];
    const auto& a2 = p[static_cast<std::size_t>((i + 1) % n)];
    for (std::size_t v = u + 1;
         v < order.size() && xlo[static_cast<std::size_t>(order[v])] <= xhi[static_cast<std::size_t>(i)]; ++v) {
      const int j = order[v];
      const int gap = std::abs(i - j);
      if (gap <= 1 || gap == n - 1) continue;  // neighbours share an endpoint by construction
      const auto& b1 = p[static_cast<std::size_t>(j)];
      const auto& b2 = p[static_cast<std::size_t>((j + 1) % n)];
      if (std::max(a1.y(), a2.y()) < std::min(b1.y(), b2.y()) || std::max(b1.y(), b2.y()) < std::min(a1.y(), a2.y()))
        continue;
      if (segments_intersect(a1, a2, b1, b2)) return true;
    }
  }
  return false;
}

void validate(const TrackGenOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("track generator: " + what); };
  if (!(o.mean_radius > 0.0 && o.mean_radius <= 1e5)) bad("mean_radius must be in (0, 1e5] m");
  if (!(o.min_radius > 0.0 && o.min_radius < o.mean_radius)) bad("min_radius must be in (0, mean_radius) m");
  if (!(o.spacing > 0.0 && o.spacing <= o.min_radius / 4.0))
    bad("spacing must be in (0, min_radius / 4] m so curves are resolved");
  if (!(o.v_ref > 0.0 && o.v_ref <= 1e6)) bad("v_ref must be in (0, 1e6] m/s");
  if (o.harmonics < 2 || o.harmonics > 32) bad("harmonics must be in [2, 32]");
  // Length of a star-shaped curve with these amplitudes is well under 4 pi R0.
  if (4.0 * kPi * o.mean_radius / o.spacing > static_cast<double>(kMaxWaypoints))
    bad("mean_radius / spacing gives too many waypoints");
}

}  // namespace

Track generate_track(const TrackGenOptions& opt, const std::string& name) {
  validate(opt);
  std::mt19937 gen(opt.seed);
  Polar curve;
  curve.r0 = opt.mean_radius;
  const std::size_t nh = static_cast<std::size_t>(opt.harmonics - 1);
  curve.a.resize(nh);
  curve.phi.resize(nh);
  bool found = false;
  for (int draw = 0; draw < kMaxDraws && !found; ++draw) {
    for (std::size_t k = 0; k < nh; ++k) {  // fixed draw order: a_j then phi_j, j = 2..H
      const double j = static_cast<double>(k + 2);
      curve.a[k] = (2.0 * uniform01(gen) - 1.0) * kAmplitude / j;
      curve.phi[k] = kTwoPi * uniform01(gen);
    }
    found = admissible(curve, opt.min_radius);
  }
  if (!found)
    throw std::runtime_error("track generator: no admissible shape in " + std::to_string(kMaxDraws) +
                             " draws (min_radius too large for mean_radius?)");

  // Resample along a dense polyline of the curve (kDenseFactor points per waypoint, so linear
  // interpolation stays within micrometres of it). Two streaming passes over the same points,
  // total length first, then the waypoints, so memory stays O(waypoints).
  const double approx_len = kTwoPi * opt.mean_radius * 1.5;
  const long long m = static_cast<long long>(std::max<double>(kCheckPoints, kDenseFactor * approx_len / opt.spacing));
  auto dense = [&](long long i) {  // i = m is point 0 again: the loop closes exactly
    return curve.point(i == m ? 0.0 : kTwoPi * static_cast<double>(i) / static_cast<double>(m));
  };
  double len = 0.0;
  Eigen::Vector2d prev = dense(0);
  for (long long i = 1; i <= m; ++i) {
    const Eigen::Vector2d p = dense(i);
    len += (p - prev).norm();
    prev = p;
  }
  const long long n = std::max<long long>(3, std::llround(len / opt.spacing));  // spacing divides the loop
  if (n > kMaxWaypoints) throw std::invalid_argument("track generator: too many waypoints");

  Track track;
  track.name = name;
  track.wp.reserve(static_cast<std::size_t>(n));
  long long next = 0;  // waypoint i sits at arc length len * i / n
  double s0 = 0.0;     // arc length at the start of dense segment `seg`; same sums as pass one
  prev = dense(0);
  for (long long seg = 0; seg < m && next < n; ++seg) {
    const Eigen::Vector2d p1 = dense(seg + 1);
    const double s1 = s0 + (p1 - prev).norm();
    const double ds = s1 - s0;  // not the norm: keeps t = (target - s0) / ds inside [0, 1)
    while (next < n) {
      const double target = len * static_cast<double>(next) / static_cast<double>(n);
      if (!(target < s1)) break;
      const double t = (target - s0) / ds;  // ds > 0: target lies in [s0, s1)
      const Eigen::Vector2d p = (1.0 - t) * prev + t * p1;
      const double th = kTwoPi * (static_cast<double>(seg) + t) / static_cast<double>(m);
      const Eigen::Vector2d tan = curve.tangent(th);
      track.wp.emplace_back(p.x(), p.y(), wrap_2pi(std::atan2(tan.y(), tan.x())), opt.v_ref);
      ++next;
    }
    s0 = s1;
    prev = p1;
  }
  // Cannot happen: pass two repeats pass one's sums, and every target is below their total.
  if (next != n) throw std::logic_error("track generator: resampling ended early");
  track.spacing = track.length() / static_cast<double>(n);  // the definition load_track uses
  return track;
}

TrackStats track_stats(const Track& track) {
  const int n = track.size();
  if (n < 3) throw std::invalid_argument("track_stats: need at least 3 waypoints, got " + std::to_string(n));
  TrackStats st;
  st.length = track.length();
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto& w = track.wp[static_cast<std::size_t>(i)];
    // NaN would break the sweep's sort (no strict weak order) and every statistic anyway.
    if (!w.allFinite()) throw std::invalid_argument("track_stats: waypoint " + std::to_string(i) + " is not finite");
    p[static_cast<std::size_t>(i)] = w.head<2>();
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>((i + 1) % n);
    const double ds = (p[b] - p[a]).norm();
    const double dyaw = std::fabs(wrap_pi(track.wp[b][2] - track.wp[a][2]));
    // Heading change over the segment's length: the mean curvature along it. A zero-length
    // segment with a heading change is a kink, infinite curvature.
    const double k = ds > 0.0 ? dyaw / ds : (dyaw > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
    st.max_curvature = std::max(st.max_curvature, k);
  }
  st.min_radius = st.max_curvature > 0.0 ? 1.0 / st.max_curvature : std::numeric_limits<double>::infinity();
  st.self_intersects = self_intersects(p);
  return st;
}

}  // namespace mppi
