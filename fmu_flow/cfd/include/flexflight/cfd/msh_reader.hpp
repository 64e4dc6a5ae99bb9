#pragma once
// Reader of gmsh MSH 4.1 files (ASCII and binary).
#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd/types.hpp>

namespace ff::cfd {

/// A mesh that cannot be used; the message names the element (gmsh element tag) at fault.
class MeshError : public std::runtime_error {
 public:
  MeshError(const std::string& what, std::int64_t element)
      : std::runtime_error(what), element_(element) {}
  [[nodiscard]] std::int64_t element() const { return element_; }

 private:
  std::int64_t element_;
};

/// gmsh element types the solver accepts.
enum GmshType : int { kTri3 = 2, kQuad4 = 3, kTet4 = 4, kHex8 = 5, kPrism6 = 6, kPyramid5 = 7 };

struct RawElement {
  std::int64_t tag = 0;
  int type = 0;
  int entity_tag = 0;
  int num_nodes = 0;
  std::array<int, 8> nodes{};  ///< indices into RawMesh::nodes
};

/// The file's content, as far as the solver needs it.
struct RawMesh {
  std::vector<Vec3> nodes;
  std::vector<RawElement> volumes;                        ///< tet, pyramid, prism, hex
  std::vector<RawElement> surfaces;                       ///< tri, quad (boundary faces)
  std::map<int, std::string> surface_names;               ///< physical tag (dim 2) -> name
  std::map<int, std::vector<int>> surface_entity_groups;  ///< surface entity -> physical tags
};

/// Reads a MSH 4.1 file; throws MeshError for unknown element types and std::runtime_error for
/// malformed files.
[[nodiscard]] RawMesh read_msh(const std::string& path);

/// Number of nodes of an accepted gmsh element type, 0 if unknown.
[[nodiscard]] int gmsh_node_count(int type);

}  // namespace ff::cfd
