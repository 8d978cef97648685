#include "format/XmlDocument.h"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace ppfx::format {

std::unique_ptr<XmlDocument> XmlDocument::parse(SourceText source, Diagnostics& diags) {
    std::unique_ptr<XmlDocument> doc(new XmlDocument());
    doc->source_ = std::move(source);
    doc->buffer_ = doc->source_.text();
    // parse_doctype keeps the DOCTYPE node so its declared root can be checked; no parse_eol so offsets stay
    // identical to the file (CR characters in text content are trimmed by the value parsers).
    const unsigned flags = (pugi::parse_default | pugi::parse_doctype) & ~pugi::parse_eol;
    pugi::xml_parse_result r =
        doc->doc_.load_buffer_inplace(doc->buffer_.data(), doc->buffer_.size(), flags, pugi::encoding_utf8);
    if (!r) {
        diags.error("PPX001", doc->source_.locate(static_cast<std::size_t>(r.offset)),
                    std::string("malformed XML: ") + r.description());
        return nullptr;
    }
    for (pugi::xml_node n : doc->doc_.children()) {
        if (n.type() == pugi::node_doctype) {
            // The node's value is the text after "<!DOCTYPE": the root name comes first.
            std::string_view v = n.value();
            std::size_t b = v.find_first_not_of(" \t\r\n");
            std::size_t e = v.find_first_of(" \t\r\n[>", b == std::string_view::npos ? 0 : b);
            if (b != std::string_view::npos) {
                doc->doctypeName_ =
                    std::string(v.substr(b, e == std::string_view::npos ? v.size() - b : e - b));
            }
            doc->doctypeOffset_ = static_cast<std::size_t>(n.offset_debug());
        }
    }
    if (!doc->doc_.document_element()) {
        diags.error("PPX001", doc->source_.locate(doc->source_.text().size()),
                    "malformed XML: the document has no root element");
        return nullptr;
    }
    return doc;
}

SourceLocation XmlDocument::locate(pugi::xml_node node) const {
    std::ptrdiff_t off = node.offset_debug();
    if (off < 0) {
        return SourceLocation{source_.path(), 0, 0};
    }
    // offset_debug points at the element name; the '<' before it is where people look.
    std::size_t o = static_cast<std::size_t>(off);
    if (node.type() == pugi::node_element && o > 0 && buffer_[o - 1] == '<') {
        --o;
    }
    // Text nodes start right after the previous tag; point at their first visible character instead.
    if (node.type() == pugi::node_pcdata) {
        const std::string& text = source_.text();
        while (o < text.size() && (text[o] == ' ' || text[o] == '\t' || text[o] == '\n' || text[o] == '\r')) {
            ++o;
        }
    }
    return source_.locate(o);
}

std::size_t XmlDocument::tagEnd(std::size_t from) const {
    // The start tag ends at the first '>' outside quotes.
    char quote = 0;
    for (std::size_t i = from; i < source_.text().size(); ++i) {
        const char c = source_.text()[i];
        if (quote != 0) {
            if (c == quote) {
                quote = 0;
            }
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '>') {
            return i;
        }
    }
    return source_.text().size();
}

std::vector<std::size_t> XmlDocument::attributeOffsets(pugi::xml_node node, std::string_view name) const {
    std::vector<std::size_t> found;
    const std::ptrdiff_t off = node.offset_debug();
    if (off < 0 || name.empty()) {
        return found;
    }
    const std::string& text = source_.text();
    const std::size_t start = static_cast<std::size_t>(off);
    const std::size_t end = tagEnd(start);
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    char quote = 0;
    for (std::size_t i = start; i + name.size() <= end; ++i) {
        const char c = text[i];
        if (quote != 0) {
            if (c == quote) {
                quote = 0;
            }
            continue;
        }
        if (c == '"' || c == '\'') {
            quote = c;
            continue;
        }
        if (i > start && blank(text[i - 1]) && text.compare(i, name.size(), name) == 0) {
            std::size_t j = i + name.size();
            while (j < end && blank(text[j])) {
                ++j;
            }
            if (j < end && text[j] == '=') {
                found.push_back(i);
            }
        }
    }
    return found;
}

