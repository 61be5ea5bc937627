#include "fprm/io/roadmap_file.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_file.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "fprm/io/atomic_file.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/plate_shape.hpp"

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
    const std::string content = read_regular_file(part.path, kMaxMeshFileBytes);
    hash.word(content.size());
    hash.bytes(content.data(), content.size());
    for (int i = 0; i < 3; ++i) hash.number(part.pose.translation[i]);
    for (int i = 0; i < 3; ++i) hash.number(part.pose.rotation[i]);
  }
  return hash.hex();
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// A JSON value as the message shows it: numbers in their shortest exact form, long values cut.
std::string text(const nlohmann::json& value) { return json_excerpt(value); }

nlohmann::json built_for_json(const RoadmapContext& context) {
  return {{"obstacles", context.obstacles},
          {"resolution", context.resolution},
          {"shape_match_tolerance", context.shape_match_tolerance},
          {"clearance", context.clearance},
          {"workspace",
           {{"min", vector_json(context.workspace.min())},
            {"max", vector_json(context.workspace.max())}}},
          {"rigid", context.rigid},
          {"quadrature", context.quadrature}};
}

nlohmann::json node_json(const RoadmapNode& node, const StartWrench* start) {
  const Configuration& c = node.configuration;
  nlohmann::json out = {{"grasp", grasp_to_json(c.grasp)},
                        {"translation", vector_json(c.pose.translation)},
                        {"rotation", vector_json(c.pose.rotation)},
                        {"control_points", control_points_to_json(c.shape)},
                        {"attempts", node.attempts},
                        {"failures", node.failures}};
  // An unknown wrench is written as null (NaN has no JSON form).
  if (start)
    out["elastica_start"] =
        std::isfinite(start->curvature)
            ? nlohmann::json{start->curvature, start->force.x(), start->force.y()}
            : nlohmann::json(nullptr);
  return out;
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
  reader.reject_unknown_keys({"obstacles", "resolution", "shape_match_tolerance", "clearance",
                              "workspace", "rigid", "quadrature"});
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
  check("quadrature", "equilibria solved with the energy quadrature");
}

/// The nodes and edges of a roadmap file, taken out of the JSON document as the parser completes
/// each one, so that the document never holds them all (a DOM of 1e5 nodes takes 0.4 GB).
class ElementCollector {
 public:
  explicit ElementCollector(std::string file) : file_(std::move(file)) {}

  /// nlohmann::json::parser_callback_t: keeps everything but the elements of the top-level
  /// "nodes" and "edges" arrays, which it converts (depth 2: inside the top object and array).
  bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (depth == 1 && event == Event::key) member_ = parsed.get<std::string>();
    if (depth != 2) return true;
    if (member_ == "nodes" && event == Event::object_end) {
      nodes.push_back(read_node(parsed, "nodes[" + std::to_string(nodes.size()) + "]"));
      return false;
    }
    if (member_ == "edges" && event == Event::array_end) {
      const std::string key = "edges[" + std::to_string(edges.size()) + "]";
      if (parsed.size() != 2 || !parsed[0].is_number_unsigned() || !parsed[1].is_number_unsigned())
        throw InputError(file_, key, text(parsed), "must be [from, to]: two node indices");
      edges.emplace_back(parsed[0].get<std::uint64_t>(), parsed[1].get<std::uint64_t>());
      return false;
    }
    return true;
  }

  std::vector<RoadmapNode> nodes;
  std::vector<std::optional<StartWrench>> starts;  ///< one per node
  std::vector<std::pair<std::uint64_t, std::uint64_t>> edges;

 private:
  /// The node as written; its control points may be as many as it has (checked against the
  /// plate once the whole file is read, as members may come in any order).
  RoadmapNode read_node(const nlohmann::json& value, const std::string& key) {
    const JsonObjectReader reader(value, file_, key);
    reader.reject_unknown_keys({"grasp", "translation", "rotation", "control_points", "attempts",
                                "failures", "elastica_start"});
    const Eigen::Vector3d grasp = reader.grasp("grasp");
    RoadmapNode node;
    node.configuration.grasp = Grasp{grasp[0], grasp[1], grasp[2]};
    node.configuration.pose = Pose{reader.position("translation"), reader.rotation("rotation")};
    const nlohmann::json& points = reader.member("control_points");
    node.configuration.shape =
        control_points_from_json(points, points.is_array() ? int(points.size()) : 1, file_,
                                 reader.key_path("control_points"));
    node.attempts = count(reader, "attempts");
    node.failures = count(reader, "failures");
    if (node.failures > node.attempts) reader.fail("failures", "must not exceed attempts");
    starts.push_back(read_start(reader));
    return node;
  }

  /// A node's elastica_start [curvature, n1, n3], none when absent or null.
  static std::optional<StartWrench> read_start(const JsonObjectReader& reader) {
    if (!reader.has("elastica_start") || reader.member("elastica_start").is_null())
      return std::nullopt;
    StartWrench start;
    const nlohmann::json& value = reader.member("elastica_start");
    if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
        !value[2].is_number())
      reader.fail("elastica_start", "must be null or three numbers [curvature, n1, n3]");
    start.curvature = value[0].get<double>();
    start.force << value[1].get<double>(), value[2].get<double>();
    if (!std::isfinite(start.curvature) || !start.force.allFinite())
      reader.fail("elastica_start", "must be finite");
    return start;
  }

  std::string file_;
  std::string member_;  ///< the top-level member being parsed
};

