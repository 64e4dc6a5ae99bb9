#include <flexflight/cfd_flow/load_convergence.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ff::flow {

namespace {
constexpr double kInfinite = std::numeric_limits<double>::infinity();
}

LoadConvergence::LoadConvergence(double moment_arm, double mode_scale)
    : moment_arm_(moment_arm), mode_scale_(mode_scale), error_(kInfinite) {
  if (!(moment_arm > 0) || !(mode_scale >= 0))
    throw std::invalid_argument("LoadConvergence: moment arm must be > 0, mode scale >= 0");
}

void LoadConvergence::start() {
  count_ = 0;
  changes_.clear();
  error_ = kInfinite;
}

double LoadConvergence::add(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                            const Eigen::VectorXd& generalised) {
  if (count_ > 0) {
    // Both changes relative to the current loads, so that their ratio is the contraction.
    const double tiny = std::numeric_limits<double>::min();
    const double f = std::max(force.norm(), tiny);
    const double m = std::max(moment.norm() + force.norm() * moment_arm_, tiny);
    const bool modal = generalised.size() > 0 && generalised.size() == generalised_.size();
    const double q =
        modal ? std::max(generalised.lpNorm<Eigen::Infinity>() + force.norm() * mode_scale_, tiny)
              : 1.0;
    auto relative = [&](const Eigen::Vector3d& df, const Eigen::Vector3d& dm,
                        const Eigen::VectorXd& dq) {
      double d = std::max(df.norm() / f, dm.norm() / m);
      if (modal && dq.size() == generalised.size())
        d = std::max(d, dq.lpNorm<Eigen::Infinity>() / q);
      return d;
    };
    const Eigen::Vector3d df = force - force_, dm = moment - moment_;
    const Eigen::VectorXd dq =
        modal ? Eigen::VectorXd(generalised - generalised_) : Eigen::VectorXd();
    changes_.push_front({df, dm, dq});
    if (changes_.size() > kWindow + 1) changes_.pop_back();
    if (changes_.size() == kWindow + 1) {
      // The largest contraction over the window: a sub-iteration whose change grew (the
      // residual of dual time is not monotone) keeps the estimate infinite.
      double rho = 0.0;
      double later = relative(df, dm, dq);
      for (std::size_t j = 1; j < changes_.size(); ++j) {
        const double earlier =
            relative(changes_[j].force, changes_[j].moment, changes_[j].generalised);
        rho = std::max(rho, earlier > 0 ? later / earlier : (later > 0 ? kInfinite : 0.0));
        later = earlier;
      }
      const double d = relative(df, dm, dq);
      error_ = rho < 1.0 ? d * rho / (1.0 - rho) : kInfinite;
    }
  }
  force_ = force;
  moment_ = moment;
  generalised_ = generalised;
  ++count_;
  return error_;
}

}  // namespace ff::flow
