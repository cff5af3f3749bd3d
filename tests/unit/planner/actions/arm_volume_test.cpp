#include "planner/actions/arm_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

/// Whether `volume` holds the point p (a band whose height range and area hold it).
bool Holds(const regions::WorkspaceVolume& volume, const Eigen::Vector3d& p) {
  for (const regions::HeightBand& band : volume.bands()) {
    if (band.z0 <= p.z() && p.z() <= band.z1 && band.area.ContainsPoint(geometry::Vec2(p.x(), p.y()))) return true;
  }
  return false;
}

class ArmVolumeTest : public ::testing::Test {
 protected:
  ArmVolumeTest()
      : scene_(LoadScene(kTestData + "/scenes/actions/lone_can.yaml")),
        env_(MakeActionEnvironment(scene_, LoadRobot(scene_.robot->description))) {}

  /// From home to a configuration turned and bent from it: one long joint-space step.
  std::vector<TimedConfiguration> Motion() const {
    const Eigen::VectorXd home = env_.HomeConfiguration();
    Eigen::VectorXd bent = home;
    bent(0) += 0.6;
    bent(1) = std::clamp(bent(1) + 0.5, env_.arm().chain().Lower()(1), env_.arm().chain().Upper()(1));
    bent(3) = std::clamp(bent(3) + 0.4, env_.arm().chain().Lower()(3), env_.arm().chain().Upper()(3));
    return {{0.0, home}, {2.0, bent}};
  }

  Scene scene_;
  ActionEnvironment env_;
};

// Points of the arm's link meshes at random times of the motion (between and at its
// configurations), within the heights asked for, all lie in the volume.
TEST_F(ArmVolumeTest, HoldsEveryPointOfTheArmAlongTheMotion) {
  const std::vector<TimedConfiguration> tau = Motion();
  const double z_lo = 0.7, z_hi = 1.4;
  const regions::WorkspaceVolume volume = ArmVolumeOuter(env_.arm(), tau, z_lo, z_hi);
  ASSERT_FALSE(volume.IsEmpty());
  const std::vector<geometry::TriangleMesh> meshes = env_.arm().LinkMeshes();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0, outside = 0;
  for (int n = 0; n < 400; ++n) {
    const double t = unit(rng);
    const Eigen::VectorXd q = tau[0].q + (tau[1].q - tau[0].q) * t;
    const std::vector<Eigen::Isometry3d> poses = env_.arm().LinkPoses(q);
    for (std::size_t link = 0; link < meshes.size(); ++link) {
      const geometry::TriangleMesh& mesh = meshes[link];
      for (int i = 0; i < 4 && !mesh.triangles.empty(); ++i) {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(rng() % mesh.triangles.size())];
        double a = unit(rng), b = unit(rng);
        if (a + b > 1) {
          a = 1 - a;
          b = 1 - b;
        }
        const Eigen::Vector3d local = mesh.vertices[static_cast<std::size_t>(tri[0])] +
                                      a * (mesh.vertices[static_cast<std::size_t>(tri[1])] - mesh.vertices[static_cast<std::size_t>(tri[0])]) +
                                      b * (mesh.vertices[static_cast<std::size_t>(tri[2])] - mesh.vertices[static_cast<std::size_t>(tri[0])]);
        const Eigen::Vector3d p = poses[link] * local;
        if (p.z() < z_lo || p.z() > z_hi) continue;
        ++checked;
        if (!Holds(volume, p)) ++outside;
      }
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_EQ(outside, 0);
  // Within the heights asked for (rounded out to 2 cm), and not the whole table.
  for (const regions::HeightBand& band : volume.bands()) {
    EXPECT_GE(band.z0, std::floor(z_lo / 0.02) * 0.02 - 1e-12);
    EXPECT_LE(band.z1, std::ceil(z_hi / 0.02) * 0.02 + 1e-12);
  }
  EXPECT_LT(volume.Footprint().Area(), 1.5);
}

// The check can fail: the arm's points moved 30 cm sideways are mostly outside, and a volume
// over heights the arm never reaches is empty.
TEST_F(ArmVolumeTest, IsNotEverywhere) {
  const std::vector<TimedConfiguration> tau = Motion();
  const regions::WorkspaceVolume volume = ArmVolumeOuter(env_.arm(), tau, 0.7, 1.4);
  const std::vector<geometry::TriangleMesh> meshes = env_.arm().LinkMeshes();
  const std::vector<Eigen::Isometry3d> poses = env_.arm().LinkPoses(tau[1].q);
  int checked = 0, outside = 0;
  for (std::size_t link = 0; link < meshes.size(); ++link) {
    for (const geometry::Vec3& v : meshes[link].vertices) {
      const Eigen::Vector3d p = poses[link] * v + Eigen::Vector3d(0, 0.3, 0);
      if (p.z() < 0.7 || p.z() > 1.4) continue;
      ++checked;
      outside += !Holds(volume, p);
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(outside, checked / 4);
  EXPECT_TRUE(ArmVolumeOuter(env_.arm(), tau, 5.0, 6.0).IsEmpty());
  EXPECT_TRUE(ArmVolumeOuter(env_.arm(), {}, 0.7, 1.4).IsEmpty());
  EXPECT_THROW(ArmVolumeOuter(env_.arm(), tau, 1.4, 0.7), std::invalid_argument);
}

}  // namespace
}  // namespace pushgrasp::planner
