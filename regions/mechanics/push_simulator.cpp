#include "regions/mechanics/push_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "geometry/errors/contract.hpp"
#include "regions/mechanics/contact_geometry_internal.hpp"
#include "regions/mechanics/format_internal.hpp"
#include "regions/mechanics/quasi_static_solver_internal.hpp"

namespace pushgrasp::mechanics {

namespace {

using namespace internal;

/// A twist this close to the pusher's velocity is a rigid translation with it.
constexpr double kRigidTolerance = 1e-10;
/// A gap shrinking slower than this per unit travel is not approaching (free motion).
constexpr double kRecedingRate = -1e-9;
/// Largest rotation per step (rad): a small c spins the object fast, and the step shrinks.
constexpr double kMaxTurnPerStep = 0.02;
/// Most times an adaptive step is shortened and retried.
constexpr int kMaxStepAttempts = 8;

/// The object at `pose`, given cos_t = cos(pose.theta) and sin_t = sin(pose.theta).
Placed Place(const Body& body, const SimulatedPose& pose, double cos_t, double sin_t) {
  return internal::Place(body, Vector2d(pose.x, pose.y), cos_t, sin_t);
}

Placed Place(const Body& body, const SimulatedPose& pose) {
  return Place(body, pose, std::cos(pose.theta), std::sin(pose.theta));
}

// Solver input ---------------------------------------------------------------------------------

/// The contacts as the solver sees them (object frame, r from the COF).
int ToSolverContacts(const Body& body, const Placed& placed, const ContactSet& set,
                     std::array<SolverContact, kMaxSimulatedContacts>& out) {
  const Vector2d v_p = placed.VectorToObject(Vector2d(0, 1));
  for (int i = 0; i < set.count; ++i) {
    const Feature& f = set.contacts[static_cast<std::size_t>(i)];
    const Vector2d r = placed.ToObject(f.core - body.radius * f.normal) - body.cof;
    out[static_cast<std::size_t>(i)] = MakeSolverContact(r, placed.VectorToObject(f.normal), v_p);
  }
  return set.count;
}

/// A mode assignment for `set` taken from the modes of the contacts with the same keys in a
/// previous solve; new contacts get their preferred mode (SolveModes).
std::uint32_t WarmAssignment(const ContactSet& set, std::span<const SolverContact> solver_contacts,
                             const ContactSet& previous, std::uint32_t previous_assignment) {
  std::uint32_t assignment = 0;
  for (int i = 0; i < set.count; ++i) {
    std::uint32_t mode = solver_contacts[static_cast<std::size_t>(i)].vn <= 0 ? kSeparate : kStick;
    for (int j = 0; j < previous.count; ++j) {
      if (previous.contacts[static_cast<std::size_t>(j)].key == set.contacts[static_cast<std::size_t>(i)].key) {
        mode = ModeAt(previous_assignment, j);
        break;
      }
    }
    assignment |= mode << (2 * i);
  }
  return assignment;
}

// Motion ---------------------------------------------------------------------------------------

/// The pose after push travel ds under the constant twist v (about the COF, object frame): the
/// exact SE(2) exponential in the world, then the pusher's displacement (0, ds) taken off.
/// c, s are cos and sin of pose.theta; *c_end, *s_end receive those of the result's theta.
SimulatedPose Advance(const Body& body, const SimulatedPose& pose, double c, double s, const Twist& v, double ds,
                      double* c_end, double* s_end) {
  const double phi = v.z() * ds;
  double sinc, cosc;  // sin(phi) / phi and (1 - cos(phi)) / phi
  if (std::abs(phi) < 1e-4) {
    sinc = 1 - phi * phi / 6;
    cosc = phi / 2 - phi * phi * phi / 24;
  } else {
    sinc = std::sin(phi) / phi;
    cosc = (1 - std::cos(phi)) / phi;
  }
  const Vector2d step_body(ds * (sinc * v.x() - cosc * v.y()), ds * (cosc * v.x() + sinc * v.y()));
  const Vector2d cof_p = Vector2d(pose.x, pose.y) + Vector2d(c * body.cof.x() - s * body.cof.y(), s * body.cof.x() + c * body.cof.y()) +
                         Vector2d(c * step_body.x() - s * step_body.y(), s * step_body.x() + c * step_body.y() - ds);
  const double theta = pose.theta + phi, c1 = std::cos(theta), s1 = std::sin(theta);
  *c_end = c1;
  *s_end = s1;
  return {pose.travel + ds, cof_p.x() - (c1 * body.cof.x() - s1 * body.cof.y()),
          cof_p.y() - (s1 * body.cof.x() + c1 * body.cof.y()), theta};
}

/// Push travel of the free motion (0, -1) until the object touches a part it approaches, by
/// conservative advancement on each part's distance (convex along a translation, so a part whose
/// distance is not decreasing is never touched again); +infinity when it approaches none. Stops
/// early once past `limit`.
double FreeTravelToContact(const Body& body, std::span<const PartData> parts, SimulatedPose pose, double tolerance,
                           double limit) {
  // Newton steps from the convex side converge quadratically for a transverse approach, so the
  // first contact is found to rounding error.
  const double touch = std::min(1e-12, tolerance);
  std::uint64_t excluded = 0;
  std::array<double, kMaxParts> gap, rate;
  rate.fill(0);
  double travel = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    gap.fill(kInfinity);
    const Placed placed = Place(body, {0, pose.x, pose.y - travel, pose.theta});
    ForEachFeature(body, placed, parts, [&](const Feature& f) {
      const auto j = static_cast<std::size_t>(f.part);
      if (excluded >> j & 1u) return;
      const double r = -f.normal.y();  // d gap / d travel under (0, -1)
      if (f.gap < gap[j] - 1e-12) {
        gap[j] = f.gap;
        rate[j] = r;
      } else if (f.gap <= gap[j] + 1e-12) {
        gap[j] = std::min(gap[j], f.gap);
        rate[j] = std::min(rate[j], r);
      }
    });
    double advance = kInfinity;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if ((excluded >> j & 1u) || gap[j] == kInfinity) continue;
      if (rate[j] >= kRecedingRate) {
        excluded |= std::uint64_t{1} << j;
        continue;
      }
      if (gap[j] <= touch) return travel;
      advance = std::min(advance, gap[j] / -rate[j]);
    }
    if (advance == kInfinity) return kInfinity;
    travel += advance;
    if (travel > limit) return travel;
  }
  return travel;
}

