// Trace tables (docs/TRACE_FORMAT.md): CSV reading and writing, atomic output, SHA-256 against the
// FIPS 180-4 vectors, and the comparison of `rcac compare`; and the shared modules of common/ that
// the commands are built on: the strict JSON reader and the non-finite output policy (json.hpp),
// the decimal grammar (decimal.hpp), trim (csv.hpp) and the accuracy module (accuracy.hpp).
#include "rcac/common/json.hpp"
#include "rcac/common/trace.hpp"

#include "input_error_support.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace {

using json = nlohmann::json;
using rcac::InputError;
using rcac::Table;

using rcac::testing::error_of;

std::filesystem::path temp_dir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("rcac_test_trace_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::string> entries(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string fmt(const char* f, long double x) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// A trace-like table: k, t_s and two smooth channels written with 25 significant digits.
Table sample_table(int rows) {
  Table t;
  t.columns = {"k", "t_s", "omega_1_rad_s", "phi_eig_deg"};
  for (int k = 0; k < rows; ++k) {
    const long double t_s = k * 0.1L;
    t.rows.push_back({std::to_string(k), fmt("%.25Lg", t_s), fmt("%.25Lg", 0.01L * std::sin(t_s)),
                      fmt("%.25Lg", 150.0L * std::exp(-t_s))});
  }
  return t;
}

// ---------------------------------------------------------------- SHA-256

TEST(Sha256, MatchesTheFips180StandardVectors) {
  EXPECT_EQ(rcac::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(rcac::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(rcac::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),  // 448 bits
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(rcac::sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                             "mnopqrstnopqrstu"),  // 896 bits
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(rcac::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, HandlesEveryPaddingBoundary) {
  // Lengths around one and two blocks (55/56 decide whether the length fits in the last block).
  const std::vector<std::pair<size_t, std::string>> v = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {57, "f13b2d724659eb3bf47f2dd6af1accc87b81f09f59f2b75e5c0bed6589dfe8c6"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"}};
  for (const auto& [n, hex] : v) EXPECT_EQ(rcac::sha256_hex(std::string(n, 'a')), hex) << n;
  std::string all_bytes;  // every byte value, three times (no sign-extension bugs)
  for (int r = 0; r < 3; ++r)
    for (int b = 0; b < 256; ++b) all_bytes += static_cast<char>(b);
  EXPECT_EQ(rcac::sha256_hex(all_bytes), "f3a25aa93aa2fbba28d79260535bbd6a5eb0fc1c24a8b0f04e12b484c1dfe363");
}

// ---------------------------------------------------------------- CSV

TEST(Csv, RoundTripsThroughAFile) {
  const auto dir = temp_dir();
  const Table t = sample_table(30);
  const std::string path = (dir / "trace.csv").string();
  rcac::write_file_atomically(path, "# written by a test\n" + rcac::table_to_csv(t));
  const Table back = rcac::read_csv(path);
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"trace.csv"});  // no temporary left
  std::filesystem::remove_all(dir);
}

TEST(Csv, SkipsCommentsAndBlankLinesAndToleratesCrlfAndSpaces) {
  const Table t = rcac::parse_csv("# comment\n\nk, t_s\r\n  # indented comment\n0, 0.0\r\n\n1,0.1\n", "x.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"k", "t_s"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"0", "0.0"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"1", "0.1"}));
}

TEST(Csv, RejectsRowsOfTheWrongLengthAndTruncatedFiles) {
  InputError e = error_of([] { rcac::parse_csv("k,t_s,x\n0,0.0,1\n1,0.1\n", "a.csv"); });
  EXPECT_EQ(e.field(), "trace");
  EXPECT_EQ(e.reason(), "a.csv line 3: expected 3 fields, found 2");
  e = error_of([] { rcac::parse_csv("k,t_s\n0,0.0,1\n", "a.csv"); });
  EXPECT_EQ(e.reason(), "a.csv line 2: expected 2 fields, found 3");
  // Cut off mid-row and mid-number: both lack the final end of line.
  e = error_of([] { rcac::parse_csv("k,t_s\n0,0.0\n1,0.1", "a.csv"); });
  EXPECT_EQ(e.reason(), "a.csv line 3: truncated (no end of line)");
  e = error_of([] { rcac::parse_csv("k,t_s\n0,0.0\n1", "a.csv"); });
  EXPECT_NE(e.reason().find("line 3"), std::string::npos) << e.what();
  e = error_of([] { rcac::parse_csv("# only a comment\n", "a.csv"); });
  EXPECT_EQ(e.reason(), "a.csv: no header row");
  e = error_of([] { rcac::parse_csv("k,t_s,k\n", "a.csv"); });
  EXPECT_NE(e.reason().find("duplicate column name \"k\""), std::string::npos);
  e = error_of([] { rcac::parse_csv("k,,t_s\n", "a.csv"); });
  EXPECT_NE(e.reason().find("empty column name"), std::string::npos);
}

TEST(Csv, ReadingAMissingOrUnreadableFileIsAnInputError) {
  const auto dir = temp_dir();
  InputError e = error_of([&] { rcac::read_csv((dir / "none.csv").string()); });
  EXPECT_EQ(e.field(), "trace");
  EXPECT_EQ(e.reason(), "cannot read " + (dir / "none.csv").string() + ": No such file or directory");
  e = error_of([&] { rcac::read_csv(dir.string()); });
  EXPECT_EQ(e.reason(), "cannot read " + dir.string() + ": Is a directory");
  std::filesystem::remove_all(dir);
}

TEST(Csv, WritingRefusesWhatCouldNotBeReadBack) {
  Table t{{"a", "b"}, {{"1", "2,5"}}};
  EXPECT_EQ(error_of([&] { rcac::table_to_csv(t); }).field(), "trace");
  t = {{"a", "a"}, {}};
  EXPECT_NE(error_of([&] { rcac::table_to_csv(t); }).reason().find("duplicate"), std::string::npos);
  t = {{"a", "b"}, {{"1"}}};
  EXPECT_NE(error_of([&] { rcac::table_to_csv(t); }).reason().find("expected 2 fields, found 1"), std::string::npos);
  t = {{"a"}, {{""}}};  // would read back as a blank line
  EXPECT_NE(error_of([&] { rcac::table_to_csv(t); }).reason().find("empty"), std::string::npos);
  t = {{"a"}, {{"#1"}}};  // would read back as a comment
  EXPECT_NE(error_of([&] { rcac::table_to_csv(t); }).reason().find("'#'"), std::string::npos);
  t = {{"a"}, {{" 1"}}};
  EXPECT_NE(error_of([&] { rcac::table_to_csv(t); }).reason().find("white space"), std::string::npos);
  EXPECT_EQ(rcac::table_to_csv({{"k", "x"}, {{"0", "1.5"}, {"1", "nan"}}}), "k,x\n0,1.5\n1,nan\n");
}

RC_GTEST_PROP(Csv, AnyTableOfNumbersRoundTrips, ()) {
  const int cols = *rc::gen::inRange(1, 6);
  const int rows = *rc::gen::inRange(0, 20);
  Table t;
  for (int c = 0; c < cols; ++c) t.columns.push_back("c" + std::to_string(c));
  for (int r = 0; r < rows; ++r) {
    std::vector<std::string> row;
    for (int c = 0; c < cols; ++c) row.push_back(fmt("%.30Lg", static_cast<long double>(*rc::gen::arbitrary<double>())));
    t.rows.push_back(row);
  }
  const Table back = rcac::parse_csv(rcac::table_to_csv(t), "generated");
  RC_ASSERT(back.columns == t.columns);
  RC_ASSERT(back.rows == t.rows);
}

// ---------------------------------------------------------------- atomic writes

TEST(AtomicWrite, ReplacesAnExistingFileWhole) {
  const auto dir = temp_dir();
  const std::string path = (dir / "out.csv").string();
  rcac::write_file_atomically(path, "old\n");
  const std::string big(3 << 20, 'x');  // several write() calls
  rcac::write_file_atomically(path, big);
  EXPECT_EQ(rcac::read_text_file(path, "t"), big);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.csv"});
  // Created 0666 minus the umask, like any other output file (not mkstemp's 0600).
  const mode_t old_mask = ::umask(022);
  rcac::write_file_atomically((dir / "mode.csv").string(), "m\n");
  ::umask(old_mask);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "mode.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, FailuresThrowAndLeaveNothingBehind) {
  const auto dir = temp_dir();
  {
    // The "directory" is a regular file: nothing can be created in it.
    std::ofstream(dir / "plain") << "x";
    const std::string path = (dir / "plain" / "out.csv").string();
    const InputError e = error_of([&] { rcac::write_file_atomically(path, "data\n"); });
    EXPECT_EQ(e.field(), "out");
    EXPECT_EQ(e.reason(), "cannot write " + path + ": Not a directory");
  }
  {
    const std::string path = (dir / "no" / "such" / "dir" / "out.csv").string();
    const InputError e = error_of([&] { rcac::write_file_atomically(path, "data\n"); });
    EXPECT_EQ(e.reason(), "cannot write " + path + ": No such file or directory");
  }
  {
    // The target is a directory: the temporary is written, the rename fails, and the temporary
    // must then be removed.
    std::filesystem::create_directory(dir / "target");
    const std::string path = (dir / "target").string();
    const InputError e = error_of([&] { rcac::write_file_atomically(path, "data\n"); });
    EXPECT_EQ(e.field(), "out");
    EXPECT_NE(e.reason().find("cannot write " + path + ": "), std::string::npos);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "target"));
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"plain", "target"}));
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, AnUnwritableDirectoryThrowsAndLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions (the cases above still run)";
  const auto dir = temp_dir();
  std::filesystem::create_directory(dir / "ro");
  ::chmod((dir / "ro").c_str(), 0555);
  const std::string path = (dir / "ro" / "out.csv").string();
  const InputError e = error_of([&] { rcac::write_file_atomically(path, "data\n"); });
  EXPECT_EQ(e.reason(), "cannot write " + path + ": Permission denied");
  EXPECT_TRUE(entries(dir / "ro").empty());
  ::chmod((dir / "ro").c_str(), 0755);
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- compare

const rcac::ChannelDiff& channel(const rcac::CompareResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.column == name) return c;
  throw std::runtime_error("no channel " + name);
}

