#include <flexflight/motion/idw_interpolation.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace ff::motion {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

double ipow(double x, int n) {
  double r = 1.0;
  for (int k = 0; k < n; ++k) r *= x;
  return r;
}

using Vec12 = Eigen::Matrix<double, 12, 1>;

Eigen::Vector3d apply(const Vec12& v, const Eigen::Vector3d& r) {
  return Eigen::Vector3d(v[0] * r[0] + v[1] * r[1] + v[2] * r[2] + v[9],
                         v[3] * r[0] + v[4] * r[1] + v[5] * r[2] + v[10],
                         v[6] * r[0] + v[7] * r[1] + v[8] * r[2] + v[11]);
}

}  // namespace

IdwInterpolation::IdwInterpolation(std::vector<Eigen::Vector3d> sources, std::vector<double> areas,
                                   double l_def, IdwParameters params)
    : sources_(std::move(sources)),
      areas_(std::move(areas)),
      l_def_(l_def),
      params_(params),
      tree_(sources_, areas_, params.leaf_size) {
  if (!(l_def_ > 0.0)) throw std::invalid_argument("IDW: L_def must be > 0");
  if (params_.a < 1 || params_.b < params_.a)
    throw std::invalid_argument("IDW: exponents need 1 <= a <= b");
  const auto& order = tree_.order();
  for (auto* v : {&sx_, &sy_, &sz_, &sa_}) v->resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto i = at(order[k]);
    sx_[k] = sources_[i].x();
    sy_[k] = sources_[i].y();
    sz_[k] = sources_[i].z();
    sa_[k] = areas_[i];
  }
}

double IdwInterpolation::luke_alpha(const std::vector<Eigen::Vector3d>& s) const {
  if (s.size() != sources_.size()) throw std::invalid_argument("IDW: one displacement a source");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    mean += areas_[i] * s[i];
    area += areas_[i];
  }
  mean /= area;
  double spread = 0.0;
  for (const auto& v : s) spread = std::max(spread, (v - mean).norm());
  return params_.eta * spread / l_def_;
}

double IdwInterpolation::weight(double area, double d) const {
  const double t = l_def_ / d;
  return area * (ipow(t, params_.a) + ipow(alpha_ * t, params_.b));
}

