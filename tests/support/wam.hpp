#pragma once
// The robot this project ships (data/robots/wam/wam7.urdf), loaded for tests, and the Barrett
// WAM's published standard DH parameters, to check its kinematics against by hand.

#include <array>
#include <filesystem>

#include "robot/urdf_loader.hpp"

namespace pushgrasp::testing {

inline std::filesystem::path WamFolder() { return std::filesystem::path(PUSHGRASP_SOURCE_DATA_DIR) / "robots" / "wam"; }

inline robot::RobotModel LoadWam() {
  return robot::LoadUrdf(WamFolder() / "wam7.urdf", {{{"wam_description", WamFolder()}}, {}}).model;
}

/// Standard DH rows (a, alpha, d) of the WAM's joints 1-7 (Barrett's WAM manual).
struct DhRow {
  double a, alpha, d;
};
inline constexpr std::array<DhRow, 7> kWamDh = {{{0, -M_PI / 2, 0},
                                                 {0, M_PI / 2, 0},
                                                 {0.045, -M_PI / 2, 0.55},
                                                 {-0.045, M_PI / 2, 0},
                                                 {0, -M_PI / 2, 0.3},
                                                 {0, M_PI / 2, 0},
                                                 {0, 0, 0.06}}};

/// prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i): the base to DH frame 7 (the WAM's tool flange).
inline Eigen::Isometry3d WamDhPose(const Eigen::VectorXd& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < kWamDh.size(); ++i) {
    const DhRow& r = kWamDh[i];
    pose = pose * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], Eigen::Vector3d::UnitZ()) *
           Eigen::Translation3d(r.a, 0, r.d) * Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX());
  }
  return pose;
}

}  // namespace pushgrasp::testing