nlohmann::json parse_roadmap_document(const std::string& file, ElementCollector& collector) {
  return parse_json_text(read_regular_file(file, kMaxJsonFileBytes), file, std::ref(collector));
}

}  // namespace

RoadmapContext roadmap_context(const Scene& scene, const PlannerOptions& resolved_options,
                               const SolveOptions& solve_options, const PlateMeshOptions& mesh) {
  RoadmapContext context{scene.plate,
                         obstacles_fingerprint(scene.obstacles),
                         resolved_options.resolution,
                         resolved_options.shape_match_tolerance,
                         scene.clearance,
                         scene.workspace,
                         resolved_options.rigid,
                         quadrature_description(solve_options, scene.plate.control_points),
                         scene.plate.control_points};
  if (shapes_are_polylines(scene.plate)) {
    const int segments = elastica_shape_segments(scene.plate, mesh.chordal_tolerance);
    context.quadrature = "elastica, " +
                         std::to_string(elastica_shape_options(scene.plate, segments).steps) +
                         " RK4 steps, " + std::to_string(segments + 1) + " vertices";
    context.shape_points = segments + 1;
  }
  return context;
}

void write_roadmap_file(const std::string& file, const RoadmapContext& context,
                        const Roadmap& roadmap, FlexiblePrm::StreamPositions streams,
                        const std::vector<StartWrench>& starts) {
  // Written piece by piece, one node or edge per line, rather than as one JSON document: a
  // roadmap of 1e5 nodes would otherwise be held twice in memory (document and text).
  write_file_atomically(file, [&](std::ostream& out) {
    out << "{\"format\":\"" << kFormat << "\",\"version\":" << kVersion
        << ",\n\"plate\":" << plate_to_json(context.plate)
        << ",\n\"built_for\":" << built_for_json(context).dump() << ",\n\"streams\":"
        << nlohmann::json{{"grasp_samples", streams.grasp_samples}, {"walks", streams.walks}}
        << ",\n\"nodes\":[";
    for (std::size_t i = 0; i < roadmap.node_count(); ++i)
      out << (i ? ",\n" : "\n")
          << node_json(roadmap.node(i), i < starts.size() ? &starts[i] : nullptr).dump();
    out << "\n],\n\"edges\":[";
    const std::vector<RoadmapEdge>& edges = roadmap.edges();
    for (std::size_t e = 0; e < edges.size(); ++e)
      out << (e ? ",\n[" : "\n[") << edges[e].from << "," << edges[e].to << "]";
    out << "\n]}\n";
  });
}

RoadmapFile read_roadmap_file(const std::string& file, const RoadmapContext& expected) {
  ElementCollector elements(file);
  const nlohmann::json document = parse_roadmap_document(file, elements);
  const JsonObjectReader reader(document, file, "");
  reader.reject_unknown_keys(
      {"format", "version", "plate", "built_for", "streams", "nodes", "edges"});
  if (reader.string("format") != kFormat) reader.fail("format", "must be \"fprm-roadmap\"");
  if (reader.integer("version") != kVersion) reader.fail("version", "must be 1");
  const Plate plate = parse_plate(reader.member("plate"), file, "plate").plate;
  check_plate(file, plate, expected.plate);
  check_built_for(file, reader.object("built_for"), expected);

  RoadmapFile out{expected, Roadmap(ConfigurationMetric(plate.length)), {}, {}};
  const JsonObjectReader streams = reader.object("streams");
  streams.reject_unknown_keys({"grasp_samples", "walks"});
  out.streams.grasp_samples = count(streams, "grasp_samples");
  out.streams.walks = count(streams, "walks");

  // What is left of "nodes" and "edges" once the collector took their elements: empty arrays.
  // Anything else left in them was not a node object or an edge array.
  const auto emptied = [&](const std::string& key) {
    return reader.member(key).is_array() && reader.member(key).empty();
  };
  if (!emptied("nodes")) reader.fail("nodes", "must be an array of node objects");
  if (!emptied("edges")) reader.fail("edges", "must be an array of [from, to] pairs");
  const bool elastica = shapes_are_polylines(plate);
  for (std::size_t i = 0; i < elements.nodes.size(); ++i) {
    const std::string node = "nodes[" + std::to_string(i) + "]";
    const Eigen::Index points = elements.nodes[i].configuration.shape.cols();
    if (points != expected.shape_points)
      throw InputError(file, node + ".control_points", std::to_string(points) + " points",
                       "must have the plate's " + std::to_string(expected.shape_points));
    if (elastica)
      out.starts.push_back(elements.starts[i].value_or(
          StartWrench{std::numeric_limits<double>::quiet_NaN(), Eigen::Vector2d::Zero()}));
    else if (elements.starts[i])
      throw InputError(file, node + ".elastica_start", "", "is only for an elastica plate");
    out.roadmap.add_node(std::move(elements.nodes[i]));
  }
  const std::uint64_t node_count = out.roadmap.node_count();
  for (std::size_t e = 0; e < elements.edges.size(); ++e) {
    const auto [from, to] = elements.edges[e];
    if (from >= node_count || to >= node_count || from == to)
      throw InputError(
          file, "edges[" + std::to_string(e) + "]",
          "[" + std::to_string(from) + "," + std::to_string(to) + "]",
          "must be [from, to]: two different node indices below " + std::to_string(node_count));
    out.roadmap.add_edge(std::size_t(from), std::size_t(to));
  }
  return out;
}

}  // namespace fprm
