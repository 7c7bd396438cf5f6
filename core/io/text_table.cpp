#include "core/io/text_table.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace motbench {

struct TextTable::FileSource {
  int fd = -1;
  std::vector<char> buffer;
  bool at_end = false;
  ~FileSource() {
    if (fd >= 0) ::close(fd);
  }
};

TextTable::TextTable(std::string path, std::string_view content, char separator)
    : path_(std::move(path)), content_(content), sep_(separator) {}

TextTable::TextTable(TextTable&&) noexcept = default;
TextTable& TextTable::operator=(TextTable&&) noexcept = default;
TextTable::~TextTable() = default;

TextTable TextTable::from_file(std::string path, char separator, std::size_t chunk_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "", "is a directory, expected a file");
  auto source = std::make_unique<FileSource>();
  source->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (source->fd < 0) throw InputError(path, "", "", "cannot be opened for reading");
  source->buffer.resize(std::max<std::size_t>(chunk_bytes, 1));
  TextTable t(std::move(path), {}, separator);
  t.file_ = std::move(source);
  return t;
}

bool TextTable::refill() {
  if (!file_ || file_->at_end) return false;
  std::vector<char>& b = file_->buffer;
  const std::size_t start = std::min(pos_, content_.size());
  const std::size_t tail = content_.size() - start;
  if (tail > 0) std::memmove(b.data(), content_.data() + start, tail);
  if (tail == b.size()) b.resize(2 * b.size());  // one line longer than the buffer
  ssize_t n = 0;
  do {
    n = ::read(file_->fd, b.data() + tail, b.size() - tail);
  } while (n < 0 && errno == EINTR);
  if (n < 0) throw InputError(path_, "", "", std::string("read failed: ") + std::strerror(errno));
  if (n == 0) file_->at_end = true;
  content_ = std::string_view(b.data(), tail + static_cast<std::size_t>(n));
  pos_ = 0;
  return n > 0;
}

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

// Bit 7 of byte k is set where byte k of `x` is zero (exact: no carry crosses a byte).
std::uint64_t zero_bytes(std::uint64_t x) {
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
  return ~(((x & kLow7) + kLow7) | x | kLow7);
}

// Bit 7 of byte k is set where byte k of `w` is `c`.
std::uint64_t equal_bytes(std::uint64_t w, char c) {
  return zero_bytes(w ^ (0x0101010101010101ULL * static_cast<unsigned char>(c)));
}

// Bit 7 of byte k is set where byte k of `w` is ' ' or '\t'.
std::uint64_t blank_bytes(std::uint64_t w) {
  return equal_bytes(w, ' ') | equal_bytes(w, '\t');
}

// Bit k set where byte k of the 64 from `p` is a blank; of those only the first `n` are the
// line's, the rest count as blanks. Eight bytes at a time: their blank bytes' top bits,
// gathered into one byte by a multiplication. The 64 bytes are read in place when `readable`
// of them are there (the text after the line), else from a padded copy.
std::uint64_t blank_bits(const char* p, std::size_t n, std::size_t readable) {
  char block[64];
  if (readable < 64) {
    std::memset(block, ' ', sizeof block);
    std::memcpy(block, p, std::min(n, readable));
    p = block;
  }
  std::uint64_t bits = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (int k = 0; k < 8; ++k) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + 8 * k, sizeof w);
      bits |= ((blank_bytes(w) * 0x0002040810204081ULL) >> 56) << (8 * k);
    }
  } else {
    for (int k = 0; k < 64; ++k) bits |= std::uint64_t{is_blank(p[k])} << k;
  }
  return n < 64 ? bits | (~std::uint64_t{0} << n) : bits;
}

}  // namespace

void TextTable::grow_fields() {
  fields_.resize(2 * fields_.size() + 16);
}

