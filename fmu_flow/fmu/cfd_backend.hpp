#pragma once
// What the Flow FMU's model = cfd asks of its CFD solution, whichever process computes it: the
// solver inside the FMU (InProcessCfd over CfdFlow, cfd_ranks = 1) or an MPI job it started
// (CfdJob, cfd_job_client.hpp, cfd_ranks > 1). The calls are CfdFlow's.
#include <memory>
#include <string>
#include <vector>

#include <flexflight/cfd_flow/cfd_flow.hpp>

namespace ff::flow {

class CfdBackend {
 public:
  virtual ~CfdBackend() = default;
  virtual const CfdLoads& steady(const CfdInputs& in) = 0;
  virtual const CfdLoads& step(const CfdInputs& end, double dt) = 0;
  [[nodiscard]] virtual const CfdLoads& loads() const = 0;
  /// The physical steps so far: those that missed the inner tolerance, and their cost by part.
  [[nodiscard]] virtual const CfdInnerStatistics& inner_statistics() const = 0;
  [[nodiscard]] virtual const CfdStepCost& cost() const = 0;
  [[nodiscard]] virtual long long cells() const = 0;
  virtual void write_vtk(const std::string& prefix, double p_inf, double q_inf) = 0;
  /// The FMU state of the solution (a job: every rank's part).
  virtual void save(std::vector<char>& bytes) = 0;
  virtual void restore(const std::vector<char>& bytes) = 0;
};

/// The solver in this process, exactly as CfdFlow does it.
class InProcessCfd final : public CfdBackend {
 public:
  explicit InProcessCfd(std::unique_ptr<CfdFlow> flow) : flow_(std::move(flow)) {}
  const CfdLoads& steady(const CfdInputs& in) override { return flow_->steady(in); }
  const CfdLoads& step(const CfdInputs& end, double dt) override { return flow_->step(end, dt); }
  [[nodiscard]] const CfdLoads& loads() const override { return flow_->loads(); }
  [[nodiscard]] const CfdInnerStatistics& inner_statistics() const override {
    return flow_->inner_statistics();
  }
  [[nodiscard]] const CfdStepCost& cost() const override { return flow_->cost(); }
  [[nodiscard]] long long cells() const override { return flow_->cells(); }
  void write_vtk(const std::string& prefix, double p_inf, double q_inf) override {
    flow_->write_vtk(prefix, p_inf, q_inf);
  }
  void save(std::vector<char>& bytes) override { flow_->save(bytes); }
  void restore(const std::vector<char>& bytes) override { flow_->restore(bytes); }

 private:
  std::unique_ptr<CfdFlow> flow_;
};

}  // namespace ff::flow
