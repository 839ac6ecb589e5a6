// InputError keeps its location and its message apart: what() joins them, and a caller that adds
// context or names another location uses message() instead of cutting what() apart.
#include <gtest/gtest.h>

#include "irme/core/error.hpp"

namespace irme {
namespace {

TEST(InputError, KeepsLocationAndMessageApart) {
  const InputError e("/layers/2/modulus", "modulus must be positive and finite (Pa), got inf");
  EXPECT_EQ(e.where(), "/layers/2/modulus");
  EXPECT_EQ(e.message(), "modulus must be positive and finite (Pa), got inf");
  EXPECT_STREQ(e.what(), "/layers/2/modulus: modulus must be positive and finite (Pa), got inf");
  // A message that itself starts with the location is kept whole (nothing is parsed).
  const InputError nested("a.json", "a.json: /x: bad");
  EXPECT_EQ(nested.message(), "a.json: /x: bad");
  EXPECT_STREQ(nested.what(), "a.json: a.json: /x: bad");
}

TEST(InputError, WithoutALocationWhatIsTheMessage) {
  const InputError e("", "no layers");
  EXPECT_EQ(e.where(), "");
  EXPECT_EQ(e.message(), "no layers");
  EXPECT_STREQ(e.what(), "no layers");
}

}  // namespace
}  // namespace irme
