#include <rasterpipe/io/memory_budget.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

// cgroup v2: the memory.max of the cgroup this process runs in ("max" when unlimited).
std::uint64_t cgroupMemoryLimit() {
    std::ifstream cgroup("/proc/self/cgroup");
    std::string line, path;
    while (std::getline(cgroup, line))
        if (line.rfind("0::", 0) == 0) path = line.substr(3);
    std::ifstream max("/sys/fs/cgroup" + path + "/memory.max");
    std::string value;
    if (!(max >> value) || value == "max") return kUnlimited;
    try {
        return std::stoull(value);
    } catch (const std::exception&) {
        return kUnlimited;
    }
}

}  // namespace

std::uint64_t multiplyBytes(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > kUnlimited / a) return kUnlimited;
    return a * b;
}

std::uint64_t addBytes(std::uint64_t a, std::uint64_t b) { return b > kUnlimited - a ? kUnlimited : a + b; }

std::string formatBytes(std::uint64_t bytes) {
    if (bytes == kUnlimited) return "more than 16 EiB";
    const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double v = static_cast<double>(bytes) / 1024;
    int u = 0;
    while (v >= 1024 && u < 5) v /= 1024, ++u;
    char text[32];
    std::snprintf(text, sizeof text, v < 10 ? "%.2f %s" : v < 100 ? "%.1f %s" : "%.0f %s", v, units[u]);
    return text;
}

std::uint64_t parseByteSize(const std::string& option, const std::string& text) {
    std::size_t end = 0;
    double value = 0;
    try {
        value = std::stod(text, &end);
    } catch (const std::exception&) {
        end = 0;
    }
    std::string unit = text.substr(end);
    for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    double scale = 0;
    if (unit.empty() || unit == "B") scale = 1;
    else {
        const std::string prefixes = "KMGT";
        std::size_t k = unit.empty() ? std::string::npos : prefixes.find(unit[0]);
        std::string tail = k == std::string::npos ? std::string("?") : unit.substr(1);
        if (k != std::string::npos && (tail.empty() || tail == "B" || tail == "IB")) scale = std::pow(1024.0, static_cast<double>(k + 1));
    }
    double bytes = value * scale;
    if (end == 0 || scale == 0 || !std::isfinite(bytes) || bytes < 1 || bytes >= 1.8e19) {
        throw InputError("", option, "expected a size such as 512M, 4G or 1.5GiB, got '" + text + "'");
    }
    return static_cast<std::uint64_t>(bytes);
}

std::uint64_t defaultMemoryLimit() {
    std::uint64_t limit = kUnlimited;
    long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0) limit = multiplyBytes(static_cast<std::uint64_t>(pages), static_cast<std::uint64_t>(pageSize));
    limit = std::min(limit, cgroupMemoryLimit());
    rlimit addressSpace{};
    if (getrlimit(RLIMIT_AS, &addressSpace) == 0 && addressSpace.rlim_cur != RLIM_INFINITY) {
        limit = std::min<std::uint64_t>(limit, addressSpace.rlim_cur);
    }
    return limit == kUnlimited ? limit : limit / 4 * 3;
}

void MemoryBudget::require(std::uint64_t bytes, const std::string& what, const std::string& file,
                           const std::string& place) const {
    if (bytes <= limit_ && charged_ <= limit_ - bytes) return;
    std::string problem = what + " needs " + formatBytes(bytes);
    if (charged_ > 0) problem += " beside the " + formatBytes(charged_) + " already loaded";
    problem += ", more than the memory limit of " + formatBytes(limit_) +
               " (raise it with --max-memory SIZE; the default is 3/4 of the physical memory, docs/reliability.md, \"Limits\")";
    throw InputError(file, place, problem);
}

void MemoryBudget::charge(std::uint64_t bytes, const std::string& what, const std::string& file, const std::string& place) {
    require(bytes, what, file, place);
    charged_ += bytes;
}

}  // namespace rasterpipe
