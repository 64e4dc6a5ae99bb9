#include <flexflight/cfd/subdomain.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace ff::cfd {
namespace {

// Cells around each node of the whole mesh (CSR).
struct NodeCells {
  std::vector<int> start, cells;
};

NodeCells node_cells(const Mesh& m) {
  NodeCells nc;
  nc.start.assign(m.nodes.size() + 1, 0);
  for (int n : m.cell_nodes) ++nc.start[static_cast<std::size_t>(n) + 1];
  for (std::size_t n = 0; n < m.nodes.size(); ++n) nc.start[n + 1] += nc.start[n];
  nc.cells.resize(m.cell_nodes.size());
  std::vector<int> fill(nc.start.begin(), nc.start.end() - 1);
  for (int c = 0; c < m.num_cells(); ++c)
    for (int k = m.cell_node_start[c]; k < m.cell_node_start[c + 1]; ++k)
      nc.cells[static_cast<std::size_t>(fill[m.cell_nodes[k]]++)] = c;
  return nc;
}

// Own cells, halo cells (by owner, then global order) and the cells sent to each neighbour.
struct Layout {
  std::vector<int> cells;                   ///< global cell of each local cell
  std::map<int, std::vector<int>> send;     ///< neighbour -> own global cells it needs
  std::map<int, std::pair<int, int>> recv;  ///< neighbour -> (first local halo cell, count)
  int owned = 0;
};

Layout layout(const Mesh& whole, const std::vector<int>& part, int rank) {
  const NodeCells around = node_cells(whole);
  Layout l;
  std::vector<char> halo(static_cast<std::size_t>(whole.num_cells()), 0);
  std::vector<int> others;
  for (int c = 0; c < whole.num_cells(); ++c) {
    if (part[c] != rank) continue;
    l.cells.push_back(c);
    others.clear();
    for (int k = whole.cell_node_start[c]; k < whole.cell_node_start[c + 1]; ++k) {
      const auto n = static_cast<std::size_t>(whole.cell_nodes[k]);
      for (int j = around.start[n]; j < around.start[n + 1]; ++j) {
        const int e = around.cells[static_cast<std::size_t>(j)];
        if (part[e] == rank) continue;
        halo[e] = 1;
        others.push_back(part[e]);
      }
    }
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    for (int q : others) l.send[q].push_back(c);  // c grows: each list in global order
  }
  l.owned = static_cast<int>(l.cells.size());
  if (l.owned == 0)
    throw std::runtime_error("extract_subdomain: partition " + std::to_string(rank) +
                             " has no cells");
  std::vector<int> h;
  for (int c = 0; c < whole.num_cells(); ++c)
    if (halo[c] != 0) h.push_back(c);
  std::stable_sort(h.begin(), h.end(), [&](int a, int b) { return part[a] < part[b]; });
  for (int c : h) {
    auto [it, added] =
        l.recv.emplace(part[c], std::pair<int, int>(static_cast<int>(l.cells.size()), 0));
    ++it->second.second;
    l.cells.push_back(c);
  }
  return l;
}

}  // namespace

std::vector<PartitionSize> partition_sizes(const Mesh& whole, const std::vector<int>& part,
                                           int parts) {
  if (part.size() != static_cast<std::size_t>(whole.num_cells()))
    throw std::runtime_error("partition_sizes: " + std::to_string(part.size()) +
                             " partition numbers for " + std::to_string(whole.num_cells()) +
                             " cells");
  const NodeCells around = node_cells(whole);
  const auto np = static_cast<std::size_t>(parts);
  std::vector<PartitionSize> out(np);
  std::vector<std::vector<char>> neighbour(np, std::vector<char>(np, 0));
  std::vector<int> seen(np, -1);  // the last cell counted in each partition's halo
  for (int c = 0; c < whole.num_cells(); ++c) {
    const auto p = static_cast<std::size_t>(part[c]);
    ++out[p].owned;
    // c is in the halo of every other partition owning a cell that shares a node with c.
    for (int k = whole.cell_node_start[c]; k < whole.cell_node_start[c + 1]; ++k) {
      const auto n = static_cast<std::size_t>(whole.cell_nodes[k]);
      for (int j = around.start[n]; j < around.start[n + 1]; ++j) {
        const auto q = static_cast<std::size_t>(part[around.cells[static_cast<std::size_t>(j)]]);
        if (q == p || seen[q] == c) continue;
        seen[q] = c;
        ++out[q].halo;
        neighbour[q][p] = 1;
      }
    }
  }
  for (std::size_t p = 0; p < np; ++p)
    out[p].neighbours = static_cast<int>(std::count(neighbour[p].begin(), neighbour[p].end(), 1));
  return out;
}

