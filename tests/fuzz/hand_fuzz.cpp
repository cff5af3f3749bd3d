// Hand description files (planner/io/hand_file.hpp): refused with located errors, or accepted as
// a hand that passes HandGeometry::Validate() with every size inside the documented range.

#include "geometry/physical_limits.hpp"
#include "planner/io/hand_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pushgrasp;
  const auto loaded = fuzz::Loaded([&] { return planner::ParseHand(fuzz::Text(data, size), "fuzz.yaml"); });
  if (!loaded) return 0;
  const mechanics::HandGeometry& hand = *loaded;
  try {
    hand.Validate();
  } catch (const std::exception& e) {
    fuzz::Finding(std::string("accepted, but HandGeometry::Validate() says: ") + e.what());
  }
  const auto in_range = [](double v) { return fuzz::Within(v, limits::kMinHandSize, limits::kMaxHandSize); };
  fuzz::Check(in_range(hand.palm_width) && in_range(hand.finger_radius) && in_range(hand.finger_length) &&
                  in_range(hand.wrist_length),
              "a hand size out of range");
  fuzz::Check(fuzz::Within(hand.pushing_height, 0, limits::kMaxHandSize), "pushing height out of range");
  for (const double a : hand.apertures) {
    fuzz::Check(in_range(a), "an aperture out of range");
    // Every aperture gives a pusher profile (what every push-grasp builds first).
    fuzz::Loaded([&] { return hand.PushGraspProfile(a); });
  }
  return 0;
}
