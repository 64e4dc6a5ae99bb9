#include "ff/cfd/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ff::cfd {
namespace {
constexpr double kMinCflFactor = 1e-3;
}  // namespace

double relativeResidual(const Vec5& rms, const Vec5& first) {
  // Mass, momentum (as a vector, so a zero component in 2-D flow does not matter) and energy.
  const double mom = rms.segment<3>(1).norm() / std::max(first.segment<3>(1).norm(), 1e-300);
  return std::max({rms[0] / first[0], mom, rms[4] / first[4]});
}

Solver::Solver(const Mesh& mesh, const Gas& gas, const BoundaryConditions& bc,
               const SpatialOptions& spatial, const SolverOptions& options, ThreadPool& pool)
    : mesh_(mesh),
      gas_(gas),
      options_(options),
      pool_(pool),
      spatial_(mesh, gas, bc, spatial, pool),
      lusgs_(mesh, gas, options.blocks, options.omega) {
  diag_.resize(static_cast<std::size_t>(mesh.numCells()));
  cflFactor_.assign(static_cast<std::size_t>(mesh.numCells()), 1.0);
}

Solver::Solver(Mesh& mesh, const Gas& gas, const BoundaryConditions& bc,
               const SpatialOptions& spatial, const SolverOptions& options, ThreadPool& pool)
    : Solver(static_cast<const Mesh&>(mesh), gas, bc, spatial, options, pool) {
  movable_ = &mesh;
}

void Solver::setNodePositions(std::vector<Vec3> nodes, std::vector<Vec3> velocities) {
  if (movable_ == nullptr)
    throw std::logic_error("Solver::setNodePositions: the solver was built on a const mesh");
  if (!ale_) ale_ = std::make_unique<AleGeometry>(*movable_);
  ale_->setNextNodes(std::move(nodes), std::move(velocities));
}

void Solver::initialise(const Vec5& primitive) {
  u_.assign(static_cast<std::size_t>(mesh_.numCells()), gas_.toConservative(primitive));
}

void Solver::initialise(const std::function<Vec5(const Vec3&)>& primitiveAt) {
  u_.resize(static_cast<std::size_t>(mesh_.numCells()));
  for (int c = 0; c < mesh_.numCells(); ++c)
    u_[c] = gas_.toConservative(primitiveAt(mesh_.centroid[c]));
}

StateField Solver::primitive() const {
  StateField w(u_.size());
  for (std::size_t c = 0; c < u_.size(); ++c) w[c] = gas_.toPrimitive(u_[c]);
  return w;
}

Vec5 Solver::iterate(double cfl, double physicalDt, double bdfA, int iteration) {
  const int nc = mesh_.numCells();
  spatial_.evaluate(u_, r_);
  if (physicalDt > 0.0) physicalSource(physicalDt, bdfA);
  const auto& lsum = spatial_.cellSpectralRadius();
  Vec5 sum = Vec5::Zero();
  std::vector<Vec5> partial(static_cast<std::size_t>(ThreadPool::chunks(nc)), Vec5::Zero());
  pool_.parallelFor(nc, [&](int b, int e, int chunk) {
    Vec5 s = Vec5::Zero();
    for (int c = b; c < e; ++c) {
      diag_[c] = lsum[c] / (cfl * cflFactor_[c]) +
                 (physicalDt > 0.0 ? bdfA * mesh_.volume[c] / physicalDt : 0.0);
      const Vec5 rv = r_[c] / mesh_.volume[c];
      s += rv.cwiseProduct(rv);
      r_[c] = -r_[c];
    }
    partial[static_cast<std::size_t>(chunk)] = s;
  });
  for (const Vec5& s : partial) sum += s;
  const Vec5 rms = (sum / nc).cwiseSqrt();
  lusgs_.solve(u_, r_, diag_, spatial_.faceSpectralRadius(), spatial_.faceGridSpeed(), du_, pool_);
  // Check every updated state before committing any of them.
  std::vector<int> bad(static_cast<std::size_t>(ThreadPool::chunks(nc)),
                       std::numeric_limits<int>::max());
  scale_.resize(static_cast<std::size_t>(nc));
  const double keep = 1.0 - options_.updateLimit;
  pool_.parallelFor(nc, [&](int b, int e, int chunk) {
    for (int c = b; c < e; ++c) {
      double a = 1.0;
      if (options_.updateLimit > 0.0 && du_[c].allFinite()) {
        const double rho = u_[c][0], p = gas_.pressure(u_[c]);
        int k = 0;
        for (; k < 30; ++k) {
          const Vec5 v = u_[c] + a * du_[c];
          if (v[0] >= keep * rho && gas_.pressure(v) >= keep * p) break;
          a *= 0.5;
        }
        if (k == 30) a = 0.0;  // no acceptable step: keep the cell this iteration
      }
      scale_[c] = a;
      if (!isPhysical(gas_, u_[c] + a * du_[c])) {
        bad[static_cast<std::size_t>(chunk)] = c;
        break;
      }
    }
  });
  const int first = *std::min_element(bad.begin(), bad.end());
  if (first != std::numeric_limits<int>::max() || !rms.allFinite()) {
    const int cell = first != std::numeric_limits<int>::max() ? first : 0;
    const Vec5 w = gas_.toPrimitive(u_[cell] + du_[cell]);
    std::ostringstream msg;
    msg << "non-physical state at iteration " << iteration << " in cell " << cell
        << " (gmsh element " << mesh_.elementTag[cell] << ", centroid "
        << mesh_.centroid[cell].transpose() << "): density " << w[0] << ", pressure " << w[4];
    throw NonPhysicalStateError(msg.str(), cell, mesh_.elementTag[cell], iteration);
  }
  pool_.parallelFor(nc, [&](int b, int e, int) {
    for (int c = b; c < e; ++c) u_[c] += scale_[c] * du_[c];
  });
  // Local CFL: where the update had to be scaled, the cell's next pseudo-time step shrinks to
  // about what was acceptable; it grows back by 20 % per iteration.
  pool_.parallelFor(nc, [&](int b, int e, int) {
    for (int c = b; c < e; ++c)
      cflFactor_[c] = scale_[c] < 1.0 ? std::max(kMinCflFactor, scale_[c] * cflFactor_[c])
                                      : std::min(1.0, 1.2 * cflFactor_[c]);
  });
  if (options_.localFirstOrderHold > 0 && spatial_.secondOrder() && !spatial_.limiterFrozen()) {
    const int until = spatial_.evaluations() + options_.localFirstOrderHold;
    for (int c = 0; c < nc; ++c)
      if (scale_[c] < 1.0) spatial_.holdFirstOrder(c, until);
  }
  return rms;
}

