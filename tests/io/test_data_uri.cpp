// data: URIs (io/data_uri.hpp) and the JSON nesting scan (io/json_nesting.hpp).
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/io/data_uri.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/json_nesting.hpp>

namespace rasterpipe {
namespace {

std::string problemOf(const std::string& uri) {
    try {
        parseDataUri(uri, "f.gltf", "buffers[0].uri");
    } catch (const InputError& error) {
        EXPECT_EQ(error.place(), "buffers[0].uri");
        return error.problem();
    }
    return "";
}

TEST(DataUri, ParsesMediaTypeAndSize) {
    // RFC 4648 §10 test vectors: "foobar" and its prefixes.
    const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"Zg==", "f"},     {"Zm8=", "fo"},
                                                           {"Zm9v", "foo"}, {"Zm9vYg==", "foob"}, {"Zm9vYmE=", "fooba"},
                                                           {"Zm9vYmFy", "foobar"}, {"Zm9vYg", "foob"}};
    for (auto [encoded, plain] : vectors) {
        const std::string text = std::string("data:Application/Octet-Stream;base64,") + encoded;  // payload views it
        DataUri uri = parseDataUri(text, "f", "p");
        EXPECT_EQ(uri.mediaType, "application/octet-stream");
        EXPECT_EQ(uri.decodedSize, std::string(plain).size()) << encoded;
        std::vector<unsigned char> bytes = decodeBase64(uri.payload);
        EXPECT_EQ(std::string(bytes.begin(), bytes.end()), plain) << encoded;
    }
    EXPECT_EQ(parseDataUri("data:image/png;name=a.png;base64,AAAA", "f", "p").mediaType, "image/png");
    EXPECT_TRUE(isDataUri("DATA:x"));
    EXPECT_FALSE(isDataUri("dat"));
}

TEST(DataUri, RefusesWhatIsNotStrictBase64) {
    EXPECT_NE(problemOf("data:application/octet-stream;base64,AA!A").find("'!' at offset 2"), std::string::npos);
    EXPECT_NE(problemOf("data:application/octet-stream;base64,AA=A").find("'=' at offset 2"), std::string::npos);
    EXPECT_NE(problemOf("data:application/octet-stream;base64,AAAAA").find("truncated"), std::string::npos);
    EXPECT_NE(problemOf("data:application/octet-stream;base64,AA=").find("truncated"), std::string::npos);
    EXPECT_NE(problemOf("data:application/octet-stream,AAAA").find(";base64"), std::string::npos);
    EXPECT_NE(problemOf("data:application/octet-stream;base64").find("not a data: URI"), std::string::npos);
}

TEST(JsonNesting, CountsBracketsOutsideStrings) {
    EXPECT_EQ(jsonNestingDepth(R"({"a": [1, {"b": "[[[[\"[["}]})"), 3u);
    EXPECT_EQ(jsonNestingDepth("1"), 0u);
    std::string deep(kMaxJsonNesting + 1, '[');
    EXPECT_THROW(checkJsonNesting(deep, "deep.json"), InputError);
    EXPECT_NO_THROW(checkJsonNesting(std::string(kMaxJsonNesting, '['), "ok.json"));
}

}  // namespace
}  // namespace rasterpipe
