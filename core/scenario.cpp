#include "core/scenario.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

#include <toml++/toml.h>

#include "core/field_kinds.h"
#include "core/geometry.h"
#include "core/layout.h"
#include "core/movingai.h"
#include "core/toml_diagnostics.h"

namespace fieldcov::core {

namespace {

// ---------------------------------------------------------------------------------------------
// The schema: every key a scenario may contain. Unknown keys, "did you mean" and known_keys() all
// come from this one tree.

enum class Kind : std::uint8_t { Value, Table, TableArray };

struct KeySpec {
  std::string_view name;
  Kind kind = Kind::Value;
  std::vector<KeySpec> children;
};

const KeySpec& schema() {
  static const KeySpec root{
      "",
      Kind::Table,
      {
          {"name", Kind::Value, {}},
          {"description", Kind::Value, {}},
          {"seed", Kind::Value, {}},
          {"field",
           Kind::Table,
           {
               {"cell_size", Kind::Value, {}},
               {"map", Kind::Value, {}},
               {"map_file", Kind::Value, {}},
               {"boundary", Kind::Value, {}},
               {"holes", Kind::Value, {}},
               {"obstacle",
                Kind::TableArray,
                {
                    {"polygon", Kind::Value, {}},
                    // {center = [x, y], radius = r, sides = n}: a regular polygon,
                    // limits::kCircleSides sides by default
                    {"circle",
                     Kind::Table,
                     {
                         {"center", Kind::Value, {}},
                         {"radius", Kind::Value, {}},
                         {"sides", Kind::Value, {}},
                     }},
                }},
               // Generated obstacles (RandomLayoutSpec): on a map, or alone with cols/rows
               // as a walled empty field
               {"random",
                Kind::Table,
                {
                    {"obstacles", Kind::Value, {}},
                    {"blobs", Kind::Value, {}},
                    {"blob_size", Kind::Value, {}},
                    {"margin", Kind::Value, {}},
                    {"connected", Kind::Value, {}},
                    {"cols", Kind::Value, {}},
                    {"rows", Kind::Value, {}},
                    // "scatter" (the paper's generator, the default) | "rooms" | "maze" |
                    // "warehouse" | "cave": a floor plan first (core/field_kinds.h)
                    {"kind", Kind::Value, {}},
                    {"rooms",
                     Kind::Table,
                     {
                         {"min_size", Kind::Value, {}},
                         {"max_size", Kind::Value, {}},
                         {"door_width", Kind::Value, {}},
                     }},
                    {"maze",
                     Kind::Table,
                     {
                         {"corridor_width", Kind::Value, {}},
                         {"wall_thickness", Kind::Value, {}},
                         {"loops", Kind::Value, {}},
                     }},
                    {"warehouse",
                     Kind::Table,
                     {
                         {"min_shelf_length", Kind::Value, {}},
                         {"max_shelf_length", Kind::Value, {}},
                         {"shelf_depth", Kind::Value, {}},
                         {"aisle_width", Kind::Value, {}},
                         {"cross_aisle_width", Kind::Value, {}},
                     }},
                    {"cave",
                     Kind::Table,
                     {
                         {"fill", Kind::Value, {}},
                         {"iterations", Kind::Value, {}},
                         {"birth", Kind::Value, {}},
                         {"survival", Kind::Value, {}},
                     }},
                }},
           }},
          {"robots",
           Kind::Table,
           {
               {"count", Kind::Value, {}},
               {"actions", Kind::Value, {}},
               {"radius", Kind::Value, {}},
               {"max_speed", Kind::Value, {}},
               {"max_accel", Kind::Value, {}},
               // "map" | "given" | "random"; default "given" when starts is set, else "map"
               // when the map has start digits, else "random"
               {"placement", Kind::Value, {}},
               // [[col, row], ...] integer cells (row 0 at the top), or [[x, y], ...] metres
               // (y up) with starts_unit = "metre"
               {"starts", Kind::Value, {}},
               {"starts_unit", Kind::Value, {}},  // "cell" (default) or "metre"
               // random placement: Chebyshev distance in cells, 1..64
               {"min_separation", Kind::Value, {}},
               // Drive models and mixed fleets (RobotsSpec, RobotGroup): "holonomic" (default)
               // | "differential"; wheel keys in metres, m/s, m/s^2
               {"drive", Kind::Value, {}},
               {"wheel_base", Kind::Value, {}},
               {"max_wheel_speed", Kind::Value, {}},
               {"max_wheel_accel", Kind::Value, {}},
               {"group",
                Kind::TableArray,
                {
                    {"count", Kind::Value, {}},
                    {"drive", Kind::Value, {}},
                    {"radius", Kind::Value, {}},
                    {"max_speed", Kind::Value, {}},
                    {"max_accel", Kind::Value, {}},
                    {"wheel_base", Kind::Value, {}},
                    {"max_wheel_speed", Kind::Value, {}},
                    {"max_wheel_accel", Kind::Value, {}},
                }},
           }},
          {"sensing",
           Kind::Table,
           {
               {"radius", Kind::Value, {}},
               {"shape", Kind::Value, {}},
               {"occlusion", Kind::Value, {}},
               {"memory", Kind::Value, {}},
           }},
          {"reward",
           Kind::Table,
           {
               {"new_cell", Kind::Value, {}},
               {"revisit", Kind::Value, {}},
           }},
          {"learner",
           Kind::Table,
           {
               {"alpha", Kind::Value, {}},
               {"gamma", Kind::Value, {}},
               {"epsilon", Kind::Value, {}},
               {"decay", Kind::Value, {}},
               {"episodes", Kind::Value, {}},
               {"max_steps", Kind::Value, {}},
               // "observation" (the paper) | "location" | "observation+direction" |
               // "observation+claimed"
               {"state", Kind::Value, {}},
               {"max_states", Kind::Value, {}},  // 0: no cap on the Q-table's states
           }},
          {"physics",
           Kind::Table,
           {
               {"dt", Kind::Value, {}},
               {"velocity_iterations", Kind::Value, {}},
               {"position_iterations", Kind::Value, {}},
           }},
          // [noise]: NoiseSpec (probabilities in [0, 1]; drive & noise)
          {"noise",
           Kind::Table,
           {
               {"actuation",
                Kind::Table,
                {
                    {"velocity", Kind::Value, {}},  // relative standard deviation
                    {"slip", Kind::Value, {}},      // probability per physics step / move
                }},
               {"sensing",
                Kind::Table,
                {
                    {"missed_obstacle", Kind::Value, {}},
                    {"phantom_obstacle", Kind::Value, {}},
                    {"stale_coverage", Kind::Value, {}},
                }},
               {"localisation",
                Kind::Table,
                {
                    {"drift", Kind::Value, {}},            // m per sqrt(m) travelled
                    {"correction_rate", Kind::Value, {}},  // 1/s
                }},
           }},
          // [failures], [communication], [metrics]: FailureSpec, CommunicationSpec, MetricsSpec
          {"failures",
           Kind::Table,
           {
               {"robots", Kind::Value, {}},  // [1-based robot numbers]
               {"at", Kind::Value, {}},      // [joint steps], one per entry of robots
               {"rate", Kind::Value, {}},    // per robot per joint step
               {"seed", Kind::Value, {}},
           }},
          {"communication",
           Kind::Table,
           {
               {"range", Kind::Value, {}},  // cells (grid) or metres (physics); inf: shared
               {"line_of_sight", Kind::Value, {}},
           }},
          {"metrics",
           Kind::Table,
           {
               {"detail", Kind::Value, {}},
           }},
      }};
  return root;
}

const KeySpec* find_child(const KeySpec& level, std::string_view name) {
  for (const KeySpec& child : level.children) {
    if (child.name == name) return &child;
  }
  return nullptr;
}

std::string join_key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}

void collect_keys(const KeySpec& level, const std::string& prefix, std::vector<std::string>& out) {
  for (const KeySpec& child : level.children) {
    const std::string key = join_key(prefix, child.name);
    if (child.kind == Kind::Value) {
      out.push_back(key);
    } else {
      collect_keys(child, key, out);
    }
  }
}

// "; did you mean 'learner.alpha'?" for a close key at the same level, or for the same name
// at another level (a key put in the wrong table); "" when nothing is close.
std::string suggestion(const KeySpec& level, std::string_view prefix, std::string_view key) {
  std::vector<std::string_view> names;
  for (const KeySpec& child : level.children) names.push_back(child.name);
  if (std::string hint = diag::did_you_mean(key, names, prefix); !hint.empty()) return hint;
  for (const std::string& known : known_keys()) {
    const std::size_t dot = known.rfind('.');
    const std::string_view leaf = dot == std::string::npos
                                      ? std::string_view(known)
                                      : std::string_view(known).substr(dot + 1);
    if (diag::edit_distance(leaf, key) == 0) return diag::suggest(known);  // equal but for case
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Locations and value descriptions.

struct Context {
  std::string source;                     // file name in messages
  std::string_view text;                  // the TOML text as read, for map row positions
  std::set<std::string> override_names;   // pseudo-sources "--set KEY=VALUE"
  const MovingAiMap* movingai = nullptr;  // the field, when the scenario is a .map file

  SourceLocation where(const toml::source_region& region) const {
    const std::string path = region.path ? *region.path : source;
    if (override_names.count(path) != 0 || region.begin.line == 0) return {path, 0, 0};
    return {path, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
  }
  SourceLocation where(const toml::node& node) const { return where(node.source()); }
  bool from_file(const toml::node& node) const {
    const auto& path = node.source().path;
    return (!path || *path == source) && node.source().begin.line > 0;
  }
};

// The shared wording of TOML errors (core/toml_diagnostics.h).
using diag::char_text;
using diag::format_number;
using diag::found_text;
using diag::quote;
using diag::value_text;

// ---------------------------------------------------------------------------------------------
// Typed reads with range checks. Every error names the dotted key and the value's location.

struct Reader {
  const Context& ctx;

  [[noreturn]] void fail(const toml::node& node, const std::string& key,
                         const std::string& expected, const std::string& found) const {
    throw InputError(ctx.where(node), key, expected, found);
  }

  const toml::table* table(const toml::table& parent, std::string_view name,
                           const std::string& key) const {
    const toml::node* node = parent.get(name);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) fail(*node, key, "a table", found_text(*node));
    return node->as_table();
  }

  double number(const toml::node& node, const std::string& key) const {
    if (const auto* v = node.as_integer()) return static_cast<double>(v->get());
    if (const auto* v = node.as_floating_point()) {
      if (!std::isfinite(v->get())) fail(node, key, "a finite number", value_text(node));
      return v->get();
    }
    fail(node, key, "a number", found_text(node));
  }

  std::int64_t integer(const toml::node& node, const std::string& key) const {
    if (const auto* v = node.as_integer()) return v->get();
    fail(node, key, "an integer", found_text(node));
  }

  std::string string(const toml::node& node, const std::string& key) const {
    if (const auto* v = node.as_string()) return v->get();
    fail(node, key, "a string", found_text(node));
  }

  // A finite number in a range; lo/hi may be infinite, each end open or closed.
  void read(const toml::table* t, std::string_view name, const std::string& prefix, double& out,
            double lo, bool lo_open, double hi = std::numeric_limits<double>::infinity(),
            bool hi_open = true) const {
    if (t == nullptr) return;
    const toml::node* node = t->get(name);
    if (node == nullptr) return;
    const std::string key = join_key(prefix, name);
    const double v = number(*node, key);
    const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (!ok) {
      std::string expected;
      if (std::isinf(hi)) {
        expected = (lo_open ? "> " : ">= ") + format_number(lo);
      } else {
        expected = std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
                   format_number(hi) + (hi_open ? ")" : "]");
      }
      fail(*node, key, expected, value_text(*node));
    }
    out = v;
  }

  // An integer in [lo, hi]; without hi, up to what T holds.
  template <typename T>
  const toml::node* read_int(const toml::table* t, std::string_view name, const std::string& prefix,
                             T& out, std::int64_t lo,
                             std::optional<std::int64_t> hi = std::nullopt) const {
    if (t == nullptr) return nullptr;
    const toml::node* node = t->get(name);
    if (node == nullptr) return nullptr;
    const std::string key = join_key(prefix, name);
    const std::int64_t v = integer(*node, key);
    constexpr std::int64_t kTypeMax =
        std::cmp_greater(std::numeric_limits<T>::max(), std::numeric_limits<std::int64_t>::max())
            ? std::numeric_limits<std::int64_t>::max()
            : static_cast<std::int64_t>(std::numeric_limits<T>::max());
    if (v < lo || v > hi.value_or(kTypeMax)) {
      std::string expected;
      if (hi) {
        expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(*hi) + "]";
      } else {
        expected = v < lo ? ">= " + std::to_string(lo) : "at most " + std::to_string(kTypeMax);
      }
      fail(*node, key, expected, value_text(*node));
    }
    out = static_cast<T>(v);
    return node;
  }

  void read(const toml::table* t, std::string_view name, const std::string& prefix,
            std::string& out) const {
    if (t == nullptr) return;
    if (const toml::node* node = t->get(name)) out = string(*node, join_key(prefix, name));
  }

  void read(const toml::table* t, std::string_view name, const std::string& prefix,
            bool& out) const {
    if (t == nullptr) return;
    const toml::node* node = t->get(name);
    if (node == nullptr) return;
    const auto* v = node->as_boolean();
    if (v == nullptr) fail(*node, join_key(prefix, name), "true or false", found_text(*node));
    out = v->get();
  }

  // One of a few words; returns the index into `choices`, or -1 when absent. A near miss gets
  // "did you mean", as an unknown key does.
  template <std::size_t N>
  int read_choice(const toml::table* t, std::string_view name, const std::string& prefix,
                  const std::array<std::string_view, N>& choices) const {
    if (t == nullptr) return -1;
    const toml::node* node = t->get(name);
    if (node == nullptr) return -1;
    return static_cast<int>(diag::choice(*node, ctx.where(*node), join_key(prefix, name), choices));
  }

  // ---- polygons ----

  Polygon polygon(const toml::node& node, const std::string& key) const {
    const auto* array = node.as_array();
    if (array == nullptr) fail(node, key, "an array of [x, y] pairs", found_text(node));
    if (array->size() < 3) {
      fail(node, key, "at least 3 vertices", std::to_string(array->size()));
    }
    if (array->size() > limits::kMaxVertices) {
      fail(node, key, "at most " + std::to_string(limits::kMaxVertices) + " vertices",
           std::to_string(array->size()));
    }
    Polygon polygon;
    std::vector<const toml::node*> vertices;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& vertex = *array->get(i);
      const std::string vkey = key + "[" + std::to_string(i) + "]";
      const auto* pair = vertex.as_array();
      if (pair == nullptr || pair->size() != 2) {
        fail(vertex, vkey, "a pair [x, y] of numbers", found_text(vertex));
      }
      polygon.emplace_back(number(*pair->get(0), vkey), number(*pair->get(1), vkey));
      vertices.push_back(&vertex);
    }
    return checked(std::move(polygon), node, key, vertices);
  }

  // A circle {center = [x, y], radius = r, sides = n} as a regular polygon with n sides
  // (limits::kCircleSides unless given), its first vertex at angle 0.
  Polygon circle(const toml::node& node, const std::string& key) const {
    const auto* t = node.as_table();
    if (t == nullptr) {
      fail(node, key, "a table {center = [x, y], radius = r}", found_text(node));
    }
    const toml::node* center = t->get("center");
    const toml::node* radius = t->get("radius");
    if (center == nullptr) fail(node, key + ".center", "a centre [x, y] in metres", "none");
    if (radius == nullptr) fail(node, key + ".radius", "a radius in metres", "none");
    const auto* pair = center->as_array();
    if (pair == nullptr || pair->size() != 2) {
      fail(*center, key + ".center", "a pair [x, y] of numbers", found_text(*center));
    }
    const Point c(number(*pair->get(0), key + ".center"), number(*pair->get(1), key + ".center"));
    double r = 0.0;
    read(t, "radius", key, r, 0.0, true);
    int sides = limits::kCircleSides;
    read_int(t, "sides", key, sides, 3, 1024);
    Polygon polygon;
    constexpr double kTwoPi = 6.283185307179586;
    for (int i = 0; i < sides; ++i) {
      const double a = kTwoPi * i / sides;
      polygon.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
      if (!std::isfinite(polygon.back().x()) || !std::isfinite(polygon.back().y())) {
        fail(*radius, key + ".radius", "a circle with finite coordinates", value_text(*radius));
      }
    }
    return checked(std::move(polygon), node, key, {});
  }

  // Checks a polygon is simple with non-zero area; returns it counter-clockwise. `vertices` are
  // the nodes of its vertices (for locations), or empty when it was generated.
  Polygon checked(Polygon polygon, const toml::node& node, const std::string& key,
                  const std::vector<const toml::node*>& vertices) const {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (polygon[j] == polygon[i]) {
          const std::string vkey = key + "[" + std::to_string(i) + "]";
          throw InputError::message(vertices.empty() ? ctx.where(node) : ctx.where(*vertices[i]),
                                    vertices.empty() ? key : vkey,
                                    "vertex " + std::to_string(i) + " repeats vertex " +
                                        std::to_string(j) + " (a polygon must be simple)");
        }
      }
    }
    if (is_collinear(polygon)) {
      fail(node, key, "a polygon with non-zero area", "all vertices on one line (area 0)");
    }
    if (const auto crossing = find_self_intersection(polygon)) {
      const std::size_t n = polygon.size();
      auto edge = [n](std::size_t e) {
        return std::to_string(e) + "-" + std::to_string((e + 1) % n);
      };
      fail(node, key, "a simple polygon (edges may not cross or touch)",
           "edge " + edge(crossing->first) + " meeting edge " + edge(crossing->second) +
               " (edge i-j joins vertices i and j, from 0)");
    }
    return counter_clockwise(std::move(polygon));
  }
};

