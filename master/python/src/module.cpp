// The Python module `flexflight`: load an SSP system or an FMU, list and set
// its parameters and start values, run it (results as numpy arrays), trim it.
// Every failure raises flexflight.Error with the master's message, the
// command's exit code and reason.
#include "scripted_system.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

namespace py = pybind11;
using namespace ff;

namespace {

// Raises flexflight.Error(message) with exit_code, reason and results
// (the rows recorded before a failure, else None).
[[noreturn]] void raise_error(const master::ScriptError& e, py::object results = py::none()) {
  py::object type = py::module_::import("flexflight").attr("Error");
  py::object error = type(py::str(e.what()));
  error.attr("exit_code") = e.exit_code();
  error.attr("reason") = e.reason();
  error.attr("results") = std::move(results);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

template <class F>
auto guarded(F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const master::ScriptError& e) {
    raise_error(e);
  }
}

py::object to_python(const md::StartValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return py::none();
        else
          return py::cast(x);
      },
      v);
}

// A Python value as the master's setting text: shortest round-trip floats.
std::string setting_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__index__"))
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  throw master::ScriptError(2,
                            "cannot set a value of Python type " +
                                py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

template <class T>
py::array_t<T> to_array(std::vector<T>&& v) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({owned->size()}, {sizeof(T)}, owned->data(), free_when_done);
}

py::dict to_results(master::ScriptedRun& run) {
  py::dict d;
  d["time"] = to_array(std::move(run.time));
  for (auto& col : run.columns) {
    switch (col.type) {
      case md::VarType::Real:
        d[py::str(col.name)] = to_array(std::move(col.reals));
        break;
      case md::VarType::Boolean:
        d[py::str(col.name)] = to_array(std::move(col.integers)).attr("astype")("bool");
        break;
      case md::VarType::String:
        d[py::str(col.name)] = py::cast(col.strings);
        break;
      default:
        d[py::str(col.name)] = to_array(std::move(col.integers));
    }
  }
  return d;
}

master::IterativeOptions iterative_options(const py::dict& d) {
  master::IterativeOptions o;
  for (auto [key, value] : d) {
    const auto k = key.cast<std::string>();
    if (k == "acceleration")
      o.acceleration = value.cast<std::string>();
    else if (k == "omega")
      o.omega = value.cast<double>();
    else if (k == "reuse")
      o.reuse_steps = value.cast<int>();
    else if (k == "tolerance")
      o.rel_tolerance = value.cast<double>();
    else if (k == "max_iterations")
      o.max_iterations = value.cast<int>();
    else
      throw master::ScriptError(2, "iterative: unknown option '" + k +
                                       "' (acceleration, omega, reuse, tolerance, max_iterations)");
  }
  return o;
}

master::StepControlOptions step_control_options(const py::dict& d) {
  master::StepControlOptions o;
  for (auto [key, value] : d) {
    const auto k = key.cast<std::string>();
    if (k == "rtol")
      o.rel_tolerance = value.cast<double>();
    else if (k == "atol")
      o.abs_tolerance = value.cast<double>();
    else if (k == "min_step")
      o.min_step = value.cast<double>();
    else if (k == "max_step")
      o.max_step = value.cast<double>();
    else if (k == "order")
      o.order = value.cast<int>();
    else if (k == "error_on")
      o.error_on = value.cast<std::vector<std::string>>();
    else
      throw master::ScriptError(2, "step_control: unknown option '" + k +
                                       "' (rtol, atol, min_step, max_step, order, error_on)");
  }
  return o;
}

class PySystem {
 public:
  PySystem(const std::filesystem::path& file, const std::string& log_level)
      : system_(guarded([&] { return master::ScriptedSystem(file, log_level); })) {}

  std::string name() const { return system_.structure().name; }
  std::vector<std::string> components() const {
    std::vector<std::string> names;
    for (const auto& c : system_.structure().components) names.push_back(c.name);
    return names;
  }

