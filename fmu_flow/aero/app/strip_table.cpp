// flexflight-strip-table: evaluates a slender-body strip model (body, fins,
// drag table) at a list of Mach numbers and writes its linear coefficients
// (CNa, Cma about the centroid, Cmq, Clp, Cld, centre of pressure, drag) as
// a coefficient-model table for the Flow FMU's `coefficients` model, with the
// yaw-squared terms CN2, Cm2 of the body's viscous crossflow (the drag
// table's CDc column) for large yaw.
#include <flexflight/aero/strip_model.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>

namespace {
std::string name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write a strip model's coefficients against Mach as a coefficient table (CSV)"};
  std::string body, fins, drag, output = "coefficients.csv";
  double diameter = 0.0, x_cg = 0.0, area = 0.0;
  std::vector<double> machs{0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0};
  ff::aero::StripSettings settings;
  app.add_option("--body", body, "body station table, CSV x,r [m]")->required();
  app.add_option("--fins", fins, "fin sets, CSV (see fmu_flow/README.md)");
  app.add_option("--drag", drag, "drag table, CSV mach,CX0[,CX2]")->required();
  app.add_option("--diameter", diameter, "reference diameter d [m]")->required();
  app.add_option("--area", area, "reference area [m2] (default pi d^2 / 4)");
  app.add_option("--x-cg", x_cg, "centroid station from the nose [m]")->required();
  app.add_option("--mach", machs, "Mach numbers")->delimiter(',');
  app.add_option("--body-strips", settings.body_strips, "body strips (at least)");
  app.add_option("--fin-strips", settings.fin_strips, "spanwise strips per fin");
  app.add_option("-o,--output", output, "CSV file to write");
  CLI11_PARSE(app, argc, argv);
  try {
    ff::aero::ReferenceGeometry ref;
    ref.diameter = diameter;
    ref.area = area > 0 ? area : 0.25 * std::numbers::pi * diameter * diameter;
    ref.x_cg = x_cg;
    ref.x_ref = x_cg;
    const ff::aero::StripModel model(
        ff::aero::BodyProfile::read_csv(body),
        fins.empty() ? std::vector<ff::aero::FinSet>{} : ff::aero::read_fin_sets_csv(fins),
        ff::aero::CoefficientTable::read_drag_csv(drag), ref, settings);
    std::ostringstream refs;
    refs << "reference: d = " << diameter << " m, S = " << ref.area
         << " m2, x_ref = x_cg = " << x_cg << " m from the nose";
    model.coefficient_table(machs).write_csv(
        output, {"Written by flexflight-strip-table from the slender-body strip model.",
                 "body " + name(body) + ", fins " + (fins.empty() ? "none" : name(fins)) +
                     ", drag " + name(drag),
                 refs.str(),
                 "Cmq holds the rate term only (no Cmadot); CNpa = Cmpa = 0; CN2, Cm2 are the "
                 "viscous crossflow (CDc of the drag table) fitted exactly at alpha = 0.2 rad."});
    std::cout << "wrote " << output << " (" << machs.size() << " Mach numbers, "
              << model.strips().size() << " strips)\n";
  } catch (const std::exception& e) {
    std::cerr << "flexflight-strip-table: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
