// Gregorian calendar ↔ Julian day number (noon-based), integer arithmetic (Fliegel & Van Flandern,
// Comm. ACM 11 (1968) 657, as ERFA's eraCal2jd / eraJd2cal). Used by System B's epoch (scenario
// files give it as a UTC date and time) and by the decimal year of the field model.
#pragma once

namespace rcac::calendar {

/// Julian day number of the Gregorian date Y-M-D: the JD at noon of that day (JD at 0h is this − 0.5).
/// Valid for Y ≥ −4799 (C's truncating division is what the formula assumes).
inline long long jdn_of_date(long long Y, long long M, long long D) {
  const long long a = (M - 14) / 12;  // −1 for January and February, else 0
  return (1461 * (Y + 4800 + a)) / 4 + (367 * (M - 2 - 12 * a)) / 12 - (3 * ((Y + 4900 + a) / 100)) / 4 + D - 32075;
}

/// Julian day number of 1 January of Gregorian year Y.
inline long long jdn_of_january_1(long long Y) { return jdn_of_date(Y, 1, 1); }

/// Gregorian calendar year containing Julian day number J, valid for J ≥ 0.
inline long long gregorian_year_of_jdn(long long J) {
  long long L = J + 68569;
  const long long N = (4 * L) / 146097;
  L -= (146097 * N + 3) / 4;
  const long long I = (4000 * (L + 1)) / 1461001;
  L -= (1461 * I) / 4 - 31;
  const long long K = (80 * L) / 2447;
  L = K / 11;
  return 100 * (N - 49) + I + L;
}

/// Days in Gregorian year Y (365 or 366).
inline long long days_in_year(long long Y) { return jdn_of_january_1(Y + 1) - jdn_of_january_1(Y); }

}  // namespace rcac::calendar
