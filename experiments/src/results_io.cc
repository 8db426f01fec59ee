// Number formatting, CSV tables and atomic writes (results_io.h).
#include "objik/exp/results_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

// RFC 4180: quote a field holding a separator, quote or line break.
std::string CsvText(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

// A JSON string literal.
std::string JsonText(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// The header or row as one CSV line (with '\n').
std::string CsvLine(const CsvRow& row) {
  std::string line;
  for (size_t i = 0; i < row.size(); ++i) {
    if (i > 0) line += ',';
    line += row[i].Csv();
  }
  return line + '\n';
}

// Flushes a written file to disk (best effort: a failure here is not fatal).
void SyncFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const std::to_chars_result result = std::to_chars(
      buffer, buffer + sizeof buffer, value, std::chars_format::general, 9);
  return std::string(buffer, result.ptr);
}

std::string Value::Csv() const {
  switch (kind_) {
    case Kind::kText:
      return CsvText(text_);
    case Kind::kInteger:
      return std::to_string(integer_);
    case Kind::kNumber:
      break;
  }
  return FormatNumber(number_);
}

std::string Value::Json() const {
  switch (kind_) {
    case Kind::kText:
      return JsonText(text_);
    case Kind::kInteger:
      return std::to_string(integer_);
    case Kind::kNumber:
      break;
  }
  return std::isfinite(number_) ? FormatNumber(number_) : "null";
}

double Value::AsNumber() const {
  switch (kind_) {
    case Kind::kText:
      return std::numeric_limits<double>::quiet_NaN();
    case Kind::kInteger:
      return static_cast<double>(integer_);
    case Kind::kNumber:
      break;
  }
  return number_;
}

CsvTable::CsvTable(std::vector<std::string> header)
    : header_(std::move(header)) {
  if (header_.empty()) throw std::invalid_argument("CSV table: empty header");
  for (size_t i = 0; i < header_.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (header_[i] == header_[j]) {
        throw std::invalid_argument("CSV table: column '" + header_[i] +
                                    "' appears twice");
      }
    }
  }
}

void CsvTable::AddRow(CsvRow row) {
  if (row.size() != header_.size()) {
    throw std::invalid_argument(
        "CSV table: row " + std::to_string(rows_.size()) + " has " +
        std::to_string(row.size()) + " cells; expected " +
        std::to_string(header_.size()) + " (" + header_.front() + ", ...)");
  }
  rows_.push_back(std::move(row));
}

std::vector<double> CsvTable::Column(const std::string& name) const {
  for (size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] != name) continue;
    std::vector<double> values;
    values.reserve(rows_.size());
    for (const CsvRow& row : rows_) values.push_back(row[c].AsNumber());
    return values;
  }
  throw std::invalid_argument("CSV table: no column '" + name + "'");
}

void WriteFileAtomically(const fs::path& path,
                         const std::function<void(std::ostream&)>& write) {
  // the folder, then a temporary file beside the target
  const fs::path dir = path.parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create folder '" + dir.string() +
                             "': " + ec.message());
  }
  const fs::path temp = dir / ("." + path.filename().string() + ".tmp-" +
                               std::to_string(static_cast<long>(::getpid())));
  try {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error("cannot write '" + path.string() + "'");
    write(file);
    file.flush();
    if (!file) {
      throw std::runtime_error("cannot write '" + path.string() +
                               "': write failed (disk full?)");
    }
    file.close();
    SyncFile(temp);
    // the rename replaces the previous file in one step
    fs::rename(temp, path, ec);
    if (ec) {
      throw std::runtime_error("cannot write '" + path.string() +
                               "': " + ec.message());
    }
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void WriteCsv(const fs::path& path, const std::vector<std::string>& header,
              std::size_t row_count,
              const std::function<void(std::size_t, CsvRow*)>& fill_row) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    const CsvRow header_row(header.begin(), header.end());
    out << CsvLine(header_row);
    CsvRow row;
    for (std::size_t i = 0; i < row_count; ++i) {
      row.clear();
      fill_row(i, &row);
      if (row.size() != header.size()) {
        throw std::invalid_argument(
            "'" + path.string() + "': row " + std::to_string(i) + " has " +
            std::to_string(row.size()) + " cells; expected " +
            std::to_string(header.size()));
      }
      out << CsvLine(row);
    }
  });
}

void WriteCsv(const fs::path& path, const CsvTable& table) {
  WriteCsv(path, table.header(), table.rows().size(),
           [&](std::size_t i, CsvRow* row) { *row = table.rows()[i]; });
}

}  // namespace objik::exp
