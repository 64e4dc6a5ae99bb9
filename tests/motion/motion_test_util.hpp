#pragma once
// Helpers of the mesh-motion tests: meshes made by gmsh from tests/motion/geo at test time.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <flexflight/cfd/mesh.hpp>

namespace ff::motion::test {

inline std::string env_var(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr)
    throw std::runtime_error(std::string("environment variable ") + name + " unset");
  return v;
}

/// gmsh -3 tests/motion/geo/<geo>.geo with `-setnumber <key> <value>`; returns the mesh read
/// without reordering (node and cell numbers as gmsh wrote them).
inline ff::cfd::Mesh mesh_from_geo(const std::string& geo, const std::string& key, double value) {
  const std::string src = env_var("FF_SOURCE_DIR") + "/tests/motion/geo/" + geo + ".geo";
  std::ostringstream name;
  name << geo << '_' << key << value << ".msh";
  const std::string out = (std::filesystem::current_path() / name.str()).string();
  ff::cfd::MeshOptions options;
  options.reorder = false;
  if (std::filesystem::exists(out)) return ff::cfd::Mesh::read(out, options);
  // Tests running in parallel may make the same mesh at once: each meshes into its own file,
  // reads that one, and then renames it into place for later runs (atomic).
  const std::string own = out + "." + std::to_string(::getpid());
  std::ostringstream cmd;
  cmd << '"' << env_var("FF_GMSH") << "\" -3 \"" << src << "\" -format msh41 -setnumber " << key
      << ' ' << value << " -o \"" << own << ".tmp\" > \"" << own << ".log\" 2>&1";
  if (std::system(cmd.str().c_str()) != 0) throw std::runtime_error("gmsh failed: " + cmd.str());
  ff::cfd::Mesh mesh = ff::cfd::Mesh::read(own + ".tmp", options);
  std::filesystem::rename(own + ".tmp", out);
  return mesh;
}

}  // namespace ff::motion::test
