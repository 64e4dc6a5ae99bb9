#include <flexflight/cfd/vtk_writer.hpp>

#include <array>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace ff::cfd {
namespace {

std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("vtk: cannot write " + path);
  out << std::setprecision(10);
  return out;
}

template <class F>
void data_array(std::ofstream& out, const char* type, const char* name, int components, int n,
                F value) {
  out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) {
    value(out, i);
    out << '\n';
  }
  out << "</DataArray>\n";
}

void points(std::ofstream& out, const Mesh& mesh) {
  out << "<Points>\n";
  data_array(out, "Float64", "Points", 3, static_cast<int>(mesh.nodes.size()),
             [&](std::ofstream& o, int i) {
               o << mesh.nodes[static_cast<std::size_t>(i)][0] << ' '
                 << mesh.nodes[static_cast<std::size_t>(i)][1] << ' '
                 << mesh.nodes[static_cast<std::size_t>(i)][2];
             });
  out << "</Points>\n";
}

}  // namespace

void write_volume_vtu(const std::string& path, const Mesh& mesh, const Gas& gas,
                      const StateField& w) {
  std::ofstream out = open(path);
  const int nc = mesh.num_cells();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << mesh.nodes.size() << "\" NumberOfCells=\"" << nc << "\">\n";
  points(out, mesh);
  out << "<Cells>\n";
  // VTK wedges have the first triangle's normal pointing away from the second: reverse it.
  data_array(out, "Int64", "connectivity", 1, nc, [&](std::ofstream& o, int c) {
    const int* n = mesh.cell_nodes.data() + mesh.cell_node_start[c];
    const int count = mesh.cell_node_start[c + 1] - mesh.cell_node_start[c];
    if (mesh.cell_type[c] == CellType::Prism) {
      o << n[0] << ' ' << n[2] << ' ' << n[1] << ' ' << n[3] << ' ' << n[5] << ' ' << n[4];
      return;
    }
    for (int k = 0; k < count; ++k) o << n[k] << (k + 1 < count ? " " : "");
  });
  data_array(out, "Int64", "offsets", 1, nc,
             [&](std::ofstream& o, int c) { o << mesh.cell_node_start[c + 1]; });
  data_array(out, "UInt8", "types", 1, nc, [&](std::ofstream& o, int c) {
    static constexpr std::array<int, 4> vtk{10, 14, 13, 12};  // tet, pyramid, wedge, hex
    o << vtk[static_cast<std::size_t>(mesh.cell_type[c])];
  });
  out << "</Cells>\n<CellData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  data_array(out, "Float64", "density", 1, nc, [&](std::ofstream& o, int c) { o << w[c][0]; });
  data_array(out, "Float64", "velocity", 3, nc,
             [&](std::ofstream& o, int c) { o << w[c][1] << ' ' << w[c][2] << ' ' << w[c][3]; });
  data_array(out, "Float64", "pressure", 1, nc, [&](std::ofstream& o, int c) { o << w[c][4]; });
  data_array(out, "Float64", "mach", 1, nc, [&](std::ofstream& o, int c) {
    o << w[c].segment<3>(1).norm() / gas.sound_speed(w[c]);
  });
  data_array(out, "Int64", "element", 1, nc,
             [&](std::ofstream& o, int c) { o << mesh.element_tag[c]; });
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void write_surface_vtp(const std::string& path, const Mesh& mesh, const std::vector<double>& pb,
                       double p_inf, double q_inf) {
  std::ofstream out = open(path);
  const int ni = mesh.num_interior_faces();
  const int nb = mesh.num_boundary_faces();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
      << mesh.nodes.size() << "\" NumberOfPolys=\"" << nb << "\">\n";
  points(out, mesh);
  out << "<Polys>\n";
  data_array(out, "Int64", "connectivity", 1, nb, [&](std::ofstream& o, int b) {
    const int f = ni + b;
    for (int k = mesh.face_node_start[f]; k < mesh.face_node_start[f + 1]; ++k)
      o << mesh.face_nodes[k] << (k + 1 < mesh.face_node_start[f + 1] ? " " : "");
  });
  data_array(out, "Int64", "offsets", 1, nb, [&](std::ofstream& o, int b) {
    o << mesh.face_node_start[ni + b + 1] - mesh.face_node_start[ni];
  });
  out << "</Polys>\n<CellData Scalars=\"pressure\">\n";
  data_array(out, "Float64", "pressure", 1, nb, [&](std::ofstream& o, int b) { o << pb[b]; });
  data_array(out, "Float64", "cp", 1, nb,
             [&](std::ofstream& o, int b) { o << (pb[b] - p_inf) / q_inf; });
  data_array(out, "Int32", "patch", 1, nb,
             [&](std::ofstream& o, int b) { o << mesh.face_patch[ni + b]; });
  out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace ff::cfd