void TextTable::split_on_blanks(std::string_view line) {
  // Fields begin and end where blank and non-blank bytes meet: those edges are found 64 bytes
  // at a time, so the loop has no branch on field lengths (which vary from field to field).
  const char* const p = line.data();
  const std::size_t n = line.size();
  const auto readable = static_cast<std::size_t>(content_.data() + content_.size() - p);
  bool in_field = false;
  std::size_t start = 0;
  std::uint64_t blank_before = 1;  // the byte before the line counts as blank
  for (std::size_t base = 0; base < n; base += 64) {
    const std::uint64_t blank = blank_bits(p + base, n - base, readable - base);
    std::uint64_t edges = blank ^ ((blank << 1) | blank_before);
    blank_before = blank >> 63;
    for (; edges != 0; edges &= edges - 1) {
      const std::size_t at = base + static_cast<std::size_t>(std::countr_zero(edges));
      if (in_field) add_field(std::string_view(p + start, at - start));
      start = at;
      in_field = !in_field;
    }
  }
  if (in_field) add_field(std::string_view(p + start, n - start));
}

void TextTable::split_on_separator(std::string_view line) {
  if (line.find_first_not_of(" \t") == std::string_view::npos) return;
  std::size_t i = 0;
  while (true) {
    std::size_t j = line.find(sep_, i);
    std::string_view f = line.substr(i, j == std::string_view::npos ? line.size() - i : j - i);
    while (!f.empty() && is_blank(f.front())) f.remove_prefix(1);
    while (!f.empty() && is_blank(f.back())) f.remove_suffix(1);
    add_field(f);
    if (j == std::string_view::npos) return;
    i = j + 1;
  }
}

bool TextTable::next() {
  while (true) {
    std::size_t end = content_.find('\n', pos_);
    if (end == std::string_view::npos) {
      if (refill()) continue;
      if (pos_ >= content_.size()) return false;
      end = content_.size();  // a last line without '\n'
    }
    std::string_view line = content_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    num_fields_ = 0;
    if (sep_ == ' ')
      split_on_blanks(line);
    else
      split_on_separator(line);
    if (num_fields_ > 0) return true;
  }
}

void TextTable::expect_columns(std::size_t n, std::size_t m,
                               std::span<const std::string_view> names) const {
  const std::size_t found = num_fields_;
  if (found >= n && found <= m) return;
  std::string want = n == m ? std::to_string(n) : std::to_string(n) + " to " + std::to_string(m);
  const std::string counts = "expected " + want + " columns, found " + std::to_string(found);
  if (names.empty()) throw InputError(path_, std::to_string(line_no_), "", counts);
  if (found < n) fail(found < names.size() ? names[found] : "columns", "missing (" + counts + ")");
  fail("column " + std::to_string(m + 1), "unexpected extra column (" + counts + ")");
}

std::string_view TextTable::text(std::size_t col) const {
  return field(col);
}

void TextTable::column_out_of_range(std::size_t col) const {
  throw std::out_of_range("TextTable: column " + std::to_string(col) + " of " +
                          std::to_string(num_fields_));
}

void TextTable::fail(std::string_view name, const std::string& what) const {
  throw InputError(path_, std::to_string(line_no_), std::string(name), what);
}

namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// `v` (>= 0) with its sign bit set when `negative`, without a branch: signs vary row by row, a
// branch would often mispredict.
double with_sign(double v, bool negative) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) |
                               (static_cast<std::uint64_t>(negative) << 63));
}

// The plain decimals tracking files are made of ("-12.345678", at most 15 digits, no
// exponent), read exactly: the digits as an integer below 2^53 divided by a power of ten
// below 10^23 are two exact doubles, so their one rounded quotient is the correctly rounded
// value from_chars gives, at a fraction of its cost. False for anything else.
bool parse_plain_decimal(const char* p, const char* end, double& out) {
  const bool negative = p < end && *p == '-';
  p += negative;
  std::uint64_t digits = 0;
  int count = 0, fraction = -1;  // fraction: digits after the point, -1 before it
  for (; p < end; ++p) {
    const unsigned d = static_cast<unsigned char>(*p) - unsigned{'0'};
    if (d < 10) {
      digits = digits * 10 + d;
      ++count;
      fraction += fraction >= 0;
    } else if (*p == '.' && fraction < 0) {
      fraction = 0;
    } else {
      return false;
    }
  }
  if (count == 0 || count > 15) return false;
  out = with_sign(static_cast<double>(digits) / kPow10[fraction < 0 ? 0 : fraction], negative);
  return true;
}

