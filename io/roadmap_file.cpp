#include "io/roadmap_file.hpp"

#include <bit>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "geometry/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/equilibrium_json.hpp"
#include "io/json_reader.hpp"
#include "io/plate_file.hpp"

namespace fprm {

namespace {

constexpr const char* kFormat = "fprm-roadmap";
constexpr int kVersion = 1;

/// FNV-1a, 64 bits (Fowler, Noll, Vo; the offset basis and prime of the published parameters):
/// a stable, dependency-free hash, enough to tell scenes apart (not against an adversary).
class Fnv1a64 {
 public:
  void bytes(const char* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= static_cast<unsigned char>(data[i]);
      hash_ *= 0x100000001b3ULL;
    }
  }
  /// Little-endian, whatever the machine's order, so that the text is the same everywhere.
  void word(std::uint64_t value) {
    for (int i = 0; i < 8; ++i) {
      const char byte = static_cast<char>((value >> (8 * i)) & 0xffu);
      bytes(&byte, 1);
    }
  }
  void number(double value) { word(std::bit_cast<std::uint64_t>(value)); }
  std::string hex() const {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string text(16, '0');
    for (int i = 0; i < 16; ++i) text[15 - i] = kDigits[(hash_ >> (4 * i)) & 0xfu];
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::string obstacles_fingerprint(const std::vector<ObstaclePart>& parts) {
  Fnv1a64 hash;
  hash.word(parts.size());
  for (const ObstaclePart& part : parts) {
    std::ifstream in(part.path, std::ios::binary);
    if (!in) throw InputError(part.path, "", "", "cannot open the mesh file for reading");
    const std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    hash.word(content.size());
    hash.bytes(content.data(), content.size());
    for (int i = 0; i < 3; ++i) hash.number(part.pose.translation[i]);
    for (int i = 0; i < 3; ++i) hash.number(part.pose.rotation[i]);
  }
  return hash.hex();
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// A JSON value as the message shows it: numbers in their shortest exact form.
std::string text(const nlohmann::json& value) { return value.dump(); }

nlohmann::json built_for_json(const RoadmapContext& context) {
  return {{"obstacles", context.obstacles},
          {"resolution", context.resolution},
          {"shape_match_tolerance", context.shape_match_tolerance},
          {"clearance", context.clearance},
          {"workspace",
           {{"min", vector_json(context.workspace.min())},
            {"max", vector_json(context.workspace.max())}}},
          {"rigid", context.rigid}};
}

nlohmann::json node_json(const RoadmapNode& node) {
  const Configuration& c = node.configuration;
  return {{"grasp", grasp_to_json(c.grasp)},
          {"translation", vector_json(c.pose.translation)},
          {"rotation", vector_json(c.pose.rotation)},
          {"control_points", control_points_to_json(c.shape)},
          {"attempts", node.attempts},
          {"failures", node.failures}};
}

/// A non-negative integer member.
std::uint64_t count(const JsonObjectReader& reader, const std::string& key) {
  const nlohmann::json& value = reader.member(key);
  if (!value.is_number_unsigned()) reader.fail(key, "must be a non-negative integer");
  return value.get<std::uint64_t>();
}

/// Refuses a roadmap whose `key` holds `found` where the scene asks for `wanted`.
void require_equal(const std::string& file, const std::string& key, const nlohmann::json& found,
                   const nlohmann::json& wanted, const std::string& what) {
  if (found == wanted) return;
  throw InputError(file, key, text(found),
                   "the roadmap was built for " + what + " " + text(found) +
                       ", but the scene asks for " + text(wanted) +
                       "; plan without this roadmap file or give another one");
}

void check_plate(const std::string& file, const Plate& found, const Plate& wanted) {
  const auto check = [&](const std::string& key, double a, double b, const std::string& what) {
    require_equal(file, "plate." + key, a, b, what);
  };
  check("length", found.length, wanted.length, "a plate length of");
  check("width", found.width, wanted.width, "a plate width of");
  check("thickness", found.thickness, wanted.thickness, "a plate thickness of");
  require_equal(file, "plate.control_points", found.control_points, wanted.control_points,
                "a control point count of");
  check("youngs_modulus", found.material.youngs_modulus, wanted.material.youngs_modulus,
        "a Young's modulus of");
  check("poisson_ratio", found.material.poisson_ratio, wanted.material.poisson_ratio,
        "a Poisson ratio of");
  check("yield_strain", found.material.yield_strain, wanted.material.yield_strain,
        "a yield strain of");
}

void check_built_for(const std::string& file, const JsonObjectReader& reader,
                     const RoadmapContext& wanted) {
  reader.reject_unknown_keys(
      {"obstacles", "resolution", "shape_match_tolerance", "clearance", "workspace", "rigid"});
  const nlohmann::json expected = built_for_json(wanted);
  const auto check = [&](const std::string& key, const std::string& what) {
    require_equal(file, reader.key_path(key), reader.member(key), expected[key], what);
  };
  check("obstacles", "obstacles with fingerprint");
  check("resolution", "a resolution (m) of");
  check("shape_match_tolerance", "a shape-match tolerance (m) of");
  check("clearance", "a clearance (m) of");
  check("workspace", "the workspace");
  check("rigid", "rigid =");
}

RoadmapNode read_node(const nlohmann::json& value, const std::string& file, const std::string& key,
                      int control_points) {
  const JsonObjectReader reader(value, file, key);
  reader.reject_unknown_keys(
      {"grasp", "translation", "rotation", "control_points", "attempts", "failures"});
  const Eigen::Vector3d grasp = reader.vector3("grasp");
  RoadmapNode node;
  node.configuration.grasp = Grasp{grasp[0], grasp[1], grasp[2]};
  node.configuration.pose = Pose{reader.vector3("translation"), reader.vector3("rotation")};
  node.configuration.shape = control_points_from_json(
      reader.member("control_points"), control_points, file, reader.key_path("control_points"));
  node.attempts = count(reader, "attempts");
  node.failures = count(reader, "failures");
  if (node.failures > node.attempts) reader.fail("failures", "must not exceed attempts");
  return node;
}

void read_edges(const nlohmann::json& edges, const std::string& file, Roadmap& roadmap) {
  if (!edges.is_array()) throw InputError(file, "edges", text(edges), "must be an array");
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const nlohmann::json& edge = edges[e];
    const std::string key = "edges[" + std::to_string(e) + "]";
    const auto endpoint_ok = [&](std::size_t i) {
      return edge[i].is_number_unsigned() && edge[i].get<std::uint64_t>() < roadmap.node_count();
    };
    if (!edge.is_array() || edge.size() != 2 || !endpoint_ok(0) || !endpoint_ok(1) ||
        edge[0] == edge[1])
      throw InputError(file, key, text(edge),
                       "must be [from, to]: two different node indices below " +
                           std::to_string(roadmap.node_count()));
    roadmap.add_edge(edge[0].get<std::size_t>(), edge[1].get<std::size_t>());
  }
}

}  // namespace

RoadmapContext roadmap_context(const Scene& scene, const PlannerOptions& resolved_options) {
  return RoadmapContext{scene.plate,
                        obstacles_fingerprint(scene.obstacles),
                        resolved_options.resolution,
                        resolved_options.shape_match_tolerance,
                        scene.clearance,
                        scene.workspace,
                        resolved_options.rigid};
}

void write_roadmap_file(const std::string& file, const RoadmapContext& context,
                        const Roadmap& roadmap, FlexiblePrm::StreamPositions streams) {
  // Written piece by piece, one node or edge per line, rather than as one JSON document: a
  // roadmap of 1e5 nodes would otherwise be held twice in memory (document and text).
  write_file_atomically(file, [&](std::ostream& out) {
    out << "{\"format\":\"" << kFormat << "\",\"version\":" << kVersion
        << ",\n\"plate\":" << plate_to_json(context.plate)
        << ",\n\"built_for\":" << built_for_json(context).dump() << ",\n\"streams\":"
        << nlohmann::json{{"grasp_samples", streams.grasp_samples}, {"walks", streams.walks}}
        << ",\n\"nodes\":[";
    for (std::size_t i = 0; i < roadmap.node_count(); ++i)
      out << (i ? ",\n" : "\n") << node_json(roadmap.node(i)).dump();
    out << "\n],\n\"edges\":[";
    const std::vector<RoadmapEdge>& edges = roadmap.edges();
    for (std::size_t e = 0; e < edges.size(); ++e)
      out << (e ? ",\n[" : "\n[") << edges[e].from << "," << edges[e].to << "]";
    out << "\n]}\n";
  });
}

RoadmapFile read_roadmap_file(const std::string& file, const RoadmapContext& expected) {
  const nlohmann::json document = read_json_file(file);
  const JsonObjectReader reader(document, file, "");
  reader.reject_unknown_keys(
      {"format", "version", "plate", "built_for", "streams", "nodes", "edges"});
  if (reader.string("format") != kFormat) reader.fail("format", "must be \"fprm-roadmap\"");
  if (reader.integer("version") != kVersion) reader.fail("version", "must be 1");
  const Plate plate = parse_plate(reader.member("plate"), file, "plate").plate;
  check_plate(file, plate, expected.plate);
  check_built_for(file, reader.object("built_for"), expected);

  RoadmapFile out{expected, Roadmap(ConfigurationMetric(plate.length)), {}};
  const JsonObjectReader streams = reader.object("streams");
  streams.reject_unknown_keys({"grasp_samples", "walks"});
  out.streams.grasp_samples = count(streams, "grasp_samples");
  out.streams.walks = count(streams, "walks");

  const nlohmann::json& nodes = reader.member("nodes");
  if (!nodes.is_array()) reader.fail("nodes", "must be an array of nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i)
    out.roadmap.add_node(
        read_node(nodes[i], file, "nodes[" + std::to_string(i) + "]", plate.control_points));
  read_edges(reader.member("edges"), file, out.roadmap);
  return out;
}

}  // namespace fprm
