#include "study/sweep_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "core/io.h"
#include "core/toml_diagnostics.h"

namespace fieldcov::study {

namespace {

constexpr std::array<std::string_view, 8> kTopKeys = {
    "scenario", "seeds", "name", "description", "vary", "set", "eval", "output"};
constexpr std::array<std::string_view, 2> kEvalKeys = {"episodes", "max_steps"};
constexpr std::array<std::string_view, 1> kOutputKeys = {"keep"};
constexpr std::array<std::string_view, 2> kKeepNames = {"qtable", "curves"};
constexpr std::array<std::string_view, 2> kWorlds = {"grid", "physics"};
constexpr std::array<std::string_view, 4> kPolicies = {"qlearning", "random", "frontier",
                                                       "planner"};
constexpr std::array<std::string_view, 2> kLearners = {"paper", "tuned"};

// The shared wording of TOML errors (core/toml_diagnostics.h), so a sweep file and a scenario
// answer the same mistake the same way.
using core::diag::found_text;
using core::diag::toml_string;
using core::diag::value_text;

// "unknown key; did you mean 'x'?"; with nothing close, the keys that are allowed here (a sweep
// file's tables are small enough to list).
std::string unknown_key(std::string_view key, std::span<const std::string_view> names,
                        std::string_view prefix, std::string_view where) {
  std::string text = core::diag::unknown_key(key, names, prefix);
  if (!core::diag::closest(key, names)) {
    text += " (" + std::string(where) + " has " + core::diag::one_of(names) + ")";
  }
  return text;
}

std::string single_quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Canonical TOML text of a value: shortest round-trip numbers, floats always with a point or
// exponent (so they stay floats), inline tables with sorted, quoted keys.
std::string toml_text(const toml::node& node) {
  if (const auto* v = node.as_integer()) return std::to_string(v->get());
  if (const auto* v = node.as_floating_point()) {
    char buffer[40];
    const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v->get());
    std::string text(buffer, r.ptr);
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // n: inf, nan
    return text;
  }
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = node.as_string()) return toml_string(v->get());
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i > 0) out += ", ";
      out += toml_text(*a->get(i));
    }
    return out + "]";
  }
  if (const auto* t = node.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      if (!first) out += ", ";
      first = false;
      out += toml_string(k.str()) + " = " + toml_text(v);
    }
    return out + "}";
  }
  std::ostringstream os;  // dates and times
  if (const auto* v = node.as_date()) os << v->get();
  if (const auto* v = node.as_time()) os << v->get();
  if (const auto* v = node.as_date_time()) os << v->get();
  return os.str();
}

struct Reader {
  std::string path;

  core::SourceLocation where(const toml::source_region& region) const {
    const auto& b = region.begin;
    return {path, static_cast<int>(b.line), static_cast<int>(b.column)};
  }
  core::SourceLocation where(const toml::node& node) const { return where(node.source()); }
  core::SourceLocation where(const toml::key& key) const { return where(key.source()); }

  KeyValue value(const std::string& key, const toml::node& node) const {
    KeyValue v;
    v.key = key;
    v.text = toml_text(node);
    v.display = node.is_string() ? std::string(node.as_string()->get()) : v.text;
    v.where = where(node);
    return v;
  }

  // Checks a value of the sweep's own keys (world, policy, learner).
  void check_special(const std::string& key, const toml::node& node) const {
    if (key == "world") core::diag::choice(node, where(node), key, kWorlds);
    if (key == "policy") core::diag::choice(node, where(node), key, kPolicies);
    if (key == "learner") core::diag::choice(node, where(node), key, kLearners);
  }