// ---------------------------------------------------------------------------------------------
// Unknown keys.

struct Unknown {
  SourceLocation where;
  std::string key;
  std::string hint;
};

void find_unknown(const Context& ctx, const toml::table& table, const KeySpec& level,
                  const std::string& prefix, std::vector<Unknown>& out) {
  for (const auto& [k, node] : table) {
    const std::string key = join_key(prefix, k.str());
    const KeySpec* spec = find_child(level, k.str());
    if (spec == nullptr) {
      const SourceLocation at = k.source().begin.line > 0 ? ctx.where(k.source()) : ctx.where(node);
      out.push_back({at, key, suggestion(level, prefix, k.str())});
      continue;
    }
    if (spec->kind == Kind::Table && node.is_table()) {
      find_unknown(ctx, *node.as_table(), *spec, key, out);
    } else if (spec->kind == Kind::TableArray && node.is_array()) {
      const toml::array& array = *node.as_array();
      for (std::size_t i = 0; i < array.size(); ++i) {
        if (const toml::table* element = array.get(i)->as_table()) {
          find_unknown(ctx, *element, *spec, key + "[" + std::to_string(i) + "]", out);
        }
      }
    }
  }
}

// Reports the unknown key that comes first in the file (toml++ iterates tables by name).
void check_unknown_keys(const Context& ctx, const toml::table& root) {
  std::vector<Unknown> unknown;
  find_unknown(ctx, root, schema(), "", unknown);
  if (unknown.empty()) return;
  const auto first = std::min_element(unknown.begin(), unknown.end(), [](auto& a, auto& b) {
    auto rank = [](const Unknown& u) {
      return std::tuple(u.where.line == 0, u.where.line, u.where.column);
    };
    return rank(a) < rank(b);
  });
  throw InputError::message(first->where, first->key, "unknown key" + first->hint);
}

