#pragma once
// VTK XML output for ParaView: volume (.vtu, cell data) and boundary surface (.vtp).
#include <string>

#include <flexflight/cfd/gas.hpp>
#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

/// Cell data: density, velocity, pressure, Mach number, gmsh element number.
void write_volume_vtu(const std::string& path, const Mesh& mesh, const Gas& gas,
                      const StateField& primitive);

/// Boundary faces as polygons; cell data: pressure (of the flux), pressure coefficient, patch.
void write_surface_vtp(const std::string& path, const Mesh& mesh,
                       const std::vector<double>& boundary_pressure, double p_inf, double q_inf);

}  // namespace ff::cfd