  // [vary]: every leaf a non-empty list of distinct values; tables nest dotted keys.
  void read_vary(const toml::table& table, const std::string& prefix,
                 std::vector<std::pair<const toml::node*, VariedKey>>& out) const {
    for (const auto& [k, node] : table) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const auto* sub = node.as_table()) {
        read_vary(*sub, key, out);
        continue;
      }
      const auto* list = node.as_array();
      if (list == nullptr) {
        throw core::InputError(where(node), "vary." + key,
                               "a list of values, e.g. " + key + " = [" + value_text(node) + "]",
                               found_text(node));
      }
      if (list->empty()) {
        throw core::InputError(where(node), "vary." + key, "a non-empty list of values", "[]");
      }
      VariedKey vk;
      vk.key = key;
      vk.where = where(node);
      std::set<std::string> seen;
      for (const toml::node& element : *list) {
        if (prefix.empty()) check_special(key, element);
        KeyValue v = value(key, element);
        if (!seen.insert(v.text).second) {
          throw core::InputError::message(v.where, "vary." + key, "duplicate value " + v.text);
        }
        vk.values.push_back(std::move(v));
      }
      out.emplace_back(&node, std::move(vk));
    }
  }

  // [set]: any value; tables nest dotted keys.
  void read_set(const toml::table& table, const std::string& prefix,
                std::vector<std::pair<const toml::node*, KeyValue>>& out) const {
    for (const auto& [k, node] : table) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const auto* sub = node.as_table()) {  // [set.robots] or robots = {count = 2}
        read_set(*sub, key, out);
        continue;
      }
      if (prefix.empty()) check_special(key, node);
      out.emplace_back(&node, value(key, node));
    }
  }
};

// File order of nodes (toml++ tables iterate in key order).
template <class T>
void sort_by_source(std::vector<std::pair<const toml::node*, T>>& v) {
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    const auto& x = a.first->source().begin;
    const auto& y = b.first->source().begin;
    return std::pair(x.line, x.column) < std::pair(y.line, y.column);
  });
}

}  // namespace

const char* world_name(WorldKind w) { return w == WorldKind::Physics ? "physics" : "grid"; }

const char* policy_name(PolicyKind p) {
  switch (p) {
    case PolicyKind::QLearning:
      return "qlearning";
    case PolicyKind::Random:
      return "random";
    case PolicyKind::Frontier:
      return "frontier";
    default:
      return "planner";
  }
}

SweepSpec parse_sweep(const std::string& path) {
  return parse_sweep_string(core::read_file_bounded(path, core::limits::kMaxFileBytes, "sweep file"),
                            path);
}