TEST(Compare, IdenticalTablesAgreeToTheCap) {
  const Table t = sample_table(50);
  const auto r = rcac::compare_tables(t, t, {}, 0, 0);
  EXPECT_TRUE(r.within_tolerance);
  EXPECT_EQ(r.rows_compared, 50);
  ASSERT_EQ(r.channels.size(), 3u);  // k is not compared
  EXPECT_EQ(r.channels[0].column, "t_s");
  for (const auto& c : r.channels) {
    EXPECT_EQ(c.max_abs, 0);
    EXPECT_EQ(c.max_rel, 0);
    EXPECT_EQ(c.digits_of_agreement, 40);
    EXPECT_EQ(c.first_row_beyond_tol, -1);
    EXPECT_TRUE(std::isnan(c.t_first_beyond));
    EXPECT_EQ(c.worst_row, -1);
  }
}

TEST(Compare, APerturbedColumnIsReportedAtItsFirstRow) {
  const Table ref = sample_table(100);
  Table cand = ref;
  // Relative change 1e-9 at row 37, 1e-7 at row 60 (the worst), in phi_eig_deg only.
  for (auto [row, rel] : {std::pair<int, long double>{37, 1e-9L}, {60, 1e-7L}}) {
    const long double v = std::strtold(ref.rows[row][3].c_str(), nullptr);
    cand.rows[row][3] = fmt("%.25Lg", v * (1 + rel));
  }
  const auto r = rcac::compare_tables(ref, cand, {}, 1e-10, 1e-30);
  EXPECT_FALSE(r.within_tolerance);
  const auto& phi = channel(r, "phi_eig_deg");
  EXPECT_EQ(phi.first_row_beyond_tol, 37);
  EXPECT_NEAR(phi.t_first_beyond, 3.7, 1e-12);
  EXPECT_EQ(phi.worst_row, 60);
  EXPECT_NEAR(phi.max_rel, 1e-7, 1e-15);
  EXPECT_NEAR(phi.digits_of_agreement, 7.0, 1e-6);
  EXPECT_NEAR(phi.max_abs, 1e-7 * 150 * std::exp(-6.0), 1e-15);
  EXPECT_EQ(channel(r, "omega_1_rad_s").first_row_beyond_tol, -1);
  EXPECT_EQ(channel(r, "omega_1_rad_s").digits_of_agreement, 40);
  // Looser than the change at row 37, tighter than at row 60.
  const auto loose = rcac::compare_tables(ref, cand, {}, 1e-8, 0);
  EXPECT_EQ(channel(loose, "phi_eig_deg").first_row_beyond_tol, 60);
  EXPECT_TRUE(rcac::compare_tables(ref, cand, {}, 1e-6, 0).within_tolerance);
  // Absolute tolerance alone.
  EXPECT_TRUE(rcac::compare_tables(ref, cand, {}, 0, 1e-6).within_tolerance);
  EXPECT_FALSE(rcac::compare_tables(ref, cand, {}, 0, 1e-8).within_tolerance);
}