  py::list variables(const std::string& pattern) {
    py::list out;
    for (const auto& v : guarded([&] { return system_.variables(); })) {
      if (!master::glob_match(pattern, v.name)) continue;
      py::dict d;
      d["name"] = v.name;
      d["causality"] = md::to_string(v.variable->causality);
      d["variability"] = md::to_string(v.variable->variability);
      d["type"] = md::to_string(v.variable->type);
      d["value"] = to_python(v.value);
      d["unit"] = v.unit;
      d["variable_unit"] = v.variable->unit;
      d["origin"] = v.origin;
      d["description"] = v.variable->description;
      out.append(std::move(d));
    }
    return out;
  }

  // Parameters (causality parameter) or the other settable start values.
  py::dict values(bool parameters) {
    py::dict out;
    for (const auto& v : guarded([&] { return system_.variables(); })) {
      const auto* sv = v.variable;
      const bool is_parameter = sv->causality == md::Causality::Parameter;
      const bool settable =
          sv->variability != md::Variability::Constant &&
          (sv->causality == md::Causality::Input || sv->initial == md::Initial::Exact ||
           sv->initial == md::Initial::Approx);
      if (parameters ? is_parameter : (!is_parameter && settable))
        out[py::str(v.name)] = to_python(v.value);
    }
    return out;
  }

  py::object get(const std::string& name) {
    for (const auto& v : guarded([&] { return system_.variables(); }))
      if (v.name == name) return to_python(v.value);
    raise_error(master::ScriptError(
        2, "the system has no variable '" + name + "' (names are instance.variable)"));
  }

  void set_many(const py::dict& values) {
    guarded([&] {
      std::vector<std::pair<std::string, std::string>> texts;
      for (auto [key, value] : values) texts.emplace_back(py::str(key), setting_text(value));
      system_.set(texts);
      return 0;
    });
  }
  void set_one(const std::string& name, const py::object& value) {
    py::dict d;
    d[py::str(name)] = value;
    set_many(d);
  }
  py::dict settings() const {
    py::dict d;
    for (const auto& [name, text] : system_.settings()) d[py::str(name)] = text;
    return d;
  }
  void clear_settings() { system_.clear_settings(); }
  void add_parameters(const std::filesystem::path& ssv) {
    guarded([&] {
      system_.add_parameters(ssv);
      return 0;
    });
  }

  py::dict run(std::optional<double> stop, std::optional<double> step, std::optional<double> start,
               std::optional<std::string> algorithm, std::optional<int> extrapolation,
               std::optional<std::vector<std::string>> record, int every,
               const py::object& progress, int max_init_iterations,
               std::optional<py::dict> iterative, std::optional<py::dict> step_control) {
    master::ScriptedRunOptions o;
    std::atomic<bool> interrupt{false};
    std::optional<py::error_already_set> pending;  // raised by the callback or Ctrl-C
    guarded([&] {
      o.start = start;
      o.stop = stop;
      o.step = step;
      o.algorithm = algorithm.value_or("");
      o.extrapolation = extrapolation;
      o.record = record.value_or(std::vector<std::string>{});
      o.every = every;
      o.max_init_iterations = max_init_iterations;
      if (iterative) o.iterative = iterative_options(*iterative);
      if (step_control) o.step_control = step_control_options(*step_control);
      return 0;
    });
    const double t_stop = stop.value_or(std::nan(""));
    o.interrupt = &interrupt;
    o.on_progress = [&](double t) {
      py::gil_scoped_acquire gil;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress.is_none()) {
          py::object go_on = progress(t, t_stop);
          if (!go_on.is_none() && !go_on.cast<bool>()) interrupt.store(true);
        }
      } catch (py::error_already_set& e) {
        pending.emplace(std::move(e));
        interrupt.store(true);
      }
    };
    master::ScriptedRun r;
    try {
      py::gil_scoped_release no_gil;
      r = system_.run(o);
    } catch (const master::ScriptError& e) {
      raise_error(e);
    }
    summary_ = r.summary;
    if (pending) throw std::move(*pending);
    if (!progress.is_none() && r.result.outcome == master::RunOutcome::Completed)
      progress(r.result.end_time, t_stop);
    py::dict results = to_results(r);
    if (r.result.outcome == master::RunOutcome::Failed)
      raise_error(master::ScriptError(5, r.result.message), results);
    return results;
  }

  py::dict trim(const std::filesystem::path& spec, bool apply) {
    auto [s, result] = guarded([&] { return system_.trim(spec); });
    summary_ = result.describe(s);
    if (!result.success) raise_error(master::ScriptError(5, "the trim did not close: " + summary_));
    py::dict values;
    std::vector<std::pair<std::string, std::string>> texts;
    for (std::size_t i = 0; i < s.free.size(); ++i) {
      values[py::str(s.free[i].name)] = result.values[i];
      texts.emplace_back(s.free[i].name, setting_text(py::float_(result.values[i])));
      for (const auto& [tied, factor] : s.free[i].ties)
        texts.emplace_back(tied, setting_text(py::float_(factor * result.values[i])));
    }
    if (apply)
      guarded([&] {
        system_.set(texts);
        return 0;
      });
    return values;
  }

  const std::string& summary() const { return summary_; }

 private:
  master::ScriptedSystem system_;
  std::string summary_;
};

}  // namespace

