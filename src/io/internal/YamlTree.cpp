#include "YamlTree.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <istream>
#include <map>
#include <streambuf>

#include "cmgp/common/Exception.h"

namespace cmgp::internal {

YamlNode::YamlNode(const YamlTree& tree, std::size_t index) : tree_(&tree), index_(index) {
    if (tree.entry(index).alias) index_ = tree.entry(index).first;
}

YamlNode::Kind YamlNode::kind() const { return tree_->entry(index_).kind; }
bool YamlNode::isPlain() const { return tree_->entry(index_).plain; }
const std::string& YamlNode::scalar() const { return tree_->entry(index_).text; }
std::size_t YamlNode::size() const {
    const YamlTree::Entry& entry = tree_->entry(index_);
    return entry.kind == Kind::kMap ? entry.size / 2 : entry.size;
}
bool YamlNode::streamed() const { return tree_->entry(index_).streamed; }

std::vector<YamlNode> YamlNode::children() const {
    const YamlTree::Entry& entry = tree_->entry(index_);
    std::vector<YamlNode> result;
    result.reserve(entry.size);
    for (std::size_t i = 0, child = entry.first; i < entry.size; ++i, child = tree_->entry(child).next) {
        result.emplace_back(*tree_, child);
    }
    return result;
}

std::vector<YamlNode> YamlNode::items() const { return isSequence() ? children() : std::vector<YamlNode>{}; }

std::vector<std::pair<YamlNode, YamlNode>> YamlNode::pairs() const {
    std::vector<std::pair<YamlNode, YamlNode>> result;
    if (!isMap()) return result;
    const std::vector<YamlNode> nodes = children();
    for (std::size_t i = 0; i + 1 < nodes.size(); i += 2) result.emplace_back(nodes[i], nodes[i + 1]);
    return result;
}

namespace {

// An input stream buffer over a string's bytes, read in place (std::istringstream copies them).
class StringReadBuffer final : public std::streambuf {
public:
    explicit StringReadBuffer(const std::string& text) {
        // Only read: the get area is never written (putting back a different character fails).
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

// "line L, column C" (1-based) of a yaml-cpp mark.
std::string position(const YAML::Mark& mark) {
    return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
}

}  // namespace

// Builds the first document's tree from parser events and counts the documents after it.
//
// It notices when yaml-cpp makes no progress: on a token no node starts with (a ',' outside a flow
// collection), yaml-cpp 0.7 reports an empty document without consuming the token, again and
// again, so its LoadAll() never returns and allocates without bound (yaml-cpp issue #1040, fixed
// upstream by pull request #1319). Such a document starts where the one before it did.
//
// It also counts the nodes of the stream with every alias expanded (an alias stands for a copy of
// its anchor's node) and stops past maxNodes: the loader visits and stores every copy, so 20,000
// aliases of a 2,000-vertex polygon (a 190 KB file) took minutes and gigabytes.
class YamlTreeBuilder final : public YAML::EventHandler {
public:
    YamlTreeBuilder(const std::string& text, const std::string& source, std::size_t maxNodes,
                    const YamlStreamedList& streamed, YamlDocument& document)
        : text_(text), source_(source), maxNodes_(maxNodes), streamed_(streamed), document_(document) {}

    void OnDocumentStart(const YAML::Mark& mark) override {
        if (document_.documents > 0 && mark.pos == lastStart_.pos) {
            const auto at = static_cast<std::size_t>(mark.pos);
            const std::string token = at < text_.size() ? " \"" + text_.substr(at, 1) + "\"" : "";
            fail(mark, "YAML syntax error: unexpected token" + token);
        }
        lastStart_ = mark;
        ++document_.documents;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        leaf(mark, anchor, YamlNode::Kind::kNull, false, std::string());
    }
    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& value) override {
        leaf(mark, anchor, YamlNode::Kind::kScalar, tag == "?", value);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        if (!building()) {
            count(mark, 1);
            return;
        }
        // yaml-cpp refuses an alias to an undefined anchor; one whose node is still open names a
        // node that contains it, which no problem or plan can be.
        const auto named = anchors_.find(anchor);
        if (named == anchors_.end()) fail(mark, "recursive alias: it names a node that contains it");
        count(mark, named->second.expandedNodes);
        const std::size_t index = add(YamlTree::Entry{});
        YamlTree::Entry& entry = entries()[index];
        entry.alias = true;
        entry.first = named->second.index;
        completed(index);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value /*style*/) override {
        open(mark, anchor, YamlNode::Kind::kSequence);
    }
    void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value /*style*/) override {
        open(mark, anchor, YamlNode::Kind::kMap);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapEnd() override { close(); }

private:
    struct Anchor {
        std::size_t index;          // the anchored node (in the first document)
        std::size_t expandedNodes;  // its nodes, aliases expanded
    };
    // A collection being parsed.
    struct Frame {
        std::size_t index;        // its node
        YAML::anchor_t anchor;
        std::size_t nodesBefore;  // the expanded node count before it
        bool streamed;            // its items go to the callback
        std::size_t streamedItems{0};
        std::size_t keptItems{0};  // items of a streamed list kept in the tree (they define anchors)
        std::size_t lastKept{0};   // the last of them
    };

    std::vector<YamlTree::Entry>& entries() { return document_.tree.entries_; }
    bool building() const { return document_.documents == 1; }

    [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
        throw Exception(source_ + ": " + position(mark) + ": " + what);
    }

    void count(const YAML::Mark& mark, std::size_t nodes) {
        nodes_ += nodes;
        if (nodes_ > maxNodes_) {
            fail(mark, "with its aliases expanded the document has more than " + std::to_string(maxNodes_) + " nodes");
        }
    }

    void remember(YAML::anchor_t anchor, std::size_t index, std::size_t expandedNodes) {
        if (anchor == YAML::NullAnchor || !building()) return;
        anchors_[anchor] = {index, expandedNodes};
        lastAnchored_ = index;
    }

    // Appends a node as the next child of the open collection (or as the root).
    std::size_t add(YamlTree::Entry entry) {
        std::vector<YamlTree::Entry>& nodes = entries();
        const std::size_t index = nodes.size();
        nodes.push_back(std::move(entry));
        if (frames_.empty()) return index;
        YamlTree::Entry& parent = nodes[frames_.back().index];
        if (parent.size == 0) {
            parent.first = index;
        } else {
            nodes[parent.last].next = index;
        }
        parent.last = index;
        ++parent.size;
        return index;
    }

    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, YamlNode::Kind kind, bool plain, const std::string& text) {
        count(mark, 1);
        if (!building()) return;
        YamlTree::Entry entry;
        entry.kind = kind;
        entry.plain = plain;
        entry.text = text;
        const std::size_t index = add(std::move(entry));
        remember(anchor, index, 1);
        completed(index);
    }