TEST(Compare, ResolvesDifferencesBeyondLongDoublePrecision) {
  // Equal in long double (19 digits), different at the 30th significant digit.
  const Table ref{{"x"}, {{"0.123456789012345678901234567890"}, {"-5.5e-3"}}};
  const Table cand{{"x"}, {{"0.123456789012345678901234567891"}, {"-0.0055"}}};
  const auto r = rcac::compare_tables(ref, cand, {}, 0, 0);
  const auto& x = channel(r, "x");
  EXPECT_NEAR(x.max_abs, 1e-30, 1e-45);
  EXPECT_NEAR(x.digits_of_agreement, -std::log10(1e-30 / 0.12345678901234567), 1e-9);
  EXPECT_EQ(x.worst_row, 0);
  EXPECT_EQ(x.first_row_beyond_tol, 0);  // rtol = atol = 0 is the exact mode
  EXPECT_TRUE(rcac::compare_tables(ref, cand, {}, 1e-25, 0).within_tolerance);
  // Opposite signs add; the same number written differently is equal.
  const auto s = rcac::compare_tables(Table{{"x"}, {{"-1e-3"}, {"1.50"}}}, Table{{"x"}, {{"0.001"}, {"15e-1"}}}, {}, 0, 0);
  EXPECT_EQ(channel(s, "x").max_abs, 2e-3);
  EXPECT_EQ(channel(s, "x").worst_row, 0);
}

