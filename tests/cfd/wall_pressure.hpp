#pragma once
// The area-weighted mean of the wall pressure (the flux's, per boundary face) over the faces of
// the patch "wall" whose centroids lie in x0 <= x <= x1.
#include <cstddef>
#include <stdexcept>

#include <flexflight/cfd/spatial_operator.hpp>

namespace ff::cfd::test {

inline double mean_wall_pressure(const Mesh& mesh, const SpatialOperator& op, double x0,
                                 double x1) {
  const Patch& wall = mesh.patches[static_cast<std::size_t>(mesh.patch_index("wall"))];
  double ps = 0.0, as = 0.0;
  for (int f = wall.first_face; f < wall.first_face + wall.num_faces; ++f) {
    const double x = mesh.face_centroid[f][0];
    if (x < x0 || x > x1) continue;
    ps += op.boundary_pressure()[static_cast<std::size_t>(f - mesh.num_interior_faces())] *
          mesh.face_area[f];
    as += mesh.face_area[f];
  }
  if (!(as > 0.0)) throw std::runtime_error("mean_wall_pressure: no wall face in the range");
  return ps / as;
}

}  // namespace ff::cfd::test
