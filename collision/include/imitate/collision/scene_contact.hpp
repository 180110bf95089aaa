// The ContactModel the rollout uses (core/contact_model.hpp), backed by a CollisionWorld.
//
// Every step's motion is checked along its sweep, not only at its end, so a fast step cannot
// tunnel through a thin obstacle. Most steps cost no collision query at all: the workspace
// caches per-link clearances, and a step whose every point provably moves less than the cached
// clearance (lever-arm bound: a joint move dq moves link i by at most sum_j L(i, j) |dq_j|, see
// CollisionWorld::leverArms) is free. Otherwise the clearance is refreshed at the step's end
// (exact closed forms, FCL only where none exists); only near an obstacle are sub-postures of
// the sweep checked, at most `sweep_resolution` of point motion apart, and a block is located
// by bisection.
//
// Modes:
//   block    the arm stops at its last free sub-posture (step returns that fraction, contact set
//            when the step was cut); the paper's simulation, where the arm cannot pass through.
//   penalty  the arm passes through (step returns 1); contact is set when any sweep sample
//            penetrates and `penetration` is the depth at the step's end.
//   ghost    the arm passes through and contact is never set; only the clearance is reported.
//
// StepContact::clearance is the signed distance at the posture the arm ends at when that is
// below `exact_band`; above the band it is a lower bound that is itself above the band, so the
// minimum over a rollout is exact whenever it is below the band. The default band 0 keeps the
// cheap path cheap: clearances are exact in penetration and where a block stopped the arm, and
// elsewhere non-negative lower bounds; raise it (e.g. to 0.01) where clearances near obstacles
// matter, at the price of a refresh for every step inside the band. Penalty and ghost only: when
// the sweep passed through an obstacle that the end posture has already left, the clearance is
// instead the (non-positive) signed distance of the first sweep sample found inside, so a
// pass-through always shows in the clearance.
#pragma once

#include <memory>
#include <string>

#include "imitate/collision/collision_world.hpp"
#include "imitate/core/contact_model.hpp"

