#include "rcac/common/trace.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <set>
#include <sstream>
#include <unistd.h>

namespace rcac {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void check_field(const std::string& f, const std::string& what) {
  if (f.empty()) throw InputError("trace", what + " is empty");
  if (f.find_first_of(",\"\n\r") != std::string::npos)
    throw InputError("trace", what + " contains a comma, quote or line break: \"" + f + "\"");
  if (trim(f) != f) throw InputError("trace", what + " has leading or trailing white space: \"" + f + "\"");
}

// ---------------------------------------------------------------- exact decimal differences
//
// Trace values carry up to ~100 significant digits. long double resolves only ~19, so the
// difference of two decimal strings is formed exactly in decimal and rounded once at the end.

struct Decimal {
  bool negative = false;
  std::string digits;  ///< without leading zeros; empty = zero
  long exponent = 0;   ///< value = ±digits · 10^exponent
};

std::optional<Decimal> parse_decimal(const std::string& s) {
  // [+-]? (D+ [. D*] | . D+) ([eE] [+-]? D+)?
  Decimal d;
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) d.negative = s[i++] == '-';
  std::string mantissa;
  long fraction_digits = 0;
  bool any = false, point = false;
  for (; i < s.size(); ++i) {
    if (s[i] >= '0' && s[i] <= '9') {
      mantissa += s[i];
      any = true;
      if (point) ++fraction_digits;
    } else if (s[i] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (!any) return std::nullopt;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    const size_t first = i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
      if (i - first >= 9) return std::nullopt;  // absurd exponent: left to strtold
      exponent = exponent * 10 + (s[i] - '0');
    }
    if (i == first) return std::nullopt;
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return std::nullopt;
  const size_t nz = mantissa.find_first_not_of('0');
  d.digits = nz == std::string::npos ? "" : mantissa.substr(nz);
  d.exponent = exponent - fraction_digits;
  return d;
}

// |a − b| of non-negative integers given as digit strings of equal length.
std::string subtract_magnitudes(const std::string& a, const std::string& b) {
  const bool a_larger = a >= b;  // equal length: lexicographic = numeric
  const std::string& x = a_larger ? a : b;
  const std::string& y = a_larger ? b : a;
  std::string out(x.size(), '0');
  int borrow = 0;
  for (size_t i = x.size(); i-- > 0;) {
    int d = (x[i] - '0') - (y[i] - '0') - borrow;
    borrow = d < 0;
    if (d < 0) d += 10;
    out[i] = static_cast<char>('0' + d);
  }
  return out;
}

std::string add_magnitudes(const std::string& a, const std::string& b) {
  std::string out(a.size() + 1, '0');
  int carry = 0;
  for (size_t i = a.size(); i-- > 0;) {
    const int d = (a[i] - '0') + (b[i] - '0') + carry;
    carry = d / 10;
    out[i + 1] = static_cast<char>('0' + d % 10);
  }
  out[0] = static_cast<char>('0' + carry);
  return out;
}

// |a − b| rounded once to long double; nullopt if the exponents are too far apart to align cheaply.
std::optional<long double> exact_abs_difference(const Decimal& a, const Decimal& b) {
  if (a.digits.empty() && b.digits.empty()) return 0.0L;
  const long e = std::min(a.digits.empty() ? b.exponent : a.exponent, b.digits.empty() ? a.exponent : b.exponent);
  const long shift_a = a.digits.empty() ? 0 : a.exponent - e;
  const long shift_b = b.digits.empty() ? 0 : b.exponent - e;
  if (shift_a > 2000 || shift_b > 2000) return std::nullopt;
  std::string x = a.digits + std::string(static_cast<size_t>(shift_a), '0');
  std::string y = b.digits + std::string(static_cast<size_t>(shift_b), '0');
  const size_t n = std::max(x.size(), y.size());
  x.insert(0, n - x.size(), '0');
  y.insert(0, n - y.size(), '0');
  // Same sign: |X − Y|; opposite signs: X + Y. A zero's sign does not matter (both give the other).
  std::string r = a.negative == b.negative ? subtract_magnitudes(x, y) : add_magnitudes(x, y);
  const size_t nz = r.find_first_not_of('0');
  if (nz == std::string::npos) return 0.0L;
  r = r.substr(nz);
  // 40 significant digits are far more than long double holds; the rest only shifts the exponent.
  long exponent = e;
  if (r.size() > 40) {
    exponent += static_cast<long>(r.size() - 40);
    r.resize(40);
  }
  const std::string text = r + "e" + std::to_string(exponent);
  return std::strtold(text.c_str(), nullptr);
}

struct Value {
  long double v = 0;
  std::optional<Decimal> decimal;
};

Value parse_value(const std::string& s, const std::string& column, long row, const char* table) {
  Value out;
  errno = 0;
  char* end = nullptr;
  out.v = std::strtold(s.c_str(), &end);
  // strtold also accepts leading white space, which the CSV reader has trimmed already.
  if (s.empty() || end != s.c_str() + s.size() || std::isspace(static_cast<unsigned char>(s[0])))
    throw InputError("trace", std::string(table) + " column " + column + " row " + std::to_string(row) +
                                  ": not a number: \"" + s + "\"");
  out.decimal = parse_decimal(s);
  return out;
}

struct Difference {
  long double abs = 0;
  bool beyond = false;
};

Difference difference(const Value& r, const Value& c, double rtol, double atol) {
  if (!std::isfinite(r.v) || !std::isfinite(c.v)) {
    const bool equal = (std::isnan(r.v) && std::isnan(c.v)) || (std::isinf(r.v) && r.v == c.v);
    if (equal) return {0, false};
    return {INFINITY, true};
  }
  long double d;
  std::optional<long double> exact;
  if (r.decimal && c.decimal) exact = exact_abs_difference(*r.decimal, *c.decimal);
  d = exact ? *exact : std::fabs(c.v - r.v);
  return {d, d > static_cast<long double>(atol) + static_cast<long double>(rtol) * std::fabs(r.v)};
}

std::string format_number(double x, const char* fmt = "%.3e") {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

nlohmann::json json_number(double x) {
  if (std::isfinite(x)) return x;
  return format_number(x);
}

// ---------------------------------------------------------------- SHA-256 (FIPS 180-4)

constexpr std::array<std::uint32_t, 64> kSha256K = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

void sha256_block(std::array<std::uint32_t, 8>& h, const unsigned char* p) {
  std::uint32_t w[64];
  for (int i = 0; i < 16; ++i)
    w[i] = (std::uint32_t(p[4 * i]) << 24) | (std::uint32_t(p[4 * i + 1]) << 16) |
           (std::uint32_t(p[4 * i + 2]) << 8) | std::uint32_t(p[4 * i + 3]);
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    const std::uint32_t ch = (e & f) ^ (~e & g);
    const std::uint32_t t1 = hh + S1 + ch + kSha256K[i] + w[i];
    const std::uint32_t S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
    const std::uint32_t t2 = S0 + maj;
    hh = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += hh;
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& field) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(field, "cannot read " + path + ": " + std::strerror(errno));
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  const int err = std::ferror(f) ? errno : 0;  // e.g. EISDIR: fopen succeeds on a directory
  std::fclose(f);
  if (err) throw InputError(field, "cannot read " + path + ": " + std::strerror(err));
  return out;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  auto failure = [&](int err) { return InputError("out", "cannot write " + path + ": " + std::strerror(err)); };
  // Same directory as path, so rename() is atomic (no cross-file-system move).
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    // Mode 0666 before the umask: the final file gets the usual permissions.
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throw failure(errno);
  }
  if (fd < 0) throw failure(EEXIST);
  auto abandon = [&](int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    return failure(err);
  };
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw abandon(errno);
    }
    p += w;
    left -= static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0) throw abandon(errno);
  const int rc = ::close(fd);
  fd = -1;
  if (rc != 0) throw abandon(errno);
  if (std::rename(temp.c_str(), path.c_str()) != 0) throw abandon(errno);
}

