#include <gtest/gtest.h>

// Placeholder: filled in by the robot issue.
TEST(Placeholder, collision_properties) {}
