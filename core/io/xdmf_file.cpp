#include "io/xdmf_file.hpp"

#include <filesystem>

namespace soilfabric {

namespace {

std::string dataItem(const std::string& dims, const char* type, int precision,
                     const std::string& h5, const std::string& path) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
}

std::string attribute(const std::string& name, const char* kind, const char* centre,
                      const std::string& item) {
  return "      <Attribute Name=\"" + name + "\" AttributeType=\"" + kind + "\" Center=\"" +
         centre + "\">\n        " + item + "\n      </Attribute>\n";
}

}  // namespace

std::string xdmfDocument(const ResultFile& result, const std::string& h5) {
  const std::string n = std::to_string(result.particles.size());
  const std::string geometry = "      <Geometry GeometryType=\"XYZ\">\n        " +
                               dataItem(n + " 3", "Float", 8, h5, "/particles/position") +
                               "\n      </Geometry>\n";
  std::string x =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Uniform\">\n"
      "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" +
      n + "\" NodesPerElement=\"1\"/>\n" + geometry;
  x += attribute("radius (m)", "Scalar", "Node", dataItem(n, "Float", 8, h5, "/particles/radius"));
  x += attribute("velocity (m/s)", "Vector", "Node",
                 dataItem(n + " 3", "Float", 8, h5, "/particles/velocity"));
  x += attribute("angular_velocity (rad/s)", "Vector", "Node",
                 dataItem(n + " 3", "Float", 8, h5, "/particles/angular_velocity"));
  x += attribute("density (kg/m3)", "Scalar", "Node",
                 dataItem(n, "Float", 8, h5, "/particles/density"));
  x += attribute("interval", "Scalar", "Node", dataItem(n, "Int", 4, h5, "/particles/interval"));
  x += attribute("fabric (1 PF, 0 LP, -1 none)", "Scalar", "Node",
                 dataItem(n, "Char", 1, h5, "/particles/fabric"));
  x += "    </Grid>\n";
  std::size_t pairs = 0;
  for (const ContactRow& c : result.contacts) pairs += c.b >= 0 ? 1 : 0;
  if (pairs > 0) {
    const std::string m = std::to_string(pairs);
    x += "    <Grid Name=\"contacts\" GridType=\"Uniform\">\n"
         "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"" +
         m + "\" NodesPerElement=\"2\">\n        " +
         dataItem(m + " 2", "Int", 4, h5, "/contacts/pair_nodes") + "\n      </Topology>\n" +
         geometry;
    x += attribute("fn (N)", "Scalar", "Cell", dataItem(m, "Float", 8, h5, "/contacts/pair_fn"));
    x += attribute("ft (N)", "Scalar", "Cell", dataItem(m, "Float", 8, h5, "/contacts/pair_ft"));
    x += "    </Grid>\n";
  }
  x += "  </Domain>\n</Xdmf>\n";
  return x;
}

std::string xdmfPathFor(const std::string& h5_path) {
  return std::filesystem::path(h5_path).replace_extension(".xdmf").string();
}

}  // namespace soilfabric
