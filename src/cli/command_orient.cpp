// `rasterpipe orient`: convert an orientation between every representation of Parent ch. 2
// (docs/orientation.md has the full contract; spec.hpp the SPEC and REPR syntax).
//
//   rasterpipe orient SPEC [--to REPR[,REPR...]] [--json]   one rotation, table or JSON
//   rasterpipe orient --batch                               JSON lines on stdin → stdout
//
// Batch mode answers every input line with exactly one output line, in order, flushed at
// once (so it can run as a co-process); a bad line gets {"error": "..."} and processing goes
// on. Exit codes: 0 when all input was read (even if some lines were errors), 2 for a bad
// command line, a bad SPEC or --to value in single mode, or unreadable stdin.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/orientation/gimbal_lock.hpp>
#include <rasterpipe/orientation/spec.hpp>

#include "commands.hpp"
#include "orient_batch.hpp"
#include "arguments.hpp"
#include "exit_codes.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kOrientFooter = R"(SPEC  matrix:m00,m01,m02,m10,m11,m12,m20,m21,m22   row-major, P' = R P
      quat:s,x,y,z                                 [s, v], normalized
      axis-angle:deg,ax,ay,az                      axis normalized
      expmap:vx,vy,vz                              radians * unit axis
      fixed-ORDER:a,b,c   euler-ORDER:a,b,c        degrees
ORDER xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz
REPR  matrix quat axis-angle expmap fixed-ORDER euler-ORDER (default: all)

--batch reads JSON lines on stdin and writes one JSON line out per line in:
  {"from": SPEC, "to": [REPR, ...]}
  {"op": "slerp", "a": SPEC, "b": SPEC, "t": T, "to": [...]}
  {"op": "nlerp", "a": SPEC, "b": SPEC, "t": T, "to": [...]}
  {"op": "lerp", "in": REPR, "a": SPEC, "b": SPEC, "t": T, "to": [...]}
         (REPR's canonical numbers interpolated linearly: fixed-xyz, expmap, ...)
  {"op": "compose", "a": SPEC, "b": SPEC, "to": [...]}   (b first, then a)
bad lines give {"error": "..."}; an "id" member is copied to the output.

Examples:
  rasterpipe orient fixed-xyz:0,90,0
  rasterpipe orient euler-zyx:30,0,0 --to quat,axis-angle --json
  echo '{"from": "quat:1,0,0,0", "to": ["matrix"]}' | rasterpipe orient --batch

Exit codes: 0 converted (with --batch: all input read, even if some lines were errors),
2 a bad command line, SPEC or --to value, or unreadable stdin)";

// One orientation request, single or batch.
struct Request {
    Orientation orientation;
    std::vector<Representation> outputs;
};

// Full double precision: 17 significant digits round-trip every double. -0 prints as 0.
std::string formatExact(double value) {
    char buffer[32];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value + 0.0, std::chars_format::general, 17);
    (void)error;  // 32 characters always suffice for 17 digits and an exponent
    return std::string(buffer, end);
}

std::string formatReadable(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value + 0.0);
    return buffer;
}

std::string jsonString(const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// {"id": …, "REPR": [numbers], …} on one line.
std::string jsonLine(const Request& request, const nlohmann::json* id) {
    std::string line = "{";
    bool first = true;
    auto key = [&](const std::string& name) {
        if (!first) line += ",";
        first = false;
        line += jsonString(name);
        line += ":";
    };
    if (id != nullptr) {
        key("id");
        line += id->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    for (const Representation& representation : request.outputs) {
        key(representationName(representation));
        line += "[";
        std::vector<double> values = representationValues(request.orientation, representation);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) line += ",";
            line += formatExact(values[i]);
        }
        line += "]";
    }
    line += "}";
    return line;
}

std::string errorLine(const std::string& problem, const nlohmann::json* id) {
    std::string line = "{";
    if (id != nullptr) {
        line += "\"id\":";
        line += id->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        line += ",";
    }
    line += "\"error\":";
    line += jsonString(problem);
    line += "}";
    return line;
}

