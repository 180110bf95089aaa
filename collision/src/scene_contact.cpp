#include "imitate/collision/scene_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <typeinfo>

#include "imitate/core/error.hpp"
#include "lever_bound.hpp"

namespace imitate {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

const char* contactModeName(ContactMode mode) {
  switch (mode) {
    case ContactMode::kBlock:
      return "block";
    case ContactMode::kPenalty:
      return "penalty";
    case ContactMode::kGhost:
      return "ghost";
  }
  return "unknown";
}

ContactMode parseContactMode(const std::string& name) {
  if (name == "block") return ContactMode::kBlock;
  if (name == "penalty") return ContactMode::kPenalty;
  if (name == "ghost") return ContactMode::kGhost;
  throw InputError("unknown contact mode '" + name + "' (valid: block, penalty, ghost)");
}

bool ContactOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(sweep_resolution > 0.0 && std::isfinite(sweep_resolution)))
    return fail("ContactOptions.sweep_resolution must be > 0 m");
  if (!(contact_tolerance > 0.0 && contact_tolerance <= sweep_resolution))
    return fail("ContactOptions.contact_tolerance must be in (0, sweep_resolution] m");
  if (!(exact_band >= 0.0)) return fail("ContactOptions.exact_band must be >= 0 m");
  if (!(refresh_steps >= 1.0 && std::isfinite(refresh_steps)))
    return fail("ContactOptions.refresh_steps must be >= 1");
  if (!(certify_margin >= 0.0 && std::isfinite(certify_margin)))
    return fail("ContactOptions.certify_margin must be >= 0 m");
  if (plane_max_entries < 0) return fail("ContactOptions.plane_max_entries must be >= 0");
  if (!(refresh_ahead >= 0.0 && std::isfinite(refresh_ahead)))
    return fail("ContactOptions.refresh_ahead must be >= 0");
  if (!(ahead_steps >= 0.0 && std::isfinite(ahead_steps)))
    return fail("ContactOptions.ahead_steps must be >= 0");
  return true;
}

namespace {

// The per-thread state: the collision workspace, the clearance cache and the scratch.
class SceneContactWorkspace final : public ContactWorkspace {
 public:
  explicit SceneContactWorkspace(const CollisionWorld& w)
      : world(&w),
        lever(&w.leverArms()),
        cw(w),
        n(w.arm().dof()),
        nl(w.clearanceCount()),
        links(w.linkCount()),
        posture(nl, n),
        first(n),
        second(n),
        a_to(n),
        a_from(n),
        a_max(n),
        weights(n),
        quad(nl),
        inv(nl),
        disp(nl),
        scratch(nl),
        e_to(nl),
        e_from(nl),
        last_to(n),
        q(n),
        cache_q(n),
        cache(nl),
        rest_q(n),
        end_q(n),
        head_cache_q(n),
        head_cache(nl),
        full_q(n),
        full_cache(nl),
        full_posture(nl, n),
        full_first(n),
        full_second(n),
        plane_count(links, -1),
        plane_far(links),
        plane_off(static_cast<Eigen::Index>(links) * kPlanes * 2),
        plane_slope(static_cast<Eigen::Index>(links) * kPlanes * 2 * n),
        dq_from(n),
        dq_to(n),
        rem(nl),
        half_sq(n),
        full_plane_count(links, -1),
        full_plane_far(links),
        full_plane_off(plane_off.size()),
        full_plane_slope(plane_slope.size()),
        ahead_q(n) {
    cache_q.setZero();
    cache.setConstant(-kInf);
    posture.setZero();
    first.setZero();
    second.setZero();
  }