// ---------------------------------------------------------------------------------------------
// Overrides.

void apply_override(Context& ctx, toml::table& root, const Override& o) {
  const std::string name = o.origin.empty() ? "--set " + o.key + "=" + o.value : o.origin;
  ctx.override_names.insert(name);
  const SourceLocation here{name, 0, 0};

  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = o.key.find('.', start);
    parts.push_back(
        o.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }

  // Check the path against the schema first, so a typo gets "did you mean".
  const KeySpec* level = &schema();
  std::string prefix;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].empty()) {
      throw InputError(here, o.key, "a dotted key such as learner.alpha", quote(o.key));
    }
    const KeySpec* spec = find_child(*level, parts[i]);
    const std::string key = join_key(prefix, parts[i]);
    if (spec == nullptr) {
      throw InputError::message(here, key, "unknown key" + suggestion(*level, prefix, parts[i]));
    }
    if (i + 1 < parts.size() && spec->kind == Kind::TableArray) {
      throw InputError::message(here, key,
                                "cannot set a key inside an array of tables; set all of '" + key +
                                    "' instead, e.g. " + key + "=[{polygon=[[0,0],[1,0],[0,1]]}]");
    }
    if (i + 1 < parts.size() && spec->kind == Kind::Value) {
      throw InputError::message(here, key, "is a value, not a table");
    }
    level = spec;
    prefix = key;
  }

  toml::table* table = &root;
  prefix.clear();
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix = join_key(prefix, parts[i]);
    toml::node* node = table->get(parts[i]);
    if (node == nullptr) {
      node = table->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    }
    if (!node->is_table()) throw InputError(ctx.where(*node), prefix, "a table", found_text(*node));
    table = node->as_table();
  }

  // The value as TOML ("0.1", "true", "[1, 2]"); failing that, the text as a string.
  std::optional<toml::table> parsed;
  try {
    toml::table doc = toml::parse("v = " + o.value, std::string_view(name));
    if (doc.size() == 1 && doc.contains("v")) parsed = std::move(doc);
  } catch (const toml::parse_error&) {
  }
  if (!parsed) {
    try {
      parsed = toml::parse("v = " + diag::toml_string(o.value), std::string_view(name));
    } catch (const toml::parse_error& e) {
      throw InputError::message(here, o.key,
                                "cannot read the value: " + std::string(e.description()));
    }
  }
  // Moving (not copying) keeps the node's source, so later errors name the --set.
  table->insert_or_assign(parts.back(), std::move(*parsed->get("v")));
}

// ---------------------------------------------------------------------------------------------
// The ASCII map.

struct MapPosition {
  int line = 0;    // file line of the first row, 0 when unknown
  int column = 0;  // file column of the first row's first character
};

// Where the first map row sits in the file, when the map is a multi-line string in the file.
MapPosition first_row_position(const Context& ctx, const toml::node& node) {
  if (!ctx.from_file(node) || ctx.text.empty()) return {};
  const auto& begin = node.source().begin;
  std::size_t offset = 0;
  for (std::uint32_t line = 1; line < begin.line; ++line) {
    offset = ctx.text.find('\n', offset);
    if (offset == std::string_view::npos) return {};
    ++offset;
  }
  offset += begin.column - 1;
  const std::string_view rest = ctx.text.substr(std::min(offset, ctx.text.size()));
  if (!rest.starts_with("\"\"\"") && !rest.starts_with("'''")) return {};
  // TOML trims a newline right after the opening delimiter.
  if (rest.substr(3).starts_with("\n") || rest.substr(3).starts_with("\r\n")) {
    return {static_cast<int>(begin.line) + 1, 1};
  }
  return {static_cast<int>(begin.line), static_cast<int>(begin.column) + 3};
}

