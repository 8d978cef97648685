#include "shader/GlslScanner.h"

#include <algorithm>

namespace ppfx::shader {

bool isWordChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool isBlankChar(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool GlslScanner::atWordStart() const {
    return pos_ < text_.size() && isWordChar(text_[pos_]) && (pos_ == 0 || !isWordChar(text_[pos_ - 1]));
}

void GlslScanner::skipBlanks() {
    while (pos_ < text_.size() && isBlankChar(text_[pos_])) {
        ++pos_;
    }
}

bool GlslScanner::blanks() {
    const std::size_t from = pos_;
    skipBlanks();
    return pos_ > from;
}

bool GlslScanner::word(std::string_view w) {
    // Compared before the run is measured, so that a long word costs no more than w's length; the first
    // character alone turns most starts away.
    if (w.empty() || pos_ >= text_.size() || text_[pos_] != w[0] || text_.compare(pos_, w.size(), w) != 0) {
        return false;
    }
    const std::size_t end = pos_ + w.size();
    if (end < text_.size() && isWordChar(text_[end])) {
        return false;
    }
    pos_ = end;
    return true;
}

bool GlslScanner::wordOf(std::span<const std::string_view> words) {
    return std::any_of(words.begin(), words.end(), [&](std::string_view w) { return word(w); });
}

std::string_view GlslScanner::anyWord() {
    const std::size_t from = pos_;
    while (pos_ < text_.size() && isWordChar(text_[pos_])) {
        ++pos_;
    }
    return text_.substr(from, pos_ - from);
}

std::string_view GlslScanner::identifier() {
    if (pos_ >= text_.size() || (text_[pos_] >= '0' && text_[pos_] <= '9')) {
        return {};
    }
    return anyWord();
}

bool GlslScanner::punct(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
        ++pos_;
        return true;
    }
    return false;
}

bool GlslScanner::tokens(std::initializer_list<std::string_view> tokens) {
    const std::size_t from = pos_;
    bool first = true;
    for (std::string_view t : tokens) {
        if (!first) {
            skipBlanks();
        }
        first = false;
        const bool ok = t.size() == 1 && !isWordChar(t[0]) ? punct(t[0]) : word(t);
        if (!ok) {
            pos_ = from;
            return false;
        }
    }
    return true;
}

bool GlslScanner::past(char c) {
    // The answer for a start at or after pastFrom_ and up to pastAt_ is pastAt_: no c lies between.
    if (!(pastKnown_ && pastChar_ == c && pos_ >= pastFrom_ && pos_ <= pastAt_)) {
        pastKnown_ = true;
        pastChar_ = c;
        pastFrom_ = pos_;
        pastAt_ = text_.find(c, pos_);
    }
    if (pastAt_ == std::string_view::npos) {
        return false;
    }
    pos_ = pastAt_ + 1;
    return true;
}

void GlslScanner::skipWordsWithBlanks(std::span<const std::string_view> words) {
    // Every word start inside a run ends where the run ends.
    if (wordsKey_ == words.data() && pos_ >= wordsFrom_ && pos_ < wordsTo_ && atWordStart()) {
        pos_ = wordsTo_;
        return;
    }
    const std::size_t from = pos_;
    for (;;) {
        const std::size_t at = pos_;
        if (!(wordOf(words) && blanks())) {
            pos_ = at;
            break;
        }
    }
    if (pos_ > from) {
        wordsKey_ = words.data();
        wordsFrom_ = from;
        wordsTo_ = pos_;
    }
}

void forEachMatch(std::string_view text, const GlslPattern& pattern,
                  const std::function<void(std::size_t begin, std::size_t end)>& found) {
    GlslScanner s(text);
    std::size_t i = 0;
    while (i < text.size()) {
        if (!isWordChar(text[i]) || (i > 0 && isWordChar(text[i - 1]))) {
            ++i;
            continue;
        }
        s.seek(i);
        if (pattern(s) && s.pos() > i) {
            found(i, s.pos());
            i = s.pos();
            continue;
        }
        while (i < text.size() && isWordChar(text[i])) {
            ++i; // no other word starts inside this one
        }
    }
}

int replaceMatches(std::string& text, const GlslPattern& pattern,
                   const std::function<std::string(std::string_view match)>& replacement) {
    std::string out;
    std::size_t last = 0;
    int count = 0;
    const std::string_view view(text);
    forEachMatch(view, pattern, [&](std::size_t begin, std::size_t end) {
        out.append(view.substr(last, begin - last));
        out += replacement(view.substr(begin, end - begin));
        last = end;
        ++count;
    });
    if (count > 0) {
        out.append(view.substr(last));
        text = std::move(out);
    }
    return count;
}

bool hasWord(std::string_view text, std::string_view word) {
    std::size_t i = 0;
    while (i < text.size()) {
        if (!isWordChar(text[i])) {
            ++i;
            continue;
        }
        const std::size_t from = i;
        while (i < text.size() && isWordChar(text[i])) {
            ++i;
        }
        if (text.substr(from, i - from) == word) {
            return true;
        }
    }
    return false;
}

} // namespace ppfx::shader
