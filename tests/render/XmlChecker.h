#pragma once

// A strict XML well-formedness checker with a tiny DOM, for the renderer tests: one root element,
// matching end tags, quoted and unique attributes, only the five predefined entities and numeric
// character references, no '<' in attribute values, well-formed comments. No DTDs.

#include <cctype>
#include <cstddef>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cmgp::test {

/// An element with its attributes (entities resolved), child elements and direct character data.
struct XmlElement {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<XmlElement> children;
    std::string text;

    std::optional<std::string> attribute(const std::string& key) const {
        for (const auto& [k, v] : attributes) {
            if (k == key) return v;
        }
        return std::nullopt;
    }
    /// True when the whitespace-separated `class` attribute contains `cssClass`.
    bool hasClass(const std::string& cssClass) const {
        std::istringstream classes(attribute("class").value_or(""));
        std::string word;
        while (classes >> word) {
            if (word == cssClass) return true;
        }
        return false;
    }
};

namespace internal {

class XmlParser {
public:
    explicit XmlParser(const std::string& text) : s_(text) {}

    XmlElement document() {
        if (starts("\xEF\xBB\xBF")) pos_ += 3;
        if (starts("<?xml")) processingInstruction();
        miscellaneous();
        if (starts("<!DOCTYPE")) fail("DOCTYPE is not supported");
        XmlElement root = element();
        miscellaneous();
        if (pos_ != s_.size()) fail("content after the root element");
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("XML at offset " + std::to_string(pos_) + ": " + what);
    }
    bool eof() const { return pos_ >= s_.size(); }
    bool starts(const char* prefix) const { return s_.compare(pos_, std::strlen(prefix), prefix) == 0; }
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    static bool nameStart(char c) {
        return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' ||
               static_cast<unsigned char>(c) >= 0x80;
    }
    static bool nameChar(char c) {
        return nameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
    }
    bool skipSpace() {
        const std::size_t start = pos_;
        while (!eof() && isSpace(s_[pos_])) ++pos_;
        return pos_ > start;
    }
    void expect(char c) {
        if (eof() || s_[pos_] != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    void miscellaneous() {
        for (;;) {
            skipSpace();
            if (starts("<!--")) {
                comment();
            } else if (starts("<?")) {
                processingInstruction();
            } else {
                return;
            }
        }
    }
    void comment() {
        pos_ += 4;
        const std::size_t end = s_.find("--", pos_);
        if (end == std::string::npos) fail("unterminated comment");
        if (s_.compare(end, 3, "-->") != 0) fail("'--' inside a comment");
        pos_ = end + 3;
    }
    void processingInstruction() {
        pos_ += 2;
        name();
        const std::size_t end = s_.find("?>", pos_);
        if (end == std::string::npos) fail("unterminated processing instruction");
        pos_ = end + 2;
    }
    std::string name() {
        if (eof() || !nameStart(s_[pos_])) fail("expected a name");
        const std::size_t start = pos_;
        while (!eof() && nameChar(s_[pos_])) ++pos_;
        return s_.substr(start, pos_ - start);
    }
    static std::string utf8(unsigned long code) {
        std::string out;
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        }
        return out;
    }
    std::string reference() {
        const std::size_t end = s_.find(';', pos_);
        if (end == std::string::npos) fail("unterminated entity reference");
        const std::string ref = s_.substr(pos_ + 1, end - pos_ - 1);
        if (ref == "amp") {
            pos_ = end + 1;
            return "&";
        }
        if (ref == "lt") {
            pos_ = end + 1;
            return "<";
        }
        if (ref == "gt") {
            pos_ = end + 1;
            return ">";
        }
        if (ref == "quot") {
            pos_ = end + 1;
            return "\"";
        }
        if (ref == "apos") {
            pos_ = end + 1;
            return "'";
        }
        if (ref.size() >= 2 && ref[0] == '#') {
            const bool hex = ref[1] == 'x';
            const std::string digits = ref.substr(hex ? 2 : 1);
            const char* allowed = hex ? "0123456789abcdefABCDEF" : "0123456789";
            if (digits.empty() || digits.find_first_not_of(allowed) != std::string::npos) {
                fail("bad character reference &" + ref + ";");
            }
            pos_ = end + 1;
            return utf8(std::stoul(digits, nullptr, hex ? 16 : 10));
        }
        fail("unknown entity &" + ref + ";");
    }
    XmlElement element() {
        expect('<');
        XmlElement e;
        e.name = name();
        for (;;) {
            const bool space = skipSpace();
            if (starts("/>")) {
                pos_ += 2;
                return e;
            }
            if (starts(">")) {
                ++pos_;
                break;
            }
            if (!space) fail("expected whitespace before an attribute of <" + e.name + ">");
            const std::string key = name();
            skipSpace();
            expect('=');
            skipSpace();
            if (eof() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("attribute " + key + " is not quoted");
            const char quote = s_[pos_++];
            std::string value;
            for (;;) {
                if (eof()) fail("unterminated attribute value");
                const char c = s_[pos_];
                if (c == quote) {
                    ++pos_;
                    break;
                }
                if (c == '<') fail("'<' in the value of attribute " + key);
                if (c == '&') {
                    value += reference();
                } else {
                    value += c;
                    ++pos_;
                }
            }
            if (e.attribute(key)) fail("duplicate attribute " + key + " in <" + e.name + ">");
            e.attributes.emplace_back(key, value);
        }
        for (;;) {
            if (eof()) fail("unclosed element <" + e.name + ">");
            if (starts("</")) {
                pos_ += 2;
                if (name() != e.name) fail("mismatched end tag for <" + e.name + ">");
                skipSpace();
                expect('>');
                return e;
            }
            if (starts("<!--")) {
                comment();
            } else if (starts("<![CDATA[")) {
                const std::size_t end = s_.find("]]>", pos_);
                if (end == std::string::npos) fail("unterminated CDATA section");
                e.text += s_.substr(pos_ + 9, end - pos_ - 9);
                pos_ = end + 3;
            } else if (starts("<?")) {
                processingInstruction();
            } else if (starts("<")) {
                e.children.push_back(element());
            } else if (s_[pos_] == '&') {
                e.text += reference();
            } else if (starts("]]>")) {
                fail("']]>' in character data");
            } else {
                e.text += s_[pos_++];
            }
        }
    }

    const std::string& s_;
    std::size_t pos_{0};
};

}  // namespace internal

/// Parses a complete XML document. @throws std::runtime_error "XML at offset N: <what>" if it is not
/// well formed.
inline XmlElement parseXml(const std::string& text) { return internal::XmlParser(text).document(); }

/// Every element of the tree (root included, document order) for which `match` holds, with the chain
/// of its ancestors available through `ancestors` (outermost first) during the match.
inline std::vector<const XmlElement*> findElements(
    const XmlElement& root,
    const std::function<bool(const XmlElement&, const std::vector<const XmlElement*>& ancestors)>& match) {
    std::vector<const XmlElement*> found;
    std::vector<const XmlElement*> ancestors;
    const std::function<void(const XmlElement&)> visit = [&](const XmlElement& e) {
        if (match(e, ancestors)) found.push_back(&e);
        ancestors.push_back(&e);
        for (const XmlElement& child : e.children) visit(child);
        ancestors.pop_back();
    };
    visit(root);
    return found;
}

/// The elements with the given tag (or any tag when empty) and CSS class.
inline std::vector<const XmlElement*> elementsWithClass(const XmlElement& root, const std::string& tag,
                                                        const std::string& cssClass) {
    return findElements(root, [&](const XmlElement& e, const std::vector<const XmlElement*>&) {
        return (tag.empty() || e.name == tag) && e.hasClass(cssClass);
    });
}

}  // namespace cmgp::test