void read_map(const Reader& r, const toml::node& node, FieldSpec& field) {
  const std::string key = "field.map";
  std::string text = r.string(node, key);
  MapPosition pos = first_row_position(r.ctx, node);
  if (text.starts_with("\r\n") || text.starts_with("\n")) {
    text.erase(0, text[0] == '\r' ? 2 : 1);
    if (pos.line > 0) pos = {pos.line + 1, 1};
  }
  std::vector<std::string> rows;
  std::istringstream lines(text);
  for (std::string row; std::getline(lines, row);) {
    while (!row.empty() && (row.back() == '\r' || row.back() == ' ' || row.back() == '\t')) {
      row.pop_back();
    }
    rows.push_back(std::move(row));
  }
  while (!rows.empty() && rows.back().empty()) rows.pop_back();
  if (rows.empty()) r.fail(node, key, "a picture of the field, one line per row", "an empty map");

  // Location of map row k (from 0), column j (from 0); the value's own location when unknown.
  auto where = [&](std::size_t k, std::size_t j) {
    SourceLocation at = r.ctx.where(node);
    if (pos.line > 0) {
      at.line = pos.line + static_cast<int>(k);
      at.column = (k == 0 ? pos.column : 1) + static_cast<int>(j);
    }
    return at;
  };
  auto cell_name = [](std::size_t k, std::size_t j) {
    return "row " + std::to_string(k + 1) + ", column " + std::to_string(j + 1);
  };

  const std::size_t width = rows[0].size();
  if (rows.size() > static_cast<std::size_t>(limits::kMaxGridSide) ||
      width > static_cast<std::size_t>(limits::kMaxGridSide)) {
    r.fail(node, key, "at most " + std::to_string(limits::kMaxGridSide) + " rows and columns",
           std::to_string(rows.size()) + " rows of " + std::to_string(width));
  }
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].size() != width) {
      SourceLocation at = where(k, 0);
      if (pos.line > 0) at.column = 0;
      throw InputError(at, key, "every row " + std::to_string(width) + " cells wide (as row 1)",
                       "row " + std::to_string(k + 1) + " with " + std::to_string(rows[k].size()));
    }
  }

  field.cols = static_cast<int>(width);
  field.rows = static_cast<int>(rows.size());
  field.cells.assign(width * rows.size(), MapCell::Free);
  std::array<std::optional<std::pair<std::size_t, std::size_t>>, 10> digits{};
  std::array<SourceLocation, 10> digit_where{};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t j = 0; j < width; ++j) {
      const char c = rows[k][j];
      MapCell cell = MapCell::Free;
      if (c == '#') {
        cell = MapCell::Blocked;
      } else if (c == '@') {
        cell = MapCell::Outside;
      } else if (c >= '1' && c <= '9') {
        const int d = c - '0';
        if (digits[d]) {
          throw InputError::message(where(k, j), key,
                                    cell_name(k, j) + ": start digit '" + std::string(1, c) +
                                        "' appears twice (first at " +
                                        cell_name(digits[d]->first, digits[d]->second) + ")");
        }
        digits[d] = std::pair{k, j};
        digit_where[d] = where(k, j);
      } else if (c != '.') {
        throw InputError(
            where(k, j), key,
            "'#' (blocked), '.' (free), '@' (outside) or a start digit 1-9 at " + cell_name(k, j),
            char_text(c));
      }
      field.cells[k * width + j] = cell;
    }
  }

  int highest = 0;
  for (int d = 1; d <= 9; ++d) {
    if (digits[d]) highest = d;
  }
  for (int d = 1; d < highest; ++d) {
    if (digits[d]) continue;
    int next = d + 1;
    while (!digits[next]) ++next;
    throw InputError(digit_where[next], key, "start digits numbered 1, 2, 3, ... without gaps",
                     "'" + std::to_string(next) + "' without '" + std::to_string(d) + "'");
  }
  field.map_starts.assign(static_cast<std::size_t>(highest), std::nullopt);
  for (int d = 1; d <= highest; ++d) {
    field.map_starts[d - 1] =
        Cell{static_cast<int>(digits[d]->second), static_cast<int>(digits[d]->first)};
  }
}

// ---------------------------------------------------------------------------------------------
// Sections.

// A path in the scenario relative to the scenario file's folder (absolute paths stay).
std::string relative_to_source(const std::string& source, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || source.empty()) return path;
  return (std::filesystem::path(source).parent_path() / p).lexically_normal().string();
}

void take_movingai(const MovingAiMap& map, FieldSpec& field) {
  field.cols = map.cols;
  field.rows = map.rows;
  field.cells = map.cells;
  field.map_starts.clear();
}

// field.random.kind and its table ([field.random.rooms], ...), checked against the field's size.
void read_kind(const Reader& r, const toml::table& t, const FieldSpec& field,
               RandomLayoutSpec& spec) {
  const std::string prefix = "field.random";
  if (const int kind = r.read_choice(&t, "kind", prefix, kLayoutKindNames); kind >= 0) {
    spec.kind = static_cast<LayoutKind>(kind);
  }
  const std::string chosen(kLayoutKindNames[static_cast<std::size_t>(spec.kind)]);
  const toml::table* own = nullptr;
  for (std::size_t k = 1; k < kLayoutKindNames.size(); ++k) {
    const std::string_view name = kLayoutKindNames[k];
    const std::string key = join_key(prefix, name);
    const toml::table* sub = r.table(t, name, key);
    if (sub == nullptr) continue;
    if (static_cast<LayoutKind>(k) != spec.kind) {
      throw InputError::message(r.ctx.where(*t.get(name)), key,
                                "only with field.random.kind = \"" + std::string(name) +
                                    "\" (the kind is \"" + chosen + "\")");
    }
    own = sub;
  }
  const std::string sub_prefix = join_key(prefix, chosen);
  constexpr std::int64_t kSide = limits::kMaxGridSide;
  switch (spec.kind) {
    case LayoutKind::Scatter:
      return;
    case LayoutKind::Rooms:
      r.read_int(own, "min_size", sub_prefix, spec.rooms.min_size, 1, kSide);
      r.read_int(own, "max_size", sub_prefix, spec.rooms.max_size, 3, kSide);
      r.read_int(own, "door_width", sub_prefix, spec.rooms.door_width, 1, kSide);
      break;
    case LayoutKind::Maze:
      r.read_int(own, "corridor_width", sub_prefix, spec.maze.corridor_width, 1, kSide);
      r.read_int(own, "wall_thickness", sub_prefix, spec.maze.wall_thickness, 1, kSide);
      r.read(own, "loops", sub_prefix, spec.maze.loops, 0.0, false, 1.0, false);
      break;
    case LayoutKind::Warehouse:
      r.read_int(own, "min_shelf_length", sub_prefix, spec.warehouse.min_shelf_length, 1, kSide);
      r.read_int(own, "max_shelf_length", sub_prefix, spec.warehouse.max_shelf_length, 1, kSide);
      r.read_int(own, "shelf_depth", sub_prefix, spec.warehouse.shelf_depth, 1, kSide);
      r.read_int(own, "aisle_width", sub_prefix, spec.warehouse.aisle_width, 1, kSide);
      r.read_int(own, "cross_aisle_width", sub_prefix, spec.warehouse.cross_aisle_width, 1, kSide);
      break;
    case LayoutKind::Cave:
      r.read(own, "fill", sub_prefix, spec.cave.fill, 0.0, false, 1.0, false);
      r.read_int(own, "iterations", sub_prefix, spec.cave.iterations, 0, 64);
      r.read_int(own, "birth", sub_prefix, spec.cave.birth, 0, 8);
      r.read_int(own, "survival", sub_prefix, spec.cave.survival, 0, 8);
      break;
  }
  // Where a key of the kind's table is, or the table, or [field.random].
  auto where = [&](const std::string& key) {
    const std::string leaf = key.substr(key.rfind('.') + 1);
    if (own != nullptr) {
      if (const toml::node* node = own->get(leaf)) return r.ctx.where(*node);
      return r.ctx.where(*t.get(chosen));
    }
    return spec.where;
  };
  if (const FloorPlanProblem problem = check_floor_plan(spec, field.cols, field.rows);
      !problem.key.empty()) {
    throw InputError(where(problem.key), problem.key, problem.expected, problem.found);
  }
  // Too few free cells left: for a cave, its fill; else the kind itself.
  if (spec.kind == LayoutKind::Cave) {
    spec.culprit = sub_prefix + ".fill";
    spec.culprit_where = where(spec.culprit);
    spec.culprit_value = "fill " + format_number(spec.cave.fill);
  } else {
    spec.culprit = prefix + ".kind";
    const toml::node* kind = t.get("kind");
    spec.culprit_where = r.ctx.where(*kind);
    spec.culprit_value = "\"" + chosen + "\" on " + std::to_string(field.cols) + " x " +
                         std::to_string(field.rows) + " cells";
  }
}

