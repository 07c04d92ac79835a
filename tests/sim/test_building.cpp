#include <gtest/gtest.h>
TEST(SimBuilding, Placeholder) {}
