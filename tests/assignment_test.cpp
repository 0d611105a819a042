// The Hungarian solver against exhaustive search on small random matrices, square and
// rectangular, including ties and forbidden pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "engine/core/assignment.h"
#include "engine/core/error.h"

namespace vkp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The least total cost of a complete assignment, trying every injective map of the shorter
// side into the longer one.
double brute_force_min_cost(const Eigen::MatrixXd& c) {
  const bool rows_short = c.rows() <= c.cols();
  const int n = static_cast<int>(std::min(c.rows(), c.cols()));
  const int m = static_cast<int>(std::max(c.rows(), c.cols()));
  std::vector<int> perm(m);
  for (int j = 0; j < m; ++j) perm[j] = j;
  double best = kInf;
  do {  // the first n entries of every permutation cover every injective map (with repeats)
    double total = 0;
    for (int i = 0; i < n; ++i) total += rows_short ? c(i, perm[i]) : c(perm[i], i);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

struct Best {
  int pairs = 0;
  double cost = 0;
};

// The most allowed pairs, then the least cost, over every partial matching (recursive).
void brute_force_partial(const Eigen::MatrixXd& c, int row, std::vector<bool>& used, int pairs, double cost,
                         Best& best) {
  if (row == c.rows()) {
    if (pairs > best.pairs || (pairs == best.pairs && cost < best.cost - 1e-12)) best = {pairs, cost};
    return;
  }
  brute_force_partial(c, row + 1, used, pairs, cost, best);  // row left unmatched
  for (int j = 0; j < c.cols(); ++j) {
    if (used[j] || c(row, j) == kInf) continue;
    used[j] = true;
    brute_force_partial(c, row + 1, used, pairs + 1, cost + c(row, j), best);
    used[j] = false;
  }
}

double total_cost(const Eigen::MatrixXd& c, const std::vector<int>& col_of_row) {
  double total = 0;
  for (int r = 0; r < static_cast<int>(col_of_row.size()); ++r)
    if (col_of_row[r] >= 0) total += c(r, col_of_row[r]);
  return total;
}

void expect_valid_complete(const Eigen::MatrixXd& c, const std::vector<int>& col_of_row) {
  ASSERT_EQ(static_cast<Eigen::Index>(col_of_row.size()), c.rows());
  std::set<int> cols;
  int assigned = 0;
  for (int col : col_of_row) {
    if (col < 0) continue;
    EXPECT_LT(col, c.cols());
    EXPECT_TRUE(cols.insert(col).second) << "column " << col << " assigned twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(c.rows(), c.cols()));
}

Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols, bool integer_ties) {
  std::uniform_real_distribution<double> real(-5.0, 10.0);
  std::uniform_int_distribution<int> small(0, 3);
  Eigen::MatrixXd c(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) c(i, j) = integer_ties ? small(rng) : real(rng);
  return c;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(20240611);
  for (int rows = 1; rows <= 6; ++rows)
    for (int cols = 1; cols <= 6; ++cols)
      for (int trial = 0; trial < 12; ++trial) {
        const Eigen::MatrixXd c = random_matrix(rng, rows, cols, trial % 3 == 0);
        const std::vector<int> a = min_cost_assignment(c);
        expect_valid_complete(c, a);
        EXPECT_NEAR(total_cost(c, a), brute_force_min_cost(c), 1e-9) << rows << "x" << cols << "\n" << c;
      }
}

TEST(Assignment, WorkedThreeByThree) {
  // Every row's minimum is in column 0. The six assignments cost (by columns of rows 0,1,2):
  // 012: 1+4+2 = 7, 021: 16, 102: 2+2+2 = 6, 120: 9, 201: 16, 210: 10; the optimum is 102.
  Eigen::MatrixXd c(3, 3);
  c << 1, 2, 5,
       2, 4, 6,
       1, 9, 2;
  const std::vector<int> a = min_cost_assignment(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(total_cost(c, a), 6.0);
}

TEST(Assignment, MoreRowsThanColumnsLeavesTheDearRowsOut) {
  Eigen::MatrixXd c(3, 1);
  c << 5, 1, 3;
  EXPECT_EQ(min_cost_assignment(c), (std::vector<int>{-1, 0, -1}));
}

TEST(Assignment, EmptyMatrices) {
  EXPECT_TRUE(min_cost_assignment(Eigen::MatrixXd(0, 4)).empty());
  EXPECT_EQ(min_cost_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  EXPECT_TRUE(max_matching_min_cost(Eigen::MatrixXd(0, 0)).empty());
}

TEST(Assignment, RejectsNonFiniteCosts) {
  Eigen::MatrixXd c(1, 2);
  c << 1, kInf;
  EXPECT_THROW(min_cost_assignment(c), Error);
  c << 1, std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(max_matching_min_cost(c), Error);
}

TEST(PartialMatching, MatchesBruteForceWithForbiddenPairs) {
  std::mt19937 rng(7);
  std::bernoulli_distribution forbid(0.45);
  for (int rows = 0; rows <= 5; ++rows)
    for (int cols = 0; cols <= 5; ++cols)
      for (int trial = 0; trial < 15; ++trial) {
        Eigen::MatrixXd c = random_matrix(rng, rows, cols, trial % 2 == 0);
        for (Eigen::Index k = 0; k < c.size(); ++k)
          if (forbid(rng)) c.data()[k] = kInf;
        const auto pairs = max_matching_min_cost(c);
        std::set<int> rs, cs;
        double cost = 0;
        for (auto [r, col] : pairs) {
          EXPECT_NE(c(r, col), kInf);
          EXPECT_TRUE(rs.insert(r).second);
          EXPECT_TRUE(cs.insert(col).second);
          cost += c(r, col);
        }
        Best best;
        std::vector<bool> used(cols, false);
        brute_force_partial(c, 0, used, 0, 0.0, best);
        EXPECT_EQ(static_cast<int>(pairs.size()), best.pairs) << c;
        EXPECT_NEAR(cost, best.cost, 1e-9) << c;
      }
}

TEST(PartialMatching, PrefersTwoPairsOverOneCheapPair) {
  // Rows are persons at x = 0 and 0.7, columns predictions at 0.45 and 1.1; +inf beyond 0.5 m.
  // Nearest-first pairs (1, 0) at 0.25 and strands both others; the optimum pairs both.
  Eigen::MatrixXd c(2, 2);
  c << 0.45, kInf,
       0.25, 0.40;
  const auto pairs = max_matching_min_cost(c);
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{0, 0}, {1, 1}}));
}

}  // namespace
}  // namespace vkp