// [field.random]: the generator's settings, and the walled empty field of `cols` x `rows` when
// the field has no map of its own.
void read_random(const Reader& r, const toml::node& node, bool has_map, bool has_boundary,
                 FieldSpec& field) {
  const std::string prefix = "field.random";
  if (!node.is_table()) r.fail(node, prefix, "a table ([field.random])", found_text(node));
  const toml::table* t = node.as_table();
  RandomLayoutSpec spec;
  spec.where = r.ctx.where(node);
  constexpr std::int64_t kCells =
      static_cast<std::int64_t>(limits::kMaxGridSide) * limits::kMaxGridSide;
  r.read_int(t, "obstacles", prefix, spec.obstacles, 0, kCells);
  r.read_int(t, "blobs", prefix, spec.blobs, 0, kCells);
  r.read_int(t, "blob_size", prefix, spec.blob_size, 1, kCells);
  r.read_int(t, "margin", prefix, spec.margin, 0, limits::kMaxGridSide);
  r.read(t, "connected", prefix, spec.connected);
  const toml::node* cols = t->get("cols");
  const toml::node* rows = t->get("rows");
  if (has_boundary) {
    throw InputError::message(spec.where, prefix,
                              "random layouts need a grid field (field.map, field.map_file, or "
                              "field.random.cols and rows), not field.boundary");
  }
  if (has_map) {
    if (cols != nullptr || rows != nullptr) {
      throw InputError::message(r.ctx.where(cols != nullptr ? *cols : *rows),
                                cols != nullptr ? "field.random.cols" : "field.random.rows",
                                "only for a field without a map (the map has its own size)");
    }
  } else {
    if (cols == nullptr || rows == nullptr) {
      r.fail(node, cols == nullptr ? "field.random.cols" : "field.random.rows",
             "the size of the walled field (cols and rows, wall ring included) when there is no "
             "field.map",
             "none");
    }
    r.read_int(t, "cols", prefix, field.cols, 3, limits::kMaxGridSide);
    r.read_int(t, "rows", prefix, field.rows, 3, limits::kMaxGridSide);
    field.cells.assign(static_cast<std::size_t>(field.cols) * field.rows, MapCell::Free);
    for (int row = 0; row < field.rows; ++row) {
      for (int col = 0; col < field.cols; ++col) {
        if (row == 0 || col == 0 || row == field.rows - 1 || col == field.cols - 1) {
          field.cells[static_cast<std::size_t>(row) * field.cols + col] = MapCell::Blocked;
        }
      }
    }
    field.where = spec.where;
  }
  read_kind(r, *t, field, spec);
  field.random = std::move(spec);
}

void read_field(const Reader& r, const toml::table& root, FieldSpec& field) {
  const toml::table* t = r.table(root, "field", "field");
  r.read(t, "cell_size", "field", field.cell_size, 0.0, true);
  const toml::node* map = t ? t->get("map") : nullptr;
  const toml::node* map_file = t ? t->get("map_file") : nullptr;
  const toml::node* boundary = t ? t->get("boundary") : nullptr;
  const toml::node* holes = t ? t->get("holes") : nullptr;
  const toml::node* obstacles = t ? t->get("obstacle") : nullptr;
  const toml::node* random = t ? t->get("random") : nullptr;

  if (r.ctx.movingai != nullptr) {
    for (const auto& [node, key] :
         {std::pair{map, "field.map"}, std::pair{map_file, "field.map_file"},
          std::pair{boundary, "field.boundary"}, std::pair{holes, "field.holes"},
          std::pair{obstacles, "field.obstacle"}}) {
      if (node != nullptr) {
        throw InputError::message(
            r.ctx.where(*node), key,
            "the field is the MovingAI map " + r.ctx.source + " itself; it cannot be replaced");
      }
    }
    take_movingai(*r.ctx.movingai, field);
    field.map_file = r.ctx.source;
    field.where = {r.ctx.source, 0, 0};
    if (random != nullptr) read_random(r, *random, true, false, field);
    return;
  }

  // Exactly one form: map, map_file, boundary (or none with field.random cols/rows).
  std::vector<std::pair<const toml::node*, const char*>> forms;
  for (const auto& form : {std::pair{map, "field.map"}, std::pair{map_file, "field.map_file"},
                           std::pair{boundary, "field.boundary"}}) {
    if (form.first != nullptr) forms.push_back(form);
  }
  // The second in file order is the one reported (overrides, without a line, come last).
  std::stable_sort(forms.begin(), forms.end(), [&](const auto& a, const auto& b) {
    const SourceLocation x = r.ctx.where(*a.first);
    const SourceLocation y = r.ctx.where(*b.first);
    return std::tuple(x.line == 0, x.line, x.column) < std::tuple(y.line == 0, y.line, y.column);
  });
  const std::pair<const toml::node*, const char*>* first = nullptr;
  for (const auto& form : forms) {
    if (first != nullptr) {
      throw InputError::message(r.ctx.where(*form.first), form.second,
                                "give only one of field.map, field.map_file and field.boundary "
                                "(" +
                                    std::string(first->second) + " is at " +
                                    format_location(r.ctx.where(*first->first)) + ")");
    }
    first = &form;
  }
  if (first == nullptr && random == nullptr) {
    const SourceLocation at = t ? r.ctx.where(*t) : SourceLocation{r.ctx.source, 0, 0};
    throw InputError(at, "field",
                     "field.map (an ASCII picture) or field.boundary (metres), or field.map_file "
                     "(a MovingAI map) or field.random.cols and rows (a walled empty field)",
                     "neither");
  }
  if (first != nullptr) field.where = r.ctx.where(*first->first);

  if (boundary == nullptr) {
    for (const auto& [node, key] :
         {std::pair{holes, "field.holes"}, std::pair{obstacles, "field.obstacle"}}) {
      if (node != nullptr) {
        throw InputError::message(r.ctx.where(*node), key,
                                  "only allowed with field.boundary (a metric field), not with "
                                  "a grid field");
      }
    }
    if (map != nullptr) {
      read_map(r, *map, field);
    } else if (map_file != nullptr) {
      const std::string given = r.string(*map_file, "field.map_file");
      const std::string path = relative_to_source(r.ctx.source, given);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) {
        throw InputError::message(
            r.ctx.where(*map_file), "field.map_file",
            "cannot read the MovingAI map " + quote(given) + " (looked for " + path +
                "): " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file"));
      }
      take_movingai(load_movingai(path), field);
      field.map_file = path;
    }
    if (random != nullptr)
      read_random(r, *random, map != nullptr || map_file != nullptr, false, field);
    return;
  }
  if (random != nullptr) read_random(r, *random, false, true, field);

  field.boundary = r.polygon(*boundary, "field.boundary");
  std::size_t total_vertices = field.boundary.size();
  auto check_inside = [&](const Polygon& p, const toml::node& node, const std::string& key) {
    total_vertices += p.size();
    if (total_vertices > limits::kMaxTotalVertices) {
      r.fail(node, key,
             "at most " + std::to_string(limits::kMaxTotalVertices) +
                 " vertices in all polygons of the field together",
             "more");
    }
    if (!polygon_within(p, field.boundary)) {
      r.fail(node, key, "a polygon inside field.boundary", "one reaching outside it");
    }
  };
  if (holes != nullptr) {
    const auto* array = holes->as_array();
    if (array == nullptr) r.fail(*holes, "field.holes", "an array of polygons", found_text(*holes));
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string key = "field.holes[" + std::to_string(i) + "]";
      field.holes.push_back(r.polygon(*array->get(i), key));
      check_inside(field.holes.back(), *array->get(i), key);
    }
  }
  if (obstacles != nullptr) {
    const auto* array = obstacles->as_array();
    if (array == nullptr) {
      r.fail(*obstacles, "field.obstacle", "an array of tables ([[field.obstacle]])",
             found_text(*obstacles));
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string key = "field.obstacle[" + std::to_string(i) + "]";
      const auto* table = element.as_table();
      if (table == nullptr) {
        r.fail(element, key, "a table with a polygon or a circle", found_text(element));
      }
      const toml::node* polygon = table->get("polygon");
      const toml::node* circle = table->get("circle");
      if (polygon == nullptr && circle == nullptr) {
        r.fail(element, key + ".polygon",
               "a polygon (an array of [x, y] pairs) or a circle ({center = [x, y], radius = r})",
               "none");
      }
      if (polygon != nullptr && circle != nullptr) {
        throw InputError::message(r.ctx.where(*circle), key + ".circle",
                                  "give either a polygon or a circle, not both");
      }
      if (polygon != nullptr) {
        field.obstacles.push_back(r.polygon(*polygon, key + ".polygon"));
        check_inside(field.obstacles.back(), *polygon, key + ".polygon");
      } else {
        field.obstacles.push_back(r.circle(*circle, key + ".circle"));
        check_inside(field.obstacles.back(), *circle, key + ".circle");
      }
    }
  }

  // The raster covers the bounding box with whole cells (discretizer::grid_frame).
  Point lo = field.boundary.front();
  Point hi = lo;
  for (const Point& p : field.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double cols = std::ceil((hi.x() - lo.x()) / field.cell_size);
  const double rows = std::ceil((hi.y() - lo.y()) / field.cell_size);
  if (!(cols <= limits::kMaxGridSide && rows <= limits::kMaxGridSide)) {
    const toml::node* cell_size = t->get("cell_size");
    const toml::node& at = cell_size != nullptr ? *cell_size : *boundary;
    r.fail(at, cell_size != nullptr ? "field.cell_size" : "field.boundary",
           "at most " + std::to_string(limits::kMaxGridSide) + " cells per side of the raster",
           format_number(hi.x() - lo.x()) + " x " + format_number(hi.y() - lo.y()) +
               " m in cells of " + format_number(field.cell_size) + " m: " + format_number(cols) +
               " x " + format_number(rows) + " cells");
  }
}