/// The largest step (<= ds) before a feature pair that is not in contact would close to half the
/// tolerance, to first order under the twist v.
///
/// With `arrival_step` > 0 (adaptive steps) the pair arrives instead where fixed steps of that
/// length would first find it in contact on average, arrival_step / 2 of travel inside the
/// tolerance (but at most half of it): a slowly closing gap then enters contact at the same
/// travel whatever the step.
///
/// The pairs of a part `features` left out are added to it where that part could arrive
/// within ds (its gap bound over a bound on the speed of the object's points).
double EventLimitedStep(const Body& body, const Placed& placed, std::span<const PartData> parts, FeatureList* features,
                        const Twist& v, double tolerance, double ds, double arrival_step = 0) {
  auto limit = [&](const Feature& f) {
    if (f.gap <= tolerance) return;
    const Vector2d r = placed.ToObject(f.core) - body.cof;
    const Vector2d velocity = placed.VectorToPusher(PointVelocity(v, r)) - Vector2d(0, 1);
    const double closing = -f.normal.dot(velocity);
    if (!(closing > 0)) return;
    const double target = arrival_step > 0 ? tolerance - std::min(tolerance / 2, closing * arrival_step / 2) : tolerance / 2;
    ds = std::min(ds, (f.gap - target) / closing);
  };
  for (const Feature& f : features->features) limit(f);
  const double speed = v.head<2>().norm() + std::abs(v.z()) * body.bounding_radius + 1;
  for (std::size_t c = 0; c < features->culled.size();) {
    const auto [j, bound] = features->culled[c];
    if ((bound - tolerance) / speed >= ds) {
      ++c;
      continue;
    }
    ForEachPartFeature(body, placed, parts[static_cast<std::size_t>(j)], j, [&](const Feature& f) {
      limit(f);
      features->features.push_back(f);
    });
    features->culled.erase(features->culled.begin() + static_cast<std::ptrdiff_t>(c));
  }
  return ds;
}

