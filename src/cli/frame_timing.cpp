#include "frame_timing.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

namespace rasterpipe::cli {

void addBenchOptions(CLI::App& command, BenchArguments& bench) {
    addSceneOptions(command, bench.scene);
    addValueOption(command, "--frames", "N",
                   "frames timed after the warm-up frame (default " + std::to_string(BenchArguments::kDefaultFrames) + ")",
                   [&bench](const std::string& option, const std::string& text) { bench.frames = parsePositiveInt(option, text); });
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> timeFrames(int frames, const std::function<void()>& frame) {
    frame();  // the warm-up frame
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
        auto start = std::chrono::steady_clock::now();
        frame();
        ms.push_back(millisecondsSince(start));
    }
    return ms;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    std::size_t middle = values.size() / 2;
    return values.size() % 2 ? values[middle] : (values[middle - 1] + values[middle]) / 2;
}

std::string formatBenchReport(const BenchReport& r) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "frames=" << r.frameMs.size() << " ms_per_frame_median=" << median(r.frameMs)
         << " ms_per_frame_min=" << *std::min_element(r.frameMs.begin(), r.frameMs.end()) << " triangles=" << r.triangles
         << " pixels=" << r.width << "x" << r.height << " threads=" << r.threads << " backend=" << r.backend
         << " load_ms=" << r.loadMs << "\n";
    return line.str();
}

}  // namespace rasterpipe::cli