// robots.starts: [[col, row], ...] cells, or [[x, y], ...] metres with starts_unit = "metre".
void read_starts(const Reader& r, const toml::node& node, bool metric, RobotsSpec& robots) {
  const std::string key = "robots.starts";
  const auto* array = node.as_array();
  if (array == nullptr) {
    r.fail(node, key, metric ? "an array of [x, y] points" : "an array of [col, row] cells",
           found_text(node));
  }
  if (array->empty()) r.fail(node, key, "at least one start", "an empty array");
  if (array->size() > limits::kMaxStarts) {
    r.fail(node, key, "at most " + std::to_string(limits::kMaxStarts) + " starts",
           std::to_string(array->size()));
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& entry = *array->get(i);
    const std::string ekey = key + "[" + std::to_string(i) + "]";
    const auto* pair = entry.as_array();
    StartSpec start;
    start.metric = metric;
    start.where = r.ctx.where(entry);
    if (pair == nullptr || pair->size() != 2) {
      r.fail(entry, ekey, metric ? "a point [x, y] in metres" : "a cell [col, row]",
             found_text(entry));
    }
    if (metric) {
      start.point = Point(r.number(*pair->get(0), ekey), r.number(*pair->get(1), ekey));
    } else {
      std::array<int, 2> v{};
      for (std::size_t k = 0; k < 2; ++k) {
        const toml::node& x = *pair->get(k);
        if (!x.is_integer()) {
          r.fail(x, ekey,
                 "an integer cell " + std::string(k == 0 ? "column" : "row") +
                     " (for metres set robots.starts_unit = \"metre\")",
                 found_text(x));
        }
        const std::int64_t n = x.as_integer()->get();
        if (n < 0 || n >= limits::kMaxGridSide) {
          r.fail(x, ekey,
                 std::string(k == 0 ? "a column" : "a row") + " in 0.." +
                     std::to_string(limits::kMaxGridSide - 1),
                 std::to_string(n));
        }
        v[k] = static_cast<int>(n);
      }
      start.cell = {v[0], v[1]};
      for (std::size_t j = 0; j < robots.starts.size(); ++j) {
        if (robots.starts[j].cell == start.cell) {
          throw InputError(start.where, ekey, "a cell no other robot starts on",
                           "cell [" + std::to_string(v[0]) + ", " + std::to_string(v[1]) +
                               "], the start of robot " + std::to_string(j + 1) +
                               " (robots.starts[" + std::to_string(j) + "])");
        }
      }
    }
    robots.starts.push_back(start);
  }
}

void read_robots(const Reader& r, const toml::table& root, const FieldSpec& field,
                 RobotsSpec& robots) {
  const toml::table* t = r.table(root, "robots", "robots");
  const int digits = static_cast<int>(field.map_starts.size());

  constexpr std::array<std::string_view, 3> kUnits{"cell", "metre", "meter"};
  const bool metric = r.read_choice(t, "starts_unit", "robots", kUnits) > 0;
  const toml::node* starts = t ? t->get("starts") : nullptr;
  if (starts != nullptr) read_starts(r, *starts, metric, robots);

  constexpr std::array<std::string_view, 3> kPlacements{"map", "given", "random"};
  const int placement = r.read_choice(t, "placement", "robots", kPlacements);
  const toml::node* placement_node = t ? t->get("placement") : nullptr;
  if (placement == 0) {
    robots.placement = Placement::Map;
    if (digits == 0) {
      r.fail(*placement_node, "robots.placement",
             "start digits in field.map for \"map\" (or \"given\" with robots.starts, or "
             "\"random\")",
             "none in the field");
    }
  } else if (placement == 1) {
    robots.placement = Placement::Given;
    if (starts == nullptr) {
      r.fail(*placement_node, "robots.placement", "robots.starts for \"given\"", "none");
    }
  } else if (placement == 2) {
    robots.placement = Placement::Random;
  } else {
    robots.placement = starts != nullptr ? Placement::Given
                       : digits > 0      ? Placement::Map
                                         : Placement::Random;
  }
  if (placement_node != nullptr) {
    robots.placement_where = r.ctx.where(*placement_node);
  } else if (starts != nullptr) {
    robots.placement_where = r.ctx.where(*starts);
  }

  switch (robots.placement) {
    case Placement::Map:
      robots.count = digits;
      break;
    case Placement::Given:
      robots.count = static_cast<int>(robots.starts.size());
      break;
    case Placement::Random:
      robots.count = 1;
      break;
  }
  const toml::node* count = r.read_int(t, "count", "robots", robots.count, 1, limits::kMaxRobots);
  robots.count_where = count != nullptr ? r.ctx.where(*count) : field.where;
  if (const toml::node* sep = r.read_int(t, "min_separation", "robots", robots.min_separation, 1,
                                         limits::kMaxSeparation)) {
    robots.separation_where = r.ctx.where(*sep);
  }
  if (const toml::node* actions = t ? t->get("actions") : nullptr) {
    const std::int64_t v = r.integer(*actions, "robots.actions");
    if (v != 4 && v != 8) r.fail(*actions, "robots.actions", "4 or 8", value_text(*actions));
    robots.actions = static_cast<int>(v);
  }
  r.read(t, "radius", "robots", robots.radius, 0.0, true);
  r.read(t, "max_speed", "robots", robots.max_speed, 0.0, true);
  r.read(t, "max_accel", "robots", robots.max_accel, 0.0, true);

  // A robot fits in a cell, so robots in neighbouring cells never overlap.
  if (2.0 * robots.radius > field.cell_size) {
    const toml::node* radius = t ? t->get("radius") : nullptr;
    const toml::node* cell_size = root["field"]["cell_size"].node();
    const SourceLocation at = radius != nullptr      ? r.ctx.where(*radius)
                              : cell_size != nullptr ? r.ctx.where(*cell_size)
                                                     : field.where;
    throw InputError(at, radius != nullptr ? "robots.radius" : "field.cell_size",
                     "a robot no larger than a cell: robots.radius at most field.cell_size / 2 "
                     "(" +
                         format_number(field.cell_size / 2.0) + " m)",
                     "radius " + format_number(robots.radius) + " m");
  }
}

void read_sensing(const Reader& r, const toml::table& root, SensingSpec& sensing) {
  const toml::table* t = r.table(root, "sensing", "sensing");
  r.read_int(t, "radius", "sensing", sensing.radius, 1, limits::kMaxSensingRadius);
  constexpr std::array<std::string_view, 2> kShapes{"square", "disc"};
  constexpr std::array<std::string_view, 2> kMemory{"shared", "none"};
  if (const int i = r.read_choice(t, "shape", "sensing", kShapes); i >= 0) {
    sensing.shape = i == 0 ? SensingShape::Square : SensingShape::Disc;
  }
  r.read(t, "occlusion", "sensing", sensing.occlusion);
  if (const int i = r.read_choice(t, "memory", "sensing", kMemory); i >= 0) {
    sensing.memory = i == 0 ? SensingMemory::Shared : SensingMemory::None;
  }
}

void read_reward(const Reader& r, const toml::table& root, RewardSpec& reward) {
  const toml::table* t = r.table(root, "reward", "reward");
  r.read(t, "new_cell", "reward", reward.new_cell, 0.0, false);
  r.read(t, "revisit", "reward", reward.revisit, 0.0, false);
}

void read_learner(const Reader& r, const toml::table& root, LearnerSpec& learner) {
  const toml::table* t = r.table(root, "learner", "learner");
  r.read(t, "alpha", "learner", learner.alpha, 0.0, true, 1.0, false);
  r.read(t, "gamma", "learner", learner.gamma, 0.0, false, 1.0, true);
  r.read(t, "epsilon", "learner", learner.epsilon, 0.0, false, 1.0, false);
  r.read(t, "decay", "learner", learner.decay, 0.0, true, 1.0, false);
  r.read_int(t, "episodes", "learner", learner.episodes, 1);
  r.read_int(t, "max_steps", "learner", learner.max_steps, 1);
  if (const int i = r.read_choice(t, "state", "learner", kLearnerStateNames); i >= 0) {
    learner.state = static_cast<LearnerState>(i);
  }
  r.read_int(t, "max_states", "learner", learner.max_states, 0, limits::kMaxQStates);
}