std::string decimal_digits(unsigned __int128 v) {
  std::string digits;
  do {
    digits.insert(0, 1, static_cast<char>('0' + static_cast<int>(v % 10)));
    v /= 10;
  } while (v > 0);
  return digits;
}

// The exact decimal difference agrees with 128-bit integer arithmetic for 38-digit values that
// differ by a small amount (cancellation far beyond long double), written at any decimal scale,
// with or without a decimal point, with any sign.
RC_GTEST_PROP(Compare, DecimalDifferenceIsExact, (std::uint64_t high, std::uint64_t low, std::int32_t delta)) {
  const int scale = *rc::gen::inRange(-40, 40);
  // a < 2^126 (38 digits), b = a + delta; both signs of a.
  const __int128 a_mag = static_cast<__int128>(((static_cast<unsigned __int128>(high >> 2)) << 64) | low);
  const __int128 a = *rc::gen::arbitrary<bool>() ? -a_mag : a_mag;
  const __int128 b = a + delta;
  auto write = [&](__int128 m, bool with_point) {
    const std::string sign = m < 0 ? "-" : "";
    std::string digits = decimal_digits(static_cast<unsigned __int128>(m < 0 ? -m : m));
    if (!with_point) return sign + digits + "e" + std::to_string(scale);
    // Move the decimal point 3 places left and compensate in the exponent: "-12.345E-2".
    while (digits.size() < 4) digits.insert(0, "0");
    digits.insert(digits.size() - 3, ".");
    return sign + digits + "E" + std::to_string(scale + 3);
  };
  const Table ref{{"x"}, {{write(a, *rc::gen::arbitrary<bool>())}}};
  const Table cand{{"x"}, {{write(b, *rc::gen::arbitrary<bool>())}}};
  const std::string exact = decimal_digits(static_cast<unsigned __int128>(delta < 0 ? -static_cast<__int128>(delta) : delta));
  const double expected = static_cast<double>(std::strtold((exact + "e" + std::to_string(scale)).c_str(), nullptr));
  const auto r = rcac::compare_tables(ref, cand, {}, 0, 0);
  RC_ASSERT(r.channels.at(0).max_abs == expected);
}

TEST(Compare, MatchesColumnsByNameAndIgnoresExtraCandidateColumns) {
  const Table ref = sample_table(20);
  Table cand;
  const std::vector<size_t> order = {3, 0, 2, 1};
  for (size_t i : order) cand.columns.push_back(ref.columns[i]);
  cand.columns.push_back("u_1");  // not in the reference
  for (const auto& row : ref.rows) {
    std::vector<std::string> r;
    for (size_t i : order) r.push_back(row[i]);
    r.push_back("123");
    cand.rows.push_back(r);
  }
  const auto r = rcac::compare_tables(ref, cand, {}, 0, 0);
  EXPECT_TRUE(r.within_tolerance);
  ASSERT_EQ(r.channels.size(), 3u);
  EXPECT_EQ(r.channels[0].column, "t_s");  // reference order
  EXPECT_EQ(r.channels[2].column, "phi_eig_deg");
  // Swapping two candidate columns' values (but not names) is detected.
  std::swap(cand.columns[2], cand.columns[3]);
  EXPECT_FALSE(rcac::compare_tables(ref, cand, {}, 1e-6, 0).within_tolerance);
}

TEST(Compare, AMissingColumnIsReportedAndFails) {
  const Table ref = sample_table(10);
  Table cand = ref;
  cand.columns.erase(cand.columns.begin() + 2);  // omega_1_rad_s
  for (auto& row : cand.rows) row.erase(row.begin() + 2);
  const auto r = rcac::compare_tables(ref, cand, {}, 1e-12, 0);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_EQ(r.missing_in_candidate, std::vector<std::string>{"omega_1_rad_s"});
  EXPECT_EQ(r.channels.size(), 2u);
  EXPECT_NE(rcac::compare_report_text(r).find("missing in candidate: omega_1_rad_s"), std::string::npos);
  EXPECT_EQ(rcac::compare_report_json(r)["missing_in_candidate"][0], "omega_1_rad_s");
}

TEST(Compare, DifferentRowCountsCompareTheCommonPrefixAndFail) {
  const Table ref = sample_table(30);
  Table cand = ref;
  cand.rows.resize(25);
  const auto r = rcac::compare_tables(ref, cand, {}, 1e-12, 0);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_EQ(r.rows_compared, 25);
  EXPECT_EQ(r.reference_rows, 30);
  EXPECT_EQ(r.candidate_rows, 25);
  for (const auto& c : r.channels) EXPECT_EQ(c.first_row_beyond_tol, -1);
  EXPECT_NE(rcac::compare_report_text(r).find("row counts differ"), std::string::npos);
}

