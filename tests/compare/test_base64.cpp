// Base64 against the test vectors of RFC 4648 §10.
#include <gtest/gtest.h>

#include <rasterpipe/compare/base64.hpp>

namespace rasterpipe::compare {
namespace {

TEST(Base64, Rfc4648TestVectors) {
    EXPECT_EQ(encodeBase64(""), "");
    EXPECT_EQ(encodeBase64("f"), "Zg==");
    EXPECT_EQ(encodeBase64("fo"), "Zm8=");
    EXPECT_EQ(encodeBase64("foo"), "Zm9v");
    EXPECT_EQ(encodeBase64("foob"), "Zm9vYg==");
    EXPECT_EQ(encodeBase64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(encodeBase64("foobar"), "Zm9vYmFy");
}

TEST(Base64, HighBytes) {
    EXPECT_EQ(encodeBase64(std::string("\xff\xfe\x00", 3)), "//4A");
}

}  // namespace
}  // namespace rasterpipe::compare
