// Test FMU "Faulty": injects a fault on demand once time passes t_fault.
//   fault = 0 none, 1 fmi2DoStep returns fmi2Error, 2 output y turns NaN,
//   3 fmi2ExitInitializationMode fails.
// The Integer input level has the range [0, 5]: a value outside is refused
// by fmi2SetInteger with fmi2Error (a crash-free refusal).
// Outputs: y = u + clock, clock = time, count = steps taken.
#include <flexflight/fmi2/model.hpp>

#include <limits>
#include <stdexcept>

namespace ff::testfmu {

class Faulty final : public fmi::Model {
 public:
  explicit Faulty(const fmi::ModelContext& context) : Model(context) {
    auto& t = variables();
    t.add_unit({"s", md::BaseUnit{0, 0, 1, 0, 0, 0, 0, 0, 1.0, 0.0}, {}});
    t.integer("fault", fault_, "0 none, 1 step error, 2 NaN output, 3 init error").parameter();
    t.real("t_fault", t_fault_, "time after which the fault strikes").parameter().unit("s");
    t.real("u", u_, "input").input();
    t.integer("level", level_, "input in [0, 5]").input().min(0).max(5);
    t.integer("count", count_, "steps taken").output().depends_on({});
    t.real("y", y_, "u + clock").output().depends_on({"u"});
    t.real("clock", clock_, "time").output().unit("s").depends_on({});
  }
  fmi::ModelInfo info() const override {
    fmi::ModelInfo i;
    i.model_name = "Faulty";
    i.model_identifier = "Faulty";
    i.description = "Fault injection on demand (test FMU)";
    i.version = "1.0";
    i.default_experiment = {0.0, 1.0, std::nullopt, 0.1};
    i.outputs_always_finite = false;  // fault = 2 must reach the master as fmi2OK
    return i;
  }
  void setup_experiment(double start, std::optional<double>, std::optional<double>) override {
    clock_ = start;
  }
  void compute_outputs() override {
    y_ = u_ + clock_;
    if (fault_ == 2 && clock_ > t_fault_) y_ = std::numeric_limits<double>::quiet_NaN();
  }
  void exit_initialization() override {
    if (fault_ == 3) throw std::invalid_argument("injected initialization failure (fault=3)");
    compute_outputs();
  }
  void do_step(double t, double h) override {
    if (fault_ == 1 && t + h > t_fault_ + 1e-12)
      throw std::runtime_error("injected step failure (fault=1) at t=" + std::to_string(t));
    clock_ = t + h;
    ++count_;
    compute_outputs();
  }

 private:
  int fault_ = 0, level_ = 0, count_ = 0;
  double t_fault_ = 0.5, u_ = 0.0, y_ = 0.0, clock_ = 0.0;
};

}  // namespace ff::testfmu

FF_FMI2_MODEL(ff::testfmu::Faulty)
