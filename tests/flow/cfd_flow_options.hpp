#pragma once
// The spatial options CfdFlow (fmu_flow/cfd_flow/src/cfd_flow.cpp) gives its solver, for the tests
// that run ff_cfd alone as the reference of a Flow FMU run with model = cfd.
#include <flexflight/cfd/spatial_operator.hpp>

namespace ff::flow::test {

/// Order `order`; the limiter's length scale is `limiter_length`, m (the FMU's
/// cfd_limiter_length, which is d_ref when 0).
inline ff::cfd::SpatialOptions cfd_flow_spatial_options(int order, double limiter_length) {
  ff::cfd::SpatialOptions sp;
  sp.order = order;
  sp.ref_length = limiter_length;
  return sp;
}

}  // namespace ff::flow::test
