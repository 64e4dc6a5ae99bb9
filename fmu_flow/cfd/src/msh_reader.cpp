#include <flexflight/cfd/msh_reader.hpp>

#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace ff::cfd {
namespace {

// Node count of element types that may appear in lower-dimensional entities (skipped).
int skippable_node_count(int type) {
  switch (type) {
    case 15:
      return 1;  // point
    case 1:
      return 2;  // line
    case 8:
      return 3;  // 3-node line
    case 26:
      return 4;  // 4-node line
    default:
      return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case 9:
      return "6-node triangle";
    case 10:
      return "9-node quadrangle";
    case 11:
      return "10-node tetrahedron";
    case 12:
      return "27-node hexahedron";
    case 13:
      return "18-node prism";
    case 14:
      return "14-node pyramid";
    case 16:
      return "8-node quadrangle";
    case 17:
      return "20-node hexahedron";
    default:
      return "unsupported element";
  }
}

// Cursor over the file content, reading either ASCII tokens or binary values.
class Cursor {
 public:
  explicit Cursor(std::string data) : data_(std::move(data)) {}
  bool binary = false;

  bool at_end() {
    skip_space();
    return pos_ >= data_.size();
  }
  std::string line() {
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string::npos) end = data_.size();
    std::string s = data_.substr(pos_, end - pos_);
    pos_ = std::min(end + 1, data_.size());
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  std::string token() {
    skip_space();
    std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (start == pos_) throw std::runtime_error("msh: unexpected end of file");
    return data_.substr(start, pos_ - start);
  }
  void skip_newline() {
    if (pos_ < data_.size() && data_[pos_] == '\r') ++pos_;
    if (pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
  }
  void skip_space() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
  }
  // Values: an int (4 bytes), a size_t (8 bytes) or a double in binary mode; a token in ASCII.
  long long read_int() { return binary ? raw<std::int32_t>() : std::stoll(token()); }
  long long read_size() {
    return binary ? static_cast<long long>(raw<std::uint64_t>()) : std::stoll(token());
  }
  double read_double() { return binary ? raw<double>() : std::stod(token()); }
  void skip_to_end(const std::string& section) {
    const std::string tag = "$End" + section;
    std::size_t at = data_.find(tag, pos_);
    if (at == std::string::npos) throw std::runtime_error("msh: missing " + tag);
    pos_ = at + tag.size();
  }
  void expect_end(const std::string& section) {
    skip_space();
    const std::string tag = "$End" + section;
    if (data_.compare(pos_, tag.size(), tag) != 0) throw std::runtime_error("msh: expected " + tag);
    pos_ += tag.size();
  }

 private:
  template <class T>
  T raw() {
    if (pos_ + sizeof(T) > data_.size()) throw std::runtime_error("msh: unexpected end of file");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string data_;
  std::size_t pos_ = 0;
};

struct Reader {
  Cursor& c;
  RawMesh& mesh;
  std::unordered_map<long long, int> node_index;

  void mesh_format() {
    const double version = std::stod(c.token());
    const long long file_type = std::stoll(c.token());
    const long long data_size = std::stoll(c.token());
    if (version < 4.1 - 1e-9 || version > 4.1 + 1e-9)
      throw std::runtime_error("msh: version " + std::to_string(version) + " (need 4.1)");
    if (data_size != 8) throw std::runtime_error("msh: data size must be 8");
    c.binary = file_type == 1;
    if (c.binary) {
      c.line();  // rest of the header line
      std::int32_t one = static_cast<std::int32_t>(c.read_int());
      if (one != 1) throw std::runtime_error("msh: binary file of other endianness");
    }
    c.expect_end("MeshFormat");
  }

  void physical_names() {
    const bool was = c.binary;
    c.binary = false;  // always ASCII
    const long long n = c.read_size();
    for (long long i = 0; i < n; ++i) {
      const int dim = static_cast<int>(c.read_int());
      const int tag = static_cast<int>(c.read_int());
      c.skip_space();
      std::string rest = c.line();
      const auto a = rest.find('"');
      const auto b = rest.rfind('"');
      std::string name = (a != std::string::npos && b > a) ? rest.substr(a + 1, b - a - 1) : rest;
      if (dim == 2) mesh.surface_names[tag] = name;
    }
    c.binary = was;
    c.expect_end("PhysicalNames");
  }