TEST(Compare, NanEqualsOnlyNanAndTextIsRejected) {
  const Table ref{{"t_s", "x", "y", "z"}, {{"0", "nan", "1", "inf"}, {"0.1", "nan", "2", "-inf"}}};
  Table cand = ref;
  auto r = rcac::compare_tables(ref, cand, {}, 0, 0);
  EXPECT_TRUE(r.within_tolerance);
  cand.rows[1][1] = "0";
  cand.rows[0][2] = "nan";
  cand.rows[1][3] = "inf";
  r = rcac::compare_tables(ref, cand, {}, 1, 1);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_EQ(channel(r, "x").first_row_beyond_tol, 1);
  EXPECT_EQ(channel(r, "x").t_first_beyond, 0.1);
  EXPECT_EQ(channel(r, "y").first_row_beyond_tol, 0);
  EXPECT_EQ(channel(r, "z").first_row_beyond_tol, 1);
  EXPECT_TRUE(std::isinf(channel(r, "x").max_abs));
  EXPECT_EQ(channel(r, "x").digits_of_agreement, 0);
  EXPECT_EQ(rcac::compare_report_json(r)["channels"][1]["max_abs"], "inf");

  cand.rows[0][1] = "abc";
  const InputError e = error_of([&] { rcac::compare_tables(ref, cand, {}, 0, 0); });
  EXPECT_EQ(e.field(), "trace");
  EXPECT_NE(e.reason().find("candidate column x row 0: not a number: \"abc\""), std::string::npos) << e.what();
}

TEST(Compare, AnAllZeroReferenceChannelHasNoRelativeAgreement) {
  const Table ref{{"u_1"}, {{"0"}, {"0"}}};
  const Table cand{{"u_1"}, {{"0"}, {"1e-20"}}};
  const auto r = rcac::compare_tables(ref, cand, {}, 0, 1e-15);
  EXPECT_TRUE(r.within_tolerance);  // the absolute tolerance covers it
  EXPECT_TRUE(std::isinf(r.channels[0].max_rel));
  EXPECT_EQ(r.channels[0].digits_of_agreement, 0);
  EXPECT_EQ(r.channels[0].worst_row, 1);
  EXPECT_FALSE(rcac::compare_tables(ref, cand, {}, 0, 1e-21).within_tolerance);
}

TEST(Compare, ExplicitColumnsAndTheIndexColumn) {
  const Table ref = sample_table(10);
  Table cand = ref;
  for (auto& row : cand.rows) row[0] = "7";          // k differs: not compared by default
  cand.rows[4][3] = "1";                             // phi_eig_deg differs
  EXPECT_TRUE(rcac::compare_tables(ref, cand, {"t_s", "omega_1_rad_s"}, 0, 0).within_tolerance);
  EXPECT_FALSE(rcac::compare_tables(ref, cand, {}, 0, 0).within_tolerance);
  const auto with_k = rcac::compare_tables(ref, cand, {"k"}, 0, 0);
  EXPECT_EQ(with_k.channels.at(0).first_row_beyond_tol, 0);
  EXPECT_EQ(error_of([&] { rcac::compare_tables(ref, cand, {"nope"}, 0, 0); }).field(), "columns");
  EXPECT_EQ(error_of([&] { rcac::compare_tables(ref, cand, {}, -1, 0); }).field(), "tolerance");
}

TEST(Compare, ReportsNameEveryChannelAndTheVerdict) {
  const Table ref = sample_table(10);
  Table cand = ref;
  cand.rows[2][2] = "0.5";
  const auto r = rcac::compare_tables(ref, cand, {}, 1e-12, 0);
  const std::string text = rcac::compare_report_text(r);
  for (const auto& c : {"t_s", "omega_1_rad_s", "phi_eig_deg"}) EXPECT_NE(text.find(c), std::string::npos);
  EXPECT_NE(text.find("result: NOT within tolerance"), std::string::npos) << text;
  const auto j = rcac::compare_report_json(r);
  EXPECT_FALSE(j["within_tolerance"].get<bool>());
  EXPECT_EQ(j["rows_compared"], 10);
  EXPECT_EQ(j["channels"][1]["column"], "omega_1_rad_s");
  EXPECT_EQ(j["channels"][1]["first_row_beyond_tol"], 2);
  EXPECT_NEAR(j["channels"][1]["t_first_beyond"].get<double>(), 0.2, 1e-15);
  EXPECT_TRUE(j["channels"][0]["t_first_beyond"].is_null());
  EXPECT_NE(rcac::compare_report_text(rcac::compare_tables(ref, ref, {}, 0, 0)).find("result: within tolerance"),
            std::string::npos);
}

// ---------------------------------------------------------------- strict JSON reader

TEST(StrictJson, ReadsWhatPlainJsonReads) {
  const std::string text = R"({"a": [1, 2.5, "x", null, true], "b": {"c": {}}, "d": []})";
  EXPECT_EQ(rcac::parse_json_strict(text, "request"), json::parse(text));
}

