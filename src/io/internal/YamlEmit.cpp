#include "YamlEmit.h"

#include <array>
#include <charconv>
#include <cmath>

#include "cmgp/common/Exception.h"

namespace cmgp::internal {

namespace {
// Enough for the shortest round-trip form of any double ("-1.2345678901234567e-308").
constexpr std::size_t kNumberBuffer = 32;
}  // namespace

std::string yamlNumber(double value) {
    if (std::isnan(value)) return ".nan";
    if (std::isinf(value)) return value > 0.0 ? ".inf" : "-.inf";
    std::array<char, kNumberBuffer> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string yamlQuoted(const std::string& text) {
    std::string escaped;
    escaped.reserve(text.size());
    for (const char c : text) {
        if (c == '"' || c == '\\') escaped += '\\';
        escaped += c;
    }
    // YAML's double-quoted style knows the C escapes of escapeControlCharacters() (\n, \r, \t,
    // \xNN); a value, unlike a message, is never cut.
    return "\"" + escapeControlCharacters(escaped) + "\"";
}

std::string yamlPoint(const Vector2& p) { return "[" + yamlNumber(p.x()) + ", " + yamlNumber(p.y()) + "]"; }

std::string yamlPose(const Pose2& X) {
    return "[" + yamlNumber(X.x()) + ", " + yamlNumber(X.y()) + ", " + yamlNumber(X.theta) + "]";
}

std::string yamlPolygon(const Polygon& vertices) {
    std::string out = "[";
    for (std::size_t i = 0; i < vertices.size(); ++i) out += (i > 0 ? ", " : "") + yamlPoint(vertices[i]);
    return out + "]";
}

}  // namespace cmgp::internal