SourceLocation XmlDocument::locate(pugi::xml_node node, pugi::xml_attribute attr) const {
    const std::vector<std::size_t> at =
        attr ? attributeOffsets(node, attr.name()) : std::vector<std::size_t>{};
    return at.empty() ? locate(node) : source_.locate(at.front());
}

bool XmlDocument::checkDuplicateAttributes(std::string_view code, Diagnostics& diags) const {
    bool ok = true;
    std::vector<pugi::xml_node> stack = {doc_.document_element()};
    while (!stack.empty()) {
        const pugi::xml_node el = stack.back();
        stack.pop_back();
        if (!el) {
            continue;
        }
        std::vector<std::string_view> seen;
        for (pugi::xml_attribute a : el.attributes()) {
            const std::string_view name = a.name();
            if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
                continue; // reported with its first repetition
            }
            seen.push_back(name);
            const std::vector<std::size_t> at = attributeOffsets(el, name);
            for (std::size_t k = 1; k < at.size(); ++k) {
                Diagnostic& d = diags.error(code, source_.locate(at[k]),
                                            "attribute '" + std::string(name) + "' given twice in <" +
                                                el.name() + ">: XML allows each attribute once; remove one");
                d.notes.push_back(
                    Diagnostic{Severity::Note, "", source_.locate(at[0]), "first given here", {}});
                ok = false;
            }
        }
        for (pugi::xml_node child = el.last_child(); child; child = child.previous_sibling()) {
            if (child.type() == pugi::node_element) {
                stack.push_back(child);
            }
        }
    }
    return ok;
}

SourceLocation XmlDocument::locateText(pugi::xml_node node) const {
    std::ptrdiff_t off = node.offset_debug();
    if (off < 0) {
        return SourceLocation{source_.path(), 0, 0};
    }
    std::size_t e = tagEnd(static_cast<std::size_t>(off));
    const std::string& text = source_.text();
    // A self-closing element has no text: its own position, not whatever follows it.
    if (e > 0 && e < text.size() && text[e - 1] == '/') {
        return locate(node);
    }
    std::size_t i = e + 1;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) {
        ++i;
    }
    return source_.locate(i);
}

bool parseInteger(std::string_view text, long long& out) {
    std::size_t b = text.find_first_not_of(" \t\r\n");
    std::size_t e = text.find_last_not_of(" \t\r\n");
    if (b == std::string_view::npos) {
        return false;
    }
    text = text.substr(b, e - b + 1);
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
    }
    auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && p == text.data() + text.size();
}

bool checkVersion(const XmlDocument& doc, pugi::xml_node root, Diagnostics& diags) {
    pugi::xml_attribute va = root.attribute("Version");
    if (!va) {
        diags.warning("PPV001", doc.locate(root),
                      std::string("<") + root.name() + "> has no Version attribute; read as Version=\"1\"");
        return true;
    }
    long long v = 0;
    if (!parseInteger(va.value(), v)) {
        diags.error("PPV002", doc.locate(root, va),
                    std::string("Version must be an integer, got \"") + va.value() + "\"");
        return false;
    }
    if (v < 0) {
        diags.error("PPV002", doc.locate(root, va), "invalid format version " + std::to_string(v));
        return false;
    }
    if (v == 0) {
        diags.warning("PPV001", doc.locate(root, va), "Version=\"0\" is deprecated; read as Version=\"1\"");
        return true;
    }
    if (v > 1) {
        diags.error("PPV003", doc.locate(root, va),
                    "unsupported format version " + std::to_string(v) + " (this ppfx reads version 1)");
        return false;
    }
    return true;
}

} // namespace ppfx::format
