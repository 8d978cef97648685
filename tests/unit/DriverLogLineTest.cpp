// One line of a GLSL compiler's info log (gpu/DriverLogLine.h), in the two styles gpu/Program.cpp maps back
// to the original files: Mesa's and NVIDIA's, and the lines that are neither (they become notes).
#include "gpu/DriverLogLine.h"

#include <climits>
#include <gtest/gtest.h>
#include <string>

namespace {

using ppfx::gpu::DriverLogLine;

TEST(DriverLogLineTest, MesaStyle) {
    const auto l = DriverLogLine::parse("0:12(5): error: `foo' undeclared");
    ASSERT_TRUE(l);
    EXPECT_EQ(l->sourceString, 0);
    EXPECT_EQ(l->line, 12);
    EXPECT_EQ(l->column, 5);
    EXPECT_TRUE(l->error);
    EXPECT_EQ(l->message, "`foo' undeclared");
    // Anything between the severity and its colon is skipped; "info" is a warning; blanks before the
    // message are not part of it, those inside are.
    const auto w = DriverLogLine::parse("  3:4(17): warning(prec):\t  unused  x ");
    ASSERT_TRUE(w);
    EXPECT_EQ(w->sourceString, 3);
    EXPECT_FALSE(w->error);
    EXPECT_EQ(w->message, "unused  x ");
    const auto i = DriverLogLine::parse("1:2(3): info:");
    ASSERT_TRUE(i);
    EXPECT_FALSE(i->error);
    EXPECT_EQ(i->message, "");
}

TEST(DriverLogLineTest, NvidiaStyle) {
    const auto l = DriverLogLine::parse("0(12) : error C0000: syntax error, unexpected ';'");
    ASSERT_TRUE(l);
    EXPECT_EQ(l->line, 12);
    EXPECT_EQ(l->column, 0);
    EXPECT_TRUE(l->error);
    EXPECT_EQ(l->message, "syntax error, unexpected ';'");
    const auto w = DriverLogLine::parse("2(7): warning C7050: \"x\" might be used before being initialized");
    ASSERT_TRUE(w);
    EXPECT_EQ(w->sourceString, 2);
    EXPECT_FALSE(w->error);
    EXPECT_EQ(w->message, "\"x\" might be used before being initialized");
    // No code: the first word is taken as one all the same (as the expression replaced did).
    const auto n = DriverLogLine::parse("0(1) : error : bad");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->message, "bad");
}

TEST(DriverLogLineTest, OtherLinesAreNotParsed) {
    for (const char* line : {"", "error: no location", "0:12(5) error: no colon", "0:12(5): fatal: x",
                             "0:12: error: no column", "a:1(2): error: x", "0(12) : note: x",
                             "0(12 : error: x", "0:1(2): error no colon after the severity"}) {
        EXPECT_FALSE(DriverLogLine::parse(line)) << line;
    }
    // A carriage return (a log with CRLF line ends) in the message: not a log line, as '.' never matched it.
    EXPECT_FALSE(DriverLogLine::parse("0:1(2): error: x\r"));
    EXPECT_TRUE(DriverLogLine::parse("0:1(2): error:\r"));
}

TEST(DriverLogLineTest, LongNumbersAndLongLines) {
    // std::stoi threw on these; the parse takes the largest int.
    const auto l = DriverLogLine::parse("99999999999999999999:00000000000000000012(2147483648): error: x");
    ASSERT_TRUE(l);
    EXPECT_EQ(l->sourceString, INT_MAX);
    EXPECT_EQ(l->line, 12);
    EXPECT_EQ(l->column, INT_MAX);
    const std::string blanks(1 << 20, ' ');
    const auto b = DriverLogLine::parse(blanks + "0:1(2): error:" + blanks + "x" + blanks);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->message, "x" + blanks);
    EXPECT_FALSE(DriverLogLine::parse(blanks));
    EXPECT_FALSE(DriverLogLine::parse(std::string(1 << 20, '0')));
}

} // namespace