  void entities() {
    long long count[4];
    for (auto& n : count) n = c.read_size();
    for (int dim = 0; dim < 4; ++dim) {
      for (long long e = 0; e < count[dim]; ++e) {
        const int tag = static_cast<int>(c.read_int());
        const int nbox = dim == 0 ? 3 : 6;
        for (int k = 0; k < nbox; ++k) c.read_double();
        const long long nphys = c.read_size();
        std::vector<int> phys;
        for (long long k = 0; k < nphys; ++k) phys.push_back(static_cast<int>(c.read_int()));
        if (dim > 0) {
          const long long nb = c.read_size();
          for (long long k = 0; k < nb; ++k) c.read_int();
        }
        if (dim == 2) mesh.surface_entity_groups[tag] = phys;
      }
    }
    c.expect_end("Entities");
  }

  void nodes() {
    const long long blocks = c.read_size();
    const long long total = c.read_size();
    c.read_size();
    c.read_size();
    mesh.nodes.reserve(static_cast<std::size_t>(total));
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = c.read_int();
      c.read_int();
      const long long parametric = c.read_int();
      const long long n = c.read_size();
      std::vector<long long> tags(static_cast<std::size_t>(n));
      for (auto& t : tags) t = c.read_size();
      const long long extra = parametric != 0 ? dim : 0;
      for (long long k = 0; k < n; ++k) {
        Vec3 x;
        x[0] = c.read_double();
        x[1] = c.read_double();
        x[2] = c.read_double();
        for (long long p = 0; p < extra; ++p) c.read_double();
        node_index[tags[static_cast<std::size_t>(k)]] = static_cast<int>(mesh.nodes.size());
        mesh.nodes.push_back(x);
      }
    }
    c.expect_end("Nodes");
  }

  void elements() {
    const long long blocks = c.read_size();
    c.read_size();
    c.read_size();
    c.read_size();
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = c.read_int();
      const int entity = static_cast<int>(c.read_int());
      const int type = static_cast<int>(c.read_int());
      const long long n = c.read_size();
      int nn = gmsh_node_count(type);
      const bool wanted = (dim == 3 && (type >= kTet4 && type <= kPyramid5)) ||
                          (dim == 2 && (type == kTri3 || type == kQuad4));
      if (!wanted) {
        nn = (dim <= 1) ? skippable_node_count(type) : 0;
        if (nn == 0) {
          const long long first = n > 0 ? c.read_size() : 0;
          throw MeshError("msh: element " + std::to_string(first) + ": unknown element type " +
                              std::to_string(type) + " (" + type_name(type) + ") in a " +
                              std::to_string(dim) + "-D entity",
                          first);
        }
        for (long long k = 0; k < n * (nn + 1); ++k) c.read_size();
        continue;
      }
      auto& out = dim == 3 ? mesh.volumes : mesh.surfaces;
      for (long long k = 0; k < n; ++k) {
        RawElement e;
        e.tag = c.read_size();
        e.type = type;
        e.entity_tag = entity;
        e.num_nodes = nn;
        for (int j = 0; j < nn; ++j) {
          const long long t = c.read_size();
          auto it = node_index.find(t);
          if (it == node_index.end())
            throw MeshError("msh: element " + std::to_string(e.tag) + " refers to missing node " +
                                std::to_string(t),
                            e.tag);
          e.nodes[static_cast<std::size_t>(j)] = it->second;
        }
        out.push_back(e);
      }
    }
    c.expect_end("Elements");
  }
};

}  // namespace

int gmsh_node_count(int type) {
  switch (type) {
    case kTri3:
      return 3;
    case kQuad4:
      return 4;
    case kTet4:
      return 4;
    case kHex8:
      return 8;
    case kPrism6:
      return 6;
    case kPyramid5:
      return 5;
    default:
      return 0;
  }
}

RawMesh read_msh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("msh: cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  Cursor c(ss.str());
  RawMesh mesh;
  Reader r{c, mesh, {}};
  bool format = false;
  while (!c.at_end()) {
    const std::string head = c.token();
    if (head.size() < 2 || head[0] != '$')
      throw std::runtime_error("msh: expected a section, found '" + head.substr(0, 20) + "'");
    const std::string name = head.substr(1);
    if (c.binary) c.skip_newline();
    if (name == "MeshFormat") {
      r.mesh_format();
      format = true;
    } else if (!format) {
      throw std::runtime_error("msh: $MeshFormat must come first");
    } else if (name == "PhysicalNames") {
      r.physical_names();
    } else if (name == "Entities") {
      r.entities();
    } else if (name == "Nodes") {
      r.nodes();
    } else if (name == "Elements") {
      r.elements();
    } else {
      c.skip_to_end(name);
    }
  }
  if (mesh.volumes.empty()) throw std::runtime_error("msh: " + path + " has no volume elements");
  return mesh;
}

}  // namespace ff::cfd
