#include "cmgp/common/Exception.h"

#include <array>
#include <cstdio>

namespace cmgp {

namespace {

// Bytes below this are control characters (ASCII C0), as is kDelete.
constexpr unsigned char kFirstPrintable = 0x20;
constexpr unsigned char kDelete = 0x7f;
// "\xNN" plus the terminator.
constexpr std::size_t kHexEscapeBuffer = 8;

// The two-character C escape of a line break or tab; nullptr for any other byte.
const char* letterEscape(char c) {
    switch (c) {
        case '\n':
            return "\\n";
        case '\r':
            return "\\r";
        case '\t':
            return "\\t";
        default:
            return nullptr;
    }
}

}  // namespace

std::string singleLine(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (const char* escape = letterEscape(c)) {
            out += escape;
        } else if (byte < kFirstPrintable || byte == kDelete) {
            std::array<char, kHexEscapeBuffer> hex{};
            std::snprintf(hex.data(), hex.size(), "\\x%02x", static_cast<unsigned>(byte));
            out += hex.data();
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace cmgp