void IdwInterpolation::set_fields(const std::vector<AffineField>& fields) {
  num_fields_ = static_cast<int>(fields.size());
  const auto nf = fields.size();
  const std::size_t n = sources_.size();
  source_data_.assign(n * nf, Vec12::Zero());
  for (std::size_t f = 0; f < nf; ++f) {
    const AffineField& field = fields[f];
    if (field.vector.size() != n || (!field.matrix.empty() && field.matrix.size() != n))
      throw std::invalid_argument("IDW: a field needs one entry per source");
    for (std::size_t j = 0; j < n; ++j) {
      const auto i = at(tree_.order()[j]);
      Vec12& d = source_data_[j * nf + f];
      Eigen::Vector3d k = field.vector[i];
      if (!field.matrix.empty()) {
        const Eigen::Matrix3d& m = field.matrix[i];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) d[3 * r + c] = m(r, c);
        k -= m * sources_[i];
      }
      d.tail<3>() = k;
    }
  }
  // Expansions bottom-up: children come after their parent, so walk the clusters backwards.
  const auto& cl = tree_.clusters();
  monopole_.assign(cl.size() * nf, Vec12::Zero());
  dipole_.assign(cl.size() * nf * 3, Vec12::Zero());
  const bool quad = params_.order >= 2;
  quadrupole_.assign(quad ? cl.size() * nf * 6 : 0, Vec12::Zero());
  area_quadrupole_.assign(quad ? cl.size() * 6 : 0, 0.0);
  static constexpr std::array<int, 6> qj{0, 1, 2, 0, 0, 1}, qk{0, 1, 2, 1, 2, 2};
  for (std::size_t c = cl.size(); c-- > 0;) {
    const SourceCluster& cluster = cl[c];
    for (std::size_t f = 0; f < nf; ++f) {
      Vec12& mono = monopole_[c * nf + f];
      Vec12* dip = &dipole_[(c * nf + f) * 3];
      Vec12* qu = quad ? &quadrupole_[(c * nf + f) * 6] : nullptr;
      double* aq = quad ? &area_quadrupole_[c * 6] : nullptr;
      if (cluster.left < 0) {
        for (int k = cluster.begin; k < cluster.end; ++k) {
          const auto i = at(k);
          const Vec12 v = sa_[i] * source_data_[i * nf + f];
          const Eigen::Vector3d arm = Eigen::Vector3d(sx_[i], sy_[i], sz_[i]) - cluster.centroid;
          mono += v;
          for (int j = 0; j < 3; ++j) dip[j] += arm[j] * v;
          if (!quad) continue;
          for (std::size_t m = 0; m < 6; ++m) {
            const double s2 = arm[qj[m]] * arm[qk[m]];
            qu[m] += s2 * v;
            if (f == 0) aq[m] += sa_[i] * s2;
          }
        }
        continue;
      }
      for (int child : {cluster.left, cluster.right}) {
        const auto ch = at(child);
        const Vec12& cm = monopole_[ch * nf + f];
        const Vec12* cd = &dipole_[(ch * nf + f) * 3];
        const Eigen::Vector3d shift = cl[ch].centroid - cluster.centroid;
        mono += cm;
        for (int j = 0; j < 3; ++j) dip[j] += cd[j] + shift[j] * cm;
        if (!quad) continue;
        // Second moments about the parent: Q + s_j D_k + s_k D_j + s_j s_k M (area dipole 0).
        const Vec12* cq = &quadrupole_[(ch * nf + f) * 6];
        for (std::size_t m = 0; m < 6; ++m) {
          const int j = qj[m], k = qk[m];
          qu[m] += cq[m] + shift[j] * cd[k] + shift[k] * cd[j] + shift[j] * shift[k] * cm;
          if (f == 0) aq[m] += area_quadrupole_[ch * 6 + m] + shift[j] * shift[k] * cl[ch].area;
        }
      }
    }
  }
}

void IdwInterpolation::add_sources(const Eigen::Vector3d& r, int first, int last, double& den,
                                   std::vector<Vec12>& num, int& exact) const {
  // In chunks: the weights as SIMD array expressions, then the accumulation.
  constexpr int chunk = 64;
  using Arr = Eigen::Array<double, Eigen::Dynamic, 1, 0, chunk, 1>;
  using Map = Eigen::Map<const Eigen::ArrayXd>;
  const auto nf = static_cast<std::size_t>(num_fields_);
  const int a = params_.a, b = params_.b;
  const double la = ipow(l_def_, a);
  const double lb = ipow(alpha_ * l_def_, b);
  const double tiny2 = 1e-24 * l_def_ * l_def_;
  for (int base = first; base < last; base += chunk) {
    const int m = std::min(chunk, last - base);
    const auto o = at(base);
    const Arr d2 = (r.x() - Map(&sx_[o], m)).square() + (r.y() - Map(&sy_[o], m)).square() +
                   (r.z() - Map(&sz_[o], m)).square();
    Eigen::Index near = 0;
    if (d2.minCoeff(&near) <= tiny2) {
      exact = base + static_cast<int>(near);
      return;
    }
    const Arr inv = d2.rsqrt();
    Arr w(m);
    if (a == 3 && b == 5) {
      const Arr inv2 = inv.square();
      w = Map(&sa_[o], m) * inv2 * inv * (la + lb * inv2);
    } else {
      for (int j = 0; j < m; ++j) {
        const double x = inv[j];
        w[j] = sa_[o + at(j)] * (la * ipow(x, a) + lb * ipow(x, b));
      }
    }
    for (int k = 0; k < m; ++k) {
      den += w[k];
      const Vec12* src = &source_data_[(o + at(k)) * nf];
      for (std::size_t f = 0; f < nf; ++f) num[f] += w[k] * src[f];
    }
  }
}

