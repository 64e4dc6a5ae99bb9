#include <flexflight/master/coupling.hpp>

#include <stdexcept>
#include <utility>

namespace ff::master {

namespace {

// Which components get input derivatives, and which must provide output
// derivatives to them; notes where a capability is missing.
std::vector<std::string> plan_extrapolation(CoupledSystem& sys, int order,
                                            std::vector<char>& interpolate) {
  std::vector<std::string> notes;
  if (order < 0 || order > 1)
    throw std::invalid_argument("extrapolation order must be 0 or 1, got " + std::to_string(order));
  interpolate.assign(sys.size(), 0);
  for (std::size_t i = 0; i < sys.size(); ++i) {
    Component& c = sys.component(i);
    if (order == 0 || c.in_vrs.empty()) continue;
    if (c.capabilities().can_interpolate_inputs)
      interpolate[i] = 1;
    else
      notes.push_back("component '" + c.name() +
                      "' cannot interpolate inputs (canInterpolateInputs=false): its inputs are "
                      "held constant over each step (order 0)");
  }
  for (std::size_t i = 0; i < sys.size(); ++i) {
    Component& c = sys.component(i);
    c.out_prev = c.out;
    if (order >= 1) sys.read_output_derivatives(c);
    if (order >= 1 && c.connected_outputs() > 0 && c.capabilities().max_output_derivative_order < 1)
      notes.push_back("component '" + c.name() +
                      "' has maxOutputDerivativeOrder=0: its output derivatives are backward "
                      "differences over the last step");
  }
  return notes;
}

// After a step: connected outputs at the new point, the old ones kept for
// differences (recorded-only outputs are read by the recorder).
void advance_outputs(CoupledSystem& sys, Component& c, int order) {
  std::swap(c.out, c.out_prev);
  sys.read_connected_outputs(c);
  if (order >= 1) sys.read_output_derivatives(c);
}

}  // namespace

std::vector<std::string> JacobiCoupling::prepare(CoupledSystem& system) {
  return plan_extrapolation(system, options_.extrapolation_order, interpolate_);
}

void JacobiCoupling::step(CoupledSystem& sys, double t, double h) {
  const std::size_t n = sys.size();
  for (std::size_t i = 0; i < n; ++i) {
    Component& c = sys.component(i);
    const bool interp = interpolate_[i] != 0;
    for (std::size_t k = 0; k < c.real_links.size(); ++k) {
      const RealLink& l = sys.real_links[c.real_links[k]];
      const Component& src = sys.component(l.src);
      c.in[k] = l.factor * src.out[l.src_slot] + l.offset;
      if (interp) c.in_der[k] = l.factor * src.out_der[l.src_slot];
    }
    sys.write_inputs(c, interp);
    sys.transfer_discrete(c);
  }
  for (std::size_t i = 0; i < n; ++i) sys.do_step(sys.component(i), t, h);
  for (std::size_t i = 0; i < n; ++i)
    advance_outputs(sys, sys.component(i), options_.extrapolation_order);
}

std::vector<std::string> GaussSeidelCoupling::prepare(CoupledSystem& system) {
  std::vector<std::string> notes =
      plan_extrapolation(system, options_.extrapolation_order, interpolate_);
  const StepOrder so = step_order(system);
  order_ = so.order;
  std::string text = "Gauss-Seidel order:";
  for (std::size_t i : order_) text += " " + system.component(i).name();
  notes.insert(notes.begin(), text);
  for (const auto& b : so.broken_names)
    notes.push_back("feedback loop broken at " + b + " (its value comes from the step's start)");
  return notes;
}

void GaussSeidelCoupling::step(CoupledSystem& sys, double t, double h) {
  const double t_end = t + h;
  const double inv_h = 1.0 / h;
  for (std::size_t i : order_) {
    Component& c = sys.component(i);
    const bool interp = interpolate_[i] != 0;
    for (std::size_t k = 0; k < c.real_links.size(); ++k) {
      const RealLink& l = sys.real_links[c.real_links[k]];
      const Component& src = sys.component(l.src);
      const bool stepped = src.time >= t_end - 1e-12 * h && src.steps > 0 && &src != &c;
      if (stepped && interp) {
        c.in[k] = l.factor * src.out_prev[l.src_slot] + l.offset;
        c.in_der[k] = l.factor * (src.out[l.src_slot] - src.out_prev[l.src_slot]) * inv_h;
      } else {
        c.in[k] = l.factor * src.out[l.src_slot] + l.offset;
        if (interp) c.in_der[k] = l.factor * src.out_der[l.src_slot];
      }
    }
    sys.write_inputs(c, interp);
    sys.transfer_discrete(c);
    sys.do_step(c, t, h);
    advance_outputs(sys, c, options_.extrapolation_order);
  }
}

std::unique_ptr<CouplingAlgorithm> make_coupling(const std::string& name, CouplingOptions options) {
  if (name == "jacobi") return std::make_unique<JacobiCoupling>(options);
  if (name == "gauss-seidel" || name == "gs") return std::make_unique<GaussSeidelCoupling>(options);
  throw std::invalid_argument("unknown coupling algorithm '" + name + "' (jacobi, gauss-seidel)");
}

}  // namespace ff::master
