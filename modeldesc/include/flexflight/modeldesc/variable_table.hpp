// The one table in which a model registers its variables, bound to the
// model's own storage. It yields both the fmi2Get/Set calls (by value
// reference) and the ModelVariables/ModelStructure of modelDescription.xml.
#pragma once

#include <flexflight/modeldesc/model_description.hpp>
#include <flexflight/modeldesc/state_buffer.hpp>

#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ff::md {

class VariableTable;

// A handle on one registered variable, or on all elements of an array, to
// set attributes: table.real("mass", mass_).parameter().unit("kg").min(0);
class VariableGroup {
 public:
  VariableGroup(VariableTable& table, std::vector<std::size_t> indices);

  VariableGroup& parameter();             // parameter, fixed, exact
  VariableGroup& tunable();               // variability tunable (parameters)
  VariableGroup& calculated_parameter();  // calculatedParameter, fixed, calculated
  VariableGroup& input();                 // input (continuous for Real, discrete otherwise)
  VariableGroup& output();                // output (continuous/discrete), calculated
  VariableGroup& local();                 // local, calculated
  VariableGroup& constant();              // constant, exact
  VariableGroup& discrete();              // variability discrete
  VariableGroup& initial(Initial);
  VariableGroup& unit(const std::string&);
  VariableGroup& display_unit(const std::string&);
  VariableGroup& quantity(const std::string&);
  VariableGroup& min(double);
  VariableGroup& max(double);
  VariableGroup& nominal(double);
  VariableGroup& description(const std::string&);
  // Outputs and initial unknowns: the knowns (inputs, parameters) this
  // depends on, by name (an array's base name stands for all its elements).
  // Without a call the XML omits `dependencies` (depends on all knowns).
  VariableGroup& depends_on(const std::vector<std::string>& names);

  std::vector<ValueReference> value_references() const;
  std::size_t size() const { return indices_.size(); }

 private:
  ScalarVariable& var(std::size_t k);
  VariableTable& table_;
  std::vector<std::size_t> indices_;
};

class VariableTable {
 public:
  VariableTable() = default;
  VariableTable(const VariableTable&) = delete;
  VariableTable& operator=(const VariableTable&) = delete;

  // Registration: the start value is the storage's value at this call.
  VariableGroup real(const std::string& name, double& storage, const std::string& description = {});
  VariableGroup real_array(const std::string& base, std::span<double> storage,
                           const std::string& description = {});
  VariableGroup integer(const std::string& name, int& storage, const std::string& description = {});
  VariableGroup boolean(const std::string& name, bool& storage,
                        const std::string& description = {});
  VariableGroup string(const std::string& name, std::string& storage,
                       const std::string& description = {});
  VariableGroup enumeration(const std::string& name, const std::string& type_name, int& storage,
                            const std::string& description = {});

  void add_unit(Unit unit);
  void add_type(SimpleType type);

  // Lookup
  std::size_t size() const { return entries_.size(); }
  const ScalarVariable& variable(std::size_t index0) const { return entries_[index0].var; }
  const ScalarVariable* find(ValueReference vr) const;
  const ScalarVariable* find(const std::string& name) const;
  std::vector<ValueReference> value_references(const std::string& name_or_base) const;

  // Values by value reference; throw std::invalid_argument naming the
  // reference on an unknown one or a type mismatch.
  double get_real(ValueReference vr) const;
  // Where a Real variable's value lives (valid as long as the model); throws as get_real.
  const double* real_address(ValueReference vr) const;
  // A variable and where its value lives, without checks: {nullptr, nullptr}
  // for an unknown value reference.
  std::pair<const ScalarVariable*, void*> lookup(ValueReference vr) const {
    const Entry* e = by_vr(vr);
    return e == nullptr ? std::pair<const ScalarVariable*, void*>{nullptr, nullptr}
                        : std::pair<const ScalarVariable*, void*>{&e->var, e->storage};
  }
  int get_integer(ValueReference vr) const;  // Integer and Enumeration
  bool get_boolean(ValueReference vr) const;
  const std::string& get_string(ValueReference vr) const;
  void set_real(ValueReference vr, double v);
  void set_integer(ValueReference vr, int v);
  void set_boolean(ValueReference vr, bool v);
  void set_string(ValueReference vr, const std::string& v);

  // All bound storage, in registration order (FMU state). restore checks
  // the whole section first (check_saved) and throws std::runtime_error
  // naming the variable, writing nothing, when it is not a valid state.
  void save(ByteWriter& out) const;
  void restore(ByteReader& in);
  // The section must end where the reader ends; Reals of parameters and
  // inputs pass check_real, Integers their range, Enumerations their items.
  void check_saved(ByteReader in) const;
  // "" when x is acceptable for v, else why not, naming v: a parameter or an
  // input must be finite and within its declared min/max.
  static std::string check_real(const ScalarVariable& v, double x);

  // ModelVariables, units, types and ModelStructure for the description.
  void describe(ModelDescription& md) const;

 private:
  friend class VariableGroup;
  struct Entry {
    ScalarVariable var;
    void* storage = nullptr;
    std::optional<std::vector<std::string>> depends_on;
  };
  VariableGroup add(ScalarVariable var, void* storage);
  const Entry& entry(ValueReference vr, VarType expected) const;
  std::vector<std::size_t> resolve(const std::string& name_or_base) const;

  std::vector<Entry> entries_;
  // Value references are given in order from 1 (add()): vr k is entries_[k - 1].
  const Entry* by_vr(ValueReference vr) const {
    return vr >= 1 && vr <= entries_.size() ? &entries_[vr - 1] : nullptr;
  }
  std::unordered_map<std::string, std::size_t> by_name_;
  std::vector<Unit> units_;
  std::vector<SimpleType> types_;
  ValueReference next_vr_ = 1;
};

}  // namespace ff::md
