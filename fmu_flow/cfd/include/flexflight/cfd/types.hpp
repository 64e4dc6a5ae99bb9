#pragma once
// Basic numeric types of the CFD solver.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace ff::cfd {

using Vec3 = Eigen::Vector3d;
/// Five-component state: primitive (rho, u, v, w, p) or conservative (rho, rho u, rho v, rho w, rho
/// E).
using Vec5 = Eigen::Matrix<double, 5, 1>;
/// Gradient of the five primitive variables: row k is grad(W_k).
using Grad5 = Eigen::Matrix<double, 5, 3>;

using StateField = std::vector<Vec5>;

}  // namespace ff::cfd