  const CollisionWorld* world;
  // The world's lever arms (CollisionWorld::leverArms, fixed with the world): kept here so that
  // a step does not ask the world for them (a call into its implementation) twice.
  const Eigen::MatrixXd* lever;
  CollisionWorkspace cw;
  int n, nl;
  // Clearance entries 0..links-1 are the links; links..nl-1 the self pairs.
  int links;
  // The posture lever arms at cache_q (CollisionWorld::postureLevers): a move a = |q - cache_q|
  // changes entry i by at most posture.row(i) a + lever.row(i) secondOrderWeights(a).
  Eigen::MatrixXd posture;
  // The same bound over every entry at once, each entry's terms divided by its room
  // cache[i] - certify_margin (> 0 when `normalised`) and the largest taken joint by joint:
  // first a + second secondOrderWeights(a) < 1 proves every entry free. One row instead of one
  // per entry, so a certified step costs O(n); room_min is the smallest room.
  Eigen::VectorXd first, second;
  bool normalised = false;
  double room_min = 0.0;
  double last_s = 0.0;                           // first's term from cache_q to last_to
  Eigen::VectorXd a_to, a_from, a_max, weights;  // per joint: |to - cache_q|, |from - cache_q|
  Eigen::VectorXd quad;                          // per entry: the second-order term
  Eigen::VectorXd inv;                           // per entry: 1 / room (normalise's scratch)
  // The entries of least room at the cache (or the first without room): a step whose one-row
  // certificate fails checks them first, as the per-entry check most often fails there.
  static constexpr int kProbes = 4;
  int probe[kProbes] = {};
  int probes = 0;
  Eigen::VectorXd disp;     // per link: largest point displacement over the whole step [m]
  Eigen::VectorXd scratch;  // per link clearances of a sweep sample
  // Per entry: the first-order posture bound from the cache posture to this step's `to` and
  // `from` (the per-entry check when the normalised one fails).
  Eigen::VectorXd e_to, e_from;
  // The last step's end, when `have_last`: a step that continues from it reuses last_s.
  Eigen::VectorXd last_to;
  bool have_last = false;
  Eigen::VectorXd q;  // a sub-posture of the sweep
  // Clearance cache: cache[i] is a lower bound on link i's clearance at cache_q.
  bool cache_valid = false;
  Eigen::VectorXd cache_q, cache;
  // After a block cut the arm rests against an obstacle at rest_q (free, clearance rest_c).
  bool resting = false;
  Eigen::VectorXd rest_q;
  double rest_c = 0.0;
  // The last step ended at end_q, which is known to be free.
  bool end_free = false;
  Eigen::VectorXd end_q;
  // The cache before a block step's refresh, for the step's certified head.
  Eigen::VectorXd head_cache_q, head_cache;
  // The last full refresh (SceneContactModel::clearance: every entry exact) at full_q, with the
  // query switches and margin it was made with. Its cache, posture lever arms and normalised
  // certificate are functions of the posture alone, so a rollout's clearance at the same start
  // restores them instead of recomputing: the same values, without the queries.
  bool full_valid = false;
  bool full_cull = false, full_closed_form = false, full_normalised = false;
  int full_probe[kProbes] = {};
  int full_probes = 0;
  double full_margin = 0.0, full_room_min = 0.0;
  Eigen::VectorXd full_q, full_cache;
  Eigen::MatrixXd full_posture;
  Eigen::VectorXd full_first, full_second;
  // The directional certificate (ContactOptions::plane_certificate): per link entry, up to
  // kPlanes separating planes at cache_q (CollisionWorld::linkPlanes; plane_count -1: none),
  // link i's plane p, end e at offset (i kPlanes + p) 2 + e of plane_off and, times n, of
  // plane_slope; plane_far: the cheap bound over the link's obstacles without a plane. Valid
  // with the cache when planes_valid.
  static constexpr int kPlanes = 3;
  bool planes_valid = false;
  std::vector<int> plane_count;
  Eigen::VectorXd plane_far, plane_off, plane_slope;
  Eigen::VectorXd dq_from, dq_to;  // signed moves from cache_q (the plane check's scratch)
  // Per entry, with planes: the plane check's remainder less quad (see planeCheck), summed by
  // entryCheck from half_sq = a_max^2 / 2 per joint.
  Eigen::VectorXd rem, half_sq;
  bool full_planes_valid = false;  // the kept full refresh's planes
  std::vector<int> full_plane_count;
  Eigen::VectorXd full_plane_far, full_plane_off, full_plane_slope;
  // The refresh ahead (Stepper::refreshAhead): the steps the cache proved free since it was
  // made, how far ahead it was made (0: at a step's end), whether the next failure may refresh
  // ahead, and where.
  int served = 0;
  double ahead_m = 0.0;
  bool ahead_ok = true;
  Eigen::VectorXd ahead_q;
  ContactCounters counters;
};

// dst = q for a posture of the workspace's size (checked by the step): a plain copy, without
// Eigen's resize check and dispatch, on the certified step's path.
// N > 0: the size, known at compile time (see stepWith).
template <int N = 0>
inline void copyPosture(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd& dst) {
  std::copy_n(q.data(), N > 0 ? N : dst.size(), dst.data());
}

template <int N = 0>
bool same(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = N > 0 ? N : a.size();
  for (Eigen::Index j = 0; j < n; ++j)
    if (a[j] != b[j]) return false;
  return true;
}

// std::max, std::min and std::clamp(s, 0, 1), by value: an accumulator passed by reference to
// std::max can stay in memory through a loop, a chain of store-load latencies.
inline double maxOf(double a, double b) { return a < b ? b : a; }
inline double minOf(double a, double b) { return b < a ? b : a; }
inline double clamp01(double s) { return s < 0.0 ? 0.0 : 1.0 < s ? 1.0 : s; }

// The certified head and tail of a step (Stepper::certifiedHead, certifiedTail): the fraction s
// of the step with every entry's room (cache - moved - margin) above s times its displacement
// over the step. Out of line: inlined into the step, the accumulator, live across the step's
// later calls (which preserve no floating-point register), stays in memory through the loop.
[[gnu::noinline]] double headFraction(const double* cache, const double* moved, const double* disp,
                                      int nl, double margin) {
  double s = kInf;
  for (int i = 0; i < nl; ++i) {
    const double room = cache[i] - moved[i] - margin;
    if (disp[i] > 0.0) {
      s = minOf(s, room / disp[i]);
    } else if (room <= 0.0) {
      s = 0.0;
    }
  }
  return clamp01(s);
}
[[gnu::noinline]] double tailFraction(const double* cache, const double* disp, int nl,
                                      double margin) {
  double s = 0.0;
  for (int i = 0; i < nl; ++i) {
    const double room = cache[i] - margin;
    if (disp[i] > 0.0) {
      s = maxOf(s, 1.0 - room / disp[i]);
    } else if (room <= 0.0) {
      s = 1.0;
    }
  }
  return clamp01(s);
}

// Bit for bit (a -0.0 is not a 0.0): the posture a kept full refresh was made at.
bool identical(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

}  // namespace

SceneContactModel::SceneContactModel(std::shared_ptr<const CollisionWorld> world,
                                     const ContactOptions& options)
    : world_(std::move(world)), options_(options) {
  checkArgument(world_ != nullptr, "SceneContactModel: null world");
  std::string why;
  checkArgument(options_.isValid(&why), why);
}

std::unique_ptr<ContactWorkspace> SceneContactModel::makeWorkspace() const {
  return std::make_unique<SceneContactWorkspace>(*world_);
}

namespace {

SceneContactWorkspace& cast(ContactWorkspace& base, const CollisionWorld* world) {
  // The class is final, so comparing the dynamic type is enough (and cheaper than a
  // dynamic_cast on every step).
  checkArgument(typeid(base) == typeid(SceneContactWorkspace) &&
                    static_cast<SceneContactWorkspace&>(base).world == world,
                "SceneContactModel: the workspace was not made by a model of this world");
  return static_cast<SceneContactWorkspace&>(base);
}

// The step logic, with the model's world and options at hand. N > 0: the arm's joints, known at
// compile time, so that the loops over them are unrolled (0: any, read from the workspace).
template <int N, int NL = 0>
class Stepper {
 public:
  // The joints.
  int dof() const { return N > 0 ? N : ws_.n; }
  // The clearance entries (NL > 0: known at compile time).
  int entries() const { return NL > 0 ? NL : ws_.nl; }