void read_physics(const Reader& r, const toml::table& root, PhysicsSpec& physics) {
  const toml::table* t = r.table(root, "physics", "physics");
  r.read(t, "dt", "physics", physics.dt, 0.0, true);
  r.read_int(t, "velocity_iterations", "physics", physics.velocity_iterations, 1);
  r.read_int(t, "position_iterations", "physics", physics.position_iterations, 1);
}

// ---- Drive models, mixed fleets and [noise] (drive & noise) ----

// robots.drive, the wheel keys and [[robots.group]]; after read_robots (robots.count read, or
// set here from the groups' counts when nothing else fixes it).
void read_drive(const Reader& r, const toml::table& root, const FieldSpec& field,
                RobotsSpec& robots) {
  const toml::table* t = r.table(root, "robots", "robots");
  if (t == nullptr) return;
  if (const int i = r.read_choice(t, "drive", "robots", kDriveNames); i >= 0) {
    robots.drive = static_cast<Drive>(i);
  }
  r.read(t, "wheel_base", "robots", robots.wheel_base, 0.0, true);
  r.read(t, "max_wheel_speed", "robots", robots.max_wheel_speed, 0.0, true);
  r.read(t, "max_wheel_accel", "robots", robots.max_wheel_accel, 0.0, true);

  const toml::node* groups = t->get("group");
  if (groups == nullptr) return;
  const auto* array = groups->as_array();
  if (array == nullptr || array->empty()) {
    r.fail(*groups, "robots.group", "one or more [[robots.group]] tables", found_text(*groups));
  }
  if (array->size() > static_cast<std::size_t>(limits::kMaxRobots)) {
    r.fail(*groups, "robots.group", "at most " + std::to_string(limits::kMaxRobots) + " groups",
           std::to_string(array->size()));
  }
  std::int64_t total = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& entry = *array->get(i);
    const std::string key = "robots.group[" + std::to_string(i) + "]";
    const toml::table* g = entry.as_table();
    if (g == nullptr) r.fail(entry, key, "a table", found_text(entry));
    RobotGroup group;
    group.where = r.ctx.where(entry);
    group.drive = robots.drive;
    group.radius = robots.radius;
    group.max_speed = robots.max_speed;
    group.max_accel = robots.max_accel;
    group.wheel_base = robots.wheel_base;
    group.max_wheel_speed = robots.max_wheel_speed;
    group.max_wheel_accel = robots.max_wheel_accel;
    if (g->get("count") == nullptr) r.fail(entry, key + ".count", "a robot count", "none");
    r.read_int(g, "count", key, group.count, 1, limits::kMaxRobots);
    if (const int d = r.read_choice(g, "drive", key, kDriveNames); d >= 0) {
      group.drive = static_cast<Drive>(d);
    }
    r.read(g, "radius", key, group.radius, 0.0, true);
    r.read(g, "max_speed", key, group.max_speed, 0.0, true);
    r.read(g, "max_accel", key, group.max_accel, 0.0, true);
    r.read(g, "wheel_base", key, group.wheel_base, 0.0, true);
    r.read(g, "max_wheel_speed", key, group.max_wheel_speed, 0.0, true);
    r.read(g, "max_wheel_accel", key, group.max_wheel_accel, 0.0, true);
    if (2.0 * group.radius > field.cell_size) {
      const toml::node* radius = g->get("radius");
      r.fail(radius != nullptr ? *radius : entry, key + ".radius",
             "a robot no larger than a cell: at most field.cell_size / 2 (" +
                 format_number(field.cell_size / 2.0) + " m)",
             "radius " + format_number(group.radius) + " m");
    }
    total += group.count;
    largest = std::max(largest, group.radius);
    robots.groups.push_back(group);
  }
  // The counts add up to robots.count when something fixes the count (robots.count itself,
  // robots.starts or the map's start digits); otherwise they set it.
  const bool count_fixed = t->get("count") != nullptr || robots.placement != Placement::Random;
  if (count_fixed && total != robots.count) {
    r.fail(*groups, "robots.group",
           "group counts adding up to robots.count (" + std::to_string(robots.count) + ")",
           std::to_string(total));
  }
  if (!count_fixed) {
    if (total > limits::kMaxRobots) {
      r.fail(*groups, "robots.group",
             "group counts adding up to at most " + std::to_string(limits::kMaxRobots),
             std::to_string(total));
    }
    robots.count = static_cast<int>(total);
    robots.count_where = r.ctx.where(*groups);
  }
  robots.radius = largest;
}

void read_noise(const Reader& r, const toml::table& root, NoiseSpec& noise) {
  const toml::table* t = r.table(root, "noise", "noise");
  if (t == nullptr) return;
  const toml::table* a = r.table(*t, "actuation", "noise.actuation");
  r.read(a, "velocity", "noise.actuation", noise.actuation.velocity, 0.0, false, 1.0, false);
  r.read(a, "slip", "noise.actuation", noise.actuation.slip, 0.0, false, 1.0, true);
  const toml::table* sn = r.table(*t, "sensing", "noise.sensing");
  r.read(sn, "missed_obstacle", "noise.sensing", noise.sensing.missed_obstacle, 0.0, false, 1.0,
         false);
  r.read(sn, "phantom_obstacle", "noise.sensing", noise.sensing.phantom_obstacle, 0.0, false, 1.0,
         false);
  r.read(sn, "stale_coverage", "noise.sensing", noise.sensing.stale_coverage, 0.0, false, 1.0,
         false);
  const toml::table* l = r.table(*t, "localisation", "noise.localisation");
  r.read(l, "drift", "noise.localisation", noise.localisation.drift, 0.0, false, 10.0, false);
  r.read(l, "correction_rate", "noise.localisation", noise.localisation.correction_rate, 0.0, false,
         1000.0, false);
}

// ---- [failures], [communication], [metrics] ----

void read_failures(const Reader& r, const toml::table& root, Scenario& s) {
  FailureSpec& f = s.failures;
  f.seed = s.seed;
  const toml::table* t = r.table(root, "failures", "failures");
  if (t == nullptr) return;
  // Two parallel arrays of integers: robots (1..robots.count) and at (joint steps >= 0).
  auto int_array = [&](std::string_view name, std::int64_t lo, std::int64_t hi,
                       const std::string& what, auto& out) -> const toml::node* {
    const toml::node* node = t->get(name);
    if (node == nullptr) return nullptr;
    const std::string key = join_key("failures", name);
    const auto* array = node->as_array();
    if (array == nullptr) r.fail(*node, key, "an array of " + what, found_text(*node));
    if (array->size() > static_cast<std::size_t>(limits::kMaxRobots)) {
      r.fail(*node, key, "at most " + std::to_string(limits::kMaxRobots) + " entries",
             std::to_string(array->size()));
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& item = *array->get(i);
      const std::string ikey = key + "[" + std::to_string(i) + "]";
      const std::int64_t v = r.integer(item, ikey);
      if (v < lo || v > hi) {
        r.fail(item, ikey, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
               value_text(item));
      }
      out.push_back(static_cast<typename std::decay_t<decltype(out)>::value_type>(v));
    }
    return node;
  };
  const toml::node* robots = int_array("robots", 1, s.robots.count, "robot numbers", f.robots);
  const toml::node* at = int_array("at", 0, std::numeric_limits<std::int64_t>::max() / 2,
                                   "joint steps", f.at);
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (f.robots[k] == f.robots[i]) {
        r.fail(*robots->as_array()->get(i), "failures.robots[" + std::to_string(i) + "]",
               "each robot at most once", std::to_string(f.robots[i]));
      }
    }
  }
  if (f.robots.size() != f.at.size()) {
    const toml::node& where = at != nullptr ? *at : *robots;
    r.fail(where, at != nullptr ? "failures.at" : "failures.robots",
           "as many entries in failures.at as in failures.robots (" +
               std::to_string(f.robots.size()) + ")",
           std::to_string(f.at.size()));
  }
  r.read(t, "rate", "failures", f.rate, 0.0, false, 1.0, true);
  r.read_int(t, "seed", "failures", f.seed, 0);
}

void read_communication(const Reader& r, const toml::table& root, CommunicationSpec& c) {
  const toml::table* t = r.table(root, "communication", "communication");
  if (t == nullptr) return;
  if (const toml::node* node = t->get("range")) {
    // inf (TOML's infinity) is the default, a shared map; otherwise a finite number >= 0.
    const auto* v = node->as_floating_point();
    if (v != nullptr && std::isinf(v->get()) && v->get() > 0) {
      c.range = v->get();
    } else {
      r.read(t, "range", "communication", c.range, 0.0, false);
    }
  }
  r.read(t, "line_of_sight", "communication", c.line_of_sight);
}