/// The step (<= ds) at which, interpolating linearly between the step's start and `end`, the
/// first feature pair that was not in contact at the start and penetrates at the end would have
/// arrived as in EventLimitedStep; ds if there is none (see also the halving below).
double ArrivalLimitedStep(const FeatureList& start, const FeatureList& end, double tolerance, double ds,
                          double arrival_step) {
  double limited = ds;
  for (const Feature& f : end.features) {
    if (!(f.gap < 0)) continue;
    bool seen = false;
    for (const Feature& g : start.features) {
      if (g.key != f.key) continue;
      if (g.gap > tolerance) {
        const double closing = (g.gap - f.gap) / ds;
        const double target = tolerance - std::min(tolerance / 2, closing * arrival_step / 2);
        limited = std::min(limited, (g.gap - target) / closing);
      }
      seen = true;
      break;
    }
    // A pair that had no feature at the start (a face turning flush) and penetrates deeper
    // than the tolerance: halve the step.
    if (!seen && f.gap < -tolerance) limited = std::min(limited, ds / 2);
  }
  return limited;
}

/// Translates the object out of every penetrating feature pair along its normal
/// (Gauss-Seidel over the pairs); `features` are the pose's. Returns whether the pose moved.
bool ProjectOutPenetration(const FeatureList& features, SimulatedPose* pose) {
  std::array<Feature, kMaxRawContacts> deep;
  int count = 0;
  for (const Feature& f : features.features) {
    if (f.gap < 0 && count < kMaxRawContacts) deep[static_cast<std::size_t>(count++)] = f;
  }
  Vector2d shift = Vector2d::Zero();
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (int i = 0; i < count; ++i) {
      const Feature& f = deep[static_cast<std::size_t>(i)];
      const double g = f.gap + shift.dot(f.normal);
      if (g < 0) {
        shift -= g * f.normal;
        moved = true;
      }
    }
    if (!moved) break;
  }
  pose->x += shift.x();
  pose->y += shift.y();
  return shift.x() != 0 || shift.y() != 0;
}

bool InCaptureStrip(const Body& body, const Placed& placed, const PusherProfile& pusher, double tolerance) {
  double lo = kInfinity, hi = -kInfinity;
  for (int i = 0; i < body.n; ++i) {
    lo = std::min(lo, placed.v[static_cast<std::size_t>(i)].x());
    hi = std::max(hi, placed.v[static_cast<std::size_t>(i)].x());
  }
  return lo - body.radius >= pusher.capture_x_lo - tolerance && hi + body.radius <= pusher.capture_x_hi + tolerance;
}

// Inputs ---------------------------------------------------------------------------------------

void RequireFinite(const char* what, double value) {
  PUSHGRASP_REQUIRE(std::isfinite(value), std::string("SimulatePush: ") + what + " must be finite, got " + Show(value));
}

/// The first part (in order) that the object at `start` penetrates by more than `tolerance`.
std::optional<PartPenetration> FirstPenetration(const Body& body, std::span<const PartData> parts,
                                                const SimulatedPose& start, double tolerance) {
  const Placed placed = Place(body, start);
  for (std::size_t j = 0; j < parts.size(); ++j) {
    const double gap = SignedGap(body, placed, parts[j], static_cast<int>(j));
    if (gap < -tolerance) return PartPenetration{j, -gap};
  }
  return std::nullopt;
}

// The stepping loop -------------------------------------------------------------------------

/// One push from its start to its outcome: SimulatePush's stepping loop (Run) and the state it
/// carries from step to step. Each method does one job of a step; those that can end the push
/// return its outcome.
class PushRun {
 public:
  PushRun(const Body& body, std::span<const PartData> parts, const PusherProfile& pusher, const PushParameters& params,
          const SimulationOptions& options, const SimulatedPose& start)
      : body_(body),
        parts_(parts),
        pusher_(pusher),
        options_(options),
        mu_(params.mu),
        inv_c2_(1 / (params.c * params.c)),
        tolerance_(options.contact_tolerance),
        travel_end_(start.travel + options.max_travel),
        adaptive_(options.max_step > options.step),
        radius2_(body.bounding_radius * body.bounding_radius),
        h_(options.step),
        pose_(start) {}