Subdomain extract_subdomain(const Mesh& whole, const std::vector<int>& part, int rank) {
  if (part.size() != static_cast<std::size_t>(whole.num_cells()))
    throw std::runtime_error("extract_subdomain: " + std::to_string(part.size()) +
                             " partition numbers for " + std::to_string(whole.num_cells()) +
                             " cells");
  const Layout l = layout(whole, part, rank);
  Subdomain s;
  s.owned = l.owned;
  s.total_cells = whole.num_cells();
  Mesh& m = s.mesh;
  const int nc = static_cast<int>(l.cells.size());
  std::vector<int> local(static_cast<std::size_t>(whole.num_cells()), -1);
  for (int c = 0; c < nc; ++c) local[l.cells[c]] = c;

  // Nodes of the local cells, in the whole mesh's order.
  std::vector<int> node(whole.nodes.size(), -1);
  for (int g : l.cells)
    for (int k = whole.cell_node_start[g]; k < whole.cell_node_start[g + 1]; ++k)
      node[static_cast<std::size_t>(whole.cell_nodes[k])] = 0;
  for (std::size_t n = 0; n < whole.nodes.size(); ++n)
    if (node[n] == 0) {
      node[n] = static_cast<int>(m.nodes.size());
      m.nodes.push_back(whole.nodes[n]);
      s.global_node.push_back(static_cast<int>(n));
    }

  // Cells: copied geometry.
  m.cell_node_start.assign(1, 0);
  for (int g : l.cells) {
    m.cell_type.push_back(whole.cell_type[g]);
    for (int k = whole.cell_node_start[g]; k < whole.cell_node_start[g + 1]; ++k)
      m.cell_nodes.push_back(node[static_cast<std::size_t>(whole.cell_nodes[k])]);
    m.cell_node_start.push_back(static_cast<int>(m.cell_nodes.size()));
    m.volume.push_back(whole.volume[g]);
    m.centroid.push_back(whole.centroid[g]);
    m.element_tag.push_back(whole.element_tag[g]);
  }
  m.global_cell = l.cells;

  // Faces with both sides local (interior) or a local owner (boundary), in the whole mesh's
  // order: interior faces first, boundary faces grouped by patch, as Mesh::build leaves them.
  m.patches = whole.patches;
  for (Patch& p : m.patches) p.num_faces = 0;
  m.face_node_start.assign(1, 0);
  auto add_face = [&](int f) {
    const int nbr = whole.face_neighbour[f];
    m.face_owner.push_back(local[whole.face_owner[f]]);
    m.face_neighbour.push_back(nbr >= 0 ? local[nbr] : -1);
    m.face_patch.push_back(whole.face_patch[f]);
    m.face_normal.push_back(whole.face_normal[f]);
    m.face_area.push_back(whole.face_area[f]);
    m.face_centroid.push_back(whole.face_centroid[f]);
    for (int k = whole.face_node_start[f]; k < whole.face_node_start[f + 1]; ++k)
      m.face_nodes.push_back(node[static_cast<std::size_t>(whole.face_nodes[k])]);
    m.face_node_start.push_back(static_cast<int>(m.face_nodes.size()));
  };
  for (int f = 0; f < whole.num_interior_faces(); ++f)
    if (local[whole.face_owner[f]] >= 0 && local[whole.face_neighbour[f]] >= 0) add_face(f);
  m.num_interior = static_cast<int>(m.face_owner.size());
  for (std::size_t p = 0; p < whole.patches.size(); ++p) {
    const Patch& wp = whole.patches[p];
    m.patches[p].first_face = static_cast<int>(m.face_owner.size());
    for (int f = wp.first_face; f < wp.first_face + wp.num_faces; ++f)
      if (local[whole.face_owner[f]] >= 0) {
        add_face(f);
        ++m.patches[p].num_faces;
      }
  }

  // Cell -> faces, each cell's faces in increasing order (the whole mesh's order).
  m.index_cell_faces();

  // Traffic: a neighbour that needs own cells also sends its cells (the node relation is
  // symmetric).
  for (const auto& [q, cells] : l.send) {
    HaloNeighbour h;
    h.rank = q;
    for (int g : cells) h.send.push_back(local[g]);
    const auto r = l.recv.find(q);
    if (r == l.recv.end())
      throw std::logic_error("extract_subdomain: partition " + std::to_string(q) +
                             " needs cells of " + std::to_string(rank) + " but sends none");
    h.recv_first = r->second.first;
    h.recv_count = r->second.second;
    s.neighbours.push_back(std::move(h));
  }
  if (s.neighbours.size() != l.recv.size())
    throw std::logic_error("extract_subdomain: halo and send partners differ on partition " +
                           std::to_string(rank));
  return s;
}

}  // namespace ff::cfd
