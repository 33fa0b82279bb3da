#include <gtest/gtest.h>
TEST(Attach, Placeholder) {}