  Stepper(const CollisionWorld& world, const ContactOptions& o, SceneContactWorkspace& ws)
      : world_(world), o_(o), ws_(ws), lever_(*ws.lever), query_{o.cull, o.closed_form} {}

  // Refreshes the cache at q: exact per-link clearances below the horizon. The old cache,
  // moved by the lever bound, is a valid lower bound at q: links it keeps above the horizon
  // are not queried again. Returns the minimum.
  // `first_order`, when given, is the posture bound's first-order term from the cache posture to
  // q (posture * |q - cache_q|), already computed by the step.
  double refresh(const Eigen::Ref<const Eigen::VectorXd>& q, double horizon, bool depth,
                 const Eigen::VectorXd* first_order = nullptr) {
    ++ws_.counters.refreshes;
    // A cache made ahead that served fewer steps than it was made ahead by did not pay (the arm
    // turned, or closed in on an obstacle): the next failure refreshes at the step's end.
    if (ws_.ahead_m > 0.0 && ws_.served < ws_.ahead_m) ws_.ahead_ok = false;
    ws_.ahead_m = 0.0;
    ws_.served = 0;
    if (ws_.cache_valid) {
      // The old cache moved to q by the posture bound at the old cache posture.
      for (int j = 0; j < dof(); ++j) ws_.a_from[j] = std::abs(q[j] - ws_.cache_q[j]);
      detail::secondOrderWeights(ws_.a_from.data(), dof(), ws_.weights.data());
      if (!first_order) {
        detail::leverSums(ws_.posture, ws_.a_from.data(), ws_.e_from);
        first_order = &ws_.e_from;
      }
      detail::leverSums(lever_, ws_.weights.data(), ws_.scratch);
      ws_.cache -= *first_order + ws_.scratch;
    } else {
      ws_.cache.setConstant(-kInf);
    }
    world_.refineClearances(q, ws_.cw, horizon, depth, ws_.cache, query_);
    world_.postureLevers(q, ws_.cw, ws_.posture);
    normalise();
    makePlanes(q, horizon);
    ws_.cache_q = q;
    ws_.cache_valid = true;
    ws_.last_to = q;  // the next step most likely starts here, at no distance from the cache
    ws_.last_s = 0.0;
    ws_.have_last = true;
    return ws_.cache.size() ? ws_.cache.minCoeff() : kInf;
  }
  // SceneContactModel::clearance: refresh(q, kInf, true), which makes every entry exact, so that
  // the cache and all that follows from it depend on q (and the query switches and margin) alone;
  // the last such refresh is kept and restored for the same q.
  double fullRefresh(const Eigen::Ref<const Eigen::VectorXd>& q) {
    ws_.ahead_m = 0.0;  // (a rollout's refreshes ahead do not depend on the one before)
    ws_.ahead_ok = true;
    if (ws_.full_valid && identical(q, ws_.full_q) && ws_.full_cull == query_.cull &&
        ws_.full_closed_form == query_.closed_form && ws_.full_margin == o_.certify_margin) {
      ++ws_.counters.refreshes;
      ws_.served = 0;
      ws_.cache = ws_.full_cache;
      ws_.posture = ws_.full_posture;
      ws_.first = ws_.full_first;
      ws_.second = ws_.full_second;
      ws_.room_min = ws_.full_room_min;
      ws_.normalised = ws_.full_normalised;
      std::copy(ws_.full_probe, ws_.full_probe + SceneContactWorkspace::kProbes, ws_.probe);
      ws_.probes = ws_.full_probes;
      ws_.planes_valid = ws_.full_planes_valid;
      if (ws_.planes_valid) {  // (only then: the Panda's slopes alone are 4 KB)
        ws_.plane_count = ws_.full_plane_count;
        ws_.plane_far = ws_.full_plane_far;
        ws_.plane_off = ws_.full_plane_off;
        ws_.plane_slope = ws_.full_plane_slope;
      }
      ws_.cache_q = q;
      ws_.cache_valid = true;
      ws_.last_to = q;
      ws_.last_s = 0.0;
      ws_.have_last = true;
      return ws_.cache.size() ? ws_.cache.minCoeff() : kInf;
    }
    const double c = refresh(q, kInf, true);
    ws_.full_valid = true;
    ws_.full_q = q;
    ws_.full_cull = query_.cull;
    ws_.full_closed_form = query_.closed_form;
    ws_.full_margin = o_.certify_margin;
    ws_.full_cache = ws_.cache;
    ws_.full_posture = ws_.posture;
    ws_.full_first = ws_.first;
    ws_.full_second = ws_.second;
    ws_.full_room_min = ws_.room_min;
    ws_.full_normalised = ws_.normalised;
    std::copy(ws_.probe, ws_.probe + SceneContactWorkspace::kProbes, ws_.full_probe);
    ws_.full_probes = ws_.probes;
    ws_.full_planes_valid = ws_.planes_valid;
    if (ws_.planes_valid) {
      ws_.full_plane_count = ws_.plane_count;
      ws_.full_plane_far = ws_.plane_far;
      ws_.full_plane_off = ws_.plane_off;
      ws_.full_plane_slope = ws_.plane_slope;
    }
    return c;
  }