void read_metrics(const Reader& r, const toml::table& root, MetricsSpec& m) {
  const toml::table* t = r.table(root, "metrics", "metrics");
  r.read(t, "detail", "metrics", m.detail);
}

Scenario validate(const Context& ctx, const toml::table& root) {
  const Reader r{ctx};
  Scenario s;
  s.source = ctx.source;
  s.name = std::filesystem::path(ctx.source).stem().string();
  r.read(&root, "name", "", s.name);
  r.read(&root, "description", "", s.description);
  r.read_int(&root, "seed", "", s.seed, 0);
  s.layout_seed = s.seed;
  read_field(r, root, s.field);
  read_robots(r, root, s.field, s.robots);
  read_drive(r, root, s.field, s.robots);
  if (s.field.random) {
    // Generated obstacles keep off every cell a robot may start on.
    RandomLayoutSpec& random = *s.field.random;
    for (const auto& digit : s.field.map_starts) {
      if (digit) random.keep_free.push_back(*digit);
    }
    const StartGrid grid = map_grid(s.field);
    for (const StartSpec& start : s.robots.starts) {
      random.keep_free.push_back(start.metric ? grid.cell_at(start.point) : start.cell);
    }
    random.base = s.field.cells;
    random.min_free = s.robots.count;
    generate_layout(s.field, s.layout_seed);
  }
  // Grid fields are checked here; metric fields when discretizer::start_cells rasterizes them.
  if (s.field.has_map()) resolve_starts(s, s.robots.count, map_grid(s.field));
  read_sensing(r, root, s.sensing);
  read_reward(r, root, s.reward);
  read_learner(r, root, s.learner);
  read_physics(r, root, s.physics);
  read_failures(r, root, s);
  read_communication(r, root, s.communication);
  read_metrics(r, root, s.metrics);
  read_noise(r, root, s.noise);
  return s;
}

std::string trim(std::string_view s) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return std::string(s);
}

// Rejects keys with more than limits::kMaxKeyDepth dotted parts and values nested deeper than
// that, before toml++ sees them: it builds (and later destroys) nested tables recursively, so a
// key of 100000 parts would overflow the stack. A light scan: strings and comments are skipped,
// dots count only where a key is expected (line starts, table headers, after '{' or ',' in an
// inline table), brackets and braces count everywhere else.
void check_nesting(std::string_view text, const std::string& source) {
  int line = 1;
  std::size_t line_start = 0;
  bool in_key = true;      // reading a key (or a table header)
  int key_parts = 1;       // dotted parts of the current key
  std::vector<char> nest;  // open '[' and '{' of values
  auto fail = [&](std::size_t i, const std::string& what) {
    throw InputError::message(
        {source, line, static_cast<int>(i - line_start) + 1}, "",
        what + " nested more than " + std::to_string(limits::kMaxKeyDepth) + " levels deep");
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      if (nest.empty()) {
        in_key = true;
        key_parts = 1;
      }
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool triple = text.substr(i, 3) == std::string(3, c);
      const std::size_t open = triple ? 3 : 1;
      std::size_t j = i + open;
      for (; j < text.size(); ++j) {
        if (c == '"' && text[j] == '\\') {
          ++j;
          continue;
        }
        if (text[j] == '\n') {
          if (!triple) break;  // a bad string: toml++ reports it
          ++line;
          line_start = j + 1;
        }
        if (text[j] == c && (!triple || text.substr(j, 3) == std::string(3, c))) break;
      }
      if (j < text.size() && text[j] == c && triple) {
        // Up to two more quotes may end the string ("""a""""" is legal).
        j += 2;
        while (j + 1 < text.size() && text[j + 1] == c) ++j;
      }
      i = j < text.size() && text[j] == '\n' ? j - 1 : std::min(j, text.size());
      continue;
    }
    if (in_key) {
      if (c == '.') {
        if (++key_parts > limits::kMaxKeyDepth) fail(i, "a key");
      } else if (c == '=') {
        in_key = false;
        key_parts = 1;
      } else if (c == '}' && !nest.empty()) {
        nest.pop_back();  // an empty inline table
        in_key = false;
      } else if (c == ']') {
        key_parts = 1;
      }
      continue;
    }
    if (c == '[' || c == '{') {
      nest.push_back(c);
      if (static_cast<int>(nest.size()) > limits::kMaxKeyDepth) fail(i, "a value");
      if (c == '{') {
        in_key = true;
        key_parts = 1;
      }
    } else if ((c == ']' || c == '}') && !nest.empty()) {
      nest.pop_back();
    } else if (c == ',' && !nest.empty() && nest.back() == '{') {
      in_key = true;
      key_parts = 1;
    }
  }
}

// A MovingAI map as a scenario: the map is the field, everything else has its default.
Scenario movingai_scenario(const std::string& text, const std::string& source_name,
                           const std::vector<Override>& overrides) {
  if (text.size() > limits::kMaxFileBytes) {
    throw InputError::message(
        {source_name, 0, 0}, "",
        "the map is larger than " + std::to_string(limits::kMaxFileBytes >> 20) + " MiB");
  }
  const MovingAiMap map = parse_movingai(text, source_name);
  Context ctx{source_name, {}, {}};
  ctx.movingai = &map;
  toml::table root;
  for (const Override& o : overrides) apply_override(ctx, root, o);
  check_unknown_keys(ctx, root);
  return validate(ctx, root);
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  const SourceLocation here{"--set " + text, 0, 0};
  if (eq == std::string::npos) {
    throw InputError(here, "", "KEY=VALUE (e.g. learner.alpha=0.1)", quote(text));
  }
  Override o{trim(std::string_view(text).substr(0, eq)),
             trim(std::string_view(text).substr(eq + 1)), ""};
  if (o.key.empty()) {
    throw InputError(here, "", "a key before '=' (e.g. learner.alpha=0.1)", quote(text));
  }
  return o;
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  const std::string text = read_input_file(path, "scenario");
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".map") return movingai_scenario(text, path, overrides);
  return load_scenario_string(text, path, overrides);
}

Scenario load_scenario_string(const std::string& toml_text, const std::string& source_name,
                              const std::vector<Override>& overrides) {
  if (looks_like_movingai(toml_text)) {
    return movingai_scenario(toml_text, source_name, overrides);
  }
  if (toml_text.size() > limits::kMaxFileBytes) {
    throw InputError::message(
        {source_name, 0, 0}, "",
        "the scenario is larger than " + std::to_string(limits::kMaxFileBytes >> 20) + " MiB");
  }
  check_nesting(toml_text, source_name);
  Context ctx{source_name, toml_text, {}};
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw diag::invalid_toml(e, source_name);
  }
  for (const Override& o : overrides) apply_override(ctx, root, o);
  check_unknown_keys(ctx, root);
  return validate(ctx, root);
}

RobotModel RobotsSpec::model(int robot) const {
  auto resolve = [](Drive drive, double radius, double max_speed, double max_accel,
                    double wheel_base, double max_wheel_speed, double max_wheel_accel) {
    RobotModel m;
    m.drive = drive;
    m.radius = radius;
    m.max_speed = max_speed;
    m.max_accel = max_accel;
    m.wheel_base = wheel_base > 0.0 ? wheel_base : 2.0 * radius;
    m.max_wheel_speed = max_wheel_speed > 0.0 ? max_wheel_speed : max_speed;
    m.max_wheel_accel = max_wheel_accel > 0.0 ? max_wheel_accel : max_accel;
    return m;
  };
  if (groups.empty()) {
    return resolve(drive, radius, max_speed, max_accel, wheel_base, max_wheel_speed,
                   max_wheel_accel);
  }
  const RobotGroup* g = &groups.back();
  int first = 0;
  for (const RobotGroup& group : groups) {
    if (robot < first + group.count) {
      g = &group;
      break;
    }
    first += group.count;
  }
  return resolve(g->drive, g->radius, g->max_speed, g->max_accel, g->wheel_base, g->max_wheel_speed,
                 g->max_wheel_accel);
}

const std::vector<std::string>& known_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    collect_keys(schema(), "", out);
    return out;
  }();
  return keys;
}

}  // namespace fieldcov::core