SteadyResult Solver::runSteady(const Monitor& monitor) {
  SteadyResult result;
  Vec5 first = Vec5::Zero();
  const double tiny = 1e-300;
  const bool start1 = spatial_.options().order >= 2 &&
                      (options_.firstOrderIterations > 0 || options_.firstOrderDrop > 0.0);
  spatial_.setFirstOrder(start1);
  double secondStart = 0.0;  // orders dropped when second order began
  for (int it = 1; it <= options_.maxIterations; ++it) {
    const double ramp =
        options_.cflRampIterations > 0
            ? std::min(1.0, (it - 1) / static_cast<double>(options_.cflRampIterations))
            : 1.0;
    const double cfl = options_.cflStart + ramp * (options_.cfl - options_.cflStart);
    ++iteration_;
    const Vec5 rms = iterate(cfl, 0.0, 0.0, iteration_);
    if (it == 1) first = rms.cwiseMax(tiny);
    const double relative = relativeResidual(rms, first);
    IterationRecord rec{iteration_, 0, rms, relative, cfl, spatial_.firstOrderCells()};
    if (monitor) monitor(rec);
    result.iterations = it;
    result.ordersDropped = -std::log10(std::max(relative, tiny));
    if (options_.divergenceRise > 0.0 && -result.ordersDropped > options_.divergenceRise)
      throw DivergedError("the residual rose " + std::to_string(-result.ordersDropped) +
                              " orders above its first value at iteration " +
                              std::to_string(iteration_) + ": the run diverged",
                          iteration_);
    if (!spatial_.secondOrder()) {
      if (start1 &&
          ((options_.firstOrderIterations > 0 && it >= options_.firstOrderIterations) ||
           (options_.firstOrderDrop > 0.0 && result.ordersDropped >= options_.firstOrderDrop))) {
        spatial_.setFirstOrder(false);
        secondStart = result.ordersDropped;
      }
      continue;  // the steady stop and the limiter freeze count at second order only
    }
    if (options_.limiterFreezeDrop > 0.0 &&
        result.ordersDropped - secondStart >= options_.limiterFreezeDrop)
      spatial_.freezeLimiter(true);
    if (result.ordersDropped >= options_.residualDrop) {
      result.converged = true;
      break;
    }
  }
  return result;
}

void Solver::physicalSource(double dt, double a) {
  // BDF: R* = R + V (a U - b U^n + c U^(n-1)) / dt, with (a, b, c) = (1.5, 2, 0.5) or (1, 1, 0).
  const double b = a > 1.0 ? 2.0 : 1.0;
  const double c2 = a > 1.0 ? 0.5 : 0.0;
  if (ale_) {  // moving mesh: V^(n+1), V^n, V^(n-1)
    const std::vector<double>& vn = ale_->volumeN();
    const std::vector<double>& vnm1 = ale_->volumeNm1();
    pool_.parallelFor(mesh_.numCells(), [&](int lo, int hi, int) {
      for (int c = lo; c < hi; ++c) {
        Vec5 s = a * mesh_.volume[c] * u_[c] - b * vn[c] * un_[c];
        if (c2 != 0.0) s += c2 * vnm1[c] * unm1_[c];
        r_[c] += s / dt;
      }
    });
    return;
  }
  pool_.parallelFor(mesh_.numCells(), [&](int lo, int hi, int) {
    for (int c = lo; c < hi; ++c) {
      Vec5 s = a * u_[c] - b * un_[c];
      if (c2 != 0.0) s += c2 * unm1_[c];
      r_[c] += mesh_.volume[c] / dt * s;
    }
  });
}

int Solver::advance(double dt, const Monitor& monitor) {
  const bool bdf2 = step_ > 0 && std::abs(dtPrevious_ - dt) <= 1e-12 * dt;
  unm1_ = un_;
  un_ = u_;
  const double a = bdf2 ? 1.5 : 1.0;
  if (ale_) {
    ale_->advance(dt, bdf2, options_.gridFlux, spatial_.faceGridSpeed(),
                  spatial_.faceGridVelocity());
    spatial_.updateGeometry();
  }
  ++step_;
  Vec5 first = Vec5::Zero();
  int used = 0;
  for (int k = 1; k <= options_.innerIterations; ++k) {
    ++iteration_;
    const Vec5 rms = iterate(options_.cfl, dt, a, iteration_);
    if (k == 1) first = rms.cwiseMax(1e-300);
    const double relative = relativeResidual(rms, first);
    if (monitor)
      monitor({iteration_, step_, rms, relative, options_.cfl, spatial_.firstOrderCells()});
    used = k;
    if (relative <= std::pow(10.0, -options_.innerDrop)) break;
  }
  time_ += dt;
  dtPrevious_ = dt;
  return used;
}

}  // namespace ff::cfd