  // The normalised one-row certificate of the fresh cache (see the workspace): over the entries
  // up to the first without room, first[j] = max(0, max_i posture(i, j) / room_i) and likewise
  // second from the lever arms. Column by column (the matrices are column-major), eight entries
  // at a time in SIMD packets; the largest of the (non-negative, finite) terms is the same in any
  // order.
  // It also picks the probes: the entries of least room (or the first without room).
  void normalise() {
    // (In locals, not the workspace's members, which the compiler would keep in memory through
    // the loop: a store-load chain per entry.)
    constexpr int kProbes = SceneContactWorkspace::kProbes;
    const double* cache = ws_.cache.data();
    double* inv_room = ws_.inv.data();
    const double margin = o_.certify_margin;
    double room_min = kInf;
    double probe_room[kProbes];
    int probe[kProbes];
    int probes = 0;
    int used = 0;
    for (; used < entries(); ++used) {
      const double room = cache[used] - margin;
      room_min = minOf(room_min, room);
      if (!(room > 0.0)) {
        probe[0] = used;  // fails every per-entry check
        probes = 1;
        break;
      }
      inv_room[used] = 1.0 / room;
      // Insertion into the few smallest rooms so far.
      int k = probes < kProbes ? probes++ : probes;
      for (; k > 0 && room < probe_room[k - 1]; --k) {
        if (k < kProbes) {
          probe_room[k] = probe_room[k - 1];
          probe[k] = probe[k - 1];
        }
      }
      if (k < kProbes) {
        probe_room[k] = room;
        probe[k] = used;
      }
    }
    ws_.room_min = room_min;
    ws_.probes = probes;
    std::copy(probe, probe + probes, ws_.probe);
    ws_.normalised = entries() > 0 && ws_.room_min > 0.0 && ws_.room_min < kInf;
    if (used == 0) {
      ws_.first.setZero();
      ws_.second.setZero();
      return;
    }
    constexpr int kBlock = 8;
    using Block = Eigen::Array<double, kBlock, 1>;
    using In = Eigen::Map<const Block, Eigen::Unaligned>;
    const int nl = entries();
    const double* inv = ws_.inv.data();
    for (int j = 0; j < dof(); ++j) {
      const double* p = ws_.posture.data() + static_cast<Eigen::Index>(j) * nl;
      const double* l = lever_.data() + static_cast<Eigen::Index>(j) * nl;
      double fj = 0.0, sj = 0.0;
      int i = 0;
      if (used >= kBlock) {
        Block f = Block::Zero(), s = Block::Zero();
        for (; i + kBlock <= used; i += kBlock) {
          const Block v = In(inv + i);
          f = f.max(In(p + i) * v);
          s = s.max(In(l + i) * v);
        }
        fj = f.maxCoeff();
        sj = s.maxCoeff();
      }
      for (; i < used; ++i) {
        fj = std::max(fj, p[i] * inv[i]);
        sj = std::max(sj, l[i] * inv[i]);
      }
      ws_.first[j] = fj;
      ws_.second[j] = sj;
    }
  }

  // The separating planes of the fresh cache at q (see the workspace), for the links with an
  // entry below the horizon (the others are left to the lever bounds).
  void makePlanes(const Eigen::Ref<const Eigen::VectorXd>& q, double horizon) {
    // (linkPlanes makes none in a world that uses the broad phase.)
    ws_.planes_valid = o_.plane_certificate && entries() <= o_.plane_max_entries &&
                       world_.obstacleCount() < world_.options().broad_phase_min_obstacles;
    if (!ws_.planes_valid) return;
    constexpr int kPlanes = SceneContactWorkspace::kPlanes;
    const Eigen::Index n = dof();
    for (int i = 0; i < ws_.links; ++i) {
      ws_.plane_count[i] =
          ws_.cache[i] < horizon
              ? world_.linkPlanes(
                    q, ws_.cw, i, horizon, kPlanes,
                    ws_.plane_off.data() + static_cast<Eigen::Index>(i) * kPlanes * 2,
                    ws_.plane_slope.data() + static_cast<Eigen::Index>(i) * kPlanes * 2 * n,
                    ws_.plane_far[i])
              : -1;
    }
  }