SweepSpec parse_sweep_string(const std::string& text, const std::string& path) {
  const Reader r{path};
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw core::diag::invalid_toml(e, path);
  }

  // Unknown keys first, the first in file order.
  {
    std::vector<const toml::key*> unknown;
    for (const auto& [k, node] : root) {
      if (std::find(kTopKeys.begin(), kTopKeys.end(), k.str()) == kTopKeys.end()) {
        unknown.push_back(&k);
      }
    }
    std::sort(unknown.begin(), unknown.end(), [](const toml::key* a, const toml::key* b) {
      return std::pair(a->source().begin.line, a->source().begin.column) <
             std::pair(b->source().begin.line, b->source().begin.column);
    });
    if (!unknown.empty()) {
      const std::string key(unknown.front()->str());
      throw core::InputError::message(r.where(*unknown.front()), key,
                                      unknown_key(key, kTopKeys, "", "a sweep file"));
    }
  }

  SweepSpec spec;
  spec.path = path;
  spec.name = std::filesystem::path(path).stem().string();

  auto string_key = [&](const char* key, std::string& out) -> const toml::node* {
    const toml::node* node = root.get(key);
    if (node == nullptr) return nullptr;
    const auto* s = node->as_string();
    if (s == nullptr) throw core::InputError(r.where(*node), key, "a string", found_text(*node));
    out = s->get();
    return node;
  };

  // scenario
  const toml::node* scenario = string_key("scenario", spec.scenario_written);
  if (scenario == nullptr) {
    throw core::InputError(
        {path, 0, 0}, "scenario",
        "the scenario file to run, e.g. scenario = \"../scenarios/paper-12x12.toml\"",
        "no scenario key");
  }
  spec.scenario_where = r.where(*scenario);
  {
    namespace fs = std::filesystem;
    const fs::path written(spec.scenario_written);
    const fs::path resolved =
        written.is_absolute() ? written : fs::path(path).parent_path() / written;
    spec.scenario_path = resolved.lexically_normal().string();
    std::error_code ec;
    if (spec.scenario_written.empty() || !fs::is_regular_file(resolved, ec)) {
      throw core::InputError(spec.scenario_where, "scenario",
                             "an existing scenario file (relative to the sweep file's folder)",
                             toml_string(spec.scenario_written) + ", which is " +
                                 single_quoted(spec.scenario_path) + ": no such file");
    }
  }
  string_key("name", spec.name);
  string_key("description", spec.description);

  // seeds
  if (const toml::node* node = root.get("seeds")) {
    if (const auto* n = node->as_integer()) {
      if (n->get() < 1 || n->get() > kMaxTrials) {
        throw core::InputError(
            r.where(*node), "seeds",
            "a number of seeds from 1 to " + std::to_string(kMaxTrials) + " or a list of seeds",
            std::to_string(n->get()));
      }
      for (std::int64_t s = 1; s <= n->get(); ++s)
        spec.seeds.push_back(static_cast<std::uint64_t>(s));
    } else if (const auto* list = node->as_array()) {
      if (list->empty()) throw core::InputError(r.where(*node), "seeds", "at least one seed", "[]");
      std::set<std::int64_t> seen;
      for (const toml::node& e : *list) {
        const auto* s = e.as_integer();
        if (s == nullptr || s->get() < 0) {
          throw core::InputError(r.where(e), "seeds", "a seed (an integer >= 0)",
                                 s == nullptr ? found_text(e) : value_text(e));
        }
        if (!seen.insert(s->get()).second) {
          throw core::InputError::message(r.where(e), "seeds",
                                          "duplicate seed " + std::to_string(s->get()));
        }
        spec.seeds.push_back(static_cast<std::uint64_t>(s->get()));
      }
    } else {
      throw core::InputError(r.where(*node), "seeds", "a number of seeds or a list of seeds",
                             found_text(*node));
    }
  } else {
    spec.seeds.push_back(1);
  }

  // vary
  if (const toml::node* node = root.get("vary")) {
    const auto* table = node->as_table();
    if (table == nullptr)
      throw core::InputError(r.where(*node), "vary", "a table ([vary])", found_text(*node));
    std::vector<std::pair<const toml::node*, VariedKey>> keys;
    r.read_vary(*table, "", keys);
    sort_by_source(keys);
    for (auto& [n, vk] : keys) spec.vary.push_back(std::move(vk));
  }

  // set
  if (const toml::node* node = root.get("set")) {
    const auto* table = node->as_table();
    if (table == nullptr)
      throw core::InputError(r.where(*node), "set", "a table ([set])", found_text(*node));
    std::vector<std::pair<const toml::node*, KeyValue>> values;
    r.read_set(*table, "", values);
    sort_by_source(values);
    for (auto& [n, v] : values) {
      const auto dup = std::find_if(spec.vary.begin(), spec.vary.end(),
                                    [&key = v.key](const VariedKey& vk) { return vk.key == key; });
      if (dup != spec.vary.end()) {
        throw core::InputError::message(v.where, "set." + v.key,
                                        "also varied at " + core::format_location(dup->where) +
                                            "; give it in [vary] or in [set], not both");
      }
      spec.set.push_back(std::move(v));
    }
  }

  // eval
  if (const toml::node* node = root.get("eval")) {
    const auto* table = node->as_table();
    if (table == nullptr)
      throw core::InputError(r.where(*node), "eval", "a table ([eval])", found_text(*node));
    for (const auto& [k, v] : *table) {
      const std::string key(k.str());
      if (key == "episodes" || key == "max_steps") {
        const auto* n = v.as_integer();
        const std::int64_t limit = key == "episodes" ? 100000 : std::int64_t{1} << 40;
        if (n == nullptr || n->get() < 1 || n->get() > limit) {
          throw core::InputError(r.where(v), "eval." + key,
                                 "an integer from 1 to " + std::to_string(limit),
                                 n == nullptr ? found_text(v) : value_text(v));
        }
        if (key == "episodes") {
          spec.eval_episodes = static_cast<int>(n->get());
        } else {
          spec.eval_max_steps = n->get();
        }
      } else {
        throw core::InputError::message(r.where(k), "eval." + key,
                                        unknown_key(key, kEvalKeys, "eval", "[eval]"));
      }
    }
  }

  // output
  if (const toml::node* node = root.get("output")) {
    const auto* table = node->as_table();
    if (table == nullptr)
      throw core::InputError(r.where(*node), "output", "a table ([output])", found_text(*node));
    for (const auto& [k, v] : *table) {
      const std::string key(k.str());
      if (key != "keep") {
        throw core::InputError::message(r.where(k), "output." + key,
                                        unknown_key(key, kOutputKeys, "output", "[output]"));
      }
      const auto* list = v.as_array();
      if (list == nullptr) {
        throw core::InputError(r.where(v), "output.keep",
                               "a list of artifacts to keep per trial, e.g. keep = [\"qtable\", "
                               "\"curves\"]",
                               found_text(v));
      }
      for (const toml::node& element : *list) {
        const std::size_t which = core::diag::choice(element, r.where(element), "output.keep",
                                                     kKeepNames);
        bool& flag = which == 0 ? spec.keep_qtable : spec.keep_curves;
        if (flag) {
          throw core::InputError::message(r.where(element), "output.keep",
                                          "duplicate value " + toml_text(element));
        }
        flag = true;
      }
    }
  }

  std::int64_t trials = static_cast<std::int64_t>(spec.seeds.size());
  for (const VariedKey& vk : spec.vary) {
    trials *= static_cast<std::int64_t>(vk.values.size());
    if (trials > kMaxTrials) {
      throw core::InputError(vk.where, "vary." + vk.key,
                             "at most " + std::to_string(kMaxTrials) + " trials in all",
                             "more (configurations x seeds)");
    }
  }
  return spec;
}

