#include <flexflight/cfd/forces.hpp>

#include <cmath>

namespace ff::cfd {

ForceCoefficients integrate_forces(const Mesh& mesh, const std::vector<double>& boundary_pressure,
                                   double p_inf, double q_inf, double alpha, double beta,
                                   const ReferenceValues& ref) {
  ForceCoefficients out;
  const int ni = mesh.num_interior_faces();
  for (const Patch& p : mesh.patches) {
    if (p.type != BcType::SlipWall) continue;
    for (int f = p.first_face; f < p.first_face + p.num_faces; ++f) {
      const Vec3 df = (boundary_pressure[static_cast<std::size_t>(f - ni)] - p_inf) *
                      mesh.face_area[f] * mesh.face_normal[f];
      out.force += df;
      out.moment += (mesh.face_centroid[f] - ref.moment_center).cross(df);
    }
  }
  out.cf = out.force / (q_inf * ref.area);
  out.cm = out.moment / (q_inf * ref.area * ref.length);
  const Vec3 drag(std::cos(alpha) * std::cos(beta), std::sin(beta),
                  std::sin(alpha) * std::cos(beta));
  const Vec3 lift(-std::sin(alpha), 0.0, std::cos(alpha));
  out.cd = out.cf.dot(drag);
  out.cl = out.cf.dot(lift);
  return out;
}

}  // namespace ff::cfd