  // The directional certificate of the step from `from` to `to`, after the per-entry check
  // (entryCheck, whose e_from, e_to, quad and rem it reads) failed: every entry that the lever
  // bound does not prove free must be a link with planes at cache_q, whose far obstacles the
  // lever bound proves free, and whose every plane p and core end E keeps the link off the
  // obstacle along the whole step:
  //   min(h + g.(from - cache_q), h + g.(to - cache_q)) - R > margin,
  // with h = plane_off and g = plane_slope (CollisionWorld::linkPlanes): first order exactly,
  // and R the remainder for joint moves a = a_max (each |q_j - cache_q_j| along the step is at
  // most a_j, and the first-order term is affine along the step, so its least is at an end).
  // Moving the joints one at a time from the distal end, joint j turns the end about its axis
  // at cache_q (the joints before j have not moved) by theta = q_j - cache_q_j. With v the end's
  // offset from the axis after the joints beyond j moved (its offset at cache_q plus delta,
  // |delta| <= sum_{k > j} L(i, k) a_k, L = leverArms()) and v_p its part normal to the axis,
  //   (Rot - I) v = theta w x v + (cos theta - 1) v_p + (sin theta - theta) w x v_p,
  // whose last two terms are orthogonal, each of norm |v_p| times the real or imaginary part of
  // e^{i theta} - 1 - i theta, so together at most |v_p| theta^2 / 2 <= L(i, j) a_j^2 / 2. And
  // u.(theta w x v) is theta g_j (g_j at cache_q) plus at most a_j |delta|. So
  //   R = sum_j a_j sum_{k > j} L(i, k) a_k + sum_j L(i, j) a_j^2 / 2
  // (its first sum is quad, the lever bound's own second-order term). A prismatic joint moves
  // the end by exactly theta along its axis (the terms above only add slack). On success
  // `at_to` is a lower bound on every entry's clearance at `to`.
  bool planeCheck(const Eigen::Ref<const Eigen::VectorXd>& from,
                  const Eigen::Ref<const Eigen::VectorXd>& to, double& at_to) {
    constexpr int kPlanes = SceneContactWorkspace::kPlanes;
    const int nl = entries(), n = dof();
    const double margin = o_.certify_margin;
    const double* c = ws_.cache.data();
    const double* ef = ws_.e_from.data();
    const double* et = ws_.e_to.data();
    const double* qd = ws_.quad.data();
    const double* rm = ws_.rem.data();
    double* dqf = ws_.dq_from.data();
    double* dqt = ws_.dq_to.data();
    bool moves = false;
    double lb_to = kInf;
    for (int i = 0; i < nl; ++i) {
      const double moved = maxOf(ef[i], et[i]) + qd[i];
      if (c[i] - moved > margin) {
        lb_to = minOf(lb_to, c[i] - et[i] - qd[i]);
        continue;
      }
      if (i >= ws_.links || ws_.plane_count[i] < 0) return false;
      const double far = ws_.plane_far[i];
      if (far < kInf) {
        if (!(far - moved > margin)) return false;
        lb_to = minOf(lb_to, far - et[i] - qd[i]);
      }
      if (!moves) {
        for (int j = 0; j < n; ++j) {
          dqf[j] = from[j] - ws_.cache_q[j];
          dqt[j] = to[j] - ws_.cache_q[j];
        }
        moves = true;
      }
      const double rem = qd[i] + rm[i];
      const Eigen::Index base = static_cast<Eigen::Index>(i) * kPlanes * 2;
      for (int k = 0; k < 2 * ws_.plane_count[i]; ++k) {
        const double* g = ws_.plane_slope.data() + (base + k) * n;
        const double h = ws_.plane_off[base + k];
        double lf = 0.0, lt = 0.0;
        for (int j = 0; j < n; ++j) {
          lf += g[j] * dqf[j];
          lt += g[j] * dqt[j];
        }
        if (!(h + minOf(lf, lt) - rem > margin)) return false;
        lb_to = minOf(lb_to, h + lt - rem);
      }
    }
    at_to = lb_to;
    return true;
  }

  // After the cache failed on the step from `from` to `to` (ContactOptions::refresh_ahead): a
  // refresh ahead of the arm, at to + m (to - from), m = refresh_ahead times the steps the failed
  // cache proved free (at most ahead_steps), so that the new cache is centred on the coming steps
  // instead of starting at them: a cache proves free the postures near it, behind as well as
  // ahead. Returns whether it refreshed (the step's test is then run again). It is a guess: when
  // the new cache fails on the step too, the step refreshes at `to` as before, one refresh
  // wasted, and a cache made ahead that serves fewer steps than it was made ahead by
  // (refresh) skips the next one. With planes as well: the directional certificate's remainder
  // grows with the square of the joints' moves from the cache posture, so a cache centred on
  // the coming steps serves more of them.
  bool refreshAhead(const Eigen::Ref<const Eigen::VectorXd>& from,
                    const Eigen::Ref<const Eigen::VectorXd>& to) {
    const double m = minOf(std::floor(o_.refresh_ahead * ws_.served), o_.ahead_steps);
    if (!(m >= 1.0)) return false;
    if (!ws_.ahead_ok) {  // the last cache made ahead did not pay: not this time
      ws_.ahead_ok = true;
      return false;
    }
    detail::linkDisplacements(lever_, to, from, ws_.disp);
    const double bmax = entries() ? ws_.disp.maxCoeff() : 0.0;
    if (!(bmax > 0.0)) return false;
    for (int j = 0; j < dof(); ++j) ws_.ahead_q[j] = to[j] + m * (to[j] - from[j]);
    ++ws_.counters.ahead_refreshes;
    refresh(ws_.ahead_q, horizon(bmax) + m * bmax, false);
    ws_.ahead_m = m;
    return true;
  }

  // Links closer than this get exact values at a refresh. Above twice the certificate margin,
  // so that whether a posture is free is always decided on exact values.
  double horizon(double bmax) const {
    return std::max({o_.exact_band, o_.refresh_steps * bmax, 2.0 * o_.certify_margin});
  }

  // Collision of the sub-posture from + s (to - from).
  bool collidesAt(const Eigen::Ref<const Eigen::VectorXd>& from,
                  const Eigen::Ref<const Eigen::VectorXd>& to, double s) {
    ++ws_.counters.samples;
    for (int j = 0; j < dof(); ++j) ws_.q[j] = from[j] + s * (to[j] - from[j]);
    return world_.collides(ws_.q, ws_.cw, query_);
  }

  // Exact signed clearance of the sub-posture from + s (to - from), leaving the cache alone.
  double clearanceAt(const Eigen::Ref<const Eigen::VectorXd>& from,
                     const Eigen::Ref<const Eigen::VectorXd>& to, double s) {
    for (int j = 0; j < dof(); ++j) ws_.q[j] = from[j] + s * (to[j] - from[j]);
    world_.linkClearances(ws_.q, ws_.cw, 0.0, true, ws_.scratch, query_);
    return ws_.scratch.size() ? ws_.scratch.minCoeff() : kInf;
  }

