// Graspable and liftable follow from the hand and the payload: FittingApertures agrees exactly
// with the check that makes PushGraspCapture refuse an aperture the object cannot pass, for
// every shipped object at every aperture of the shipped hand.

#include "planner/object_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "planner/io/hand_file.hpp"
#include "planner/io/scene_file.hpp"
#include "regions/capture_region.hpp"

namespace pushgrasp::planner {
namespace {

namespace fs = std::filesystem;

const fs::path kData = PUSHGRASP_SOURCE_DATA_DIR;
const fs::path kTestData = PUSHGRASP_TEST_DATA_DIR;

/// Whether PushGraspCapture's constructor refuses `aperture` because the object cannot pass.
bool CaptureRefusesTheAperture(const SceneObject& object, const mechanics::HandGeometry& hand, double aperture) {
  try {
    regions::PushGraspCapture capture(object.shape, hand, aperture, PushRanges(object));
    return false;
  } catch (const std::invalid_argument& e) {
    return std::string(e.what()).find("is too small for") != std::string::npos;
  }
}

TEST(FittingApertures, AgreeWithPushGraspCaptureForEveryShippedObject) {
  const mechanics::HandGeometry hand = LoadHand((kData / "hands/barrett.yaml").string());
  int fitting = 0, refused = 0;
  for (const fs::path& file : {kData / "scenes/tabletop.yaml", kData / "scenes/box_goal.yaml",
                               kTestData / "scenes/shelf.yaml", kTestData / "scenes/two_tables.yaml"}) {
    const Scene scene = LoadScene(file.string());
    for (const SceneObject& object : scene.objects) {
      const std::vector<double> apertures = FittingApertures(object.shape, hand);
      for (const double aperture : hand.apertures) {
        const bool fits = std::find(apertures.begin(), apertures.end(), aperture) != apertures.end();
        EXPECT_EQ(fits, !CaptureRefusesTheAperture(object, hand, aperture))
            << file.filename() << " " << object.name << " at aperture " << aperture;
        fits ? ++fitting : ++refused;
      }
      EXPECT_EQ(Graspable(object.shape, hand), !apertures.empty()) << object.name;
    }
  }
  // Both answers occur: the comparison is not vacuous.
  EXPECT_GT(fitting, 0);
  EXPECT_GT(refused, 0);
}

TEST(FittingApertures, ABoxPassesBySide_ACylinderByDiameter) {
  mechanics::HandGeometry hand;
  hand.palm_width = 0.28;
  hand.finger_radius = 0.01;
  hand.finger_length = 0.09;
  hand.wrist_length = 0.1;
  hand.pushing_height = 0.03;
  hand.apertures = {0.06, 0.08, 0.10};
  hand.Validate();
  // A 0.06 m side needs aperture - 0.02 > 0.06: only 0.10.
  EXPECT_EQ(FittingApertures(mechanics::ObjectShape::Box(0.2, 0.06, 0.1), hand), std::vector<double>{0.10});
  // The narrower side counts, in either direction.
  EXPECT_EQ(FittingApertures(mechanics::ObjectShape::Box(0.03, 0.2, 0.1), hand), (std::vector<double>{0.06, 0.08, 0.10}));
  // Radius 0.025: aperture / 2 - 0.035 > 0 from 0.08 on.
  EXPECT_EQ(FittingApertures(mechanics::ObjectShape::Cylinder(0.025, 0.1), hand), (std::vector<double>{0.08, 0.10}));
  EXPECT_TRUE(Graspable(mechanics::ObjectShape::Cylinder(0.025, 0.1), hand));
  EXPECT_FALSE(Graspable(mechanics::ObjectShape::Cylinder(0.045, 0.1), hand));
  EXPECT_FALSE(Graspable(mechanics::ObjectShape::Box(0.2, 0.15, 0.25), hand));
}

TEST(Liftable, NeedsAMovableObjectWithinThePayload) {
  const Scene scene = LoadScene((kData / "scenes/tabletop.yaml").string());
  const SceneObject& can = scene.GoalObject();
  EXPECT_TRUE(Liftable(can, 1.0));
  EXPECT_TRUE(Liftable(can, can.mass));  // at the payload exactly
  EXPECT_FALSE(Liftable(can, can.mass / 2));
  const SceneObject& dumbbell = scene.objects[5];
  ASSERT_EQ(dumbbell.name, "dumbbell");
  EXPECT_FALSE(Liftable(dumbbell, 100.0));  // fixed clutter, whatever the payload
}

}  // namespace
}  // namespace pushgrasp::planner
