#include "cmgp/common/Exception.h"

#include <array>
#include <cstdio>
#include <locale>
#include <sstream>

namespace cmgp {

namespace {

// Bytes below this are control characters (ASCII C0), as is kDelete.
constexpr unsigned char kFirstPrintable = 0x20;
constexpr unsigned char kDelete = 0x7f;
// "\xNN" plus the terminator.
constexpr std::size_t kHexEscapeBuffer = 8;
// Quoted text ("...") in a message keeps at most this many bytes, the whole message at most
// kMaxMessageBytes; the rest is replaced by kCutMark and the number of bytes left out.
constexpr std::size_t kMaxQuotedBytes = 200;
constexpr std::size_t kMaxMessageBytes = 2000;
// What the readers quote of a key or a value of a file: enough to recognise it.
constexpr std::size_t kMaxEchoedBytes = 60;
// Significant digits of numbers quoted in messages.
constexpr int kMessageDigits = 6;
constexpr const char* kCutMark = "\u2026 (";
// UTF-8 continuation bytes are 10xxxxxx: a cut never splits a character.
constexpr unsigned char kContinuationMask = 0xc0;
constexpr unsigned char kContinuationBits = 0x80;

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

constexpr const char* kCutEnd = " more bytes)";

// Whether `text` is already the result of capped(..., limit), so that capping twice (an exception's
// text printed by the executable) changes nothing.
bool isCapped(const std::string& text, std::size_t limit) {
    const std::string end = kCutEnd;
    const std::size_t mark = text.rfind(kCutMark);
    return mark != std::string::npos && mark <= limit && text.size() >= end.size() &&
           text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The first `limit` bytes of `text`, moved back to a UTF-8 character boundary, plus
// "… (N more bytes)"; `text` itself when it fits.
std::string capped(const std::string& text, std::size_t limit) {
    if (text.size() <= limit || isCapped(text, limit)) return text;
    std::size_t cut = limit;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & kContinuationMask) == kContinuationBits) --cut;
    return text.substr(0, cut) + kCutMark + std::to_string(text.size() - cut) + kCutEnd;
}

// `text` with the contents of every double-quoted run capped at kMaxQuotedBytes (an unmatched
// quote runs to the end).
std::string capQuoted(const std::string& text) {
    std::string out;
    std::size_t position = 0;
    while (position < text.size()) {
        const std::size_t open = text.find('"', position);
        if (open == std::string::npos) {
            out.append(text, position, std::string::npos);
            break;
        }
        const std::size_t close = text.find('"', open + 1);
        const std::size_t end = close == std::string::npos ? text.size() : close;
        out.append(text, position, open + 1 - position);
        out += capped(text.substr(open + 1, end - open - 1), kMaxQuotedBytes);
        if (close != std::string::npos) out += '"';
        position = end + 1;
    }
    return out;
}

}  // namespace

std::string escapeControlCharacters(const std::string& text) {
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

std::string clipForMessage(const std::string& text) { return capped(text, kMaxEchoedBytes); }

std::string showNumber(double value) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(kMessageDigits);
    out << value;
    return out.str();
}

std::string singleLine(const std::string& text) {
    return capped(escapeControlCharacters(capQuoted(text)), kMaxMessageBytes);
}

}  // namespace cmgp