  SimulationResult Run() {
    Record();
    if (const auto outcome = SkipFreeTravel()) return Finish(*outcome);
    result_.first_contact_travel = pose_.travel;
    cos_t_ = std::cos(pose_.theta);
    sin_t_ = std::sin(pose_.theta);
    features_.Reserve(body_, parts_.size());
    features_mid_.Reserve(body_, parts_.size());
    features_end_.Reserve(body_, parts_.size());
    while (true) {
      if (const auto outcome = Step()) return Finish(*outcome);
    }
  }

 private:
  /// The previous step, for sizing the next adaptive one.
  struct LastStep {
    bool valid = false;  // a step in contact whose midpoint kept its contacts
    double ds = 0;
    Twist v = Twist::Zero(), v_mid = Twist::Zero();
  };
  /// Where a step under the midpoint twist v_mid ends.
  struct StepEnd {
    double ds = 0;
    Twist v_mid;
    bool mid_solved = false;  // v_mid was solved at the midpoint (else it is the start's twist)
    SimulatedPose pose;
    double cos_t = 0, sin_t = 0;
    bool placed = false;  // placed_end_ and features_end_ hold the end's placement
  };

  /// One iteration of the loop: find the contacts, solve the twist, and either decide the
  /// outcome, skip free travel, or take a step.
  std::optional<PushOutcome> Step() {
    if (!placed_current_) PlaceCurrent();
    placed_current_ = false;
    const ContactSet contacts = FindContacts(body_, features_, parts_, tolerance_);
    if (contacts.count == 0) {
      previous_.count = 0;
      last_.valid = false;
      return SkipFreeTravel();
    }
    const std::optional<SolvedModes> solved = Solve(placed_, contacts, previous_, previous_assignment_);
    if (!solved) return PushOutcome::kJammed;
    previous_ = contacts;
    previous_assignment_ = solved->assignment;
    if (solved->assignment == (1u << (2 * contacts.count)) - 1) return RestUntilReached();
    if (const auto outcome = OutcomeBeforeStep(contacts, solved->twist)) return outcome;
    const StepEnd end = Integrate(contacts, solved->assignment, solved->twist, StepLength(solved->twist));
    Commit(end, solved->twist);
    return std::nullopt;
  }

  /// The twist for `contacts` at `placed`, warm-started from the modes `previous` had in
  /// `previous_assignment`.
  std::optional<SolvedModes> Solve(const Placed& placed, const ContactSet& contacts, const ContactSet& previous,
                                   std::uint32_t previous_assignment) {
    const std::span<const SolverContact> solver_contacts(
        solver_contacts_.data(), static_cast<std::size_t>(ToSolverContacts(body_, placed, contacts, solver_contacts_)));
    return SolveModes(solver_contacts, mu_, inv_c2_,
                      WarmAssignment(contacts, solver_contacts, previous, previous_assignment));
  }

  /// Free travel to the next contact; an outcome when there is none before the travel's end.
  std::optional<PushOutcome> SkipFreeTravel() {
    const double free = FreeTravelToContact(body_, parts_, pose_, tolerance_, travel_end_ - pose_.travel);
    if (free == kInfinity) return PushOutcome::kEscaped;
    if (pose_.travel + free >= travel_end_) {
      MoveFree(travel_end_ - pose_.travel);
      pose_.travel = travel_end_;
      return PushOutcome::kMaxTravel;
    }
    MoveFree(free);
    Record();
    return std::nullopt;
  }

  /// Every contact separates: the object rests in the world until the pusher reaches it again.
  std::optional<PushOutcome> RestUntilReached() {
    last_.valid = false;
    const double free = FreeTravelToContact(body_, parts_, pose_, tolerance_, travel_end_ - pose_.travel);
    if (free == kInfinity) return PushOutcome::kEscaped;
    MoveFree(std::min(free > 0 ? free : options_.step, travel_end_ - pose_.travel));
    PlaceCurrent();
    Project();
    if (AtTravelEnd()) {
      pose_.travel = travel_end_;
      return PushOutcome::kMaxTravel;
    }
    Record();
    return std::nullopt;
  }

