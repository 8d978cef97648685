// A cursor over shader text for the small pattern scans of the shader code: the output scan every shader goes
// through (shader/ShaderSource.h) and the text analysis and rewriting of pass fusion (shader/PassFusion.h).
// They were regular expressions; std::regex recurses once per character a quantifier matches, and adversarial
// input (a long run of blanks, an unclosed "layout(") overflowed the stack (tests/fuzz/README.md). Every step
// here is a loop. A pattern tried at every word start reads each part of the text a bounded number of times
// when the two steps that may jump far ("up to the next ')'", a run of qualifiers) remember their last
// answer: consecutive starts that lead to the same place ask them the same question (the patterns of shader/
// remember, on top, where a continuation already failed).
//
// The character classes are those of the expressions replaced, in the C locale: a word character is
// [A-Za-z0-9_] (a number is a word too, as \w saw it), a blank one of " \t\n\v\f\r".
#pragma once

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

namespace ppfx::shader {

bool isWordChar(char c);
bool isBlankChar(char c);

class GlslScanner {
public:
    explicit GlslScanner(std::string_view text) : text_(text) {}

    [[nodiscard]] std::string_view text() const { return text_; }
    [[nodiscard]] std::size_t pos() const { return pos_; }
    void seek(std::size_t pos) { pos_ = pos < text_.size() ? pos : text_.size(); }
    [[nodiscard]] bool atEnd() const { return pos_ >= text_.size(); }
    // A word starts here: \b followed by a word character.
    [[nodiscard]] bool atWordStart() const;

    // Each step consumes what it matches and says whether it matched; a step that does not match leaves the
    // position where it was.

    // \s*
    void skipBlanks();
    // \s+
    bool blanks();
    // The word here (the whole run of word characters) is w.
    bool word(std::string_view w);
    // The word here is one of words.
    bool wordOf(std::span<const std::string_view> words);
    // \w+: the word here, whatever it is (empty when there is none).
    std::string_view anyWord();
    // [A-Za-z_]\w*: the word here when it does not start with a digit.
    std::string_view identifier();
    // The character c.
    bool punct(char c);
    // tokens in order with optional blanks between them (\s* between each two): a token made of word
    // characters is a whole word, any other is one character. Two words in a row would also match as one.
    bool tokens(std::initializer_list<std::string_view> tokens);
    // [^c]*c: up to and past the next c.
    bool past(char c);
    // (?:(?:w1|w2|...)\s+)*: every word of words that a blank follows. words should outlive the scanner (a
    // static array): the last answer is remembered by its address.
    void skipWordsWithBlanks(std::span<const std::string_view> words);

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    // The last answers of the steps that may jump far. A run of words with blanks [from, to) ends at `to`
    // from any word start inside it; the next c at or after `from` is at `at` from any start up to it.
    const std::string_view* wordsKey_ = nullptr;
    std::size_t wordsFrom_ = 0, wordsTo_ = 0;
    bool pastKnown_ = false;
    char pastChar_ = '\0';
    std::size_t pastFrom_ = 0, pastAt_ = 0;
};

// A pattern tried at a word start: true when it matches there, the scanner after its end.
using GlslPattern = std::function<bool(GlslScanner&)>;

// Calls found(begin, end) for every match of pattern, as std::regex_iterator would find those of an
// expression that starts with \b and a word: tried at each word start, leftmost first, the next search from
// the end of the last match.
void forEachMatch(std::string_view text, const GlslPattern& pattern,
                  const std::function<void(std::size_t begin, std::size_t end)>& found);

// Replaces every match (as forEachMatch finds them) by what replacement returns for its text; the count.
int replaceMatches(std::string& text, const GlslPattern& pattern,
                   const std::function<std::string(std::string_view match)>& replacement);

// The text has the whole word `word` somewhere (\bword\b).
bool hasWord(std::string_view text, std::string_view word);

} // namespace ppfx::shader
