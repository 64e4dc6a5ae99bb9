#pragma once
// Cell gradients of the primitive variables: weighted least squares or Green-Gauss.
#include <memory>
#include <string>

#include <flexflight/cfd/mesh.hpp>
#include <flexflight/cfd/thread_pool.hpp>

namespace ff::cfd {

enum class GradientMethod { LeastSquares, GreenGauss };
[[nodiscard]] GradientMethod gradient_method_from_name(const std::string& name);

class Gradient {
 public:
  virtual ~Gradient() = default;
  /// W: cell values; wb: values on the boundary faces (index f - num_interior_faces).
  virtual void compute(const StateField& w, const StateField& wb, std::vector<Grad5>& grad,
                       ThreadPool& pool) const = 0;
  /// Recomputes what depends on the mesh geometry (after the mesh moved).
  virtual void update_geometry() {}
};

/// Inverse-distance-squared weighted least squares over face neighbours and boundary faces.
class LeastSquaresGradient final : public Gradient {
 public:
  explicit LeastSquaresGradient(const Mesh& mesh);
  void compute(const StateField& w, const StateField& wb, std::vector<Grad5>& grad,
               ThreadPool& pool) const override;
  void update_geometry() override;

 private:
  const Mesh& mesh_;
  std::vector<Eigen::Matrix3d> inverse_;  ///< (sum w d d^T)^-1 per cell
};

/// Green-Gauss with arithmetic face averages.
class GreenGaussGradient final : public Gradient {
 public:
  explicit GreenGaussGradient(const Mesh& mesh) : mesh_(mesh) {}
  void compute(const StateField& w, const StateField& wb, std::vector<Grad5>& grad,
               ThreadPool& pool) const override;

 private:
  const Mesh& mesh_;
};

[[nodiscard]] std::unique_ptr<Gradient> make_gradient(GradientMethod method, const Mesh& mesh);

}  // namespace ff::cfd