std::string table_to_csv(const Table& t) {
  if (t.columns.empty()) throw InputError("trace", "a table needs at least one column");
  std::set<std::string> seen;
  for (const auto& c : t.columns) {
    check_field(c, "column name");
    if (!seen.insert(c).second) throw InputError("trace", "duplicate column name \"" + c + "\"");
  }
  if (t.columns[0][0] == '#') throw InputError("trace", "the first column name starts with '#' (a comment)");
  std::string out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) out += ',';
      out += fields[i];
    }
    out += '\n';
  };
  line(t.columns);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string where = "row " + std::to_string(r);
    if (row.size() != t.columns.size())
      throw InputError("trace", where + ": expected " + std::to_string(t.columns.size()) + " fields, found " +
                                    std::to_string(row.size()));
    for (size_t i = 0; i < row.size(); ++i) check_field(row[i], where + " column " + t.columns[i]);
    if (row[0][0] == '#') throw InputError("trace", where + ": the first value starts with '#' (a comment)");
    line(row);
  }
  return out;
}

Table parse_csv(const std::string& text, const std::string& source) {
  Table t;
  bool have_header = false;
  size_t pos = 0;
  long line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const size_t nl = text.find('\n', pos);
    const std::string raw = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    // Every line written ends in '\n'; one without it was cut off (e.g. mid-number).
    if (nl == std::string::npos)
      throw InputError("trace", source + " line " + std::to_string(line_no) + ": truncated (no end of line)");
    std::vector<std::string> fields = split_fields(line);
    if (!have_header) {
      std::set<std::string> seen;
      for (const auto& c : fields) {
        if (c.empty()) throw InputError("trace", source + " line " + std::to_string(line_no) + ": empty column name");
        if (!seen.insert(c).second)
          throw InputError("trace", source + " line " + std::to_string(line_no) + ": duplicate column name \"" +
                                        c + "\"");
      }
      t.columns = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw InputError("trace", source + " line " + std::to_string(line_no) + ": expected " +
                                    std::to_string(t.columns.size()) + " fields, found " +
                                    std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
  }
  if (!have_header) throw InputError("trace", source + ": no header row");
  return t;
}

Table read_csv(const std::string& path) { return parse_csv(read_text_file(path, "trace"), path); }

std::string sha256_hex(const std::string& bytes) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t n = bytes.size();
  size_t i = 0;
  for (; i + 64 <= n; i += 64) sha256_block(h, data + i);
  // Padding: 0x80, zeros, then the message length in bits as a 64-bit big-endian number.
  unsigned char tail[128] = {};
  const size_t rest = n - i;
  std::memcpy(tail, data + i, rest);
  tail[rest] = 0x80;
  const size_t tail_len = rest + 1 + 8 <= 64 ? 64 : 128;
  const std::uint64_t bits = static_cast<std::uint64_t>(n) * 8;
  for (int b = 0; b < 8; ++b) tail[tail_len - 1 - b] = static_cast<unsigned char>(bits >> (8 * b));
  sha256_block(h, tail);
  if (tail_len == 128) sha256_block(h, tail + 64);
  char out[65];
  for (int k = 0; k < 8; ++k) std::snprintf(out + 8 * k, 9, "%08x", static_cast<unsigned>(h[k]));
  return std::string(out, 64);
}