  // The per-entry form of a step's certificate: e_from = posture a_from, e_to = posture a_to and
  // quad = lever weights (each sum in joint order from 0.0, as detail::leverSums), worst = min_i
  // cache_i - max(e_from_i, e_to_i) - quad_i, at_to = min_i cache_i - e_to_i - quad_i. One pass in
  // blocks of eight entries (SIMD packets); the minima are the same in any order.
  // With kRem (planes valid), it also sums each entry's plane remainder less quad, rem =
  // sum_j L(i, j) a_j^2 / 2 (see planeCheck), a = a_max, in the same pass over the lever arms.
  template <bool kRem>
  void entryCheck(double& worst, double& at_to) const {
    constexpr int kBlock = 8;
    using Block = Eigen::Array<double, kBlock, 1>;
    using In = Eigen::Map<const Block, Eigen::Unaligned>;
    using Out = Eigen::Map<Block, Eigen::Unaligned>;
    const int nl = entries(), n = dof();
    const double* p = ws_.posture.data();
    const double* l = lever_.data();
    const double* af = ws_.a_from.data();
    const double* at = ws_.a_to.data();
    const double* w = ws_.weights.data();
    const double* c = ws_.cache.data();
    double* ef = ws_.e_from.data();
    double* et = ws_.e_to.data();
    double* qd = ws_.quad.data();
    double* rm = ws_.rem.data();
    double* hs = ws_.half_sq.data();
    if (kRem) {
      const double* am = ws_.a_max.data();
      for (int j = 0; j < n; ++j) hs[j] = 0.5 * am[j] * am[j];
    }
    Block worst_b = Block::Constant(kInf), at_b = Block::Constant(kInf);
    int i = 0;
    for (; i + kBlock <= nl; i += kBlock) {
      Block f = Block::Zero(), t = Block::Zero(), q = Block::Zero(), r = Block::Zero();
      for (int j = 0; j < n; ++j) {
        const In pj(p + static_cast<Eigen::Index>(j) * nl + i);
        const In lj(l + static_cast<Eigen::Index>(j) * nl + i);
        f += pj * af[j];
        t += pj * at[j];
        q += lj * w[j];
        if (kRem) r += lj * hs[j];
      }
      Out(ef + i) = f;
      Out(et + i) = t;
      Out(qd + i) = q;
      if (kRem) Out(rm + i) = r;
      const Block ci = In(c + i);
      worst_b = worst_b.min(ci - f.max(t) - q);
      at_b = at_b.min(ci - t - q);
    }
    worst = i > 0 ? worst_b.minCoeff() : kInf;
    at_to = i > 0 ? at_b.minCoeff() : kInf;
    for (; i < nl; ++i) {
      double f = 0.0, t = 0.0, q = 0.0, r = 0.0;
      for (int j = 0; j < n; ++j) {
        const double pj = p[static_cast<Eigen::Index>(j) * nl + i];
        const double lj = l[static_cast<Eigen::Index>(j) * nl + i];
        f += pj * af[j];
        t += pj * at[j];
        q += lj * w[j];
        if (kRem) r += lj * hs[j];
      }
      ef[i] = f;
      et[i] = t;
      qd[i] = q;
      if (kRem) rm[i] = r;
      worst = std::min(worst, c[i] - std::max(f, t) - q);
      at_to = std::min(at_to, c[i] - t - q);
    }
  }

  // Whether a probe entry (see the workspace) fails the per-entry check, which then fails too:
  // its value, the same sums as entryCheck's, is at most the margin.
  bool probeFails() const {
    const int nl = entries(), n = dof();
    const double* p = ws_.posture.data();
    const double* l = lever_.data();
    for (int k = 0; k < ws_.probes; ++k) {
      const int i = ws_.probe[k];
      double f = 0.0, t = 0.0, q = 0.0;
      for (int j = 0; j < n; ++j) {
        const double pj = p[static_cast<Eigen::Index>(j) * nl + i];
        f += pj * ws_.a_from[j];
        t += pj * ws_.a_to[j];
        q += l[static_cast<Eigen::Index>(j) * nl + i] * ws_.weights[j];
      }
      if (ws_.cache[i] - std::max(f, t) - q <= o_.certify_margin) return true;
    }
    return false;
  }

  // The part [0, s] of the step that the cache proves free (starting at `from`).
  double certifiedHead(const Eigen::Ref<const Eigen::VectorXd>& from) const {
    return ws_.cache_valid ? certifiedHead(from, ws_.cache, ws_.cache_q) : 0.0;
  }
  // The same for a cache `cache` at `cache_q` (the one before a refresh).
  double certifiedHead(const Eigen::Ref<const Eigen::VectorXd>& from, const Eigen::VectorXd& cache,
                       const Eigen::VectorXd& cache_q) const {
    detail::linkDisplacements(lever_, from, cache_q, ws_.e_from);
    return headFraction(cache.data(), ws_.e_from.data(), ws_.disp.data(), entries(),
                        o_.certify_margin);
  }
  // The part [s, 1] of the step that the cache, just refreshed at `to`, proves free.
  double certifiedTail() const {
    return tailFraction(ws_.cache.data(), ws_.disp.data(), entries(), o_.certify_margin);
  }

  // First colliding sample after `lo` (up to which the step is known free) and before `tail`
  // (from where it is certified free), -1 when none collides. The samples lie on the step's fixed
  // grid s = m ds, ds = sweep_resolution of point motion: every grid point outside (lo, tail) is
  // known free, so the first colliding one, and with it where a block stops the arm, does not
  // depend on how much of the step the clearance cache certified. `lo` becomes the last grid
  // point known free (for the bisection that locates the contact).
  double sweep(const Eigen::Ref<const Eigen::VectorXd>& from,
               const Eigen::Ref<const Eigen::VectorXd>& to, double bmax, double tail, double& lo) {
    const double ds = o_.sweep_resolution / bmax;
    double m = std::floor(lo / ds);
    lo = m * ds;
    for (m += 1.0; m * ds < tail; m += 1.0) {
      const double s = m * ds;
      if (collidesAt(from, to, s)) return s;
      lo = s;
    }
    return -1.0;
  }

  void endFree(const Eigen::Ref<const Eigen::VectorXd>& q) {
    ws_.end_free = true;
    copyPosture<N>(q, ws_.end_q);
    ws_.resting = false;
  }

