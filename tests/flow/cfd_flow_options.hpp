#pragma once
// The spatial options CfdFlow (fmu_flow/cfd_flow/src/cfd_flow.cpp) gives its solver, for the tests
// that run ff_cfd alone as the reference of a Flow FMU run with model = cfd.
#include <algorithm>

#include <flexflight/cfd/mesh.hpp>
#include <flexflight/cfd/spatial_operator.hpp>

namespace ff::flow::test {

/// Order `order`; the limiter's length scale is the mesh's largest node distance from the origin.
inline ff::cfd::SpatialOptions cfd_flow_spatial_options(const ff::cfd::Mesh& mesh, int order) {
  ff::cfd::SpatialOptions sp;
  sp.order = order;
  double length = 0.0;
  for (const auto& x : mesh.nodes) length = std::max(length, x.norm());
  sp.ref_length = length > 0 ? length : 1.0;
  return sp;
}

}  // namespace ff::flow::test
