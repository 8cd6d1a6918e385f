#pragma once

// A compact YAML tree built from yaml-cpp's parser events, for the problem loader. yaml-cpp's own
// tree (YAML::Load) costs about 90 bytes of memory per byte of text (8.4 GB for a problem with
// 10^6 boxes); this one keeps a node in a few dozen bytes, and hands the items of one list (the
// problem's environment) to a callback as each is parsed, keeping none of them.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace cmgp::internal {

class YamlTree;

/// A node of a YamlTree; an alias reads as the node it names.
class YamlNode {
public:
    enum class Kind : std::uint8_t { kNull, kScalar, kSequence, kMap };

    YamlNode(const YamlTree& tree, std::size_t index);

    Kind kind() const;
    bool isNull() const { return kind() == Kind::kNull; }
    bool isScalar() const { return kind() == Kind::kScalar; }
    bool isSequence() const { return kind() == Kind::kSequence; }
    bool isMap() const { return kind() == Kind::kMap; }
    /// A plain scalar without a tag (yaml-cpp's tag "?"): only these can be numbers.
    bool isPlain() const;
    /// The text of a scalar (empty for other nodes).
    const std::string& scalar() const;
    /// The items of a sequence, or the keys and values of a map (empty for other nodes).
    std::size_t size() const;
    /// The items of a sequence, in order.
    std::vector<YamlNode> items() const;
    /// The key-value pairs of a map, in order (duplicates kept).
    std::vector<std::pair<YamlNode, YamlNode>> pairs() const;
    /// Whether this is the streamed list: its items went to the callback of parseYaml().
    bool streamed() const;

private:
    std::vector<YamlNode> children() const;

    const YamlTree* tree_;
    std::size_t index_;  // of the node itself, aliases resolved
};

/// The nodes of the first document of a YAML stream.
class YamlTree {
public:
    struct Entry {
        YamlNode::Kind kind{YamlNode::Kind::kNull};
        bool plain{false};
        bool streamed{false};
        bool alias{false};
        std::size_t size{0};   // children
        std::size_t first{0};  // first child, or the node an alias names
        std::size_t last{0};   // last child
        std::size_t next{0};   // next sibling (0: none; node 0 is the root, nobody's sibling)
        std::string text;
    };

    /// The root node; the tree must not be empty.
    YamlNode root() const { return YamlNode(*this, 0); }
    bool empty() const { return entries_.empty(); }
    const Entry& entry(std::size_t index) const { return entries_[index]; }

private:
    friend class YamlTreeBuilder;
    std::vector<Entry> entries_;
};

/// One list whose items are handed to a callback as they are parsed instead of being kept: the
/// value of `key` in the top-level map, when it is a sequence without an anchor. An item that
/// defines an anchor is kept (an alias may name it later).
struct YamlStreamedList {
    std::string key;
    /// Called with each item and its index in the list.
    std::function<void(const YamlNode& item, std::size_t index)> onItem;
};

/// The first document of a stream and the number of documents in it.
struct YamlDocument {
    YamlTree tree;
    std::size_t documents{0};
};

/**
 * Parses a YAML stream, keeping its first document (and counting the rest).
 * @param text the YAML text
 * @param source names the text in messages
 * @param maxNodes the most nodes the stream may have with every alias expanded
 * @param streamed the list to stream
 * @throws cmgp::Exception "<source>: line L, column C: <what>" on a syntax error, nesting deeper
 *         than yaml-cpp allows, more than maxNodes nodes, or a token yaml-cpp 0.7 would loop on
 */
YamlDocument parseYaml(const std::string& text, const std::string& source, std::size_t maxNodes,
                       const YamlStreamedList& streamed);

}  // namespace cmgp::internal