CompareResult compare_tables(const Table& ref, const Table& cand, const std::vector<std::string>& columns,
                             double rtol, double atol) {
  if (!(rtol >= 0) || !(atol >= 0) || !std::isfinite(rtol) || !std::isfinite(atol))
    throw InputError("tolerance", "rtol and atol must be finite and >= 0");
  auto index_of = [](const Table& t, const std::string& name) -> long {
    long found = -1;
    for (size_t i = 0; i < t.columns.size(); ++i)
      if (t.columns[i] == name) {
        if (found >= 0) throw InputError("trace", "duplicate column name \"" + name + "\"");
        found = static_cast<long>(i);
      }
    return found;
  };
  auto check_rows = [](const Table& t, const char* which) {
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.rows[r].size() != t.columns.size())
        throw InputError("trace", std::string(which) + " row " + std::to_string(r) + ": expected " +
                                      std::to_string(t.columns.size()) + " fields, found " +
                                      std::to_string(t.rows[r].size()));
  };
  check_rows(ref, "reference");
  check_rows(cand, "candidate");

  std::vector<std::string> wanted = columns;
  if (wanted.empty()) {
    for (const auto& c : ref.columns)
      if (c != "k") wanted.push_back(c);
  } else {
    std::set<std::string> seen;
    for (const auto& c : wanted) {
      if (!seen.insert(c).second) throw InputError("columns", "\"" + c + "\" is listed twice");
      if (index_of(ref, c) < 0) throw InputError("columns", "\"" + c + "\" is not a column of the reference");
    }
  }

  CompareResult result;
  result.rtol = rtol;
  result.atol = atol;
  result.reference_rows = static_cast<long>(ref.rows.size());
  result.candidate_rows = static_cast<long>(cand.rows.size());
  result.rows_compared = std::min(result.reference_rows, result.candidate_rows);
  const long t_col = index_of(ref, "t_s");

  for (const auto& name : wanted) {
    const long ri = index_of(ref, name);
    const long ci = index_of(cand, name);
    if (ci < 0) {
      result.missing_in_candidate.push_back(name);
      continue;
    }
    std::vector<Value> r(result.rows_compared), c(result.rows_compared);
    long double scale = 0;
    for (long k = 0; k < result.rows_compared; ++k) {
      r[k] = parse_value(ref.rows[k][ri], name, k, "reference");
      c[k] = parse_value(cand.rows[k][ci], name, k, "candidate");
      if (std::isfinite(r[k].v)) scale = std::max(scale, std::fabs(r[k].v));
    }
    // Relative differences are taken against max(|r|, floor); the floor only keeps exact zeros of
    // the reference from dividing by zero, so it is tiny against the channel's own scale.
    const long double floor = 1e-30L * scale;
    ChannelDiff ch;
    ch.column = name;
    long double max_abs = 0, max_rel = 0;
    for (long k = 0; k < result.rows_compared; ++k) {
      const Difference d = difference(r[k], c[k], rtol, atol);
      const long double denom = std::max(std::fabs(r[k].v), floor);
      const long double rel = d.abs == 0 ? 0.0L : (denom > 0 && std::isfinite(denom) ? d.abs / denom : INFINITY);
      max_abs = std::max(max_abs, d.abs);
      if (rel > max_rel) {
        max_rel = rel;
        ch.worst_row = k;
      }
      if (d.beyond && ch.first_row_beyond_tol < 0) {
        ch.first_row_beyond_tol = k;
        if (t_col >= 0) ch.t_first_beyond = static_cast<double>(std::strtold(ref.rows[k][t_col].c_str(), nullptr));
      }
    }
    ch.max_abs = static_cast<double>(max_abs);
    ch.max_rel = static_cast<double>(max_rel);
    ch.digits_of_agreement =
        max_rel == 0 ? 40.0 : std::clamp(static_cast<double>(-std::log10(max_rel)), 0.0, 40.0);
    if (ch.first_row_beyond_tol >= 0) result.within_tolerance = false;
    result.channels.push_back(ch);
  }
  if (!result.missing_in_candidate.empty() || result.reference_rows != result.candidate_rows)
    result.within_tolerance = false;
  return result;
}