TEST(StrictJson, ADuplicateKeyIsAnErrorNamingItsPath) {
  InputError e = error_of([] { rcac::parse_json_strict(R"({"u": 1, "u": 2})", "request"); });
  EXPECT_EQ(e.field(), "u");
  EXPECT_EQ(e.reason(), "duplicate key");
  e = error_of([] { rcac::parse_json_strict(R"({"state": {"R": [[1], [2]], "omega": 0, "R": 3}})", "request"); });
  EXPECT_EQ(e.field(), "state.R");
  e = error_of([] { rcac::parse_json_strict(R"({"wheels": [{}, {"mass_kg": 1, "mass_kg": 2}]})", "scenario"); });
  EXPECT_EQ(e.field(), "wheels[1].mass_kg");
  // The same key in different objects is not a duplicate.
  EXPECT_NO_THROW(rcac::parse_json_strict(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})", "r"));
}

TEST(StrictJson, AnOverflowingNumberIsAnErrorNamingItsPath) {
  InputError e = error_of([] { rcac::parse_json_strict(R"({"u": [1, 1e999, 3]})", "request"); });
  EXPECT_EQ(e.field(), "u[1]");
  EXPECT_NE(e.reason().find("expected a finite number"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("1e999"), std::string::npos) << e.what();
  e = error_of([] { rcac::parse_json_strict(R"({"J": [[1, 0], [0, -1e400]]})", "scenario"); });
  EXPECT_EQ(e.field(), "J[1][1]");
  // Outside any object or array: the field the caller names.
  EXPECT_EQ(error_of([] { rcac::parse_json_strict("1e999", "a[2]"); }).field(), "a[2]");
}

TEST(StrictJson, MalformedTextIsASyntaxErrorWithItsByteOffset) {
  try {
    rcac::parse_json_strict(R"({"duration_s": 5,})", "scenario");
    ADD_FAILURE() << "nothing thrown";
  } catch (const rcac::JsonSyntaxError& e) {
    EXPECT_EQ(e.field(), "scenario");
    EXPECT_EQ(e.byte(), 18u);
    EXPECT_EQ(e.reason().rfind("invalid JSON at byte 18: parse error at line 1, column 18", 0), 0u) << e.what();
  }
  // A syntax error is an InputError too, and distinct from the errors inside valid JSON.
  EXPECT_EQ(error_of([] { rcac::parse_json_strict("", "request"); }).field(), "request");
  bool syntax = false;
  try {
    rcac::parse_json_strict(R"({"a": 1, "a": 2})", "request");
  } catch (const rcac::JsonSyntaxError&) {
    syntax = true;
  } catch (const InputError&) {
  }
  EXPECT_FALSE(syntax);
}

// ---------------------------------------------------------------- JSON output

TEST(JsonOutput, NonFiniteNumbersAreStringsAndFiniteOnesNumbers) {
  EXPECT_EQ(rcac::json_number(0.1), json(0.1));
  EXPECT_TRUE(rcac::json_number(-0.0).is_number());
  EXPECT_EQ(rcac::json_number(std::numeric_limits<double>::quiet_NaN()), json("nan"));
  EXPECT_EQ(rcac::json_number(std::numeric_limits<double>::infinity()), json("inf"));
  EXPECT_EQ(rcac::json_number(-std::numeric_limits<double>::infinity()), json("-inf"));
  // Spelled as in traces.
  EXPECT_EQ(rcac::non_finite_text(true, false), "nan");
  EXPECT_EQ(rcac::non_finite_text(false, false), "inf");
  EXPECT_EQ(rcac::non_finite_text(false, true), "-inf");
}

TEST(JsonOutput, MatrixJsonIsAListOfRows) {
  Eigen::Matrix<double, 2, 3> m;
  m << 1, 2, 3, 4, INFINITY, 6;
  EXPECT_EQ(rcac::matrix_json(m), json::parse(R"([[1.0, 2.0, 3.0], [4.0, "inf", 6.0]])"));
  // Any element writer (the CLI's writes multiprecision values as decimal strings).
  EXPECT_EQ(rcac::matrix_json(m, [](double x) { return std::isfinite(x) ? "finite" : "not"; }),
            json::parse(R"([["finite", "finite", "finite"], ["finite", "not", "finite"]])"));
}

// ---------------------------------------------------------------- decimal grammar, trim

TEST(Decimal, TheOneGrammarOfADecimalLiteral) {
  for (const char* ok : {"0", "-1", "+1", "1.", ".5", "1.5e-3", "1E+30", "00.10", "-0", "1e0000000001"})
    EXPECT_TRUE(rcac::is_decimal_literal(ok)) << ok;
  for (const char* bad : {"", ".", "-", "e5", "1e", "1e+", "1.2.3", "nan", "inf", "-inf", "0x1p3", " 1", "1 ", "1,5",
                          "１"})
    EXPECT_FALSE(rcac::is_decimal_literal(bad)) << bad;
}

TEST(Decimal, ExactDecimalsKeepEveryDigit) {
  const auto d = rcac::parse_exact_decimal("-0012.3400e-2");
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->negative);
  EXPECT_EQ(d->digits, "123400");
  EXPECT_EQ(d->exponent, -6);
  EXPECT_EQ(rcac::parse_exact_decimal("0.000")->digits, "");
  EXPECT_FALSE(rcac::parse_exact_decimal("1e0000000001"));  // a grammatical exponent, left to strtold
  EXPECT_FALSE(rcac::parse_exact_decimal("nan"));
  const auto a = rcac::parse_exact_decimal("0.123456789012345678901234567890");
  const auto b = rcac::parse_exact_decimal("0.123456789012345678901234567891");
  EXPECT_NEAR(static_cast<double>(*rcac::exact_abs_difference(*a, *b)), 1e-30, 1e-45);
  EXPECT_EQ(*rcac::exact_abs_difference(*rcac::parse_exact_decimal("-1e-3"), *rcac::parse_exact_decimal("0.001")),
            2e-3L);
}

