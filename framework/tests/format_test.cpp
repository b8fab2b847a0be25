// Text from outside made printable: what a terminal, a browser and a JSON
// writer can all take, with every odd byte still visible.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "framework/format.h"

namespace texmap {
namespace {

TEST(Printable, KeepsValidTextAndEscapesWhatIsNot) {
    EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\nnext\tcell"),
              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\nnext\tcell");
    EXPECT_EQ(printable("caf\xe9"), "caf\\xE9");                       // Latin-1
    EXPECT_EQ(printable("\x1b[2Jx\r"), "\\x1B[2Jx\\x0D");              // a terminal's escape
    EXPECT_EQ(printable("\xc0\xaf"), "\\xC0\\xAF");                    // overlong '/'
    EXPECT_EQ(printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // a surrogate
    EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // past U+10FFFF
    EXPECT_EQ(printable("\xe2\x82"), "\\xE2\\x82");                    // cut short
    EXPECT_EQ(printable("a\nb\tc", true), "a\\x0Ab\\x09c");
    EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
}

TEST(Printable, AnyBytesDumpAsStrictJson) {
    std::string all;
    for (int i = 0; i < 256; ++i) all += char(i), all += char(255 - i);
    EXPECT_NO_THROW((void)nlohmann::json(printable(all)).dump());
}

}  // namespace
}  // namespace texmap