// The value of the `n` (0 … 8) digits at `p`, with 8 bytes readable there; -1 when one of
// them is not a digit. All eight at once (the multiplications of fast_float's
// parse_eight_digits): the bytes past `n` are shifted out, leaving leading zeros.
std::int64_t eight_digits(const char* p, int n) {
  if (n == 0) return 0;
  std::uint64_t x = 0;
  std::memcpy(&x, p, sizeof x);
  x = (x - 0x3030303030303030ULL) << (8 * (8 - n));
  if ((((x + 0x7676767676767676ULL) | x) & 0x8080808080808080ULL) != 0) return -1;
  x = x * 10 + (x >> 8);
  x = (((x & 0x000000FF000000FFULL) * 0x000F424000000064ULL) +
       (((x >> 16) & 0x000000FF000000FFULL) * 0x0000271000000001ULL)) >>
      32;
  return static_cast<std::int64_t>(x & 0xFFFFFFFFULL);
}

// parse_plain_decimal for the usual field, at most 8 digits either side of the point and 16
// bytes readable from `p`: both parts read eight digits at a time. False when it does not
// apply or the text is not a plain decimal.
bool parse_short_decimal(const char* p, const char* end, std::size_t readable, double& out) {
  if constexpr (std::endian::native != std::endian::little) return false;
  if (readable < 17) return false;
  const bool negative = *p == '-';
  p += negative;
  const long length = end - p;
  if (length == 0 || length > 16) return false;
  std::uint64_t w = 0;
  std::memcpy(&w, p, sizeof w);
  const std::uint64_t dots = equal_bytes(w, '.');
  const long dot = dots ? std::countr_zero(dots) >> 3 : length;  // past the field: no point
  const long whole = std::min(dot, length), fraction = dot < length ? length - dot - 1 : 0;
  if (whole > 8 || fraction > 8 || whole + fraction == 0 || whole + fraction > 15) return false;
  const std::int64_t a = eight_digits(p, static_cast<int>(whole));
  const std::int64_t b = eight_digits(p + dot + 1, static_cast<int>(fraction));
  if (a < 0 || b < 0) return false;
  const auto scale = static_cast<std::int64_t>(kPow10[fraction]);
  out = with_sign(static_cast<double>(a * scale + b) / kPow10[fraction], negative);
  return true;
}

}  // namespace

double TextTable::number(std::size_t col, std::string_view name) const {
  std::string_view f = field(col);
  double v = 0;
  const char* begin = f.data();
  if (!f.empty() && f.front() == '+') ++begin;
  const auto readable = static_cast<std::size_t>(content_.data() + content_.size() - begin);
  if (parse_short_decimal(begin, f.data() + f.size(), readable, v)) return v;
  if (parse_plain_decimal(begin, f.data() + f.size(), v)) return v;
  auto [ptr, ec] = std::from_chars(begin, f.data() + f.size(), v);
  if (ec != std::errc() || ptr != f.data() + f.size() || f.empty())
    fail(name, "'" + std::string(f) + "' is not a number");
  if (!std::isfinite(v)) fail(name, "'" + std::string(f) + "' is not finite");
  return v;
}

void TextTable::numbers(std::size_t first, std::span<double> out,
                        std::span<const std::string_view> names) const {
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = number(first + k, names[k]);
}

long TextTable::integer(std::size_t col, std::string_view name) const {
  std::string_view f = field(col);
  long v = 0;
  auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || ptr != f.data() + f.size() || f.empty())
    fail(name, "'" + std::string(f) + "' is not an integer");
  return v;
}

}  // namespace motbench