void addOutput(std::vector<Representation>& outputs, const Representation& representation) {
    for (const Representation& existing : outputs)
        if (existing == representation) return;
    outputs.push_back(representation);
}

// "matrix,quat,fixed-xyz" → representations (duplicates once, in first-seen order).
std::vector<Representation> parseRepresentationList(std::string_view list) {
    std::vector<Representation> outputs;
    std::size_t start = 0;
    while (true) {
        std::size_t comma = list.find(',', start);
        std::string_view name = list.substr(start, comma == std::string_view::npos ? list.npos : comma - start);
        while (!name.empty() && name.front() == ' ') name.remove_prefix(1);  // "--to 'quat, matrix'"
        while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
        addOutput(outputs, parseRepresentation(name));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return outputs;
}

// ---- batch ----------------------------------------------------------------------------

// A problem with one batch line; `place` prefixes the message ("from", "to[2]" …).
struct LineError {
    std::string message;
};

[[noreturn]] void lineError(const std::string& place, const std::string& problem) {
    throw LineError{place.empty() ? problem : place + ": " + problem};
}

Orientation specMember(const nlohmann::json& object, const char* name) {
    auto it = object.find(name);
    if (it == object.end()) lineError("", std::string("missing \"") + name + "\"");
    if (!it->is_string()) lineError(name, "expected a SPEC string such as \"fixed-xyz:10,20,30\"");
    try {
        return parseOrientation(it->get<std::string>());
    } catch (const InputError& error) {
        lineError(name, error.problem());
    }
}

Request batchRequest(const nlohmann::json& object) {
    static const char* const kKnownKeys[] = {"from", "op", "a", "b", "t", "in", "to", "id"};
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool known = false;
        for (const char* name : kKnownKeys) known = known || it.key() == name;
        if (!known) lineError("", "unknown key \"" + it.key() + "\" (expected from, op, a, b, t, in, to, id)");
    }
    Request request;
    auto to = object.find("to");
    if (to == object.end()) {
        request.outputs = allRepresentations();
    } else {
        if (!to->is_array()) lineError("to", "expected an array of representation names");
        for (std::size_t i = 0; i < to->size(); ++i) {
            std::string place = "to[" + std::to_string(i) + "]";
            if (!(*to)[i].is_string()) lineError(place, "expected a representation name");
            try {
                addOutput(request.outputs, parseRepresentation((*to)[i].get<std::string>()));
            } catch (const InputError& error) {
                lineError(place, error.problem());
            }
        }
    }
    auto op = object.find("op");
    if (op == object.end()) {
        for (const char* name : {"a", "b", "t", "in"})
            if (object.contains(name)) lineError("", std::string("\"") + name + "\" needs \"op\"");
        request.orientation = specMember(object, "from");
        return request;
    }
    if (!op->is_string()) lineError("op", "expected \"slerp\", \"nlerp\", \"lerp\" or \"compose\"");
    std::string operation = op->get<std::string>();
    if (operation != "slerp" && operation != "nlerp" && operation != "lerp" && operation != "compose")
        lineError("op", "unknown operation \"" + operation + "\" (expected \"slerp\", \"nlerp\", \"lerp\" or \"compose\")");
    if (operation != "lerp" && object.contains("in")) lineError("in", "is only used with \"op\": \"lerp\"");
    if (object.contains("from")) lineError("", "\"from\" is not used with \"op\"; give \"a\" and \"b\"");
    Orientation a = specMember(object, "a");
    Orientation b = specMember(object, "b");
    if (operation == "compose") {
        if (object.contains("t")) lineError("", "\"t\" is only used with \"op\": \"slerp\", \"nlerp\" or \"lerp\"");
        request.orientation = compose(a, b);
        return request;
    }
    auto t = object.find("t");
    if (t == object.end()) lineError("", "missing \"t\"");
    if (!t->is_number()) lineError("t", "expected a number");
    double parameter = t->get<double>();
    if (!std::isfinite(parameter)) lineError("t", "NaN or infinite value");
    if (operation == "slerp") {
        request.orientation = slerp(a, b, parameter);
    } else if (operation == "nlerp") {
        request.orientation = nlerp(a, b, parameter);
    } else {
        auto in = object.find("in");
        if (in == object.end()) lineError("", "missing \"in\": the representation to interpolate in");
        if (!in->is_string()) lineError("in", "expected a representation name");
        try {
            request.orientation = lerpInRepresentation(a, b, parameter, parseRepresentation(in->get<std::string>()));
        } catch (const InputError& error) {
            lineError("in", error.problem());
        }
    }
    return request;
}

}  // namespace

