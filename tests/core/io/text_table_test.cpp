#include "core/io/text_table.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "robustness/robustness_support.hpp"

namespace motbench {
namespace {

struct Row {
  std::size_t line;
  std::vector<std::string> fields;
  bool operator==(const Row&) const = default;
};

std::vector<Row> rows_of(TextTable& t) {
  std::vector<Row> rows;
  while (t.next()) {
    Row r{t.line_number(), {}};
    for (std::size_t c = 0; c < t.columns(); ++c) r.fields.emplace_back(t.text(c));
    rows.push_back(std::move(r));
  }
  return rows;
}

// Lines of 0 … 300 characters, blank lines, tabs, CRLF endings and a last line without '\n'.
std::string awkward_content() {
  std::mt19937 rng(7);
  std::string s;
  for (int line = 0; line < 400; ++line) {
    const int n = static_cast<int>(rng() % 40);
    for (int f = 0; f < n; ++f) {
      s += std::to_string(rng() % 100000);
      s += rng() % 5 == 0 ? "\t" : " ";
    }
    s += line % 17 == 0 ? "\r\n" : "\n";
  }
  return s + "9 8 7";
}

TEST(TextTable, FromFileReadsTheRowsOfTheWholeContentForEveryChunkSize) {
  test::TempFolder dir("text_table");
  const std::string content = awkward_content();
  const std::string path = dir.write("rows.txt", content);
  TextTable whole(path, content, ' ');
  const std::vector<Row> expected = rows_of(whole);
  ASSERT_GT(expected.size(), 300u);
  EXPECT_EQ(expected.back(), (Row{401, {"9", "8", "7"}}));
  // Chunks of 1 and 7 bytes split every line and make the buffer grow for the long ones.
  for (std::size_t chunk : {1u, 7u, 64u, 4096u, 1u << 16}) {
    TextTable streamed = TextTable::from_file(path, ' ', chunk);
    EXPECT_EQ(rows_of(streamed), expected) << "chunk " << chunk;
  }
}

// Fields as a plain scan finds them: runs of bytes other than ' ' and '\t'.
std::vector<std::string> plain_split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line + " ") {
    if (c != ' ' && c != '\t') {
      field += c;
    } else if (!field.empty()) {
      out.push_back(field);
      field.clear();
    }
  }
  return out;
}

TEST(TextTable, SplitsLikeAPlainScanOnRandomLines) {
  // Lines of 0 … 200 bytes (across the splitter's 64-byte blocks, and exactly 64 and 128),
  // with blank runs of any length, fields of one byte, blanks first and last.
  std::mt19937 rng(13);
  const char alphabet[] = {' ', ' ', '\t', 'a', '7', '.', '-', 'Z'};
  std::string content;
  std::vector<std::vector<std::string>> expected;
  for (int line = 0; line < 3000; ++line) {
    const std::size_t length = line % 50 == 0 ? 64 * (1 + line % 3) : rng() % 201;
    std::string text;
    for (std::size_t k = 0; k < length; ++k) text += alphabet[rng() % 8];
    content += text + "\n";
    if (!plain_split(text).empty()) expected.push_back(plain_split(text));
  }
  for (const bool from_file : {false, true}) {
    test::TempFolder dir("text_table");
    const std::string path = dir.write("random.txt", content);
    TextTable t = from_file ? TextTable::from_file(path, ' ', 100) : TextTable(path, content, ' ');
    std::size_t k = 0;
    while (t.next()) {
      ASSERT_LT(k, expected.size());
      std::vector<std::string> fields;
      for (std::size_t c = 0; c < t.columns(); ++c) fields.emplace_back(t.text(c));
      EXPECT_EQ(fields, expected[k]) << "row " << k << (from_file ? " (from file)" : "");
      ++k;
    }
    EXPECT_EQ(k, expected.size());
  }
}

TEST(TextTable, FromFileOfAnEmptyFileHasNoRows) {
  test::TempFolder dir("text_table");
  TextTable t = TextTable::from_file(dir.write("empty.txt", ""), ' ');
  EXPECT_FALSE(t.next());
  EXPECT_FALSE(t.next());
}

TEST(TextTable, FromFileNamesAMissingFileAndAFolder) {
  test::TempFolder dir("text_table");
  test::expect_named_error([&] { (void)TextTable::from_file(dir.file("absent.txt"), ' '); },
                           dir.file("absent.txt"), "", "", "cannot be opened");
  test::expect_named_error([&] { (void)TextTable::from_file(dir.file(""), ' '); }, dir.file(""), "",
                           "", "is a directory");
}

double from_chars_value(const std::string& s) {
  double v = 0;
  const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), v);
  EXPECT_TRUE(ec == std::errc() && ptr == s.data() + s.size()) << s;
  return v;
}

// The field read as the first of a line followed by `after`: with 16 bytes or more after it
// number() reads eight bytes at a time past the field's end, so what follows must not matter.
double table_value(const std::string& s, const std::string& after) {
  const std::string line = s + after;
  TextTable t("numbers.txt", line, ' ');
  EXPECT_TRUE(t.next());
  return t.number(0, "value");
}

void expect_same_bits(const std::string& s) {
  const double b = from_chars_value(s);
  for (const char* after : {"", "\n", " 3.25 1.5 7 8 9 10 11 12", " ........ 12345678901234",
                            "\t1234567890.123456789"}) {
    const double a = table_value(s, after);
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a, sizeof a);
    std::memcpy(&y, &b, sizeof b);
    EXPECT_EQ(x, y) << s << "|" << after << ": " << a << " vs " << b;
  }
}

// number() takes a shortcut for plain decimals; it must give from_chars' double bit for bit.
TEST(TextTable, NumberGivesFromCharsValueBitForBit) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 60000; ++k) {
    const int digits = 1 + static_cast<int>(rng() % 17);  // 16 and 17 take the slow path
    std::string s = rng() % 2 ? "-" : "";
    const int point = static_cast<int>(rng() % (digits + 2)) - 1;  // -1: no point
    for (int d = 0; d < digits; ++d) {
      if (d == point) s += '.';
      s += static_cast<char>('0' + rng() % 10);
    }
    if (point == digits) s += '.';
    expect_same_bits(s);
  }
  for (const char* s : {"0",
                        "-0",
                        "-0.000000",
                        "1.",
                        ".5",
                        "-.25",
                        "+2.5",
                        "0.1",
                        "0.3",
                        "776.295323",
                        "-1.983535",
                        "123456789012345",
                        "999999999999999",
                        "9007199254740993",
                        "0.000000000000001",
                        "1e3",
                        "-2.5E-3",
                        "1234.5e2",
                        "12345678",
                        "123456789",
                        "1234567890",
                        "12345678.12345678",
                        "1234567.123456789",
                        "-0.12345678",
                        "99999999.9999999",
                        ".12345678"})
    expect_same_bits(s);
}

TEST(TextTable, NumberStillRefusesWhatIsNotANumber) {
  for (const char* s : {"1.2.3", "-", ".", "1-2", "--1", "1,5", "abc", "0x10", "inf", "nan",
                        "12.3a", "1.-5", "-.", "1..5", "12345678.1.2"}) {
    const std::string line = std::string(s) + " 1234567890.1234567890";
    TextTable t("numbers.txt", line, ' ');
    ASSERT_TRUE(t.next());
    EXPECT_THROW((void)t.number(0, "value"), InputError) << s;
  }
}

}  // namespace
}  // namespace motbench