TEST(Trim, RemovesSpacesTabsAndCarriageReturnsAtBothEnds) {
  EXPECT_EQ(rcac::trim(" \t x y\r"), "x y");
  EXPECT_EQ(rcac::trim("\r\n"), "\n");  // only ' ', '\t', '\r'
  EXPECT_EQ(rcac::trim(" \t\r"), "");
}

// ---------------------------------------------------------------- accuracy

TEST(Accuracy, DigitsOfAgreement) {
  EXPECT_NEAR(rcac::digits_of_agreement(1e-7, 1.0, 40.0), 7.0, 1e-12);
  EXPECT_NEAR(rcac::digits_of_agreement(3e-10L, 3.0L, 40.0), 10.0, 1e-12);
  EXPECT_EQ(rcac::digits_of_agreement(0.0, 1.0, 40.0), 40.0);          // exact agreement: the cap
  EXPECT_EQ(rcac::digits_of_agreement(1e-60, 1.0, 53.0), 53.0);        // no more than the cap
  EXPECT_EQ(rcac::digits_of_agreement(2.0, 1.0, 40.0), 0.0);           // error above the scale
  EXPECT_EQ(rcac::digits_of_agreement(std::numeric_limits<double>::infinity(), 1.0, 40.0), 0.0);
  EXPECT_EQ(rcac::digits_of_agreement(1.0, 0.0, 40.0), 0.0);           // any error against scale 0
  EXPECT_EQ(rcac::digits_of_agreement(static_cast<double>(NAN), 1.0, 40.0), 0.0);
  // long double resolves what double cannot: 1 + 1e-17 against 1.
  EXPECT_NEAR(rcac::digits_of_agreement((1.0L + 1e-17L) - 1.0L, 1.0L, 40.0), 17.0, 0.1);
}

TEST(Accuracy, ChannelFamilies) {
  EXPECT_EQ(rcac::channel_family("R_B_12"), "R_B");
  EXPECT_EQ(rcac::channel_family("omega_3_rad_s"), "omega_rad_s");
  EXPECT_EQ(rcac::channel_family("omega_meas_1_rad_s"), "omega_meas_rad_s");
  EXPECT_EQ(rcac::channel_family("theta_17"), "theta");
  EXPECT_EQ(rcac::channel_family("phi_eig_deg"), "phi_eig_deg");
  EXPECT_EQ(rcac::channel_family("k"), "k");
}

TEST(Accuracy, AFamilyIsMeasuredAgainstItsLargestValueAtLeastTheFloor) {
  const rcac::Table t{{"k", "R_B_11", "R_B_12", "omega_1_rad_s", "omega_2_rad_s", "min_sv_B_cmg"},
                      {{"0", "1", "0", "1e-5", "-2e-5", "nan"},
                       {"1", "0.5", "-0.75", "inf", "3e-6", "nan"},
                       {"2", "0.25", "1.5", "0", "0", "nan"}}};
  const auto s = rcac::family_scales<double>(t);
  EXPECT_EQ(s.at("R_B"), 1.5);                         // the largest |value| of any member
  EXPECT_EQ(s.at("omega_rad_s"), rcac::kFamilyScaleFloor);  // tiny (and inf ignored): the floor
  EXPECT_EQ(s.at("min_sv_B_cmg"), rcac::kFamilyScaleFloor);  // never finite: the floor
  EXPECT_EQ(s.at("k"), 2.0);
  EXPECT_EQ(rcac::column_max_abs<long double>(t, 2), 1.5L);
  EXPECT_EQ(rcac::column_max_abs<double>(t, 5), 0.0);
  // Read in the caller's precision: a long double scale keeps digits a double loses.
  const rcac::Table fine{{"x_1"}, {{"1.0000000000000000001"}}};
  EXPECT_EQ(rcac::family_scales<double>(fine).at("x"), 1.0);
  EXPECT_GT(rcac::family_scales<long double>(fine).at("x"), 1.0L);
}

