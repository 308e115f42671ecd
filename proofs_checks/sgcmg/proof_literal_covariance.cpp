// Finding A-1: what the literal covariance update (A.31) does on the nominal scenario, in double,
// long double and 50 digits, against the default symmetric form.
//
// For each precision and form it reports, over the 50 s run: the largest relative asymmetry
// ‖P − Pᵀ‖/‖P‖, whether every P_k (symmetric part) is positive definite (Cholesky), the settling
// time, and the largest difference in eigenangle from the 50-digit symmetric run (degrees).
// The checks that can fail are those of the default form: exactly symmetric, positive definite
// at every step, in every precision, and its double trace within 1e-6° of the 50-digit one.
#include "proof_report.hpp"
#include "rcac/common/metrics.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

#include <optional>

namespace rcac {
namespace {
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;

struct Stats {
  double max_asymmetry = 0;
  int first_indefinite_k = -1;
  std::optional<double> settling_time_s;
  std::vector<double> phi_deg;
  bool diverged = false;
};

template <class T> Stats run(CovarianceUpdate form) {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().options.covariance_update = form;
  Stats st;
  RunSettings<T> settings;
  settings.on_rcac_step = [&](int k, const RcacState<T>& s) {
    const T asym = T(sqrt(T((s.P - s.P.transpose()).squaredNorm())) / sqrt(T(s.P.squaredNorm())));
    st.max_asymmetry = std::max(st.max_asymmetry, static_cast<double>(asym));
    const MatX<T> sym = (s.P + s.P.transpose()) / T(2);
    if (st.first_indefinite_k < 0 && Eigen::LLT<MatX<T>>(sym).info() != Eigen::Success) st.first_indefinite_k = k;
  };
  const RunResult<T> r = simulate<T>(sc, settings);
  std::vector<double> t;
  for (const auto& s : r.samples) {
    t.push_back(static_cast<double>(s.t_s));
    st.phi_deg.push_back(static_cast<double>(s.phi_eig_deg));
  }
  st.settling_time_s = settling_time_s(t, st.phi_deg);
  st.diverged = r.diverged;
  return st;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

}  // namespace
}  // namespace rcac

int main(int argc, char** argv) {
  using namespace rcac;
  // The 50-digit run of the literal form is a row of the table only (no check depends on it) and
  // half the run time: the default suite leaves it out, --with-mp50-literal (label long) adds it.
  const bool with_mp50_literal = argc > 1 && std::string(argv[1]) == "--with-mp50-literal";
  proofs::Report rep;
  const Stats truth = run<mp50>(CovarianceUpdate::Symmetric);
  struct Row { std::string precision; std::string form; Stats s; };
  std::vector<Row> rows;
  for (auto form : {CovarianceUpdate::Literal, CovarianceUpdate::Symmetric}) {
    rows.push_back({"double", to_string(form), run<double>(form)});
    rows.push_back({"long-double", to_string(form), run<long double>(form)});
  }
  if (with_mp50_literal) rows.push_back({"mp50", "literal", run<mp50>(CovarianceUpdate::Literal)});
  rows.push_back({"mp50", "symmetric", truth});
  std::printf("%-12s %-10s %-14s %-18s %-10s %-9s %s\n", "precision", "form", "max asym", "first indefinite k", "settling", "diverged",
              "max |phi - phi_mp50| deg");
  for (const Row& r : rows)
    std::printf("%-12s %-10s %-14.3e %-18d %-10.1f %-9d %.3e\n", r.precision.c_str(), r.form.c_str(), r.s.max_asymmetry,
                r.s.first_indefinite_k, r.s.settling_time_s.value_or(-1), r.s.diverged, max_difference(r.s.phi_deg, truth.phi_deg));
  for (const Row& r : rows) {
    if (r.form != "symmetric") continue;
    rep.check("default form stays exactly symmetric (" + r.precision + ")", r.s.max_asymmetry, 1.0, 0.0);
    rep.check("default form positive definite at every step (" + r.precision + "), first failing k + 1",
              static_cast<double>(r.s.first_indefinite_k + 1), 1.0, 0.0);
  }
  rep.check("default form in double: max |phi_eig - phi_eig(mp50)| over 50 s (deg)",
            max_difference(rows[2].s.phi_deg, truth.phi_deg), 1.0, 1e-6);
  return rep.exit_code();
}
