// `rasterpipe drift`: the error-considerations experiment of Parent ch. 2 (orientation/
// drift.hpp) run for 1 … N steps, written as a CSV table and a log–log chart, one line per
// update strategy (debug/line_chart.hpp).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <rasterpipe/debug/line_chart.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/orientation/drift.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_timing.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kDriftFooter = R"(Rotates a cube by a fixed small angle N times with each of the notes' update strategies
(transform the data by the delta RM; update the RM by the delta RM; update the angle and
rebuild the RM), each with and without orthonormalization, and measures how far the result
is from the exact rotation by N times the angle (docs/orientation.md, "Error
considerations"). Step counts from 1 to N, ten per decade.

Examples:
  rasterpipe drift --csv drift.csv --chart drift.png
  rasterpipe drift --csv drift.csv --chart drift.png --steps 1000000 --precision double

Exit codes: 0 written, 2 bad input)";

constexpr int kMaxSteps = 10'000'000;
constexpr int kCountsPerDecade = 10;
constexpr int kChartWidth = 820, kChartHeight = 440;

std::vector<int> stepCounts(int most) {
    std::vector<int> counts;
    for (int k = 0;; ++k) {
        int n = static_cast<int>(std::lround(std::pow(10.0, static_cast<double>(k) / kCountsPerDecade)));
        if (n > most) break;
        if (counts.empty() || n != counts.back()) counts.push_back(n);
    }
    if (counts.back() != most) counts.push_back(most);
    return counts;
}

struct DriftOptions {
    std::string csvPath, chartPath;
    int steps = 100000;
    double delta = 1.0;
    bool useFloat = true;
};

int runDrift(const CLI::App& command, const DriftOptions& o);

}  // namespace

CommandRunner defineDriftCommand(CLI::App& command) {
    auto o = std::make_shared<DriftOptions>();
    command.footer(kDriftFooter);
    addValueOption(command, "--csv", "OUT.csv",
                   "the table: steps, strategy (transform-data, update-matrix,\n"
                   "update-angle), orthonormalized (0/1), precision, position error,\n"
                   "orthonormality error (written atomically)",
                   o->csvPath);
    addValueOption(command, "--chart", "OUT.png", "the relative position error against the step count, log-log", o->chartPath);
    addValueOption(command, "--steps", "N", "the largest step count (default 100000, at most 10000000)",
                   [o](const std::string& option, const std::string& text) {
                       o->steps = parsePositiveInt(option, text);
                       if (o->steps > kMaxSteps) throw InputError("", option, "must be at most " + std::to_string(kMaxSteps));
                   });
    addValueOption(command, "--delta", "DEG", "the angle of one step in degrees (default 1)",
                   [o](const std::string& option, const std::string& text) {
                       o->delta = parseDouble(option, text);
                       if (!(std::abs(o->delta) > 0 && std::abs(o->delta) <= 180)) {
                           throw InputError("", option, "must be non-zero and at most 180 degrees");
                       }
                   });
    addChoiceOption<bool>(command, "--precision", "the arithmetic (default float, where the drift shows soonest)",
                          {{"float", true}, {"double", false}}, [o](bool useFloat) { o->useFloat = useFloat; });
    return [&command, o] { return runDrift(command, *o); };
}

namespace {

int runDrift(const CLI::App& command, const DriftOptions& o) {
    rejectExtraWords(command, "drift", "drift takes no positional arguments");
    const std::string& csvPath = o.csvPath;
    const std::string& chartPath = o.chartPath;
    const int steps = o.steps;
    const double delta = o.delta;
    const bool useFloat = o.useFloat;
    if (csvPath.empty() || chartPath.empty()) throw InputError("", "", "give both --csv OUT.csv and --chart OUT.png");
    if (!hasExtension(chartPath, {".png"})) throw InputError(chartPath, "", "the chart must be a .png file");
    for (const std::string& p : {csvPath, chartPath}) {
        std::filesystem::path parent = std::filesystem::path(p).parent_path();
        if (!parent.empty() && !std::filesystem::is_directory(parent)) throw InputError(p, "", "the output directory does not exist");
    }

    struct Variant {
        UpdateStrategy strategy;
        bool orthonormalize;
        std::array<std::uint8_t, 3> rgb;
        const char* id;  // the CSV's strategy column: no commas, no spaces
    };
    const Variant variants[] = {
        {UpdateStrategy::TransformData, false, {240, 90, 80}, "transform-data"},
        {UpdateStrategy::TransformData, true, {250, 170, 150}, "transform-data"},
        {UpdateStrategy::UpdateMatrix, false, {90, 170, 250}, "update-matrix"},
        {UpdateStrategy::UpdateMatrix, true, {160, 210, 255}, "update-matrix"},
        {UpdateStrategy::UpdateAngle, false, {110, 210, 110}, "update-angle"},
        {UpdateStrategy::UpdateAngle, true, {190, 240, 170}, "update-angle"},
    };
    std::ostringstream csv;
    csv << "steps,strategy,orthonormalized,precision,position_error,orthonormality_error\n" << std::setprecision(9);
    debug::LineChart chart;
    std::ostringstream title;
    title << "Accumulated round-off: " << (useFloat ? "float" : "double") << ", " << delta << " deg per step";
    chart.title = title.str();
    chart.xLabel = "steps";
    chart.yLabel = "relative position error";
    const std::vector<int> counts = stepCounts(steps);
    for (const Variant& v : variants) {
        auto variantStart = std::chrono::steady_clock::now();
        debug::ChartSeries series{updateStrategyName(v.strategy) + (v.orthonormalize ? " + ortho" : ""), v.rgb, {}, {}};
        for (int n : counts) {
            DriftSetup setup;
            setup.strategy = v.strategy;
            setup.orthonormalize = v.orthonormalize;
            setup.steps = n;
            setup.deltaAngleDegrees = delta;
            DriftReport r = useFloat ? measureDrift<float>(setup) : measureDrift<double>(setup);
            csv << n << "," << v.id << "," << (v.orthonormalize ? 1 : 0) << "," << (useFloat ? "float" : "double")
                << "," << r.positionError << "," << r.orthonormalityError << "\n";
            series.x.push_back(n);
            series.y.push_back(r.positionError);
        }
        if (verbose()) {
            std::cerr << "rasterpipe drift: " << series.name << ": " << counts.size() << " step counts in "
                      << millisecondsSince(variantStart) << " ms\n";
        }
        chart.series.push_back(std::move(series));
    }
    writeTextFileAtomically(csvPath, csv.str());
    writeSrgb8Image(chartPath, debug::drawLineChart(chart, kChartWidth, kChartHeight));
    if (!quiet()) std::cout << "rasterpipe drift: wrote " << csvPath << " and " << chartPath << " (" << counts.size() << " step counts, 6 strategies)\n";
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