namespace imitate {

enum class ContactMode { kBlock, kPenalty, kGhost };

/// "block", "penalty" or "ghost".
const char* contactModeName(ContactMode mode);
/// Inverse of contactModeName; throws InputError listing the valid names for an unknown one.
ContactMode parseContactMode(const std::string& name);

struct ContactOptions {
  ContactMode mode = ContactMode::kBlock;
  /// Largest link-point displacement between two checked sub-postures of a sweep [m]. Only an
  /// obstacle thinner than this minus twice the link's radius could be passed through unseen:
  /// with the HOAP-3 radii (2 cm and more), none.
  double sweep_resolution = 0.005;
  bool cull = true;  ///< bounding-volume culling in every query (never changes an answer)
  /// Let exact closed forms settle pairs before FCL is asked (QueryOptions::closed_form).
  bool closed_form = true;
  /// Block: the arm stops within this much largest point displacement of the first contact [m]
  /// (the bisection's tolerance).
  double contact_tolerance = 1e-4;
  /// StepContact::clearance is exact below this [m] (see the header comment); a larger band
  /// costs more clearance refreshes near obstacles.
  double exact_band = 0.0;
  /// A clearance refresh computes exact distances for pairs closer than this many times the
  /// step's largest point displacement (or exact_band), so the cache also covers the next steps.
  /// 5 (callgrind, 64 rollouts): the Panda's start 23 costs 2.73x the unchecked rollout's
  /// instructions against 2.94x at 3, every other start within 1% of 3's; answers do not depend
  /// on it (only the refresh counts and the lower bounds above exact_band do).
  double refresh_steps = 5.0;
  /// Safety margin of the clearance certificates [m], above FCL's distance error.
  double certify_margin = 1e-5;
  /// When the lever bound cannot prove a step free, try the directional certificate before a
  /// refresh: the separating planes between each near link and obstacle at the cache posture
  /// (CollisionWorld::linkPlanes) and how fast the step moves the link toward each, to first
  /// order plus a bounded remainder. A link gliding past an obstacle moves little toward it, so
  /// near obstacles most steps need no refresh. Answers do not depend on it (only the refresh
  /// counts and the lower bounds above exact_band do).
  bool plane_certificate = true;
  /// The directional certificate is tried only in worlds with at most this many clearance
  /// entries (CollisionWorld::clearanceCount(): links and self pairs), as it needs the
  /// per-entry lever bound of every entry first. Measured (callgrind, instructions per rollout,
  /// 64 rollouts): the HOAP-3's 3 links on the paper scene gain (start 18: 481k -> 430k), the
  /// Panda's 41 entries (13 links, 28 self pairs) lose at its slowest start (23: 614k -> 677k),
  /// so the Panda does without it.
  int plane_max_entries = 8;
  /// When a cache fails on a step, refresh it first ahead of the arm: at the step's end plus
  /// this times the steps the failed cache proved free, times the step (at most ahead_steps
  /// steps), so that the new cache is centred on the coming steps instead of starting at them.
  /// If the cache made ahead does not prove the step free, or later serves fewer steps than it
  /// was made ahead by (the arm closed in on an obstacle or turned), the step's end is refreshed
  /// as without it, and so is the next failure's. 0: at the step's end only. Answers do not
  /// depend on it. Measured (min of 2-3 runs, alternated): the Panda's start 23 36.6 -> 33 us,
  /// starts 1 and 12 +6%; with the directional certificate, the HOAP-3's starts 13-23 on the
  /// paper scene -5 to -7.5%, starts 1-7 +5-6%, all starts -2.5% (the certificate's remainder
  /// grows with the square of the joints' moves from the cache posture, so a cache centred on the
  /// coming steps serves more of them).
  double refresh_ahead = 0.25;
  double ahead_steps = 8.0;  ///< the most steps ahead refresh_ahead goes
  bool isValid(std::string* error) const;
};

/// What a workspace's steps did (for tests and benchmarks).
struct ContactCounters {
  long steps = 0;            ///< step() calls
  long certified = 0;        ///< steps proved free by the cached clearance, with no query
  long plane_certified = 0;  ///< of those, the steps only the separating planes proved free
  long refreshes = 0;        ///< clearance refreshes (bounds, closed forms, FCL where needed)
  long samples = 0;  ///< sub-postures checked with a collide query (sweep, probe, bisection)
  long cuts = 0;     ///< steps a block cut short
  long ahead_refreshes = 0;  ///< of the refreshes, those ahead of the arm (refresh_ahead)
};

class SceneContactModel : public ContactModel {
 public:
  /// Throws std::invalid_argument for a null world or invalid options.
  explicit SceneContactModel(std::shared_ptr<const CollisionWorld> world,
                             const ContactOptions& options = {});

  std::unique_ptr<ContactWorkspace> makeWorkspace() const override;
  /// See the header comment. `from` and `to` have dim n [rad]; `ws` must come from
  /// makeWorkspace() of a model on the same world. Allocation-free in our code (FCL allocates
  /// small solver objects inside each narrow-phase call).
  double step(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
              const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) const override;
  /// Exact signed distance of posture q (dim n, rad) to the nearest obstacle [m].
  double clearance(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  bool blocks() const override { return options_.mode == ContactMode::kBlock; }
  /// The world's links.
  int linkCount() const override;
  /// CollisionWorld::linkClearances with this model's query switches (cull, closed_form).
  void linkClearances(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      double horizon, bool penetration_depth,
                      Eigen::Ref<Eigen::VectorXd> out) const override;
  /// CollisionWorld::collides with this model's query switches.
  bool collides(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  /// The lever-arm bound, CollisionWorld::displacementBound.
  double displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                           const Eigen::Ref<const Eigen::VectorXd>& to) const override;

  const CollisionWorld& world() const { return *world_; }
  const ContactOptions& options() const { return options_; }
  /// Counters of a workspace made by a SceneContactModel.
  static const ContactCounters& counters(const ContactWorkspace& ws);
  /// FCL calls made with a workspace made by a SceneContactModel.
  static long narrowPhaseCalls(const ContactWorkspace& ws);

 private:
  std::shared_ptr<const CollisionWorld> world_;
  ContactOptions options_;
};

}  // namespace imitate
