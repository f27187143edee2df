// The confinement rule (io/file_confinement.hpp), on a folder tree made for each test:
//   ROOT/secret.png, ROOT/scene/model.gltf (the naming file), ROOT/scene/tex/a.png,
//   ROOT/scene/out -> ROOT (a symbolic link inside the folder that leads outside it).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/io/file_confinement.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {
namespace {

namespace fs = std::filesystem;

class Confinement : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("rasterpipe-confinement-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        fs::create_directories(root_ / "scene" / "tex");
        for (const fs::path& p : {root_ / "secret.png", root_ / "scene" / "model.gltf", root_ / "scene" / "tex" / "a.png"})
            std::ofstream(p) << "x";
        fs::create_directory_symlink(root_, root_ / "scene" / "out");
        root_ = fs::canonical(root_);
    }
    void TearDown() override { fs::remove_all(root_); }

    fs::path resolve(const std::string& reference, ReferenceSyntax syntax = ReferenceSyntax::Uri,
                     const FileConfinement& rule = {}) {
        return resolveConfinedReference(reference, syntax, naming(), rule, "images[0].uri");
    }
    // The message of the refusal of `reference` (empty when it is not refused).
    std::string refusal(const std::string& reference, ReferenceSyntax syntax = ReferenceSyntax::Uri) {
        try {
            resolve(reference, syntax);
        } catch (const InputError& error) {
            EXPECT_EQ(error.file(), naming().string());
            EXPECT_EQ(error.place(), "images[0].uri");
            return error.problem();
        }
        return "";
    }
    fs::path naming() const { return root_ / "scene" / "model.gltf"; }
    fs::path root_;
};

TEST_F(Confinement, RelativeReferencesInsideTheFolderResolve) {
    EXPECT_EQ(resolve("tex/a.png"), root_ / "scene" / "tex" / "a.png");
    EXPECT_EQ(resolve("./tex/../tex/a.png"), root_ / "scene" / "tex" / "a.png");
    EXPECT_EQ(resolve("tex%2Fa.png"), root_ / "scene" / "tex" / "a.png");  // %2F decodes to '/'
    EXPECT_EQ(resolve("missing.png"), root_ / "scene" / "missing.png");     // need not exist
    EXPECT_EQ(resolve("my%20texture.png"), root_ / "scene" / "my texture.png");
}

TEST_F(Confinement, EscapesAreRefusedNamingTheReferenceAndTheRule) {
    for (const char* escape : {"../secret.png", "tex/../../secret.png", "%2e%2e/secret.png", "%2E%2E%2Fsecret.png",
                               "out/secret.png"}) {
        std::string problem = refusal(escape);
        EXPECT_NE(problem.find(std::string("'") + escape + "' is refused"), std::string::npos) << problem;
        EXPECT_NE(problem.find("outside " + (root_ / "scene").string()), std::string::npos) << problem;
        EXPECT_NE(problem.find("confinement rule"), std::string::npos) << problem;
        EXPECT_NE(problem.find("--allow-outside"), std::string::npos) << problem;
    }
}

TEST_F(Confinement, AbsolutePathsSchemesAndOddFormsAreRefused) {
    const std::string absolute = (root_ / "scene" / "tex" / "a.png").string();
    EXPECT_NE(refusal(absolute).find("absolute path"), std::string::npos);  // even inside the folder
    EXPECT_NE(refusal("file://" + absolute).find("scheme 'file:'"), std::string::npos);
    EXPECT_NE(refusal("http://example.com/a.png").find("scheme 'http:'"), std::string::npos);
    EXPECT_NE(refusal("HTTPS://example.com/a.png").find("scheme 'https:'"), std::string::npos);
    EXPECT_NE(refusal("//example.com/a.png").find("network-path"), std::string::npos);
    EXPECT_NE(refusal("tex\\a.png").find("backslash"), std::string::npos);
    EXPECT_NE(refusal("a.png?x=1").find("query"), std::string::npos);
    EXPECT_NE(refusal("a%00.png").find("NUL"), std::string::npos);
    EXPECT_NE(refusal("a%2.png").find("two hexadecimal digits"), std::string::npos);
    EXPECT_NE(refusal("a%").find("two hexadecimal digits"), std::string::npos);
}

TEST_F(Confinement, PathSyntaxIsNotPercentDecodedButConfinedAlike) {
    EXPECT_EQ(resolve("tex%2Fa.png", ReferenceSyntax::Path), root_ / "scene" / "tex%2Fa.png");
    EXPECT_NE(refusal("../secret.png", ReferenceSyntax::Path).find("outside"), std::string::npos);
    EXPECT_NE(refusal(root_.string() + "/secret.png", ReferenceSyntax::Path).find("absolute path"), std::string::npos);
}

TEST_F(Confinement, AllowOutsideWidensTheRuleToWhatItNames) {
    FileConfinement folder{{root_}};
    EXPECT_EQ(resolve("../secret.png", ReferenceSyntax::Uri, folder), root_ / "secret.png");
    EXPECT_EQ(resolve(root_.string() + "/secret.png", ReferenceSyntax::Uri, folder), root_ / "secret.png");
    FileConfinement oneFile{{root_ / "secret.png"}};
    EXPECT_EQ(resolve("../secret.png", ReferenceSyntax::Uri, oneFile), root_ / "secret.png");
    // A sibling of the allowed file is still refused, and a scheme always is.
    std::ofstream(root_ / "other.png") << "x";
    EXPECT_THROW(resolve("../other.png", ReferenceSyntax::Uri, oneFile), InputError);
    EXPECT_THROW(resolve("file://" + root_.string() + "/secret.png", ReferenceSyntax::Uri, folder), InputError);
}

TEST(PercentEncoding, DecodesAndDetectsSchemes) {
    EXPECT_EQ(decodePercentEncoding("a%41%62+c", "f", "p"), "aAb+c");  // '+' is not a space in a path
    std::string scheme;
    EXPECT_TRUE(hasUriScheme("Data:image/png;base64,", &scheme));
    EXPECT_EQ(scheme, "data");
    EXPECT_TRUE(hasUriScheme("c:/x"));
    EXPECT_FALSE(hasUriScheme("tex/a:b.png"));  // a colon after a '/' is in a path segment
    EXPECT_FALSE(hasUriScheme("1abc:x"));
    EXPECT_FALSE(hasUriScheme("a.png"));
}

}  // namespace
}  // namespace rasterpipe
