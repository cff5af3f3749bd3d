#pragma once
/// The quasi-static mode solver (MECHANICS.md sections 3 and 5): the twist of an object that a
/// rigid pusher touches at several points, by exact case analysis over the contact modes.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>

#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::mechanics {

/// Most contacts the twist solver takes at once (after merging a line contact into its two
/// ends); the case analysis costs up to 4^k small solves.
inline constexpr int kMaxSimulatedContacts = 6;

/// The quasi-static twist of one step.
struct QuasiStaticSolution {
  Twist twist;  ///< (vx, vy, omega) about the COF, object frame, per unit push travel
  std::array<ContactMode, kMaxSimulatedContacts> modes{};  ///< modes[i] of contacts[i]
};

/// The object's twist when a rigid pusher moving with v_p (object frame) touches it at
/// `contacts` (r from the COF, n unit from the pusher into the object): with M = diag(1, 1, c^2),
/// M V = sum_i (lambda_n_i J_n_i + lambda_t_i J_t_i), normal velocity u_n_i >= 0 complementary
/// to lambda_n_i >= 0, and Coulomb friction with coefficient mu (sliding along the friction-cone
/// edge that opposes the slip). Exact case analysis: the first consistent mode assignment, in
/// the order all contacts in their preferred mode (sticking; separating where v_p . n_i <= 0),
/// then fewer contacts out of it, fewer of them separating (or sticking) first. Several
/// assignments can be consistent (frictional indeterminacy); the order decides. std::nullopt
/// when none is consistent (jammed). Throws std::invalid_argument for more than
/// kMaxSimulatedContacts contacts. Modes follow PointPushResponse: kSlidingPlus is the edge
/// f = n + mu t (the object slides along -t relative to the pusher).
/// Each assignment is a small linear system in the friction-cone coefficients: one or two
/// unknowns far from singular (a single contact, most simulator steps) in closed form, the
/// others by a complete orthogonal decomposition that also decides their rank.
std::optional<QuasiStaticSolution> SolveQuasiStaticTwist(std::span<const PointContact> contacts,
                                                         const Eigen::Vector2d& v_p, double mu,
                                                         const LimitSurface& ls);

}  // namespace pushgrasp::mechanics