std::string compare_report_text(const CompareResult& r) {
  std::ostringstream o;
  o << "rows compared: " << r.rows_compared << " (reference " << r.reference_rows << ", candidate "
    << r.candidate_rows << ")\n";
  o << "tolerance: |c - r| <= atol + rtol |r|, rtol = " << format_number(r.rtol, "%.1e")
    << ", atol = " << format_number(r.atol, "%.1e") << "\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-20s %11s %11s %7s %12s %12s %10s\n", "column", "max_abs", "max_rel", "digits",
                "first_beyond", "t_s", "worst_row");
  o << buf;
  for (const auto& c : r.channels) {
    const std::string first = c.first_row_beyond_tol < 0 ? "-" : std::to_string(c.first_row_beyond_tol);
    const std::string t = c.first_row_beyond_tol < 0 ? "-" : format_number(c.t_first_beyond, "%.6g");
    const std::string worst = c.worst_row < 0 ? "-" : std::to_string(c.worst_row);
    std::snprintf(buf, sizeof buf, "%-20s %11s %11s %7.2f %12s %12s %10s\n", c.column.c_str(),
                  format_number(c.max_abs).c_str(), format_number(c.max_rel).c_str(), c.digits_of_agreement,
                  first.c_str(), t.c_str(), worst.c_str());
    o << buf;
  }
  if (!r.missing_in_candidate.empty()) {
    o << "missing in candidate:";
    for (const auto& m : r.missing_in_candidate) o << ' ' << m;
    o << "\n";
  }
  if (r.reference_rows != r.candidate_rows) o << "row counts differ: only the common prefix was compared\n";
  o << "result: " << (r.within_tolerance ? "within tolerance" : "NOT within tolerance") << "\n";
  return o.str();
}

nlohmann::json compare_report_json(const CompareResult& r) {
  nlohmann::json j = nlohmann::json::object();
  j["within_tolerance"] = r.within_tolerance;
  j["rows_compared"] = r.rows_compared;
  j["reference_rows"] = r.reference_rows;
  j["candidate_rows"] = r.candidate_rows;
  j["rtol"] = json_number(r.rtol);
  j["atol"] = json_number(r.atol);
  j["missing_in_candidate"] = r.missing_in_candidate;
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& c : r.channels) {
    nlohmann::json o = nlohmann::json::object();
    o["column"] = c.column;
    o["max_abs"] = json_number(c.max_abs);
    o["max_rel"] = json_number(c.max_rel);
    o["digits_of_agreement"] = c.digits_of_agreement;
    o["first_row_beyond_tol"] = c.first_row_beyond_tol;
    o["t_first_beyond"] = c.first_row_beyond_tol < 0 ? nlohmann::json(nullptr) : json_number(c.t_first_beyond);
    o["worst_row"] = c.worst_row;
    channels.push_back(std::move(o));
  }
  j["channels"] = std::move(channels);
  return j;
}

}  // namespace rcac

namespace rcac {
std::string channel_family(const std::string& name) {
  std::string f;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '_' && i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]))) {
      while (i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]))) ++i;
      continue;
    }
    f += name[i];
  }
  return f;
}
}  // namespace rcac
