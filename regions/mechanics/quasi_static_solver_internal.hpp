#pragma once
/// The mode solver as the push simulator drives it: contacts pre-multiplied into wrench rows,
/// mode assignments packed into integers, and a warm start from the previous step's modes.
/// Not public API.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>

#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::mechanics::internal {

/// Contact modes as 2-bit codes; a mode assignment packs one code per contact.
enum ModeCode : std::uint32_t { kStick = 0, kSlidePlus = 1, kSlideMinus = 2, kSeparate = 3 };

/// The code of contact i in a packed assignment.
inline std::uint32_t ModeAt(std::uint32_t assignment, int i) { return (assignment >> (2 * i)) & 3u; }

ContactMode ToContactMode(std::uint32_t code);

/// One contact as the solver sees it: the wrench rows J_n, J_t (J . V is the contact point's
/// velocity along n, t) and the pusher velocity's components along n and t.
struct SolverContact {
  Eigen::Vector3d jn, jt;
  double vn, vt;
};

/// The contact at r (from the COF) with unit normal n, pushed with v_p (all object frame).
SolverContact MakeSolverContact(const Eigen::Vector2d& r, const Eigen::Vector2d& n, const Eigen::Vector2d& v_p);

struct SolvedModes {
  Twist twist;
  std::uint32_t assignment;
};

/// The first consistent mode assignment, trying `warm` (the previous step's modes) first. Each
/// contact's preferred mode is sticking, or separating where the pusher does not move into the
/// object (v_p . n <= 0: with a small c and a long lever friction can also hold such a contact
/// closed, and the pushing model takes the separating answer there); the other assignments are
/// tried in SolveQuasiStaticTwist's order relative to the preferred one. inv_c2 = 1 / c^2.
std::optional<SolvedModes> SolveModes(std::span<const SolverContact> contacts, double mu, double inv_c2,
                                      std::optional<std::uint32_t> warm);

}  // namespace pushgrasp::mechanics::internal
