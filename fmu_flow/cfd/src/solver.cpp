#include <flexflight/cfd/solver.hpp>

#include <flexflight/cfd/msh_reader.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
#include <string>

namespace ff::cfd {
namespace {
constexpr double kMinCflFactor = 1e-3;
}  // namespace

double relative_residual(const Vec5& rms, const Vec5& first) {
  // Mass, momentum (as a vector, so a zero component in 2-D flow does not matter) and energy.
  const double mom = rms.segment<3>(1).norm() / std::max(first.segment<3>(1).norm(), 1e-300);
  return std::max({rms[0] / first[0], mom, rms[4] / first[4]});
}

Vec5 Solver::residual_reference(const Vec5& rms) const {
  // Relative to the state's RMS per equation (mass, momentum vector, energy), no equation's
  // reference lies more than 3 orders below the largest: a start where one equation's residual
  // is nearly zero (a uniform stream along an adiabatic no-slip wall at first order: energy)
  // would otherwise count that equation's first rise as divergence.
  Vec5 scale = Vec5::Zero();
  for (int c = 0; c < owned_; ++c) {
    scale[0] += u_[c][0] * u_[c][0];
    scale[1] += u_[c].segment<3>(1).squaredNorm();
    scale[4] += u_[c][4] * u_[c][4];
  }
  if (coupling_ != nullptr) {
    double sums[3] = {scale[0], scale[1], scale[4]};
    coupling_->sum(sums);
    scale << sums[0], sums[1], 0.0, 0.0, sums[2];
  }
  scale = (scale / total_cells_).cwiseSqrt().cwiseMax(1e-300);
  const double mom = rms.segment<3>(1).norm();
  const double largest = std::max({rms[0] / scale[0], mom / scale[1], rms[4] / scale[4]});
  Vec5 ref = rms.cwiseMax(1e-300);
  ref[0] = std::max(ref[0], 1e-3 * largest * scale[0]);
  ref[4] = std::max(ref[4], 1e-3 * largest * scale[4]);
  const double mom_floor = 1e-3 * largest * scale[1];
  if (mom < mom_floor) ref.segment<3>(1).setConstant(mom_floor / std::sqrt(3.0));
  return ref;
}

Solver::Solver(const Mesh& mesh, const Gas& gas, const BoundaryConditions& bc,
               const SpatialOptions& spatial, const SolverOptions& options, ThreadPool& pool,
               PartitionCoupling* coupling)
    : mesh_(mesh),
      gas_(gas),
      options_(options),
      pool_(pool),
      coupling_(coupling),
      owned_(coupling != nullptr ? coupling->owned_cells() : mesh.num_cells()),
      total_cells_(coupling != nullptr ? static_cast<double>(coupling->total_cells())
                                       : static_cast<double>(mesh.num_cells())),
      spatial_(mesh, gas, bc, spatial, pool),
      lusgs_(mesh, gas, options.blocks, options.omega, owned_, options.line_anisotropy) {
  spatial_.set_coupling(coupling);
  if (spatial.viscous == ViscousModel::SpalartAllmaras) {
    if (coupling != nullptr)
      throw std::invalid_argument(
          "viscous = sa: the Spalart–Allmaras model runs on one partition only");
    turbulence_ = std::make_unique<TurbulenceTransport>(mesh, gas, spatial.viscosity, bc,
                                                        options.turbulence, lusgs_.lines(), pool);
    spatial_.set_eddy_viscosity(&turbulence_->eddy_viscosity());
  }
  if (options.krylov_vectors > 0) {
    if (coupling != nullptr)
      throw std::invalid_argument(
          "krylov_vectors: the Newton–Krylov iteration runs on one partition only; set it to 0 "
          "for a distributed solver");
    krylov_ = std::make_unique<KrylovSolver>(mesh.num_cells(), options.krylov_vectors);
    spatial_.keep_lagged_gradients(true);
  }
  diag_.resize(static_cast<std::size_t>(mesh.num_cells()));
  cfl_factor_.assign(static_cast<std::size_t>(mesh.num_cells()), 1.0);
}

Solver::Solver(Mesh& mesh, const Gas& gas, const BoundaryConditions& bc,
               const SpatialOptions& spatial, const SolverOptions& options, ThreadPool& pool,
               PartitionCoupling* coupling)
    : Solver(static_cast<const Mesh&>(mesh), gas, bc, spatial, options, pool, coupling) {
  movable_ = &mesh;
}

void Solver::set_node_positions(std::vector<Vec3> nodes, std::vector<Vec3> velocities) {
  if (movable_ == nullptr)
    throw std::logic_error("Solver::set_node_positions: the solver was built on a const mesh");
  if (!ale_) ale_ = std::make_unique<AleGeometry>(*movable_);
  ale_->set_next_nodes(std::move(nodes), std::move(velocities));
}

void Solver::initialise(const Vec5& primitive) {
  u_.assign(static_cast<std::size_t>(mesh_.num_cells()), gas_.to_conservative(primitive));
  if (turbulence_) turbulence_->initialise(this->primitive());
}

void Solver::initialise(const std::function<Vec5(const Vec3&)>& primitive_at) {
  u_.resize(static_cast<std::size_t>(mesh_.num_cells()));
  for (int c = 0; c < mesh_.num_cells(); ++c)
    u_[c] = gas_.to_conservative(primitive_at(mesh_.centroid[c]));
  if (turbulence_) turbulence_->initialise(this->primitive());
}

StateField Solver::primitive() const {
  StateField w(u_.size());
  for (std::size_t c = 0; c < u_.size(); ++c) w[c] = gas_.to_primitive(u_[c]);
  return w;
}

int Solver::first_order_cells() const {
  if (coupling_ == nullptr) return spatial_.first_order_cells();
  double n = spatial_.first_order_cells(owned_);
  coupling_->sum(std::span<double>(&n, 1));
  return static_cast<int>(n);
}

void Solver::check_update(const std::vector<int>& bad, const Vec5& rms, int iteration) {
  const int first = *std::min_element(bad.begin(), bad.end());
  std::string message;
  int cell = 0;
  if (first != std::numeric_limits<int>::max() || !rms.allFinite()) {
    cell = first != std::numeric_limits<int>::max() ? first : 0;
    const Vec5 w = gas_.to_primitive(u_[cell] + du_[cell]);
    std::ostringstream msg;
    msg << "non-physical state at iteration " << iteration << " in cell " << cell
        << " (gmsh element " << mesh_.element_tag[cell] << ", centroid "
        << mesh_.centroid[cell].transpose() << "): density " << w[0] << ", pressure " << w[4];
    message = msg.str();
  }
  if (coupling_ != nullptr) {  // every partition stops, with the first partition's message
    const bool here = !message.empty();
    message = coupling_->first_message(message);
    if (!here) cell = -1;  // the cell is another partition's
  }
  if (!message.empty())
    throw NonPhysicalStateError(message, cell, cell >= 0 ? mesh_.element_tag[cell] : -1, iteration);
}

Vec5 Solver::iterate(double cfl, double physical_dt, double bdf_a, int iteration) {
  const int nc = owned_;  // a partition updates its own cells only
  spatial_.evaluate(u_, r_);
  if (physical_dt > 0.0) physical_source(u_, r_, physical_dt, bdf_a);
  const auto& lsum = spatial_.cell_spectral_radius();
  Vec5 sum = Vec5::Zero();
  std::vector<Vec5> partial(static_cast<std::size_t>(ThreadPool::chunks(nc)), Vec5::Zero());
  pool_.parallel_for(nc, [&](int b, int e, int chunk) {
    Vec5 s = Vec5::Zero();
    for (int c = b; c < e; ++c) {
      diag_[c] = lsum[c] / (cfl * cfl_factor_[c]) +
                 (physical_dt > 0.0 ? bdf_a * mesh_.volume[c] / physical_dt : 0.0);
      const Vec5 rv = r_[c] / mesh_.volume[c];
      s += rv.cwiseProduct(rv);
      r_[c] = -r_[c];
    }
    partial[static_cast<std::size_t>(chunk)] = s;
  });
  for (const Vec5& s : partial) sum += s;
  if (coupling_ != nullptr) coupling_->sum(std::span<double>(sum.data(), 5));
  const Vec5 rms = (sum / total_cells_).cwiseSqrt();
  if (krylov_ && newton_)
    newton_krylov_step(cfl, physical_dt, bdf_a);
  else
    lusgs_.solve(u_, r_, diag_, spatial_.face_spectral_radius(), spatial_.face_grid_speed(), du_,
                 pool_);
  // Check every updated state before committing any of them.
  std::vector<int> bad(static_cast<std::size_t>(ThreadPool::chunks(nc)),
                       std::numeric_limits<int>::max());
  scale_.resize(static_cast<std::size_t>(mesh_.num_cells()));  // with a partition's halo
  const double keep = 1.0 - options_.update_limit;
  pool_.parallel_for(nc, [&](int b, int e, int chunk) {
    for (int c = b; c < e; ++c) {
      double a = 1.0;
      if (options_.update_limit > 0.0 && du_[c].allFinite()) {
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
      if (!is_physical(gas_, u_[c] + a * du_[c])) {
        bad[static_cast<std::size_t>(chunk)] = c;
        break;
      }
    }
  });
  check_update(bad, rms, iteration);
  pool_.parallel_for(nc, [&](int b, int e, int) {
    for (int c = b; c < e; ++c) u_[c] += scale_[c] * du_[c];
  });
  // RANS: nu~ about this iteration's evaluation, at the same pseudo-time step.
  if (turbulence_) {
    try {
      // The pseudo-time step of nu~: the mean flow's, at most at the turbulence's CFL.
      turbulence_diag_.resize(diag_.size());
      const double turbulence_cfl = options_.turbulence.cfl > 0.0 ? options_.turbulence.cfl : 1e300;
      for (int c = 0; c < nc; ++c)
        turbulence_diag_[c] = std::max(diag_[c], lsum[c] / turbulence_cfl);
      turbulence_residual_ =
          turbulence_->iterate(spatial_, turbulence_diag_, physical_dt, bdf_a, nc);
    } catch (const std::runtime_error& e) {
      throw NonPhysicalStateError(
          std::string(e.what()) + " at iteration " + std::to_string(iteration), -1, -1, iteration);
    }
  }
  // Local CFL: where the update had to be scaled, the cell's next pseudo-time step shrinks to
  // about what was acceptable; it grows back by 20 % per iteration.
  pool_.parallel_for(nc, [&](int b, int e, int) {
    for (int c = b; c < e; ++c)
      cfl_factor_[c] = scale_[c] < 1.0 ? std::max(kMinCflFactor, scale_[c] * cfl_factor_[c])
                                       : std::min(1.0, 1.2 * cfl_factor_[c]);
  });
  // A partition's halo cells take their owners' new states and update scales (the scales give
  // them their owners' first-order holds below).
  if (coupling_ != nullptr) {
    const HaloField fields[] = {halo_field(u_), halo_field(scale_)};
    coupling_->exchange(fields);
  }
  // Newton–Krylov iterations set no holds: a hold changes the discrete equations in the middle
  // of the Newton iteration, and where it falls depends on the iteration's path (two settings
  // then converge to moments 1.4e-3 apart instead of 8e-7; integration_cfd_free_flight).
  if (options_.local_first_order_hold > 0 && spatial_.second_order() && !newton_ &&
      !spatial_.limiter_frozen()) {
    const bool permanent = options_.steady_hold_permanent && physical_dt <= 0.0;
    const int until = permanent ? std::numeric_limits<int>::max()
                                : spatial_.evaluations() + options_.local_first_order_hold;
    const int held = coupling_ != nullptr ? mesh_.num_cells() : nc;  // with the halo
    for (int c = 0; c < held; ++c)
      if (scale_[c] < 1.0) spatial_.hold_first_order(c, until);
  }
  return rms;
}

SteadyResult Solver::run_steady(const Monitor& monitor) {
  SteadyResult result;
  Vec5 first = Vec5::Zero();
  const double tiny = 1e-300;
  const bool start1 = spatial_.options().order >= 2 &&
                      (options_.first_order_iterations > 0 || options_.first_order_drop > 0.0);
  spatial_.set_first_order(start1);
  double second_start = 0.0;  // orders dropped when second order began
  krylov_iterations_ = 0;
  newton_ = false;
  double newton_cfl = 0.0, newton_relative = 1.0, last_relative = 1.0;
  for (int it = 1; it <= options_.max_iterations; ++it) {
    const double ramp =
        options_.cfl_ramp_iterations > 0
            ? std::min(1.0, (it - 1) / static_cast<double>(options_.cfl_ramp_iterations))
            : 1.0;
    double cfl = options_.cfl_start + ramp * (options_.cfl - options_.cfl_start);
    // Newton–Krylov: switched evolution relaxation, the CFL growing as the residual falls
    // from where the Newton iteration began, up to krylov_cfl.
    if (newton_)
      cfl = std::clamp(newton_cfl * newton_relative / std::max(last_relative, tiny),
                       std::min(options_.cfl_start, newton_cfl),
                       std::max(newton_cfl, options_.krylov_cfl));
    ++iteration_;
    const Vec5 rms = iterate(cfl, 0.0, 0.0, iteration_);
    if (it == 1) {
      if (steady_reference_.isZero()) steady_reference_ = residual_reference(rms);
      first = steady_reference_;
    }
    double relative = relative_residual(rms, first);
    // The divergence check and the Newton CFL follow the mean flow; the stop waits for nu~ too
    // (its residual first grows as the boundary layer turns turbulent: relative to its peak).
    const double mean_relative = relative;
    if (turbulence_) {
      if (it == 1) turbulence_peak_ = 0.0;
      turbulence_peak_ = std::max(turbulence_peak_, turbulence_residual_);
      relative = std::max(relative, turbulence_residual_ / std::max(turbulence_peak_, tiny));
    }
    last_relative = mean_relative;
    IterationRecord rec{iteration_,         0, rms, turbulence_residual_, relative, cfl,
                        first_order_cells()};
    if (monitor) monitor(rec);
    result.iterations = it;
    result.krylov_iterations = krylov_iterations_;
    result.orders_dropped = -std::log10(std::max(relative, tiny));
    const double mean_dropped = -std::log10(std::max(mean_relative, tiny));
    if (options_.divergence_rise > 0.0 && -mean_dropped > options_.divergence_rise)
      throw DivergedError("the residual rose " + std::to_string(-mean_dropped) +
                              " orders above its first value at iteration " +
                              std::to_string(iteration_) + ": the run diverged",
                          iteration_);
    if (start1 && !spatial_.second_order()) {  // the first-order start of a second-order run
      if ((options_.first_order_iterations > 0 && it >= options_.first_order_iterations) ||
          (options_.first_order_drop > 0.0 && mean_dropped >= options_.first_order_drop)) {
        spatial_.set_first_order(false);
        second_start = mean_dropped;
      }
      continue;  // the steady stop and the limiter freeze count at second order only
    }
    if (krylov_ && !newton_ && mean_dropped - second_start >= options_.krylov_start_drop) {
      newton_ = true;
      newton_cfl = cfl;
      newton_relative = mean_relative;
      spatial_.freeze_limiter(true);
    }
    if (options_.limiter_freeze_drop > 0.0 &&
        mean_dropped - second_start >= options_.limiter_freeze_drop)
      spatial_.freeze_limiter(true);
    if (result.orders_dropped >= options_.residual_drop) {
      result.converged = true;
      break;
    }
  }
  return result;
}

void Solver::physical_source(const StateField& u, StateField& r, double dt, double a) const {
  // BDF: R* = R + V (a U - b U^n + c U^(n-1)) / dt, with (a, b, c) = (1.5, 2, 0.5) or (1, 1, 0).
  const double b = a > 1.0 ? 2.0 : 1.0;
  const double c2 = a > 1.0 ? 0.5 : 0.0;
  if (ale_) {  // moving mesh: V^(n+1), V^n, V^(n-1)
    const std::vector<double>& vn = ale_->volume_n();
    const std::vector<double>& vnm1 = ale_->volume_nm1();
    pool_.parallel_for(mesh_.num_cells(), [&](int lo, int hi, int) {
      for (int c = lo; c < hi; ++c) {
        Vec5 s = a * mesh_.volume[c] * u[c] - b * vn[c] * un_[c];
        if (c2 != 0.0) s += c2 * vnm1[c] * unm1_[c];
        r[c] += s / dt;
      }
    });
    return;
  }
  pool_.parallel_for(mesh_.num_cells(), [&](int lo, int hi, int) {
    for (int c = lo; c < hi; ++c) {
      Vec5 s = a * u[c] - b * un_[c];
      if (c2 != 0.0) s += c2 * unm1_[c];
      r[c] += mesh_.volume[c] / dt * s;
    }
  });
}

void Solver::move_mesh(double dt, bool bdf2) {
  if (coupling_ == nullptr) {
    ale_->advance(dt, bdf2, options_.grid_flux, spatial_.face_grid_speed(),
                  spatial_.face_grid_velocity());
    return;
  }
  std::string error;  // every partition stops, with the first partition's message
  std::int64_t element = -1;
  try {
    ale_->advance(dt, bdf2, options_.grid_flux, spatial_.face_grid_speed(),
                  spatial_.face_grid_velocity());
  } catch (const MeshError& e) {
    error = e.what();
    element = e.element();
  }
  const std::string first = coupling_->first_message(error);
  if (!first.empty()) throw MeshError(first, first == error ? element : -1);
}

void Solver::predict(double ratio) {
  // Every cell, halo cells included: a halo cell's U^n and U^(n-1) are its owner's, so is its
  // prediction.
  const double gamma = gas_.gamma;
  auto pressure = [gamma](const Vec5& w) {
    return (gamma - 1.0) * (w[4] - 0.5 * w.segment<3>(1).squaredNorm() / w[0]);
  };
  pool_.parallel_for(mesh_.num_cells(), [&](int lo, int hi, int) {
    for (int c = lo; c < hi; ++c) {
      const Vec5 w = un_[c] + ratio * (un_[c] - unm1_[c]);
      if (w[0] >= 0.5 * un_[c][0] && pressure(w) >= 0.5 * pressure(un_[c])) u_[c] = w;
    }
  });
}

int Solver::advance(double dt, const Monitor& monitor, const InnerStop& stop) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const bool bdf2 = step_ > 0 && std::abs(dt_previous_ - dt) <= 1e-12 * dt;
  unm1_ = un_;
  un_ = u_;
  if (options_.predictor == 1 && step_ > 0) predict(dt / dt_previous_);
  const double a = bdf2 ? 1.5 : 1.0;
  last_step_ = StepReport{};
  const auto start = Clock::now();
  if (ale_) {
    move_mesh(dt, bdf2);
    spatial_.update_geometry();
  }
  if (turbulence_) {
    turbulence_->begin_step();
    if (ale_) turbulence_->update_geometry();
  }
  last_step_.geometry_seconds = since(start);
  const auto inner = Clock::now();
  ++step_;
  krylov_iterations_ = 0;
  // Newton–Krylov: the step's limiter values are those of its first sub-iteration, so that the
  // residual the Newton iteration converges is differentiable (a limiter recomputed at every
  // sub-iteration switches between stencils and stalls it).
  const bool freeze_in_step = krylov_ && spatial_.second_order() && !spatial_.limiter_frozen();
  newton_ = krylov_ != nullptr;
  Vec5 first = Vec5::Zero();
  double first_turbulence = 0.0;
  for (int k = 1; k <= options_.inner_iterations; ++k) {
    ++iteration_;
    const double cfl = newton_ ? options_.krylov_cfl : options_.cfl;
    const Vec5 rms = iterate(cfl, dt, a, iteration_);
    if (k == 1) {
      first = rms.cwiseMax(1e-300);
      first_turbulence = std::max(turbulence_residual_, 1e-300);
      if (freeze_in_step) spatial_.freeze_limiter(true, false);
    }
    double relative = relative_residual(rms, first);
    if (turbulence_) relative = std::max(relative, turbulence_residual_ / first_turbulence);
    // (first_order_cells() sums over the partitions: only when someone looks.)
    const IterationRecord record{iteration_,
                                 step_,
                                 rms,
                                 turbulence_residual_,
                                 relative,
                                 cfl,
                                 monitor || stop ? first_order_cells() : 0};
    if (monitor) monitor(record);
    last_step_.iterations = k;
    last_step_.krylov_iterations = krylov_iterations_;
    last_step_.orders_dropped = -std::log10(std::max(relative, 1e-300));
    const bool dropped = relative <= std::pow(10.0, -options_.inner_drop);
    if (dropped || (stop && stop(record))) {
      last_step_.converged = true;
      break;
    }
  }
  if (freeze_in_step) spatial_.freeze_limiter(false);
  last_step_.iteration_seconds = since(inner);
  time_ += dt;
  dt_previous_ = dt;
  return last_step_.iterations;
}

}  // namespace ff::cfd
