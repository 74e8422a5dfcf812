#include "app/replay.h"

#include <sstream>

#include "app/format.h"
#include "core/error.h"
#include "env/world.h"

namespace fieldcov::app {

namespace {

struct Field {
  std::string text;
  int column;  // 1-based column of the field's first character
};

std::vector<Field> split_line(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::string t = line.substr(start, end - start);
    std::size_t lead = 0;
    while (lead < t.size() && (t[lead] == ' ' || t[lead] == '\t')) ++lead;
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.pop_back();
    out.push_back({t.substr(std::min(lead, t.size())), static_cast<int>(start + lead + 1)});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

long parse_positive(const Field& f, const std::string& name, int line, const char* key) {
  long v = 0;
  if (f.text.empty() || f.text.size() > 9 ||
      f.text.find_first_not_of("0123456789") != std::string::npos || (v = std::stol(f.text)) < 1) {
    throw core::InputError({name, line, f.column}, key, "a positive integer", "'" + f.text + "'");
  }
  return v;
}

// Non-blank lines after the header. A valid file gives every step at least one row, so no step
// exceeds it: checking that first keeps a typo such as step 999999999 from allocating a script
// of that length.
long data_rows(const std::string& text) {
  long rows = -1;
  std::istringstream count(text);
  for (std::string l; std::getline(count, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.find_first_not_of(" \t") != std::string::npos) ++rows;
  }
  return rows;
}

// The action of a row's third field, refused with the move set's names when unknown.
env::Action parse_action_field(const Field& f, const std::string& name, int line_no, int actions) {
  const auto action = env::parse_action(f.text, actions);
  if (action) return *action;
  throw core::InputError(
      {name, line_no, f.column}, "action",
      actions == 8 ? "one of left, up, right, down, up_left, up_right, "
                     "down_left, down_right"
                   : "one of left, up, right, down",
      "'" + f.text + "'" +
          (actions == 4 && env::parse_action(f.text, 8) ? " (diagonals need robots.actions = 8)"
                                                        : ""));
}

// Every (step, robot) must have been given (line_of: the line that gave it, 0 when none).
void check_complete(const std::vector<std::vector<int>>& line_of, const std::string& name,
                    int robots) {
  // The first line that gives step `s`, or (for a step with no rows at all) a later step.
  const auto line_of_step = [&](std::size_t s) {
    for (; s < line_of.size(); ++s) {
      int first = 0;
      for (int l : line_of[s]) {
        if (l != 0 && (first == 0 || l < first)) first = l;
      }
      if (first != 0) return first;
    }
    return 0;
  };
  for (std::size_t s = 0; s < line_of.size(); ++s) {
    for (int r = 0; r < robots; ++r) {
      if (line_of[s][r] == 0) {
        throw core::InputError::message({name, line_of_step(s), 1}, "step",
                                        "step " + std::to_string(s + 1) +
                                            " has no action for robot " + std::to_string(r + 1) +
                                            " (every robot needs one row per step)");
      }
    }
  }
}

}  // namespace

ActionScript parse_action_csv(const std::string& text, const std::string& name, int robots,
                              int actions) {
  const long rows = data_rows(text);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  ActionScript script;
  std::vector<std::vector<int>> line_of;  // where each (step, robot) was given
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<Field> f = split_line(line);
    if (!header) {
      if (f.size() != 3 || f[0].text != "step" || f[1].text != "robot" || f[2].text != "action") {
        throw core::InputError({name, line_no, 1}, "header", "'step,robot,action'",
                               "'" + line + "'");
      }
      header = true;
      continue;
    }
    if (f.size() != 3) {
      throw core::InputError({name, line_no, 1}, "row", "3 columns (step,robot,action)",
                             std::to_string(f.size()) + (f.size() == 1 ? " column" : " columns"));
    }
    const long step = parse_positive(f[0], name, line_no, "step");
    const long robot = parse_positive(f[1], name, line_no, "robot");
    if (robot > robots) {
      throw core::InputError({name, line_no, f[1].column}, "robot", "1.." + std::to_string(robots),
                             f[1].text);
    }
    const env::Action action = parse_action_field(f[2], name, line_no, actions);
    if (step > rows) {
      throw core::InputError({name, line_no, f[0].column}, "step",
                             "at most " + std::to_string(rows) + " (the file's row count)",
                             f[0].text);
    }
    if (step > static_cast<long>(script.size())) {
      script.resize(static_cast<std::size_t>(step),
                    std::vector<env::Action>(static_cast<std::size_t>(robots), env::Action::Left));
      line_of.resize(static_cast<std::size_t>(step),
                     std::vector<int>(static_cast<std::size_t>(robots), 0));
    }
    int& seen = line_of[step - 1][robot - 1];
    if (seen != 0) {
      throw core::InputError::message({name, line_no, f[0].column}, "step",
                                      "step " + std::to_string(step) + " robot " +
                                          std::to_string(robot) + " given twice (first on line " +
                                          std::to_string(seen) + ")");
    }
    seen = line_no;
    script[step - 1][robot - 1] = action;
  }
  if (!header)
    throw core::InputError({name, 1, 1}, "header", "'step,robot,action'", "an empty file");
  check_complete(line_of, name, robots);
  return script;
}

namespace {

template <env::CoverageWorld World>
std::string trace_any(const World& world, const ActionScript& script) {
  typename World::State state;
  world.reset(state);
  std::string out = "step,robot,action,col,row,reward,done\n";
  const int n = world.robots();
  for (int i = 0; i < n; ++i) {
    const core::Cell c = world.cell_of(state, i);
    out += "0," + std::to_string(i + 1) + ",," + std::to_string(c.col) + "," +
           std::to_string(c.row) + ",," + (state.done ? "1" : "0") + "\n";
  }
  std::vector<double> rewards(static_cast<std::size_t>(n));
  for (std::size_t s = 0; s < script.size() && !state.done; ++s) {
    const bool done = world.step(state, script[s], rewards);
    for (int i = 0; i < n; ++i) {
      const core::Cell c = world.cell_of(state, i);
      out += std::to_string(s + 1) + "," + std::to_string(i + 1) + "," +
             std::string(env::action_name(script[s][i])) + "," + std::to_string(c.col) + "," +
             std::to_string(c.row) + "," + fmt_double(rewards[i]) + "," + (done ? "1" : "0") + "\n";
    }
  }
  return out;
}

}  // namespace

std::string replay_trace(const env::GridWorld& world, const ActionScript& script) {
  return trace_any(world, script);
}

std::string replay_trace(const env::PhysicsCoverageWorld& world, const ActionScript& script) {
  return trace_any(world, script);
}

}  // namespace fieldcov::app