  /// The outcome decided before a step under the twist v: moving rigidly with the pusher
  /// (captured, or nothing changes from here on), or at the end of the travel.
  std::optional<PushOutcome> OutcomeBeforeStep(const ContactSet& contacts, const Twist& v) {
    const Vector2d v_p = placed_.VectorToObject(Vector2d(0, 1));
    if ((v.head<2>() - v_p).norm() <= kRigidTolerance && std::abs(v.z()) * body_.bounding_radius <= kRigidTolerance) {
      if (pusher_.Captures() && contacts.touches_palm && InCaptureStrip(body_, placed_, pusher_, tolerance_)) {
        return PushOutcome::kCaptured;
      }
      pose_.travel = travel_end_;
      return PushOutcome::kMaxTravel;
    }
    if (AtTravelEnd()) {
      pose_.travel = travel_end_;
      return PushOutcome::kMaxTravel;
    }
    if (pose_.travel - result_.first_contact_travel > options_.max_travel_after_contact) return PushOutcome::kMaxTravel;
    return std::nullopt;
  }

  /// The next step's length under the twist v: the adaptive or fixed length, cut to the end of
  /// the travel, to kMaxTurnPerStep and to the arrival of new contacts (EventLimitedStep).
  double StepLength(const Twist& v) {
    if (adaptive_) h_ = AdaptiveLength(v);
    double ds = std::min(h_, travel_end_ - pose_.travel);
    if (std::abs(v.z()) * ds > kMaxTurnPerStep) ds = kMaxTurnPerStep / std::abs(v.z());
    return EventLimitedStep(body_, placed_, parts_, &features_, v, tolerance_, ds, adaptive_ ? options_.step : 0);
  }