    void open(const YAML::Mark& mark, YAML::anchor_t anchor, YamlNode::Kind kind) {
        const std::size_t before = nodes_;
        count(mark, 1);
        if (!building()) {
            frames_.push_back({0, anchor, before, false});
            return;
        }
        const bool streamed = kind == YamlNode::Kind::kSequence && anchor == YAML::NullAnchor && isStreamedValue();
        YamlTree::Entry entry;
        entry.kind = kind;
        entry.streamed = streamed;
        const std::size_t index = add(std::move(entry));
        frames_.push_back({index, anchor, before, streamed});
    }

    void close() {
        const Frame frame = frames_.back();
        frames_.pop_back();
        if (!building()) return;
        remember(frame.anchor, frame.index, nodes_ - frame.nodesBefore);
        completed(frame.index);
    }

    // Whether the next node is the value of the streamed key in the top-level map.
    bool isStreamedValue() const {
        if (frames_.size() != 1) return false;
        const YamlTree::Entry& root = document_.tree.entries_[frames_.front().index];
        if (root.kind != YamlNode::Kind::kMap || root.size % 2 != 1) return false;
        const YamlTree::Entry& key = document_.tree.entries_[root.last];
        return !key.alias && key.kind == YamlNode::Kind::kScalar && key.text == streamed_.key;
    }

    // A node is complete: an item of the streamed list goes to the callback and, unless it
    // defines an anchor, out of the tree.
    void completed(std::size_t index) {
        if (frames_.empty() || !frames_.back().streamed) return;
        Frame& list = frames_.back();
        streamed_.onItem(YamlNode(document_.tree, index), list.streamedItems++);
        std::vector<YamlTree::Entry>& nodes = entries();
        if (!anchors_.empty() && lastAnchored_ >= index) {
            ++list.keptItems;
            list.lastKept = index;
            return;
        }
        YamlTree::Entry& parent = nodes[list.index];
        parent.size = list.keptItems;
        parent.last = list.lastKept;
        if (list.keptItems > 0) nodes[list.lastKept].next = 0;
        nodes.resize(index);
    }

    const std::string& text_;
    const std::string& source_;
    std::size_t maxNodes_;
    const YamlStreamedList& streamed_;
    YamlDocument& document_;
    YAML::Mark lastStart_;
    std::size_t nodes_{0};
    std::vector<Frame> frames_;
    std::map<YAML::anchor_t, Anchor> anchors_;
    std::size_t lastAnchored_{0};
};

YamlDocument parseYaml(const std::string& text, const std::string& source, std::size_t maxNodes,
                       const YamlStreamedList& streamed) {
    YamlDocument document;
    try {
        StringReadBuffer buffer(text);
        std::istream stream(&buffer);
        YAML::Parser parser(stream);
        YamlTreeBuilder builder(text, source, maxNodes, streamed, document);
        while (parser.HandleNextDocument(builder)) {
        }
    } catch (const YAML::DeepRecursion& error) {
        // yaml-cpp's parser recurses once per level and stops itself at a fixed depth (500 in 0.7).
        throw Exception(source + ": " + position(error.mark) + ": lists and maps nested deeper than " +
                        std::to_string(error.depth()) + " levels");
    } catch (const YAML::ParserException& error) {
        throw Exception(source + ": " + position(error.mark) + ": YAML syntax error: " + error.msg);
    } catch (const YAML::Exception& error) {
        throw Exception(source + ": YAML error: " + std::string(error.what()));
    }
    return document;
}

}  // namespace cmgp::internal