PYBIND11_MODULE(flexflight, m) {
  m.doc() = "flexflight: FMI 2.0 co-simulation of SSP systems (the master as a Python module)";
  py::object runtime_error = py::reinterpret_borrow<py::object>(PyExc_RuntimeError);
  py::object error = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("flexflight.Error",
                                "A flexflight failure: the master's message, exit_code (as the "
                                "flexflight command's), reason, and results (rows before a "
                                "failed run, else None).",
                                runtime_error.ptr(), nullptr));
  error.attr("exit_code") = 1;
  error.attr("reason") = "internal";
  error.attr("results") = py::none();
  m.attr("Error") = error;

  py::class_<PySystem>(m, "System",
                       "An SSP system (.ssp, .ssd) or a single FMU (.fmu); settings persist "
                       "across runs, every run starts from a freshly instantiated system.")
      .def(py::init<const std::filesystem::path&, const std::string&>(), py::arg("file"),
           py::arg("log_level") = "warning")
      .def_property_readonly("name", &PySystem::name)
      .def_property_readonly("components", &PySystem::components)
      .def("variables", &PySystem::variables, py::arg("pattern") = "*",
           "Variables matching the glob: name, causality, variability, type, value (after the "
           "files' bindings and the settings), unit (as given), variable_unit, origin, "
           "description.")
      .def(
          "parameters", [](PySystem& s) { return s.values(true); },
          "{instance.variable: value} of every parameter")
      .def(
          "start_values", [](PySystem& s) { return s.values(false); },
          "{instance.variable: value} of the inputs and the states with a settable start")
      .def("get", &PySystem::get, py::arg("name"))
      .def("__getitem__", &PySystem::get)
      .def("set", &PySystem::set_one, py::arg("name"), py::arg("value"),
           "Sets a parameter or start value (in the variable's unit), checked now.")
      .def("set", &PySystem::set_many, py::arg("values"))
      .def("__setitem__", &PySystem::set_one)
      .def_property_readonly("settings", &PySystem::settings)
      .def("clear_settings", &PySystem::clear_settings)
      .def("add_parameters", &PySystem::add_parameters, py::arg("ssv"),
           "An extra .ssv parameter set (system-level names), applied before the settings.")
      .def("run", &PySystem::run, py::arg("stop") = py::none(), py::arg("step") = py::none(),
           py::arg("start") = py::none(), py::arg("algorithm") = py::none(),
           py::arg("extrapolation") = py::none(), py::arg("record") = py::none(),
           py::arg("every") = 1, py::arg("progress") = py::none(),
           py::arg("max_init_iterations") = 100, py::arg("iterative") = py::none(),
           py::arg("step_control") = py::none(),
           "Runs the system; returns {'time': array, 'instance.variable': array, ...}. "
           "progress(t, stop) is called about every 0.2 s and at the end; returning False "
           "stops the run (the rows so far are returned).")
      .def("trim", &PySystem::trim, py::arg("spec"), py::arg("apply") = true,
           "Ipopt trim from a specification file; returns the free variables' values and, "
           "with apply, sets them (and their ties).")
      .def_property_readonly("summary", &PySystem::summary, "the last run's (or trim's) summary");
}