  /// The trapezoid rule over the previous step (its start twist and v, this step's) against the
  /// midpoint rule it took: both third-order locally, so their difference sizes its error, and
  /// the next step is sized for that difference to be step_error.
  double AdaptiveLength(const Twist& v) const {
    if (!last_.valid) return options_.step;
    const Twist d = 0.5 * (last_.v + v) - last_.v_mid;
    const double error = last_.ds * std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z() * radius2_);
    const double grown = error == 0 ? 2 * h_ : std::min(2 * h_, last_.ds * 0.9 * std::cbrt(options_.step_error / error));
    return std::clamp(grown, options_.step, options_.max_step);
  }

  /// Midpoint rule: the twist re-solved half a step ahead with the step's own contacts drives
  /// the whole step (the start's twist v where the midpoint loses a contact). An adaptive step
  /// longer than `step` is shortened and retried where the midpoint loses a contact, turns too
  /// far, or ends past the arrival of a new contact.
  StepEnd Integrate(const ContactSet& contacts, std::uint32_t assignment, const Twist& v, double ds) {
    StepEnd end;
    for (int attempt = 0;; ++attempt) {
      const std::optional<Twist> v_mid = MidpointTwist(contacts, assignment, v, ds);
      end.ds = ds;
      end.mid_solved = v_mid.has_value();
      end.v_mid = v_mid.value_or(v);
      end.pose = Advance(body_, pose_, cos_t_, sin_t_, end.v_mid, ds, &end.cos_t, &end.sin_t);
      end.placed = false;
      if (!adaptive_ || ds <= options_.step || attempt == kMaxStepAttempts) return end;
      const double shorter = RetryLength(v, &end);
      if (!(shorter < ds)) return end;
      ds = shorter;
    }
  }

  /// The twist solved half a step of length ds ahead under v with the continued `contacts`;
  /// std::nullopt where the midpoint loses one of them or jams.
  std::optional<Twist> MidpointTwist(const ContactSet& contacts, std::uint32_t assignment, const Twist& v, double ds) {
    double cos_mid, sin_mid;
    const SimulatedPose mid = Advance(body_, pose_, cos_t_, sin_t_, v, ds / 2, &cos_mid, &sin_mid);
    const Placed placed_mid = Place(body_, mid, cos_mid, sin_mid);
    features_mid_.Collect(body_, placed_mid, parts_, tolerance_);
    const auto contacts_mid = ContinuedContacts(FindContacts(body_, features_mid_, parts_, tolerance_), contacts);
    if (!contacts_mid) return std::nullopt;
    const auto solved_mid = Solve(placed_mid, *contacts_mid, contacts, assignment);
    if (!solved_mid) return std::nullopt;
    return solved_mid->twist;
  }

  /// The length to retry an adaptive step `end` with (not shorter: keep it), the step starting
  /// under v: `step` where its midpoint lost a contact, the length turning by kConeSlack, or
  /// where a new contact arrives (which places the end).
  double RetryLength(const Twist& v, StepEnd* end) {
    if (!end->mid_solved) return options_.step;
    const double turn_rate = std::max(std::abs(v.z()), std::abs(end->v_mid.z()));
    if (turn_rate * end->ds > kConeSlack) return kConeSlack / turn_rate;
    placed_end_ = Place(body_, end->pose, end->cos_t, end->sin_t);
    features_end_.Collect(body_, placed_end_, parts_, tolerance_);
    end->placed = true;
    return ArrivalLimitedStep(features_, features_end_, tolerance_, end->ds, options_.step);
  }

  /// Moves to the step's end (started under v) and projects out penetration.
  void Commit(const StepEnd& end, const Twist& v) {
    last_ = {end.mid_solved, end.ds, v, end.v_mid};
    pose_ = end.pose;
    cos_t_ = end.cos_t;
    sin_t_ = end.sin_t;
    if (end.placed) {
      placed_ = placed_end_;
      std::swap(features_, features_end_);
    } else {
      PlaceCurrent();
    }
    Project();
    ++result_.steps;
    Record();
  }

  /// Places the pose and collects its feature pairs.
  void PlaceCurrent() {
    placed_ = Place(body_, pose_, cos_t_, sin_t_);
    features_.Collect(body_, placed_, parts_, tolerance_);
  }
  /// Projects the (just placed) pose out of penetration; its placement stays valid unless it
  /// moved.
  void Project() { placed_current_ = !ProjectOutPenetration(features_, &pose_); }

  void MoveFree(double ds) {
    pose_.y -= ds;
    pose_.travel += ds;
  }
  bool AtTravelEnd() const { return travel_end_ - pose_.travel <= 1e-12 * (1 + std::abs(travel_end_)); }

  void Record() {
    if (options_.record_trajectory) result_.trajectory.push_back(pose_);
  }
  SimulationResult Finish(PushOutcome outcome) {
    result_.outcome = outcome;
    result_.final_pose = pose_;
    if (outcome == PushOutcome::kCaptured) result_.capture_travel = pose_.travel;
    if (options_.record_trajectory && result_.trajectory.back().travel != pose_.travel) Record();
    return std::move(result_);
  }

  const Body& body_;
  const std::span<const PartData> parts_;
  const PusherProfile& pusher_;
  const SimulationOptions& options_;
  const double mu_, inv_c2_, tolerance_, travel_end_;
  const bool adaptive_;
  const double radius2_;  // squared bounding radius: weighs rotation in the step error
  double h_;              // the next step's length before limits

  SimulationResult result_;
  SimulatedPose pose_;
  double cos_t_ = 1, sin_t_ = 0;  // of pose_.theta once in contact
  // The pose's placement and feature pairs, kept from the end of the previous step while the
  // pose has not changed since (its penetration projection did not move it).
  Placed placed_;
  FeatureList features_;
  bool placed_current_ = false;
  FeatureList features_mid_, features_end_;  // workspaces of the midpoint and the step's end
  Placed placed_end_;
  ContactSet previous_;  // the previous step's contacts and their modes (the warm start)
  std::uint32_t previous_assignment_ = 0;
  std::array<SolverContact, kMaxSimulatedContacts> solver_contacts_;
  LastStep last_;
};

}  // namespace