void IdwInterpolation::add_expansion(const Eigen::Vector3d& r, int ci, double& den,
                                     std::vector<Vec12>& num) const {
  // Monopole + dipole: phi(|r - p|) ~ phi(D) - phi'(D) e.(p - c) / D.
  const auto nf = static_cast<std::size_t>(num_fields_);
  const auto c = at(ci);
  const SourceCluster& cluster = tree_.clusters()[c];
  const Eigen::Vector3d e = r - cluster.centroid;
  const double inv = 1.0 / e.norm();
  const double pa = ipow(l_def_ * inv, params_.a), pb = ipow(alpha_ * l_def_ * inv, params_.b);
  const double phi = pa + pb;
  const double g = (params_.a * pa + params_.b * pb) * inv * inv;  // -phi'(D) / D
  if (params_.order < 2) {
    den += cluster.area * phi;
    for (std::size_t f = 0; f < nf; ++f) {
      const Vec12* dip = &dipole_[(c * nf + f) * 3];
      num[f] += phi * monopole_[c * nf + f] + g * (e[0] * dip[0] + e[1] * dip[1] + e[2] * dip[2]);
    }
    return;
  }
  // Quadrupole: + 1/2 Q_jk H_jk, H = h1 e e^T / D^2 + h0 I (the Hessian of phi at e).
  const double inv2 = inv * inv;
  const double h1 = (params_.a * (params_.a + 2) * pa + params_.b * (params_.b + 2) * pb) * inv2;
  const double h0 = -g;
  const std::array<double, 6> hq{0.5 * (h1 * e[0] * e[0] * inv2 + h0),
                                 0.5 * (h1 * e[1] * e[1] * inv2 + h0),
                                 0.5 * (h1 * e[2] * e[2] * inv2 + h0),
                                 h1 * e[0] * e[1] * inv2,
                                 h1 * e[0] * e[2] * inv2,
                                 h1 * e[1] * e[2] * inv2};
  const double* aq = &area_quadrupole_[c * 6];
  double dq = cluster.area * phi;
  for (std::size_t m = 0; m < 6; ++m) dq += hq[m] * aq[m];
  den += dq;
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec12* dip = &dipole_[(c * nf + f) * 3];
    const Vec12* qu = &quadrupole_[(c * nf + f) * 6];
    num[f] += phi * monopole_[c * nf + f] + g * (e[0] * dip[0] + e[1] * dip[1] + e[2] * dip[2]) +
              hq[0] * qu[0] + hq[1] * qu[1] + hq[2] * qu[2] + hq[3] * qu[3] + hq[4] * qu[4] +
              hq[5] * qu[5];
  }
}

void IdwInterpolation::interaction_lists(const Eigen::Vector3d& centre, double radius,
                                         std::vector<int>& far, std::vector<int>& near) const {
  // A cluster is far for the whole block when radius_c < theta (D - radius_block): then every
  // point of the block sees it within the opening angle.
  far.clear();
  near.clear();
  const auto& cl = tree_.clusters();
  std::array<int, 256> stack{};
  int top = 0;
  stack[at(top++)] = 0;
  while (top > 0) {
    const int ci = stack[at(--top)];
    const SourceCluster& c = cl[at(ci)];
    const double dist = (centre - c.centroid).norm() - radius;
    if (c.radius < params_.theta * dist) {
      far.push_back(ci);
    } else if (c.left < 0) {
      near.push_back(ci);
    } else {
      if (top + 2 > static_cast<int>(stack.size())) throw std::logic_error("IDW: tree too deep");
      stack[at(top++)] = c.left;
      stack[at(top++)] = c.right;
    }
  }
}

void IdwInterpolation::store(const Eigen::Vector3d& r, std::size_t k, double den,
                             const std::vector<Vec12>& num, int exact,
                             std::vector<std::vector<Eigen::Vector3d>>& out) const {
  const auto nf = static_cast<std::size_t>(num_fields_);
  for (std::size_t f = 0; f < nf; ++f)
    out[f][k] = exact >= 0 ? apply(source_data_[at(exact) * nf + f], r) : apply(num[f], r) / den;
}

