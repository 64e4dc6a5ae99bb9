// Test FMU "Fatal": its doStep throws something that is not a std::exception
// when `throw_unknown` is set, which the export layer reports as fmi2Fatal.
// Output y = u.
#include <flexflight/fmi2/model.hpp>

namespace ff::testfmu {

class Fatal final : public fmi::Model {
 public:
  explicit Fatal(const fmi::ModelContext& context) : Model(context) {
    auto& t = variables();
    t.boolean("throw_unknown", throw_unknown_, "doStep throws a non-std exception").parameter();
    t.real("u", u_, "input").input();
    t.real("y", y_, "= u").output().depends_on({"u"});
  }
  fmi::ModelInfo info() const override {
    fmi::ModelInfo i;
    i.model_name = "Fatal";
    i.model_identifier = "Fatal";
    i.description = "fmi2Fatal on demand (export-layer test FMU)";
    i.version = "1.0";
    i.capabilities.can_get_and_set_fmu_state = true;
    i.capabilities.can_serialize_fmu_state = true;
    return i;
  }
  void exit_initialization() override { y_ = u_; }
  void compute_outputs() override { y_ = u_; }
  void do_step(double, double) override {
    if (throw_unknown_) throw 42;  // deliberately not a std::exception
    y_ = u_;
  }

 private:
  bool throw_unknown_ = false;
  double u_ = 0.0, y_ = 0.0;
};

}  // namespace ff::testfmu

FF_FMI2_MODEL(ff::testfmu::Fatal)
