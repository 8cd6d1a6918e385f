#include "YamlEmit.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace cmgp::internal {

namespace {
// Enough for the shortest round-trip form of any double ("-1.2345678901234567e-308").
constexpr std::size_t kNumberBuffer = 32;
// "\xNN" plus the terminator.
constexpr std::size_t kEscapeBuffer = 8;
}  // namespace

std::string yamlNumber(double value) {
    if (std::isnan(value)) return ".nan";
    if (std::isinf(value)) return value > 0.0 ? ".inf" : "-.inf";
    std::array<char, kNumberBuffer> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string yamlQuoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (byte < 0x20 || byte == 0x7f) {
            std::array<char, kEscapeBuffer> escape{};
            std::snprintf(escape.data(), escape.size(), "\\x%02x", static_cast<unsigned>(byte));
            out += escape.data();
        } else {
            out += c;
        }
    }
    return out + "\"";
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
