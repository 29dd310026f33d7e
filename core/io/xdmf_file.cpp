#include "io/xdmf_file.hpp"

#include <filesystem>

#include "io/result_groups.hpp"

namespace soilfabric {

namespace {

std::string dataItem(const std::string& dims, const char* type, int precision,
                     const std::string& h5, const std::string& path) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
}

std::string attribute(const std::string& indent, const std::string& name, const char* kind,
                      const char* centre, const std::string& item) {
  return indent + "<Attribute Name=\"" + name + "\" AttributeType=\"" + kind + "\" Center=\"" +
         centre + "\">\n" + indent + "  " + item + "\n" + indent + "</Attribute>\n";
}

std::string timeTag(const std::string& indent, const double* time) {
  if (time == nullptr) return {};
  char value[40];
  std::snprintf(value, sizeof value, "%.17g", *time);
  return indent + "<Time Value=\"" + value + "\"/>\n";
}

// Where one state's arrays are: the final state (/particles, /contacts) or a frame.
struct StatePaths {
  const double* time = nullptr;              // for frames
  std::string position, velocity, angular;   // N x 3
  std::string pair_nodes, pair_fn, pair_ft;  // M x 2, M, M
  std::size_t pairs = 0;
};

// The particles of a state as points, with every per-particle array.
std::string particleGrid(const std::string& indent, const std::string& name, const StatePaths& s,
                         const std::string& n, const std::string& h5) {
  const std::string in = indent + "  ";
  std::string x = indent + "<Grid Name=\"" + name + "\" GridType=\"Uniform\">\n" +
                  timeTag(in, s.time) + in + "<Topology TopologyType=\"Polyvertex\" " +
                  "NumberOfElements=\"" + n + "\" NodesPerElement=\"1\"/>\n" + in +
                  "<Geometry GeometryType=\"XYZ\">\n" + in + "  " +
                  dataItem(n + " 3", "Float", 8, h5, s.position) + "\n" + in + "</Geometry>\n";
  x += attribute(in, "radius (m)", "Scalar", "Node",
                 dataItem(n, "Float", 8, h5, "/particles/radius"));
  x += attribute(in, "velocity (m/s)", "Vector", "Node",
                 dataItem(n + " 3", "Float", 8, h5, s.velocity));
  x += attribute(in, "angular_velocity (rad/s)", "Vector", "Node",
                 dataItem(n + " 3", "Float", 8, h5, s.angular));
  x += attribute(in, "density (kg/m3)", "Scalar", "Node",
                 dataItem(n, "Float", 8, h5, "/particles/density"));
  x +=
      attribute(in, "interval", "Scalar", "Node", dataItem(n, "Int", 4, h5, "/particles/interval"));
  x += attribute(in, "fabric (1 PF, 0 LP, -1 none)", "Scalar", "Node",
                 dataItem(n, "Char", 1, h5, "/particles/fabric"));
  return x + indent + "</Grid>\n";
}

// The particle-particle contacts of a state as lines between the centres.
std::string contactGrid(const std::string& indent, const std::string& name, const StatePaths& s,
                        const std::string& n, const std::string& h5) {
  const std::string in = indent + "  ";
  const std::string m = std::to_string(s.pairs);
  std::string x =
      indent + "<Grid Name=\"" + name + "\" GridType=\"Uniform\">\n" + timeTag(in, s.time) + in +
      "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" + m +
      "\" NodesPerElement=\"2\">\n" + in + "  " + dataItem(m + " 2", "Int", 4, h5, s.pair_nodes) +
      "\n" + in + "</Topology>\n" + in + "<Geometry GeometryType=\"XYZ\">\n" + in + "  " +
      dataItem(n + " 3", "Float", 8, h5, s.position) + "\n" + in + "</Geometry>\n";
  x += attribute(in, "fn (N)", "Scalar", "Cell", dataItem(m, "Float", 8, h5, s.pair_fn));
  x += attribute(in, "ft (N)", "Scalar", "Cell", dataItem(m, "Float", 8, h5, s.pair_ft));
  return x + indent + "</Grid>\n";
}

std::string temporal(const std::string& name, const std::string& steps) {
  return "    <Grid Name=\"" + name + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
         steps + "    </Grid>\n";
}

}  // namespace

std::string xdmfDocument(const ResultFile& result, const std::string& h5) {
  const std::string n = std::to_string(result.particles.size());
  std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  if (result.frames.empty()) {
    StatePaths final_state{nullptr,
                           "/particles/position",
                           "/particles/velocity",
                           "/particles/angular_velocity",
                           "/contacts/pair_nodes",
                           "/contacts/pair_fn",
                           "/contacts/pair_ft"};
    for (const ContactRow& c : result.contacts) final_state.pairs += c.b >= 0 ? 1 : 0;
    x += particleGrid("    ", "particles", final_state, n, h5);
    if (final_state.pairs > 0) x += contactGrid("    ", "contacts", final_state, n, h5);
  } else {
    // The same two grids as temporal collections, one step per frame; the last frame is
    // the final state.
    std::string particles, contacts;
    for (std::size_t k = 0; k < result.frames.size(); ++k) {
      const std::string name = result_groups::frameGroupName(k), g = "/frames/" + name;
      const StatePaths f{&result.frames[k].time, g + "/position",
                         g + "/velocity",        g + "/angular_velocity",
                         g + "/pair_nodes",      g + "/pair_fn",
                         g + "/pair_ft",         result.frames[k].pair_fn.size()};
      particles += particleGrid("      ", name, f, n, h5);
      // Readers want at least one line per grid: a frame without contacts has none.
      if (f.pairs > 0) contacts += contactGrid("      ", name + " contacts", f, n, h5);
    }
    x += temporal("particles", particles);
    if (!contacts.empty()) x += temporal("contacts", contacts);
  }
  x += "  </Domain>\n</Xdmf>\n";
  return x;
}

std::string xdmfPathFor(const std::string& h5_path) {
  return std::filesystem::path(h5_path).replace_extension(".xdmf").string();
}

}  // namespace soilfabric