TEST(Accuracy, TorqueAndDipoleFamiliesHaveFloorsInTheirUnits) {
  // System B's u at the published tuning is ~1e-9 N m: measured against itself, not against 1e-3.
  const rcac::Table t{{"u_1_Nm", "torque_1_Nm", "d_1_Am2", "b_1_nT"}, {{"2e-9", "0", "0", "0"}}};
  const auto s = rcac::family_scales<double>(t);
  EXPECT_EQ(s.at("u_Nm"), 2e-9);
  EXPECT_EQ(s.at("torque_Nm"), 1e-12);
  EXPECT_EQ(s.at("d_Am2"), 1e-8);
  EXPECT_EQ(s.at("b_nT"), rcac::kFamilyScaleFloor);
  EXPECT_EQ(rcac::family_scale_floor("omega_rad_s"), rcac::kFamilyScaleFloor);
}

TEST(Accuracy, OmegaMeasDoesNotCountTowardTheSmallestDigits) {
  EXPECT_FALSE(rcac::counts_toward_min_digits("omega_meas_2_rad_s"));
  EXPECT_TRUE(rcac::counts_toward_min_digits("omega_2_rad_s"));
  EXPECT_TRUE(rcac::counts_toward_min_digits("u_1"));
  rcac::WorstChannel w(40);
  w.add("u_1", 12.5);
  w.add("omega_meas_1_rad_s", 3.0);  // excluded
  w.add("z_1", 9.0);
  w.add("z_2", 9.0);                 // a tie keeps the first
  w.add("u_2", 30.0);
  EXPECT_EQ(w.digits, 9.0);
  EXPECT_EQ(w.column, "z_1");
  EXPECT_TRUE(rcac::WorstChannel(40).column.empty());
}

TEST(Accuracy, TheWorstRowIsTheFirstAttainingTheLargestError) {
  rcac::WorstRow w;
  EXPECT_EQ(w.row, -1);
  w.add(0, 0);  // no error: no worst row
  EXPECT_EQ(w.row, -1);
  w.add(1e-9L, 1);
  w.add(1e-7L, 2);
  w.add(NAN, 3);  // never the largest
  w.add(1e-7L, 4);
  EXPECT_EQ(w.row, 2);
  EXPECT_EQ(w.error, 1e-7L);
}

}  // namespace

// `rcac compare --plot`: at each row, a family's digits are the fewest of its channels, each error
// measured against the family's largest |reference| value; identical rows are at the cap.
TEST(Compare, FamilyDigitsAgainstTimeTakeTheWorstChannelAgainstTheFamilyScale) {
  const Table ref{{"k", "t_s", "x_1", "x_2", "y"}, {{"0", "0", "1", "-100", "5"}, {"1", "0.5", "2", "100", "5"}, {"2", "1", "3", "50", "5"}}};
  const Table cand{{"k", "t_s", "x_1", "x_2", "y"}, {{"0", "0", "1.001", "-100", "5"}, {"1", "0.5", "2", "100.00001", "5"}, {"2", "1", "3", "50", "5.5"}}};
  const rcac::CompareResult r = rcac::compare_tables(ref, cand, {}, 1e-6, 0, true);
  const rcac::DigitsAgainstTime d = rcac::family_digits_against_time(ref, r, 20);
  EXPECT_EQ(d.x_label, "t_s");
  EXPECT_EQ(d.x, (std::vector<double>{0, 0.5, 1}));
  ASSERT_EQ(d.families, (std::vector<std::string>{"x", "y"}));  // x_1, x_2 are one family; t_s is the abscissa
  // Family x's scale is 100 (the largest |x_i|): row 0 errs by 1e-3 → 5 digits, row 1 by 1e-5 → 7.
  EXPECT_NEAR(d.digits[0][0], 5, 1e-9);
  EXPECT_NEAR(d.digits[0][1], 7, 1e-9);
  EXPECT_EQ(d.digits[0][2], 20);
  EXPECT_EQ(d.digits[1][0], 20);
  EXPECT_NEAR(d.digits[1][2], 1, 1e-12);  // 0.5 against 5
  // Without keep_rows there is nothing to draw from: refused, not drawn as agreement.
  EXPECT_THROW(rcac::family_digits_against_time(ref, rcac::compare_tables(ref, cand, {}, 1e-6, 0), 20), std::logic_error);
  // Without a t_s column the abscissa is the row.
  const Table ref2{{"a"}, {{"1"}, {"2"}}};
  const rcac::DigitsAgainstTime d2 = rcac::family_digits_against_time(ref2, rcac::compare_tables(ref2, ref2, {}, 0, 0, true), 20);
  EXPECT_EQ(d2.x_label, "row");
  EXPECT_EQ(d2.x, (std::vector<double>{0, 1}));
}
