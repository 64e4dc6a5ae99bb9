#pragma once
// Validity of a moved or deformed mesh: every cell's volume, every subtetrahedron of the
// solver's decomposition (node mean, face centroid, face edge) and every corner Jacobian (the
// triple product of the three edges at a corner; base corners of a pyramid) must stay positive.
// An inverted cell is refused with a MeshMotionError naming the cell, its gmsh element and how
// far its nodes were moved.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd/mesh.hpp>
#include <flexflight/motion/rigid_motion.hpp>

namespace ff::motion {

class MeshMotionError : public std::runtime_error {
 public:
  MeshMotionError(const std::string& what, int cell, std::int64_t element)
      : std::runtime_error(what), cell_(cell), element_(element) {}
  [[nodiscard]] int cell() const { return cell_; }                 ///< solver cell index
  [[nodiscard]] std::int64_t element() const { return element_; }  ///< gmsh element tag

 private:
  int cell_;
  std::int64_t element_;
};

struct CellQuality {
  int cell = -1;        ///< worst cell (smallest ratio)
  double volume = 0.0;  ///< its deformed volume
  double reference_volume = 0.0;
  double min_ratio = 1.0;       ///< smallest (deformed / reference) corner Jacobian or sub-volume
  double max_displacement = 0;  ///< largest node displacement of that cell
  double cell_size = 0.0;       ///< cube root of its reference volume
};

class MeshValidity {
 public:
  /// Stores the reference corner Jacobians and sub-volumes of every cell.
  MeshValidity(const ff::cfd::Mesh& mesh, const std::vector<Vec3>& reference_nodes);

  /// The worst cell of the deformed nodes (min_ratio <= 0: inverted).
  [[nodiscard]] CellQuality worst(const std::vector<Vec3>& nodes) const;
  /// Throws MeshMotionError if a cell is inverted or degenerate (min_ratio <= min_ratio_).
  void require(const std::vector<Vec3>& nodes) const;
  void set_min_ratio(double r) { min_ratio_ = r; }

 private:
  /// Corner Jacobians then sub-volumes of cell c at the nodes x (appended to out).
  void measures(int c, const std::vector<Vec3>& x, std::vector<double>& out) const;

  const ff::cfd::Mesh* mesh_;
  std::vector<Vec3> reference_;
  std::vector<int> start_;  ///< CSR into reference_measure_
  std::vector<double> reference_measure_;
  double min_ratio_ = 0.0;
};

}  // namespace ff::motion