std::vector<Configuration> configurations(const SweepSpec& spec) {
  std::size_t count = 1;
  for (const VariedKey& vk : spec.vary) count *= vk.values.size();
  std::vector<Configuration> out;
  out.reserve(count);
  for (std::size_t index = 0; index < count; ++index) {
    Configuration c;
    c.index = static_cast<int>(index);
    // Mixed radix, the last varied key changing fastest.
    std::size_t rest = index;
    c.values.resize(spec.vary.size());
    for (std::size_t k = spec.vary.size(); k-- > 0;) {
      const auto& values = spec.vary[k].values;
      c.values[k] = values[rest % values.size()];
      rest /= values.size();
    }
    std::vector<const KeyValue*> all;
    for (const KeyValue& v : spec.set) all.push_back(&v);
    for (const KeyValue& v : c.values) all.push_back(&v);
    for (const KeyValue* v : all) {
      if (v->key == "world") {
        c.world = v->display == "physics" ? WorldKind::Physics : WorldKind::Grid;
      } else if (v->key == "policy") {
        const auto p = std::find(kPolicies.begin(), kPolicies.end(), v->display);
        c.policy = static_cast<PolicyKind>(p - kPolicies.begin());
      } else if (v->key == "learner") {
        c.learner = *learner::parse_learner_name(v->display);  // checked when parsed
      } else {
        c.overrides.push_back({v->key, v->text, core::format_location(v->where)});
      }
    }
    std::stable_sort(
        c.overrides.begin(), c.overrides.end(),
        [](const core::Override& a, const core::Override& b) { return a.key < b.key; });
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace fieldcov::study
