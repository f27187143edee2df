// The `rasterpipe orient` contract, tested on the built tool: human table and gimbal-lock
// warning, --to, --json, --batch line-for-line answers with 17-significant-digit numbers
// that round-trip, per-line errors, and the exit codes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/spec.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

struct Result {
    int exitCode = -1;
    std::string out, err;
};

std::string readFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

std::string shellQuote(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) {
        if (c == '\'') {
            quoted += "'\\''";
        } else {
            quoted += c;
        }
    }
    quoted += "'";
    return quoted;
}

struct Invocation {
    std::vector<std::string> args;
    std::string input;
};

// Runs `rasterpipe orient ARGS` with `input` on stdin, for every invocation at once (the tool
// links image libraries that take about a second to load; in parallel that cost is paid once).
std::vector<Result> orientAll(const std::vector<Invocation>& invocations) {
    static int counter = 0;
    std::vector<std::string> bases;
    std::string script;
    for (const Invocation& invocation : invocations) {
        // Built with += : GCC 12 at -O3 misreports -Wrestrict for "literal" + std::string.
        std::string base = RASTERPIPE_BINARY_DIR;
        base += "/orient_cli_test_";
        base += std::to_string(getpid());
        base += "_";
        base += std::to_string(counter++);
        std::ofstream(base + ".in", std::ios::binary) << invocation.input;
        script += "( ";
        script += shellQuote(RASTERPIPE_EXECUTABLE);
        script += " orient";
        for (const std::string& arg : invocation.args) {
            script += " ";
            script += shellQuote(arg);
        }
        script += " < " + base;
        script += ".in > " + base;
        script += ".out 2> " + base;
        script += ".err; echo $? > " + base;
        script += ".rc ) & ";
        bases.push_back(base);
    }
    script += "wait";
    std::string command = "sh -c " + shellQuote(script);
    EXPECT_EQ(std::system(command.c_str()), 0);
    std::vector<Result> results;
    for (const std::string& base : bases) {
        Result result;
        std::string rc = readFile(base + ".rc");
        result.exitCode = rc.empty() ? -1 : std::stoi(rc);
        result.out = readFile(base + ".out");
        result.err = readFile(base + ".err");
        for (const char* suffix : {".in", ".out", ".err", ".rc"}) std::remove((base + suffix).c_str());
        results.push_back(result);
    }
    return results;
}

Result orient(const std::vector<std::string>& args, const std::string& input = "") {
    return orientAll({{args, input}})[0];
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::stringstream stream(text);
    for (std::string line; std::getline(stream, line);) result.push_back(line);
    return result;
}

std::string specOf(const std::string& representation, const nlohmann::json& values) {
    std::string spec = representation + ":";
    for (std::size_t i = 0; i < values.size(); ++i) {
        char buffer[40];
        std::snprintf(buffer, sizeof buffer, "%.17g", values[i].get<double>());
        if (i > 0) spec += ",";
        spec += buffer;
    }
    return spec;
}

}  // namespace

TEST(OrientCli, HumanTableAndGimbalLockWarning) {
    std::vector<Result> results = orientAll({{{"fixed-xyz:0,90,0"}, ""}, {{"fixed-xyz:10,20,30", "--to", "quat,euler-zyx"}, ""}});
    Result r = results[0];
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"matrix", "quat", "axis-angle", "expmap", "fixed-xyz", "fixed-zyz", "euler-xyz", "euler-zxz"})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
    EXPECT_NE(r.err.find("gimbal lock"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("difference"), std::string::npos) << r.err;
    // --to chooses rows; far from lock there is no warning.
    r = results[1];
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("quat"), std::string::npos);
    EXPECT_NE(r.out.find("euler-zyx"), std::string::npos);
    EXPECT_EQ(r.out.find("matrix"), std::string::npos);
    EXPECT_EQ(r.err, "");
}

