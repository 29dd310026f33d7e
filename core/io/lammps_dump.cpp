#include "io/lammps_dump.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <limits>
#include <memory>
#include <string_view>

#include "common/error.hpp"

namespace soilfabric {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Lines of a text file, read in large blocks (a line may span two blocks).
class LineReader {
 public:
  explicit LineReader(const std::string& path)
      : path_(path), file_(std::fopen(path.c_str(), "rb")) {
    if (!file_)
      throw InputError::field("dump file", path, "cannot be opened (missing or unreadable)");
    buffer_.resize(kBlock);
  }
  // The next line without its newline; false at the end of the file.
  bool next(std::string_view& line) {
    for (;;) {
      const char* begin = buffer_.data() + pos_;
      const char* end = buffer_.data() + filled_;
      const char* newline = std::find(begin, end, '\n');
      if (newline != end) {
        line = std::string_view(begin, static_cast<std::size_t>(newline - begin));
        pos_ += line.size() + 1;
        ++number_;
        return true;
      }
      if (eof_) {
        if (begin == end) return false;
        line = std::string_view(begin, static_cast<std::size_t>(end - begin));
        pos_ = filled_;
        ++number_;
        return true;
      }
      refill();
    }
  }
  std::size_t lineNumber() const { return number_; }
  const std::string& path() const { return path_; }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 22;
  void refill() {
    const std::size_t rest = filled_ - pos_;
    std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(pos_),
              buffer_.begin() + static_cast<std::ptrdiff_t>(filled_), buffer_.begin());
    if (rest == buffer_.size()) buffer_.resize(2 * buffer_.size());  // a very long line
    filled_ = rest;
    pos_ = 0;
    const std::size_t got =
        std::fread(buffer_.data() + filled_, 1, buffer_.size() - filled_, file_.get());
    filled_ += got;
    if (got == 0) {
      if (std::ferror(file_.get())) throw Error("reading " + path_ + " failed");
      eof_ = true;
    }
  }

  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0, filled_ = 0, number_ = 0;
  bool eof_ = false;
};

InputError dumpError(const LineReader& in, const std::string& what) {
  return InputError(in.path() + ", line " + std::to_string(in.lineNumber()) + ": " + what);
}

std::string_view expectLine(LineReader& in, const char* what) {
  std::string_view line;
  if (!in.next(line)) throw dumpError(in, std::string("ends before ") + what);
  return line;
}

// Calls `word` with every blank-separated word of `line`, left to right.
template <typename Word>
void forEachWord(std::string_view line, Word&& word) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) word(line.substr(start, i - start));
  }
}

template <typename T>
T parseNumber(const LineReader& in, std::string_view text, const char* what) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw dumpError(in, std::string(what) + " \"" + std::string(text) + "\" is not a number");
  }
  return value;
}

}  // namespace

LammpsDumpHeader readLammpsDump(const std::string& path, const std::vector<std::string>& requested,
                                const std::vector<std::string>& required,
                                const std::function<void(const double* values)>& row) {
  LineReader in(path);
  LammpsDumpHeader header;
  if (expectLine(in, "ITEM: TIMESTEP") != "ITEM: TIMESTEP") {
    throw dumpError(in, "is not a LAMMPS dump (it must start with \"ITEM: TIMESTEP\")");
  }
  header.timestep = parseNumber<std::int64_t>(in, expectLine(in, "the timestep"), "timestep");
  std::string_view count_item = expectLine(in, "the row count");
  if (count_item != "ITEM: NUMBER OF ATOMS" && count_item != "ITEM: NUMBER OF ENTRIES") {
    throw dumpError(in, "expected \"ITEM: NUMBER OF ATOMS\" or \"ITEM: NUMBER OF ENTRIES\"");
  }
  header.rows = parseNumber<std::size_t>(in, expectLine(in, "the row count"), "row count");
  std::string_view line = expectLine(in, "ITEM: BOX BOUNDS");
  if (!line.starts_with("ITEM: BOX BOUNDS")) throw dumpError(in, "expected \"ITEM: BOX BOUNDS\"");
  for (int axis = 0; axis < 3; ++axis) expectLine(in, "the box bounds");
  line = expectLine(in, "the column names");
  std::vector<std::string_view> items;
  forEachWord(line, [&](std::string_view w) { items.push_back(w); });
  if (items.size() < 2 || items[0] != "ITEM:" || (items[1] != "ATOMS" && items[1] != "ENTRIES")) {
    throw dumpError(in, "expected \"ITEM: ATOMS ...\" or \"ITEM: ENTRIES ...\"");
  }
  for (std::size_t k = 2; k < items.size(); ++k) header.columns.emplace_back(items[k]);
  for (const std::string& name : requested) {
    const auto at = std::find(header.columns.begin(), header.columns.end(), name);
    header.index_of_requested.push_back(
        at == header.columns.end() ? -1 : static_cast<int>(at - header.columns.begin()));
  }
  for (const std::string& name : required) {
    if (std::find(header.columns.begin(), header.columns.end(), name) == header.columns.end()) {
      throw dumpError(in, "has no column \"" + name +
                              "\" (the deck of soilfabric-cli export "
                              "writes it)");
    }
  }
  // Which requested value each column feeds, so a row is parsed left to right once.
  std::vector<int> target(header.columns.size(), -1);
  for (std::size_t r = 0; r < requested.size(); ++r) {
    if (header.index_of_requested[r] >= 0) {
      target[static_cast<std::size_t>(header.index_of_requested[r])] = static_cast<int>(r);
    }
  }
  std::vector<double> values(requested.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t rows = 0;
  while (in.next(line)) {
    if (line.empty() || line == "\r") continue;
    if (rows == header.rows)
      throw dumpError(in, "has more rows than the " + std::to_string(header.rows) +
                              " its header announces (one snapshot per file)");
    std::size_t column = 0;
    forEachWord(line, [&](std::string_view word) {
      if (column < target.size() && target[column] >= 0) {
        values[static_cast<std::size_t>(target[column])] = parseNumber<double>(in, word, "value");
      }
      ++column;
    });
    if (column != header.columns.size()) {
      throw dumpError(in, "has " + std::to_string(column) + " values for " +
                              std::to_string(header.columns.size()) + " columns");
    }
    row(values.data());
    ++rows;
  }
  if (rows != header.rows) {
    throw dumpError(in, "ends after " + std::to_string(rows) + " of the " +
                            std::to_string(header.rows) + " rows its header announces");
  }
  return header;
}

}  // namespace soilfabric
