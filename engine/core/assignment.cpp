#include "engine/core/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace vkp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Shortest augmenting paths with dual potentials (Kuhn-Munkres in the form of Jonker and
// Volgenant): rows are added one at a time; each addition grows a Dijkstra-like tree over the
// reduced costs a(i,j) - u(i) - v(j) >= 0 until it reaches a free column, then flips the path.
// Needs rows <= cols. Indices are 1-based inside; column 0 is the virtual root of each search.
class Hungarian {
 public:
  explicit Hungarian(const Eigen::MatrixXd& a)
      : a_(a), n_(a.rows()), m_(a.cols()), u_(n_ + 1, 0.0), v_(m_ + 1, 0.0), row_of_col_(m_ + 1, 0),
        way_(m_ + 1, 0) {}

  std::vector<int> solve() {
    for (int i = 1; i <= n_; ++i) add_row(i);
    std::vector<int> col_of_row(n_, -1);
    for (int j = 1; j <= m_; ++j)
      if (row_of_col_[j] != 0) col_of_row[row_of_col_[j] - 1] = j - 1;
    return col_of_row;
  }

 private:
  void add_row(int row) {
    row_of_col_[0] = row;
    std::vector<double> min_reduced(m_ + 1, kInf);
    std::vector<bool> in_tree(m_ + 1, false);
    int col = 0;
    while (row_of_col_[col] != 0) {
      in_tree[col] = true;
      col = grow_tree(col, min_reduced, in_tree);
    }
    flip_path(col);
  }

  // Relaxes the columns from the row matched to tree column `from`, moves the potentials by the
  // smallest slack so that one more column gets a zero reduced cost, and returns that column.
  int grow_tree(int from, std::vector<double>& min_reduced, const std::vector<bool>& in_tree) {
    const int i = row_of_col_[from];
    double delta = kInf;
    int next = 0;
    for (int j = 1; j <= m_; ++j) {
      if (in_tree[j]) continue;
      const double reduced = a_(i - 1, j - 1) - u_[i] - v_[j];
      if (reduced < min_reduced[j]) {
        min_reduced[j] = reduced;
        way_[j] = from;
      }
      if (min_reduced[j] < delta) {
        delta = min_reduced[j];
        next = j;
      }
    }
    for (int j = 0; j <= m_; ++j) {
      if (in_tree[j]) {
        u_[row_of_col_[j]] += delta;
        v_[j] -= delta;
      } else {
        min_reduced[j] -= delta;
      }
    }
    return next;
  }

  void flip_path(int col) {
    while (col != 0) {
      const int prev = way_[col];
      row_of_col_[col] = row_of_col_[prev];
      col = prev;
    }
  }

  const Eigen::MatrixXd& a_;
  const int n_, m_;
  std::vector<double> u_, v_;
  std::vector<int> row_of_col_, way_;
};

}  // namespace

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost) {
  require(cost.allFinite(), "assignment: costs must be finite");
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  if (cost.rows() <= cost.cols()) return Hungarian(cost).solve();
  const Eigen::MatrixXd transposed = cost.transpose();
  const std::vector<int> row_of_col = Hungarian(transposed).solve();
  std::vector<int> col_of_row(cost.rows(), -1);
  for (int c = 0; c < static_cast<int>(row_of_col.size()); ++c) col_of_row[row_of_col[c]] = c;
  return col_of_row;
}

std::vector<std::pair<int, int>> max_matching_min_cost(const Eigen::MatrixXd& cost) {
  // A forbidden pair costs more than any complete set of allowed ones, so trading one for an
  // allowed pair always pays: the optimum has the most allowed pairs, then the least cost.
  double worst = 0;
  for (Eigen::Index i = 0; i < cost.size(); ++i) {
    const double c = cost.data()[i];
    require(!std::isnan(c) && c != -kInf, "assignment: costs must be finite or +infinity");
    if (c != kInf) worst = std::max(worst, std::abs(c));
  }
  // With k allowed pairs the allowed costs span [-k·worst, k·worst], so this bound is enough.
  const double forbidden = (2.0 * worst + 1.0) * static_cast<double>(std::min(cost.rows(), cost.cols()) + 1);
  const Eigen::MatrixXd bounded = (cost.array() == kInf).select(forbidden, cost);
  const std::vector<int> col_of_row = min_cost_assignment(bounded);
  std::vector<std::pair<int, int>> pairs;
  for (int r = 0; r < static_cast<int>(col_of_row.size()); ++r)
    if (col_of_row[r] >= 0 && cost(r, col_of_row[r]) != kInf) pairs.emplace_back(r, col_of_row[r]);
  return pairs;
}

}  // namespace vkp