TEST(OrientCli, JsonMatchesHandComputedValues) {
    Result r = orient({"axis-angle:90,0,0,1", "--to", "matrix,quat,axis-angle,expmap,fixed-xyz", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    std::vector<double> matrix = j["matrix"];
    EXPECT_EQ(matrix, (std::vector<double>{0, -1, 0, 1, 0, 0, 0, 0, 1}));  // x ↦ y, exact at 90°
    std::vector<double> quat = j["quat"];
    // cos 45° = sin 45° exactly (degree_trig.hpp); normalization may move both by an ulp.
    EXPECT_EQ(quat[0], quat[3]);
    EXPECT_DOUBLE_EQ(quat[0], std::sqrt(0.5));
    EXPECT_EQ(j["axis-angle"], (nlohmann::json{90, 0, 0, 1}));
    std::vector<double> expmap = j["expmap"];
    EXPECT_NEAR(expmap[2], std::numbers::pi / 2, 1e-15);
    EXPECT_EQ(j["fixed-xyz"], (nlohmann::json{0, 0, 90}));
    EXPECT_EQ(lines(r.out).size(), 1u);
}

TEST(OrientCli, BadCommandLinesExitTwo) {
    std::vector<Result> results = orientAll({
        {{"fixed-abc:1,2,3"}, ""},
        {{"quat:0,0,0,0"}, ""},
        {{"fixed-xyz:1,2,3", "--to", "bogus"}, ""},
        {{}, ""},
        {{"--frobnicate"}, ""},
        {{"fixed-xyz:1,2,3", "quat:1,0,0,0"}, ""},
        {{"--batch", "fixed-xyz:1,2,3"}, ""},
        {{"--batch", "--json"}, ""},
        {{"--help"}, ""},
    });
    EXPECT_EQ(results[0].exitCode, 2);
    EXPECT_EQ(results[0].err.rfind("rasterpipe orient: fixed-abc:1,2,3: unknown axis order 'abc'", 0), 0u) << results[0].err;
    EXPECT_EQ(results[0].out, "");
    EXPECT_EQ(results[1].exitCode, 2);
    EXPECT_EQ(results[1].err.rfind("rasterpipe orient: quat:0,0,0,0: ", 0), 0u) << results[1].err;
    for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(results[i].exitCode, 2) << i;
    EXPECT_EQ(results[8].exitCode, 0);
    EXPECT_NE(results[8].out.find("--batch"), std::string::npos);
}

TEST(OrientCli, BatchAnswersEveryLineAndKeepsGoing) {
    std::string input =
        "{\"from\": \"fixed-xyz:0,90,0\", \"to\": [\"matrix\", \"fixed-xyz\"]}\n"
        "\n"
        "not json\n"
        "{\"from\": \"quat:0,0,0,0\", \"to\": [\"matrix\"]}\n"
        "{\"from\": \"matrix:1,0,0,0,1,0,0,0,-1\", \"to\": [\"quat\"]}\n"
        "{\"from\": \"matrix:1,0,0,0,1,0,0,0,1.1\", \"to\": [\"quat\"]}\n"
        "{\"from\": \"euler-xyz:1,2,3\", \"to\": [\"fixed-qrs\"]}\n"
        "{\"from\": \"fixed-xyz:nan,0,0\", \"to\": [\"quat\"]}\n"
        "{\"op\": \"compose\", \"a\": \"fixed-xyz:0,0,90\", \"b\": \"fixed-xyz:90,0,0\", \"to\": [\"matrix\"], \"id\": 42}\n"
        "{\"op\": \"slerp\", \"a\": \"quat:1,0,0,0\", \"b\": \"axis-angle:270,0,0,1\", \"t\": 0.5, \"to\": [\"axis-angle\"]}\n"
        "{\"op\": \"slerp\", \"a\": \"quat:1,0,0,0\", \"b\": \"quat:0,1,0,0\", \"to\": [\"quat\"]}\n"
        "{\"op\": \"twist\", \"a\": \"quat:1,0,0,0\", \"b\": \"quat:1,0,0,0\"}\n"
        "[1, 2]\n"
        "{\"from\": \"quat:1,0,0,0\", \"to\": [\"quat\"], \"tо\": 1}\n"
        "{\"from\": \"axis-angle:180,0,0,-1\", \"to\": [\"quat\", \"axis-angle\", \"expmap\"]}\r\n"
        "{\"from\": \"quat:1,0,0,0\"}";  // no final newline: still a line
    Result r = orient({"--batch"}, input);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), 16u) << r.out;
    std::vector<nlohmann::json> j;
    for (const std::string& line : out) j.push_back(nlohmann::json::parse(line));
    EXPECT_EQ(j[0]["matrix"], (nlohmann::json{0, 0, 1, 0, 1, 0, -1, 0, 0}));
    EXPECT_EQ(j[0]["fixed-xyz"], (nlohmann::json{0, 90, 0}));
    for (int bad : {1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13}) EXPECT_TRUE(j[bad].contains("error")) << bad << " " << out[bad];
    EXPECT_NE(j[4]["error"].get<std::string>().find("reflection"), std::string::npos);
    EXPECT_NE(j[6]["error"].get<std::string>().find("to[0]"), std::string::npos);
    EXPECT_EQ(j[8]["id"], 42);
    EXPECT_EQ(j[8]["matrix"], (nlohmann::json{0, 0, 1, 1, 0, 0, 0, 1, 0}));  // Rz(90) Rx(90), by hand
    std::vector<double> halfway = j[9]["axis-angle"];
    EXPECT_NEAR(halfway[0], 45, 1e-12);
    EXPECT_EQ(halfway[3], -1);
    EXPECT_EQ(j[14]["quat"], (nlohmann::json{0, 0, 0, 1}));
    EXPECT_EQ(j[14]["axis-angle"], (nlohmann::json{180, 0, 0, 1}));
    EXPECT_EQ(j[15].size(), allRepresentations().size());  // no "to": every representation
}

