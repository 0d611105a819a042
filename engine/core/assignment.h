// Optimal one-to-one assignment (the Hungarian algorithm): `eval` pairs truth persons with
// predictions in each frame and truth ids with track ids for IDF1; the tracker pairs tracks with
// detections. Greedy pairing is not enough there: nearest-first can take the one prediction
// that a second person needed.
#pragma once
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace vkp {

// A complete assignment of minimum total cost: every row gets a distinct column when
// rows <= cols, else every column gets a distinct row. Result[r] is row r's column, -1 when
// row r is left out (only when rows > cols). Costs must be finite (Error otherwise).
// O(n² m) for n = min(rows, cols), m = max(rows, cols).
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

// A partial matching where +infinity marks a pair that may not be matched: the largest number
// of allowed pairs, and among those the smallest total cost. Pairs are (row, col), by row.
std::vector<std::pair<int, int>> max_matching_min_cost(const Eigen::MatrixXd& cost);

}  // namespace vkp
