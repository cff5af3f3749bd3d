#pragma once
// The hand of data/hands/barrett.yaml, built in code so that region tests need no file.

#include "regions/mechanics/hand_profile.hpp"

namespace pushgrasp::testing {

inline mechanics::HandGeometry BarrettLikeHand() {
  mechanics::HandGeometry hand;
  hand.name = "test";
  hand.palm_width = 0.28;
  hand.finger_radius = 0.012;
  hand.finger_length = 0.09;
  hand.wrist_length = 0.12;
  hand.pushing_height = 0.03;
  for (int i = 0; i <= 8; ++i) hand.apertures.push_back(0.08 + 0.02 * i);
  return hand;
}

}  // namespace pushgrasp::testing