TEST(OrientCli, BatchNumbersHaveSeventeenDigitsAndRoundTripEveryRepresentation) {
    RandomRotations random;
    std::string input;
    std::vector<Mat3d> expected;
    std::string everything = "[";
    for (const Representation& representation : allRepresentations())
    {
        if (everything.size() > 1) everything += ",";
        everything += "\"";
        everything += representationName(representation);
        everything += "\"";
    }
    everything += "]";
    for (int i = 0; i < 200; ++i) {
        Quaterniond q = random.quaternion();
        char spec[200];
        std::snprintf(spec, sizeof spec, "quat:%.17g,%.17g,%.17g,%.17g", q.s, q.v.x, q.v.y, q.v.z);
        expected.push_back(quaternionToMatrix(q));
        input += "{\"from\": \"";
        input += spec;
        input += "\", \"to\": ";
        input += everything;
        input += "}\n";
    }
    // Gimbal lock, 1e-7° from it, 180°, tiny.
    for (const char* spec : {"fixed-xyz:10,90,20", "fixed-xyz:10,89.9999999,20", "euler-zxz:10,0.0000001,20",
                             "euler-zxz:10,180,20", "axis-angle:180,1,2,3", "axis-angle:1e-9,1,2,3"}) {
        expected.push_back(parseOrientationSpec(spec));
        input += "{\"from\": \"";
        input += spec;
        input += "\", \"to\": ";
        input += everything;
        input += "}\n";
    }
    Result r = orient({"--batch"}, input);
    ASSERT_EQ(r.exitCode, 0);
    std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), expected.size());
    // Every number is printed exactly as %.17g prints it (17 significant digits, trailing
    // zeros dropped), so it reads back to the same double.
    for (std::size_t i = 0; i < out.size(); ++i) {
        nlohmann::json j = nlohmann::json::parse(out[i]);
        ASSERT_FALSE(j.contains("error")) << out[i];
        for (auto it = j.begin(); it != j.end(); ++it) {
            for (const auto& value : *it) {
                char buffer[40];
                std::snprintf(buffer, sizeof buffer, "%.17g", value.get<double>());
                EXPECT_NE(out[i].find(buffer), std::string::npos) << buffer << " in " << out[i];
            }
            // Each representation's numbers give the same rotation back.
            Mat3d back = parseOrientationSpec(specOf(it.key(), *it));
            EXPECT_LT(maxDifference(back, expected[i]), 1e-12) << it.key() << " line " << i;
        }
    }
}

TEST(OrientCli, BatchLerpInARepresentationAndNlerp) {
    std::string input =
        "{\"op\": \"lerp\", \"in\": \"fixed-xyz\", \"a\": \"fixed-xyz:0,90,0\", \"b\": \"fixed-xyz:90,0,90\", \"t\": 0.5, \"to\": [\"fixed-xyz\"]}\n"
        "{\"op\": \"nlerp\", \"a\": \"axis-angle:0,1,0,0\", \"b\": \"axis-angle:120,0,0,1\", \"t\": 0.25, \"to\": [\"axis-angle\"]}\n"
        "{\"op\": \"lerp\", \"in\": \"expmap\", \"a\": \"expmap:0,0,0.5\", \"b\": \"expmap:0,0,1.5\", \"t\": 0.5, \"to\": [\"expmap\"]}\n"
        "{\"op\": \"lerp\", \"in\": \"matrix\", \"a\": \"quat:1,0,0,0\", \"b\": \"quat:0,1,0,0\", \"t\": 0.5}\n"
        "{\"op\": \"lerp\", \"a\": \"quat:1,0,0,0\", \"b\": \"quat:0,1,0,0\", \"t\": 0.5}\n"
        "{\"op\": \"slerp\", \"in\": \"expmap\", \"a\": \"quat:1,0,0,0\", \"b\": \"quat:0,1,0,0\", \"t\": 0.5}\n";
    Result r = orient({"--batch"}, input);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), 6u) << r.out;
    std::vector<nlohmann::json> j;
    for (const std::string& line : out) j.push_back(nlohmann::json::parse(line));
    // The notes' naive path: halfway between (0, 90, 0) and (90, 0, 90) is (45, 45, 45).
    std::vector<double> fixed = j[0]["fixed-xyz"];
    for (double angle : fixed) EXPECT_NEAR(angle, 45, 1e-12);
    // nlerp of 0° → 120° about z at t = ¼: 2 atan2(¼ sin 60°, ¾ + ¼ cos 60°) = 27.7958°,
    // less than slerp's 30°.
    std::vector<double> aa = j[1]["axis-angle"];
    const double pi = std::numbers::pi;
    EXPECT_NEAR(aa[0], 2 * std::atan2(0.25 * std::sin(pi / 3), 0.75 + 0.25 * std::cos(pi / 3)) * 180 / pi, 1e-12);
    std::vector<double> r3 = j[2]["expmap"];
    EXPECT_NEAR(r3[2], 1.0, 1e-15);
    for (int bad : {3, 4, 5}) EXPECT_TRUE(j[bad].contains("error")) << bad << " " << out[bad];
}
