#include "master/system/ssd_reader.hpp"

#include <gtest/gtest.h>

TEST(SystemError, MessageNamesFileAndLine) {
  mowersim::system::SystemError e("a.ssd", 12, "bad");
  EXPECT_STREQ(e.what(), "a.ssd:12: bad");
}