void PushParameters::Validate() const {
  using internal::Show;
  PUSHGRASP_REQUIRE(std::isfinite(mu) && mu >= 0, "PushParameters: mu must be finite and >= 0, got " + Show(mu));
  PUSHGRASP_REQUIRE(std::isfinite(c) && c > 0, "PushParameters: c must be finite and > 0, got " + Show(c));
  PUSHGRASP_REQUIRE(cof_offset.allFinite(), "PushParameters: cof_offset must be finite, got " + Show(cof_offset));
}

void SimulationOptions::Validate() const {
  using internal::Show;
  PUSHGRASP_REQUIRE(std::isfinite(step) && step > 0, "SimulationOptions: step must be finite and > 0, got " + Show(step));
  PUSHGRASP_REQUIRE(std::isfinite(contact_tolerance) && contact_tolerance > 0,
                    "SimulationOptions: contact_tolerance must be finite and > 0, got " + Show(contact_tolerance));
  PUSHGRASP_REQUIRE(std::isfinite(max_travel) && max_travel >= 0,
                    "SimulationOptions: max_travel must be finite and >= 0, got " + Show(max_travel));
  PUSHGRASP_REQUIRE(std::isfinite(max_step) && (max_step == 0 || max_step >= step),
                    "SimulationOptions: max_step must be 0 (fixed steps) or finite and >= step " + Show(step) +
                        ", got " + Show(max_step));
  PUSHGRASP_REQUIRE(std::isfinite(step_error) && step_error > 0,
                    "SimulationOptions: step_error must be finite and > 0, got " + Show(step_error));
  PUSHGRASP_REQUIRE(max_travel_after_contact >= 0,
                    "SimulationOptions: max_travel_after_contact must be >= 0, got " + Show(max_travel_after_contact));
}

std::string ToString(PushOutcome outcome) {
  switch (outcome) {
    case PushOutcome::kCaptured: return "captured";
    case PushOutcome::kEscaped: return "escaped";
    case PushOutcome::kJammed: return "jammed";
    case PushOutcome::kMaxTravel: return "max travel";
  }
  return "unknown";
}

std::optional<PartPenetration> StartPenetration(const RoundedPolygon& footprint, const SimulatedPose& start,
                                                const PusherProfile& pusher, double tolerance) {
  footprint.Validate();
  RequireFinite("start.x", start.x);
  RequireFinite("start.y", start.y);
  RequireFinite("start.theta", start.theta);
  PUSHGRASP_REQUIRE(tolerance >= 0, "StartPenetration: tolerance must be >= 0, got " + Show(tolerance));
  return FirstPenetration(MakeBody(footprint, Vec2::Zero()), MakeParts(pusher), start, tolerance);
}

SimulationResult SimulatePush(const ObjectShape& shape, const SimulatedPose& start, const PusherProfile& pusher,
                              const PushParameters& params, const SimulationOptions& options) {
  return SimulatePush(RoundedPolygon::Footprint(shape), start, pusher, params, options);
}

SimulationResult SimulatePush(const RoundedPolygon& footprint, const SimulatedPose& start,
                              const PusherProfile& pusher, const PushParameters& params,
                              const SimulationOptions& options) {
  footprint.Validate();
  params.Validate();
  options.Validate();
  PUSHGRASP_REQUIRE(footprint.Contains(params.cof_offset),
                    "PushParameters: cof_offset " + Show(params.cof_offset) + " lies outside the footprint");
  RequireFinite("start.travel", start.travel);
  RequireFinite("start.x", start.x);
  RequireFinite("start.y", start.y);
  RequireFinite("start.theta", start.theta);
  const Body body = MakeBody(footprint, params.cof_offset);
  const std::vector<PartData> parts = MakeParts(pusher);
  const std::optional<PartPenetration> penetration =
      FirstPenetration(body, parts, start, options.contact_tolerance);
  PUSHGRASP_REQUIRE(!penetration, "SimulatePush: the start pose (" + Show(start.x) + ", " + Show(start.y) + ", " +
                                      Show(start.theta) + ") penetrates pusher.parts[" +
                                      std::to_string(penetration->part) + "] by " + Show(penetration->depth) + " m");
  return PushRun(body, parts, pusher, params, options, start).Run();
}

}  // namespace pushgrasp::mechanics
