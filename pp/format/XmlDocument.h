// pugixml with positions: parses a SourceText and maps nodes and attributes back to line:column, so every
// diagnostic of the .pp and .mat parsers points at the exact place in the file.
#pragma once

#include "base/Diagnostic.h"
#include "base/SourceText.h"

#include <memory>
#include <pugixml.hpp>
#include <string_view>
#include <vector>

namespace ppfx::format {

class XmlDocument {
public:
    // Parses source; a syntax error is reported as PPX001 at its position and parse() returns nullptr.
    // An internal <!DOCTYPE ...[...]> subset is accepted and skipped; its root name is checked by the caller
    // through doctypeName().
    static std::unique_ptr<XmlDocument> parse(SourceText source, Diagnostics& diags);

    [[nodiscard]] const SourceText& source() const { return source_; }
    [[nodiscard]] pugi::xml_node root() const { return doc_.document_element(); }
    // The root name declared by <!DOCTYPE NAME ...>, empty when there is none.
    [[nodiscard]] const std::string& doctypeName() const { return doctypeName_; }
    [[nodiscard]] SourceLocation doctypeLocation() const { return source_.locate(doctypeOffset_); }

    [[nodiscard]] SourceLocation locate(pugi::xml_node node) const;
    // Position of the attribute's name inside its element's start tag (the element's position if not found).
    [[nodiscard]] SourceLocation locate(pugi::xml_node node, pugi::xml_attribute attr) const;
    // Position of the element's text content (just after the start tag).
    [[nodiscard]] SourceLocation locateText(pugi::xml_node node) const;

    // Reports `code` at every repetition of an attribute in one element (pugixml keeps them all, and
    // readers took the first or the last, whichever their loop found), with a note at the first. False
    // when there was one.
    bool checkDuplicateAttributes(std::string_view code, Diagnostics& diags) const;

private:
    XmlDocument() = default;
    [[nodiscard]] std::size_t tagEnd(std::size_t from) const;
    // Offsets of every "name=" inside the element's start tag, in order.
    [[nodiscard]] std::vector<std::size_t> attributeOffsets(pugi::xml_node node, std::string_view name) const;

    SourceText source_;
    std::string buffer_; // pugixml parses in place; offsets index this copy, identical to the source text
    pugi::xml_document doc_;
    std::string doctypeName_;
    std::size_t doctypeOffset_ = 0;
};

// Shared version rule of both formats (the original's): missing or 0 -> warning, load as version 1; 1 ->
// fine; >1 unsupported, negative or not an integer -> error. Returns false on error.
bool checkVersion(const XmlDocument& doc, pugi::xml_node root, Diagnostics& diags);

// Parses a whole-text integer/double; no trailing garbage; false on failure.
bool parseInteger(std::string_view text, long long& out);

} // namespace ppfx::format
