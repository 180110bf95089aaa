// Closed-form distances of segments, points and boxes: the cheap lower bounds that let the
// collision world skip narrow-phase pairs. Internal to imitate::collision.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace imitate::detail {

/// Distance from point p to the segment [a, b] (a == b allowed).
inline double segmentPointDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/// The nearest points a + s (b - a) and c + t (d - c) of the segments [a, b] and [c, d]
/// (degenerate segments allowed): s, t in [0, 1] and the difference of the points. Minimises
/// |(a + s u) - (c + t v)| over s, t in [0, 1]: the unconstrained optimum, then t clamped and s
/// re-optimised for it (the function is convex, so this reaches the constrained minimum).
struct SegmentSegmentNearest {
  double s, t;
  Eigen::Vector3d gap;  // (a + s u) - (c + t v)
};
inline SegmentSegmentNearest segmentSegmentNearest(const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b,
                                                   const Eigen::Vector3d& c,
                                                   const Eigen::Vector3d& d) {
  constexpr double kTiny = 1e-300;
  const Eigen::Vector3d u = b - a, v = d - c, w = a - c;
  const double A = u.squaredNorm(), B = u.dot(v), C = v.squaredNorm();
  const double D = u.dot(w), E = v.dot(w);
  double s = 0.0, t = 0.0;
  if (A <= kTiny && C <= kTiny) return {0.0, 0.0, w};
  if (A <= kTiny) {
    t = std::clamp(E / C, 0.0, 1.0);
  } else if (C <= kTiny) {
    s = std::clamp(-D / A, 0.0, 1.0);
  } else {
    const double denom = A * C - B * B;  // >= 0; 0 for parallel segments
    s = denom > 1e-14 * A * C ? std::clamp((B * E - C * D) / denom, 0.0, 1.0) : 0.0;
    t = (B * s + E) / C;
    if (t < 0.0) {
      t = 0.0;
      s = std::clamp(-D / A, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = std::clamp((B - D) / A, 0.0, 1.0);
    }
  }
  return {s, t, w + s * u - t * v};
}

/// Distance between the segments [a, b] and [c, d] (degenerate segments allowed): the norm of
/// segmentSegmentNearest's gap, by the same arithmetic, written out so that the hot path
/// (culling, self pairs) keeps everything in registers.
inline double segmentSegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  constexpr double kTiny = 1e-300;
  const Eigen::Vector3d u = b - a, v = d - c, w = a - c;
  const double A = u.squaredNorm(), B = u.dot(v), C = v.squaredNorm();
  const double D = u.dot(w), E = v.dot(w);
  double s = 0.0, t = 0.0;
  if (A <= kTiny && C <= kTiny) return w.norm();
  if (A <= kTiny) {
    t = std::clamp(E / C, 0.0, 1.0);
  } else if (C <= kTiny) {
    s = std::clamp(-D / A, 0.0, 1.0);
  } else {
    const double denom = A * C - B * B;  // >= 0; 0 for parallel segments
    s = denom > 1e-14 * A * C ? std::clamp((B * E - C * D) / denom, 0.0, 1.0) : 0.0;
    t = (B * s + E) / C;
    if (t < 0.0) {
      t = 0.0;
      s = std::clamp(-D / A, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = std::clamp((B - D) / A, 0.0, 1.0);
    }
  }
  return (w + s * u - t * v).norm();
}

/// Distance between the axis-aligned box [lo, hi] and the box [-half, half] (same frame).
inline double aabbBoxGap(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                         const Eigen::Vector3d& half) {
  double sq = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, lo[k] - half[k], -half[k] - hi[k]});
    sq += g * g;
  }
  return std::sqrt(sq);
}

}  // namespace imitate::detail

namespace imitate::detail {

/// The point of the segment [a, b] nearest the box [-half, half] (same frame): its parameter t
/// in [0, 1] and its squared distance (0 when they meet, t then any meeting point's). The
/// squared distance is convex and piecewise quadratic in the segment parameter, with breaks
/// where a coordinate crosses a face plane: minimise each piece in closed form.
struct SegmentBoxNearest {
  double squared;
  double t;
};
// (With kArg false, t is not tracked: the distance's hot path keeps a branch-free minimum.)
template <bool kArg>
inline SegmentBoxNearest segmentBoxPieces(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& half) {
  const Eigen::Vector3d d = b - a;
  double t[8];
  int n = 0;
  t[n++] = 0.0;
  t[n++] = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    for (double side : {-half[k], half[k]}) {
      const double s = (side - a[k]) / d[k];
      if (s > 0.0 && s < 1.0) t[n++] = s;
    }
  }
  for (int m = 1; m < n; ++m)  // insertion sort of at most 8 values
    for (int k = m; k > 0 && t[k] < t[k - 1]; --k) std::swap(t[k], t[k - 1]);
  double best = std::numeric_limits<double>::infinity(), arg = 0.0;
  for (int m = 0; m + 1 < n; ++m) {
    const double t0 = t[m], t1 = t[m + 1];
    if (t1 <= t0 && n > 2) continue;
    // On this piece each coordinate stays on one side of its slab (or inside it).
    const double mid = 0.5 * (t0 + t1);
    double num = 0.0, den = 0.0;
    double off[3] = {0.0, 0.0, 0.0};  // a_k - (the face it is beyond), 0 when inside
    bool active[3] = {false, false, false};
    for (int k = 0; k < 3; ++k) {
      const double p = a[k] + mid * d[k];
      if (p > half[k]) {
        active[k] = true;
        off[k] = a[k] - half[k];
      } else if (p < -half[k]) {
        active[k] = true;
        off[k] = a[k] + half[k];
      }
      if (active[k]) {
        num += off[k] * d[k];
        den += d[k] * d[k];
      }
    }
    const double ts = den > 0.0 ? std::clamp(-num / den, t0, t1) : t0;
    double f = 0.0;
    for (int k = 0; k < 3; ++k) {
      if (!active[k]) continue;
      const double e = off[k] + ts * d[k];
      f += e * e;
    }
    if constexpr (kArg) {
      if (f < best) {
        best = f;
        arg = ts;
      }
    } else {
      best = std::min(best, f);
    }
  }
  return {best, arg};
}
inline SegmentBoxNearest segmentBoxNearest(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                           const Eigen::Vector3d& half) {
  return segmentBoxPieces<true>(a, b, half);
}

/// Distance between the segment [a, b] and the box [-half, half] (same frame); 0 when they
/// meet.
inline double segmentBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& half) {
  return std::sqrt(segmentBoxPieces<false>(a, b, half).squared);
}

}  // namespace imitate::detail
