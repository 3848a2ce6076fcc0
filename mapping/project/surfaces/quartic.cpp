// Real roots of a quartic (used by the torus): Eigen's companion-matrix eigenvalues give every root at once, with
// no case analysis (Ferrari's formulas lose most digits near double roots); each real one is then polished by
// Newton's method on the polynomial itself.
#include "torus.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace texmap {

int solve_quartic(const double c[5], double roots[4]) {
  if (!(c[0] != 0)) return 0;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) M(0, i) = -c[i + 1] / c[0];
  for (int i = 1; i < 4; ++i) M(i, i - 1) = 1;
  const Eigen::EigenSolver<Eigen::Matrix4d> es(M, false);
  if (es.info() != Eigen::Success) return 0;
  const auto ev = es.eigenvalues();
  auto f = [&](double t, double& df) {
    double p = c[0], dp = 0;
    for (int i = 1; i < 5; ++i) dp = dp * t + p, p = p * t + c[i];
    df = dp;
    return p;
  };
  double scale = 0;  // the size of the polynomial's terms, for "zero" below
  for (int i = 0; i < 5; ++i) scale = std::max(scale, std::abs(c[i]));
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    double t = ev[i].real();
    // A grazing line gives a double root whose eigenvalues split into a pair about sqrt(eps) off the real axis.
    if (std::abs(ev[i].imag()) > 1e-6 * std::max(1.0, std::abs(t))) continue;
    for (int it = 0; it < 8; ++it) {
      double df;
      const double ft = f(t, df);
      if (!(std::abs(df) > 0)) break;
      const double step = ft / df;
      t -= step;
      if (std::abs(step) <= 1e-16 * std::max(1.0, std::abs(t))) break;
    }
    double df;
    if (std::abs(f(t, df)) > 1e-9 * scale * std::max(1.0, std::pow(std::abs(t), 4))) continue;
    roots[n++] = t;
  }
  std::sort(roots, roots + n);
  // The two halves of a double root (Newton converges only linearly there) end within about sqrt(eps) of each other:
  // count it once. (The torus solves in units of its radius: roots closer than 1e-6 R are one grazing contact.)
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (m == 0 || roots[i] - roots[m - 1] > 1e-6 * std::max(1.0, std::abs(roots[i]))) roots[m++] = roots[i];
  return m;
}

}  // namespace texmap
