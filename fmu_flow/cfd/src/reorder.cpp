#include <algorithm>
#include <numeric>
#include <queue>

#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

std::vector<int> reverse_cuthill_mc_kee(const std::vector<int>& adj_start,
                                        const std::vector<int>& adj) {
  const int n = static_cast<int>(adj_start.size()) - 1;
  std::vector<int> degree(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) degree[i] = adj_start[i + 1] - adj_start[i];
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  std::vector<int> by_degree(static_cast<std::size_t>(n));
  std::iota(by_degree.begin(), by_degree.end(), 0);
  std::stable_sort(by_degree.begin(), by_degree.end(),
                   [&](int a, int b) { return degree[a] < degree[b]; });
  std::vector<int> next;
  for (int start : by_degree) {
    if (seen[start]) continue;
    // Start each component from a peripheral cell: the last one reached by a first sweep.
    std::queue<int> q;
    q.push(start);
    seen[start] = 1;
    std::vector<int> comp;
    while (!q.empty()) {
      const int c = q.front();
      q.pop();
      comp.push_back(c);
      for (int k = adj_start[c]; k < adj_start[c + 1]; ++k)
        if (!seen[adj[k]]) {
          seen[adj[k]] = 1;
          q.push(adj[k]);
        }
    }
    for (int c : comp) seen[c] = 0;
    const int root = comp.back();
    q.push(root);
    seen[root] = 1;
    while (!q.empty()) {
      const int c = q.front();
      q.pop();
      order.push_back(c);
      next.clear();
      for (int k = adj_start[c]; k < adj_start[c + 1]; ++k)
        if (!seen[adj[k]]) {
          seen[adj[k]] = 1;
          next.push_back(adj[k]);
        }
      std::sort(next.begin(), next.end(), [&](int a, int b) { return degree[a] < degree[b]; });
      for (int c2 : next) q.push(c2);
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

double max_closure_error(const Mesh& mesh) {
  std::vector<Vec3> sum(static_cast<std::size_t>(mesh.num_cells()), Vec3::Zero());
  std::vector<double> area(static_cast<std::size_t>(mesh.num_cells()), 0.0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 s = mesh.face_normal[f] * mesh.face_area[f];
    sum[mesh.face_owner[f]] += s;
    area[mesh.face_owner[f]] += mesh.face_area[f];
    if (mesh.face_neighbour[f] >= 0) {
      sum[mesh.face_neighbour[f]] -= s;
      area[mesh.face_neighbour[f]] += mesh.face_area[f];
    }
  }
  double worst = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) worst = std::max(worst, sum[c].norm() / area[c]);
  return worst;
}

}  // namespace ff::cfd