  const CollisionWorld& world_;
  const ContactOptions& o_;
  SceneContactWorkspace& ws_;
  const Eigen::MatrixXd& lever_;
  QueryOptions query_;
};

}  // namespace

namespace {

// SceneContactModel::step for an arm of N joints and NL clearance entries (0: any; see
// Stepper).
template <int N, int NL = 0>
double stepWith(const CollisionWorld& world, const ContactOptions& options,
                SceneContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
                const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) {
  Stepper<N, NL> st(world, options, ws);
  const int dofs = st.dof();
  const Eigen::MatrixXd& lever = *ws.lever;
  const double margin = options.certify_margin;
  ++ws.counters.steps;
  info = StepContact{};
  // Set when the per-entry check below ran: e_to then holds posture * |to - cache_q|, which a
  // refresh at `to` needs first.
  const Eigen::VectorXd* e_to = nullptr;

  // (1) The cached clearance proves the whole sweep free. The posture bound (see
  // CollisionWorld::postureLevers) is first order at either end (convex along the segment, so its
  // largest is at an end) plus a second-order term taken at the joints' largest moves over the
  // segment (each |q_j - cache_q_j| is largest at an end, and the term grows with each). First
  // the normalised one-row form, a few multiplications per joint; if it fails, entry by entry,
  // before a refresh. This is the common case.
  // When it fails, a cache made ahead of the arm may prove the step free instead (a second pass
  // of the same test, see Stepper::refreshAhead).
  for (int pass = 0; pass < 2 && ws.cache_valid; ++pass) {
    if (pass == 1) {
      if (!st.refreshAhead(from, to)) break;
      e_to = nullptr;  // (of the cache it replaced)
    }
    const bool continuing = ws.have_last && same<N>(from, ws.last_to);
    // One pass over the joints: the moves, their second-order weights
    // (detail::secondOrderWeights) and the one-row sums, each in joint order, so that the
    // three sums' dependency chains run side by side.
    const double* cache_q = ws.cache_q.data();
    const double* first = ws.first.data();
    const double* second = ws.second.data();
    double* a_to = ws.a_to.data();
    double* a_from = ws.a_from.data();
    double* a_max = ws.a_max.data();
    double* weights = ws.weights.data();
    double prefix = 0.0, sum_to = 0.0, sum_from = 0.0, quad = 0.0;
    for (int j = 0; j < dofs; ++j) {
      const double t = std::abs(to[j] - cache_q[j]), f = std::abs(from[j] - cache_q[j]);
      const double m = maxOf(t, f);
      const double w = m * prefix;
      prefix += m;
      a_to[j] = t;
      a_from[j] = f;
      a_max[j] = m;
      weights[j] = w;
      sum_to += first[j] * t;
      sum_from += first[j] * f;
      quad += second[j] * w;
    }
    bool free = false;
    double at_to = -kInf, s_to = kInf;
    if (ws.normalised) {
      const double s_from = continuing ? ws.last_s : sum_from;
      s_to = sum_to;
      free = std::max(s_from, s_to) + quad < 1.0;
      // Entry i's clearance at `to` is >= cache[i] - (s_to + quad) room_i = margin + (1 - s_to -
      // quad) room_i.
      if (free) at_to = margin + (1.0 - (s_to + quad)) * ws.room_min;
    }
    if (!free) {
      double worst = kInf;
      // (With planes, the per-entry sums are needed either way: no probe first.)
      if (ws.planes_valid || !st.probeFails()) {
        if (ws.planes_valid) {
          st.template entryCheck<true>(worst, at_to);
        } else {
          st.template entryCheck<false>(worst, at_to);
        }
        e_to = &ws.e_to;
        free = worst > margin;
      }
      if (!free && ws.planes_valid) {  // the directional certificate (Stepper::planeCheck)
        free = st.planeCheck(from, to, at_to);
        if (free) ++ws.counters.plane_certified;
      }
      if (free && !ws.normalised) s_to = kInf;  // no one-row form to continue with
    }
    if (free) {
      ++ws.counters.certified;
      ++ws.served;
      st.endFree(to);
      copyPosture<N>(to, ws.last_to);
      ws.last_s = s_to;
      ws.have_last = ws.normalised;
      if (at_to >= options.exact_band) {
        info.clearance = at_to;
      } else {
        detail::linkDisplacements(lever, to, from, ws.disp);
        const double bmax = st.entries() ? ws.disp.maxCoeff() : 0.0;
        info.clearance = st.refresh(to, st.horizon(bmax), true, e_to);
      }
      return 1.0;
    }
  }

  detail::linkDisplacements(lever, to, from, ws.disp);
  double bmax = 0.0;
  if (st.entries()) bmax = maxOf(bmax, ws.disp.maxCoeff());

  if (options.mode != ContactMode::kBlock) {
    // Penalty and ghost: the arm passes; the sweep is still checked so that a pass through an
    // obstacle shows, as contact (penalty) and as the deepest sample's clearance (both).
    double lo = st.certifiedHead(from);
    info.clearance = st.refresh(to, st.horizon(bmax), true, e_to);
    ws.end_free = false;
    const bool penalty = options.mode == ContactMode::kPenalty;
    if (info.clearance < 0.0) {
      info.contact = penalty;
      info.penetration = penalty ? -info.clearance : 0.0;
      return 1.0;
    }
    if (bmax > 0.0) {
      const double hit = st.sweep(from, to, bmax, st.certifiedTail(), lo);
      if (hit >= 0.0) {
        info.contact = penalty;
        info.clearance = std::min({info.clearance, 0.0, st.clearanceAt(from, to, hit)});
      }
    }
    return 1.0;
  }

  // Block.
  const bool at_rest = ws.resting && same<N>(from, ws.rest_q);
  if (bmax <= 0.0) {  // no motion
    info.clearance = at_rest ? ws.rest_c : st.refresh(to, st.horizon(bmax), true, e_to);
    info.contact = info.clearance < 0.0;
    return 1.0;
  }
  double lo = 0.0;
  if (at_rest) {
    // Pushing on against the obstacle is the common case: one probe settles it.
    const double probe = std::min(1.0, options.contact_tolerance / bmax);
    if (st.collidesAt(from, to, probe)) {
      ++ws.counters.cuts;
      info.contact = true;
      info.clearance = ws.rest_c;
      return 0.0;
    }
    lo = probe;
  } else if (!(ws.end_free && same<N>(from, ws.end_q)) && st.collidesAt(from, to, 0.0)) {
    // Already inside (a start in collision): let the arm move, it can only get out.
    info.contact = true;
    info.clearance = st.refresh(to, st.horizon(bmax), true, e_to);
    ws.end_free = ws.resting = false;
    return 1.0;
  }
  // The head certified by the cache before the refresh, which is kept for it: only needed when
  // a grid point lies before the tail (the first is at ds), since the sweep samples none else
  // and the first colliding grid point does not depend on the head.
  const bool head_cache = ws.cache_valid;
  if (head_cache) {
    ws.head_cache = ws.cache;
    ws.head_cache_q = ws.cache_q;
  }
  const double c_to = st.refresh(to, st.horizon(bmax), false, e_to);
  const bool to_free = c_to > margin;
  const double tail = to_free ? st.certifiedTail() : 1.0;
  double hi = -1.0;
  if (!to_free || tail > options.sweep_resolution / bmax) {
    if (head_cache) lo = std::max(lo, st.certifiedHead(from, ws.head_cache, ws.head_cache_q));
    if (!to_free || tail > lo) {
      hi = st.sweep(from, to, bmax, tail, lo);
      if (hi < 0.0 && !to_free) hi = 1.0;
    }
  }
  if (hi < 0.0) {
    info.clearance = c_to;
    st.endFree(to);
    return 1.0;
  }
  while ((hi - lo) * bmax > options.contact_tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (st.collidesAt(from, to, mid)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  ++ws.counters.cuts;
  info.contact = true;
  for (int j = 0; j < dofs; ++j) ws.rest_q[j] = from[j] + lo * (to[j] - from[j]);
  info.clearance = st.refresh(ws.rest_q, st.horizon(bmax), true);
  ws.rest_c = info.clearance;
  st.endFree(ws.rest_q);
  ws.resting = true;
  return lo;
}

}  // namespace

double SceneContactModel::step(ContactWorkspace& base,
                               const Eigen::Ref<const Eigen::VectorXd>& from,
                               const Eigen::Ref<const Eigen::VectorXd>& to,
                               StepContact& info) const {
  SceneContactWorkspace& ws = cast(base, world_.get());
  checkSize("SceneContactModel::step from", ws.n, from.size());
  checkSize("SceneContactModel::step to", ws.n, to.size());
  // The built-in arms' joint counts, unrolled: the HOAP-3 (4, with 3 links and no self pairs)
  // and the Panda (7).
  switch (ws.n) {
    case 4:
      if (ws.nl == 3) return stepWith<4, 3>(*world_, options_, ws, from, to, info);
      return stepWith<4>(*world_, options_, ws, from, to, info);
    case 7:
      return stepWith<7>(*world_, options_, ws, from, to, info);
    default:
      return stepWith<0>(*world_, options_, ws, from, to, info);
  }
}

double SceneContactModel::clearance(ContactWorkspace& base,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) const {
  SceneContactWorkspace& ws = cast(base, world_.get());
  checkSize("SceneContactModel::clearance q", ws.n, q.size());
  Stepper<0> st(*world_, options_, ws);
  const double c = st.fullRefresh(q);
  ws.resting = false;
  ws.end_free = c > 0.0;
  ws.end_q = q;
  return c;
}

const ContactCounters& SceneContactModel::counters(const ContactWorkspace& ws) {
  const auto* w = dynamic_cast<const SceneContactWorkspace*>(&ws);
  checkArgument(w != nullptr, "SceneContactModel::counters: not a SceneContactModel workspace");
  return w->counters;
}

long SceneContactModel::narrowPhaseCalls(const ContactWorkspace& ws) {
  const auto* w = dynamic_cast<const SceneContactWorkspace*>(&ws);
  checkArgument(w != nullptr,
                "SceneContactModel::narrowPhaseCalls: not a SceneContactModel workspace");
  return w->cw.narrowPhaseCalls();
}

}  // namespace imitate

namespace imitate {

int SceneContactModel::linkCount() const { return world_->clearanceCount(); }

void SceneContactModel::linkClearances(ContactWorkspace& base,
                                       const Eigen::Ref<const Eigen::VectorXd>& q, double horizon,
                                       bool penetration_depth,
                                       Eigen::Ref<Eigen::VectorXd> out) const {
  SceneContactWorkspace& ws = cast(base, world_.get());
  checkSize("SceneContactModel::linkClearances q", ws.n, q.size());
  world_->linkClearances(q, ws.cw, horizon, penetration_depth, out,
                         QueryOptions{options_.cull, options_.closed_form});
}

bool SceneContactModel::collides(ContactWorkspace& base,
                                 const Eigen::Ref<const Eigen::VectorXd>& q) const {
  SceneContactWorkspace& ws = cast(base, world_.get());
  checkSize("SceneContactModel::collides q", ws.n, q.size());
  return world_->collides(q, ws.cw, QueryOptions{options_.cull, options_.closed_form});
}

double SceneContactModel::displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                                            const Eigen::Ref<const Eigen::VectorXd>& to) const {
  return world_->displacementBound(from, to);
}

}  // namespace imitate