void IdwInterpolation::evaluate_direct(const std::vector<Eigen::Vector3d>& points,
                                       std::vector<std::vector<Eigen::Vector3d>>& out,
                                       std::size_t first, std::size_t last,
                                       const std::vector<char>* wanted) const {
  std::vector<Vec12> num(static_cast<std::size_t>(num_fields_));
  const int n = static_cast<int>(sources_.size());
  for (std::size_t k = first; k < last; ++k) {
    if (wanted != nullptr && (*wanted)[k] == 0) continue;
    for (auto& v : num) v.setZero();
    double den = 0.0;
    int exact = -1;
    add_sources(points[k], 0, n, den, num, exact);
    store(points[k], k, den, num, exact, out);
  }
}

void IdwInterpolation::evaluate_block(const std::vector<Eigen::Vector3d>& points,
                                      const SourceTree& blocks, int leaf,
                                      std::vector<std::vector<Eigen::Vector3d>>& out,
                                      const std::vector<char>* wanted) const {
  thread_local std::vector<int> far, near;
  thread_local std::vector<Vec12> num;
  num.resize(static_cast<std::size_t>(num_fields_));
  const SourceCluster& block = blocks.clusters()[at(leaf)];
  auto skip = [&](int j) { return wanted != nullptr && (*wanted)[at(blocks.order()[at(j)])] == 0; };
  int first = block.begin;
  while (first < block.end && skip(first)) ++first;
  if (first == block.end) return;  // no wanted point in the block
  interaction_lists(block.centroid, block.radius, far, near);
  const auto& cl = tree_.clusters();
  for (int j = first; j < block.end; ++j) {
    if (skip(j)) continue;
    const auto k = at(blocks.order()[at(j)]);
    const Eigen::Vector3d& r = points[k];
    for (auto& v : num) v.setZero();
    double den = 0.0;
    int exact = -1;
    for (auto it = near.begin(); it != near.end() && exact < 0; ++it)
      add_sources(r, cl[at(*it)].begin, cl[at(*it)].end, den, num, exact);
    if (exact < 0)
      for (int c : far) add_expansion(r, c, den, num);
    store(r, k, den, num, exact, out);
  }
}

void IdwInterpolation::evaluate(const std::vector<Eigen::Vector3d>& points,
                                std::vector<std::vector<Eigen::Vector3d>>& out, bool direct,
                                const std::vector<char>* wanted) const {
  if (wanted != nullptr && wanted->size() != points.size())
    throw std::invalid_argument("IdwInterpolation::evaluate: " + std::to_string(wanted->size()) +
                                " flags for " + std::to_string(points.size()) + " points");
  out.assign(static_cast<std::size_t>(num_fields_),
             std::vector<Eigen::Vector3d>(points.size(), Eigen::Vector3d::Zero()));
  const std::size_t n = points.size();
  if (n == 0) return;
  const auto workers = static_cast<std::size_t>(std::max(1, params_.threads));
  std::vector<std::thread> pool;
  if (direct || params_.theta <= 0.0) {
    const std::size_t block = 256;
    const std::size_t num_blocks = (n + block - 1) / block;
    for (std::size_t w = 0; w < workers; ++w)
      pool.emplace_back([&, w] {
        for (std::size_t b = w; b < num_blocks; b += workers)
          evaluate_direct(points, out, b * block, std::min(n, (b + 1) * block), wanted);
      });
    for (auto& t : pool) t.join();
    return;
  }
  // Blocks of nearby points (leaves of a k-d tree of the points) share one interaction list;
  // interleaved over the workers to balance near-wall (costly) and far (cheap) blocks.
  const SourceTree blocks(points, std::vector<double>(n, 1.0), std::max(1, params_.block_size));
  std::vector<int> leaves;
  for (std::size_t c = 0; c < blocks.clusters().size(); ++c)
    if (blocks.clusters()[c].left < 0) leaves.push_back(static_cast<int>(c));
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (std::size_t i = w; i < leaves.size(); i += workers)
        evaluate_block(points, blocks, leaves[i], out, wanted);
    });
  for (auto& t : pool) t.join();
}

}  // namespace ff::motion
