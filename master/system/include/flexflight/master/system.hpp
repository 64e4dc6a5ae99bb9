// A co-simulation system ready to run: every component's FMU loaded and
// instantiated, every connection checked and compiled into links between
// value slots. Algorithms (coupling, initialization, recording) work on it.
#pragma once

#include <flexflight/master/fmu_instance.hpp>
#include <flexflight/master/ssp.hpp>

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ff::master {

// An output that turned NaN or infinite: stops the run like an fmi2Error.
class NonFiniteOutput : public FmuCallError {
 public:
  using FmuCallError::FmuCallError;
};

// fmi2DoStep returned fmi2Discard: the step was not completed (FMI 2.0 CS).
// The run asks the component whether it terminated, else may retry.
class StepDiscarded : public FmuCallError {
 public:
  StepDiscarded(const std::string& what, std::string component)
      : FmuCallError(what, fmi2Discard), component_(std::move(component)) {}
  const std::string& component() const { return component_; }

 private:
  std::string component_;
};

// A Real connection: dst.in[dst_slot] = factor * src.out[src_slot] + offset
// (unit conversion and LinearTransformation folded together).
struct RealLink {
  std::size_t src = 0, src_slot = 0, dst = 0, dst_slot = 0;
  double factor = 1.0, offset = 0.0;
  std::string name;  // "a.x -> b.u"
};

// Integer, Enumeration, Boolean and String connections, copied value by value.
struct DiscreteLink {
  std::size_t src = 0, dst = 0;
  md::VarType type = md::VarType::Integer;
  fmi2ValueReference src_vr = 0, dst_vr = 0;
  ssp::Transformation map;
  std::string name;
  std::variant<std::monostate, int, bool, std::string> last;  // the value passed on last
};

class Component {
 public:
  Component(std::string name, std::shared_ptr<const ImportedFmu> fmu, LogSink sink,
            bool logging_on);

  const std::string& name() const { return name_; }
  const ImportedFmu& fmu() const { return *fmu_; }
  FmuInstance& instance() { return *instance_; }
  const md::CoSimulationCapabilities& capabilities() const { return fmu_->capabilities(); }

  // Real values read after every step. Slots [0, connected_outputs()) feed
  // links; further slots are only recorded. add_output returns the slot.
  std::size_t add_output(const md::ScalarVariable& v, bool connected);
  std::size_t connected_outputs() const { return n_connected_; }
  std::size_t add_input(const md::ScalarVariable& v);  // one slot per connected Real input

  std::vector<fmi2ValueReference> out_vrs;
  std::vector<std::string> out_names;          // variable names, for messages
  std::vector<double> out, out_prev, out_der;  // at time, at the previous point, d/dt at time
  std::vector<fmi2Integer> out_orders;         // 1 per connected output
  std::vector<fmi2ValueReference> in_vrs;
  std::vector<fmi2Integer> in_orders;  // all 1 (first derivatives)
  std::vector<double> in, in_der;
  std::vector<std::size_t> real_links;      // indices of RealLinks ending here, by input slot
  std::vector<std::size_t> discrete_links;  // indices of DiscreteLinks ending here

  double time = 0.0;           // the communication point the outputs belong to
  double previous_step = 0.0;  // size of the last step (finite-difference derivatives)
  double step_seconds = 0.0;   // wall time spent in fmi2DoStep
  long steps = 0;

 private:
  std::string name_;
  std::shared_ptr<const ImportedFmu> fmu_;
  std::unique_ptr<FmuInstance> instance_;
  std::size_t n_connected_ = 0;
};

struct BuildOptions {
  LogSink sink = stderr_log_sink(fmi2Warning);
  bool fmu_debug_logging = false;
  // Without debug logging: every log category the FMU declares but logCalls switched on
  // (fmi2SetDebugLogging), so that its info messages reach the sink, not its call trace.
  bool fmu_info_logging = false;
  // "instance.variable=value", applied after the system's parameter bindings.
  std::vector<std::string> settings;
  // Warnings while building (unmatched parameters, ...), appended.
  std::vector<std::string>* notes = nullptr;
  // Imported FMUs by source path: when given, reused and filled, so that
  // repeated builds of one system (scripted runs) unpack each FMU once.
  std::map<std::filesystem::path, std::shared_ptr<const ImportedFmu>>* imported = nullptr;
};

class CoupledSystem {
 public:
  std::string name;
  std::vector<std::unique_ptr<Component>> components;
  std::vector<RealLink> real_links;
  std::vector<DiscreteLink> discrete_links;
  // Expires with the system (moves with it): lets a SystemSnapshot outliving it
  // fail cleanly instead of touching freed FMUs.
  std::shared_ptr<const char> lifetime = std::make_shared<const char>('\0');

  Component& component(std::size_t i) { return *components[i]; }
  std::size_t size() const { return components.size(); }
  // Index of the component of that name; std::out_of_range naming it when absent.
  std::size_t index(const std::string& name) const;

  // fmi2DoStep, timed; fmi2Discard throws StepDiscarded, worse FmuCallError.
  void do_step(Component& c, double t, double h);
  // Reads every output slot at the component's time; NonFiniteOutput on NaN/inf.
  void read_outputs(Component& c);
  // The same for the connected slots only (after every step), and for the
  // recorded-only ones (at recorded points).
  void read_connected_outputs(Component& c);
  void read_recorded_outputs(Component& c);
  // d/dt of the connected outputs at the component's time: from the FMU when
  // maxOutputDerivativeOrder >= 1, else a backward difference (0 at first).
  void read_output_derivatives(Component& c);
  // Copies the discrete links ending at c from their sources' current
  // values; returns the first link whose value changed (nullptr: none).
  const DiscreteLink* transfer_discrete(Component& c);
  // Sets c.in (and c.in_der when `with_derivatives`) through the FMI API.
  void write_inputs(Component& c, bool with_derivatives);
};

// Loads, instantiates and checks. Throws ssp::SspError (file:line, element,
// connector) for an inconsistent system and ImportError for a broken FMU.
CoupledSystem build_system(const ssp::SystemStructure& structure, const BuildOptions& options = {});

// Applies the system's parameter bindings and then the "instance.variable=value"
// settings to the instantiated (or fmi2Reset) FMUs; build_system does this
// once, a trim again after every reset. std::invalid_argument for a bad setting.
void apply_parameters(const ssp::SystemStructure& structure, CoupledSystem& system,
                      const std::vector<std::string>& settings,
                      std::vector<std::string>* notes = nullptr);

// A system of one FMU (for `flexflight run X.fmu`): one component named
// after the model, no connections.
ssp::SystemStructure single_fmu_structure(const std::filesystem::path& fmu);

// Saves every component's FMU state and the master's values; restore()
// rolls the whole system back (iterative coupling, step rejection, trim).
// Throws FmuCallError when an FMU lacks canGetAndSetFMUstate. A snapshot may
// outlive its system (the FMUs then freed its states); save/restore then throw
// std::logic_error.
class SystemSnapshot {
 public:
  explicit SystemSnapshot(CoupledSystem& system);
  ~SystemSnapshot();
  SystemSnapshot(const SystemSnapshot&) = delete;
  SystemSnapshot& operator=(const SystemSnapshot&) = delete;
  void save();     // overwrite with the current state
  void restore();  // back to the saved state
 private:
  struct Saved {
    fmi2FMUstate state = nullptr;
    std::vector<double> out, out_prev, out_der, in, in_der;
    double time = 0.0, previous_step = 0.0;
  };
  void require_system(const char* what) const;
  std::weak_ptr<const char> lifetime_;
  std::vector<Component*> components_;  // owned by the system (stable when it moves)
  std::vector<Saved> saved_;
};

}  // namespace ff::master