std::string batchLine(std::string_view line) {
    std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return errorLine("empty line", nullptr);
    nlohmann::json object;
    try {
        object = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& error) {  // parse_error, and out_of_range for 1e400
        std::string what = error.what();
        std::size_t bracket = what.find("] ");
        return errorLine("not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)),
                         nullptr);
    }
    if (!object.is_object()) return errorLine("expected a JSON object", nullptr);
    const nlohmann::json* id = object.contains("id") ? &object["id"] : nullptr;
    try {
        return jsonLine(batchRequest(object), id);
    } catch (const LineError& error) {
        return errorLine(error.message, id);
    } catch (const std::exception& error) {
        // Not expected; but one line must never end the batch.
        return errorLine(std::string("internal error: ") + error.what(), id);
    }
}

namespace {

int runBatch() {
    std::string line;
    while (std::getline(std::cin, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF input
        std::cout << batchLine(line) << '\n' << std::flush;
    }
    if (std::cin.bad()) {
        std::cerr << "rasterpipe orient: --batch: error reading standard input\n";
        return kExitBadInput;
    }
    return kExitSuccess;
}

// ---- single ---------------------------------------------------------------------------

void printTable(const Request& request, const std::string& spec) {
    constexpr std::size_t kNameWidth = 12;    // "euler-zxz" and friends, plus a gap
    constexpr std::size_t kNumberWidth = 18;  // %.10g of a negative number with exponent, plus a gap
    std::cout << "orientation " << spec << "\n";
    for (const Representation& representation : request.outputs) {
        std::string name = representationName(representation);
        std::vector<double> values = representationValues(request.orientation, representation);
        std::string unit;
        switch (representation.kind) {
            case Representation::Kind::Matrix: unit = "row-major, P' = R P"; break;
            case Representation::Kind::Quaternion: unit = "[s, x, y, z]"; break;
            case Representation::Kind::AxisAngle: unit = "[degrees, unit axis]"; break;
            case Representation::Kind::ExpMap: unit = "radians * unit axis"; break;
            default: unit = "degrees"; break;
        }
        std::size_t perRow = representation.kind == Representation::Kind::Matrix ? 3 : values.size();
        for (std::size_t i = 0; i < values.size(); i += perRow) {
            std::string row = i == 0 ? name : "";
            row.resize(kNameWidth, ' ');
            for (std::size_t j = i; j < i + perRow; ++j) {
                std::string number = formatReadable(values[j]);
                row += std::string(number.size() < kNumberWidth ? kNumberWidth - number.size() : 1, ' ');
                row += number;
            }
            if (i == 0) {
                row += "   ";
                row += unit;
            }
            std::cout << row << "\n";
        }
    }
}

void warnAboutGimbalLock(const Request& request, const std::string& spec) {
    using Kind = Representation::Kind;
    auto analyze = [](const Representation& representation, Vec3d anglesDegrees, double nearDegrees) {
        Vec3d radiansTriple{radians(anglesDegrees.x), radians(anglesDegrees.y), radians(anglesDegrees.z)};
        return representation.kind == Kind::Fixed
                   ? analyzeGimbalLock(FixedAnglesd{representation.order, radiansTriple}, nearDegrees)
                   : analyzeGimbalLock(EulerAnglesd{representation.order, radiansTriple}, nearDegrees);
    };
    // The input triple as typed (not its canonical form): warn within kNearGimbalLockDegrees.
    SpecText input = splitSpec(spec);  // already parsed once: cannot throw here
    bool inputIsTriple = input.representation.kind == Kind::Fixed || input.representation.kind == Kind::Euler;
    if (inputIsTriple) {
        Vec3d angles{input.values[0], input.values[1], input.values[2]};
        auto report = analyze(input.representation, angles, kNearGimbalLockDegrees);
        if (report.nearLock)
            std::cerr << "rasterpipe orient: warning: "
                      << describeGimbalLock(report, representationName(input.representation), angles) << "\n";
    }
    // Output triples exactly at lock: their 1st/3rd split is the lock rule's, not unique.
    for (const Representation& representation : request.outputs) {
        if (representation.kind != Kind::Fixed && representation.kind != Kind::Euler) continue;
        if (inputIsTriple && input.representation == representation) continue;
        std::vector<double> v = representationValues(request.orientation, representation);
        Vec3d angles{v[0], v[1], v[2]};
        auto report = analyze(representation, angles, kAtGimbalLockDegrees);
        if (!report.atLock) continue;
        bool fixed = representation.kind == Kind::Fixed;
        std::cerr << "rasterpipe orient: note: " << representationName(representation)
                  << " is at gimbal lock for this orientation: only the " << (report.sumMatters ? "sum" : "difference")
                  << " of its 1st and 3rd angles is defined";
        if ((fixed ? v[2] : v[0]) == 0.0)
            std::cerr << "; by the lock rule the " << (fixed ? "3rd" : "1st") << " angle is printed as 0";
        std::cerr << "\n";
    }
}

struct OrientOptions {
    bool batch = false, json = false;
    std::optional<std::string> spec;
    std::optional<std::string> toList;  // every --to, joined with commas
};

int runOrient(const CLI::App& command, const OrientOptions& o);

}  // namespace

CommandRunner defineOrientCommand(CLI::App& command) {
    auto o = std::make_shared<OrientOptions>();
    command.footer(kOrientFooter);
    addValueOption(command, "SPEC", "", "the orientation, such as fixed-xyz:0,90,0 (below)", o->spec);
    addValueOption(command, "--to", "REPR[,REPR...]", "the representations to print (repeatable; default: all)",
                   [o](const std::string&, const std::string& text) { o->toList = o->toList ? *o->toList + "," + text : text; });
    addFlag(command, "--json", "one JSON object, the same as a --batch output line", o->json);
    addFlag(command, "--batch", "JSON lines on stdin, one JSON line out per line in (below)", o->batch);
    return [&command, o] { return runOrient(command, *o); };
}

namespace {

int runOrient(const CLI::App& command, const OrientOptions& o) {
    for (const std::string& word : command.remaining()) {
        if (word.size() > 1 && word[0] == '-' && !(word[1] >= '0' && word[1] <= '9')) {
            throw InputError("", word, "unknown option (see 'rasterpipe orient --help')");
        }
        throw InputError("", word, "only one SPEC, got '" + o.spec.value_or("") + "' and '" + word + "'");
    }
    if (o.batch) {
        if (o.spec || o.json || o.toList) {
            throw InputError("", "--batch", "reads every request from standard input; it takes no SPEC, --to or --json");
        }
        return runBatch();
    }
    if (!o.spec) throw InputError("", "", "expected a SPEC such as 'fixed-xyz:0,90,0' (see 'rasterpipe orient --help')");
    const std::string& spec = *o.spec;
    const bool sawTo = o.toList.has_value();
    const std::string toList = o.toList.value_or("");

    Request request;
    try {
        request.orientation = parseOrientation(spec);
    } catch (const InputError& error) {
        throw InputError("", spec, error.problem());
    }
    try {
        request.outputs = sawTo ? parseRepresentationList(toList) : allRepresentations();
    } catch (const InputError& error) {
        throw InputError("", "--to", error.problem());
    }
    if (o.json) {
        std::cout << jsonLine(request, nullptr) << "\n";
    } else {
        printTable(request, spec);
    }
    if (!quiet()) warnAboutGimbalLock(request, spec);
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
