#include "study/table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace fieldcov::study {

namespace {

// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// A Markdown table cell: pipes escaped.
std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

template <class T>
std::string opt(const std::optional<T>& v) {
  if (!v) return "";
  if constexpr (std::is_floating_point_v<T>) {
    return fmt_number(*v);
  } else {
    return std::to_string(*v);
  }
}

// The varied keys that get a column of their own (world and policy always have one).
std::vector<std::size_t> scenario_columns(const SweepSpec& spec) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    if (spec.vary[k].key != "world" && spec.vary[k].key != "policy") out.push_back(k);
  }
  return out;
}

}  // namespace

std::string fmt_number(double v) {
  char buffer[40];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

ConfigStats config_stats(const std::vector<const TrialRecord*>& trials) {
  ConfigStats s;
  s.trials = static_cast<int>(trials.size());
  std::vector<double> steps;
  double parity = 0.0, seconds = 0.0;
  for (const TrialRecord* t : trials) {
    for (const EvalEpisode& e : t->result.episodes) {
      ++s.episodes;
      if (e.completed) {
        ++s.completed;
        steps.push_back(static_cast<double>(e.steps));
      }
    }
    parity += static_cast<double>(t->result.bound_parity);
    seconds += t->result.seconds;
  }
  if (!trials.empty()) {
    s.parity = parity / static_cast<double>(trials.size());
    s.seconds_per_trial = seconds / static_cast<double>(trials.size());
  }
  if (!steps.empty()) {
    double sum = 0.0;
    for (double v : steps) sum += v;
    const double mean = sum / static_cast<double>(steps.size());
    double var = 0.0;
    for (double v : steps) var += (v - mean) * (v - mean);
    s.mean = mean;
    s.sd = std::sqrt(var / static_cast<double>(steps.size()));
    s.min = *std::min_element(steps.begin(), steps.end());
    s.max = *std::max_element(steps.begin(), steps.end());
    if (s.parity > 0) s.ratio = mean / s.parity;
  }
  return s;
}

std::string results_csv(const SweepSpec& spec, const std::vector<Configuration>& configs,
                        const std::vector<TrialRecord>& trials) {
  const std::vector<std::size_t> columns = scenario_columns(spec);
  std::string out = "trial,config";
  for (std::size_t k : columns) {
    out += ',';
    out += csv_field(spec.vary[k].key);
  }
  out +=
      ",world,policy,seed,free_cells,bound_counting,bound_parity,steps,completed,coverage,"
      "train_steps_max,train_steps_min,train_steps_avg_after_500,q_states,sim_time_s\n";
  for (const TrialRecord& t : trials) {
    const Configuration& c = configs[static_cast<std::size_t>(t.config)];
    const TrialResult& r = t.result;
    out += std::to_string(t.index) + "," + std::to_string(t.config);
    for (std::size_t k : columns) {
      out += ',';
      out += csv_field(c.values[k].display);
    }
    out += std::string(",") + world_name(c.world) + "," + policy_name(c.policy) + "," +
           std::to_string(t.seed) + "," + std::to_string(r.free_cells) + "," +
           std::to_string(r.bound_counting) + "," + std::to_string(r.bound_parity) + "," +
           opt(r.steps()) + "," + fmt_number(r.completed()) + "," + fmt_number(r.coverage()) + ",";
    if (r.train) {
      out += std::to_string(r.train->steps_max) + "," + std::to_string(r.train->steps_min) + "," +
             fmt_number(r.train->steps_avg_after_500) + ",";
    } else {
      out += ",,,";
    }
    out += opt(r.q_states) + "," + opt(r.sim_time_s()) + "\n";
  }
  return out;
}

std::string timings_csv(const std::vector<TrialRecord>& trials) {
  std::string out = "trial,config,seed,seconds,train_seconds\n";
  for (const TrialRecord& t : trials) {
    out += std::to_string(t.index) + "," + std::to_string(t.config) + "," + std::to_string(t.seed) +
           "," + fmt_number(t.result.seconds) + "," + fmt_number(t.result.train_seconds) + "\n";
  }
  return out;
}

std::string table_markdown(const SweepSpec& spec, const std::vector<Configuration>& configs,
                           const std::vector<TrialRecord>& trials) {
  const std::vector<std::size_t> columns = scenario_columns(spec);
  std::string out = "# Sweep " + spec.name + "\n\n";
  if (!spec.description.empty()) out += spec.description + "\n\n";
  out += "Scenario `" + spec.scenario_written + "`, " + std::to_string(spec.seeds.size()) +
         (spec.seeds.size() == 1 ? " seed" : " seeds") + " per configuration, " +
         std::to_string(spec.eval_episodes) +
         (spec.eval_episodes == 1 ? " evaluation episode" : " evaluation episodes") + " per trial" +
         (spec.eval_max_steps ? " (cap " + std::to_string(*spec.eval_max_steps) + " steps)" : "") +
         ".\n"
         "Steps: joint steps to full coverage over the completed evaluation episodes, mean ± "
         "standard deviation (population), min, max; ratio: mean / parity bound; time: mean wall "
         "time per trial.\n\n";

  std::vector<std::vector<const TrialRecord*>> by_config(configs.size());
  for (const TrialRecord& t : trials) by_config[static_cast<std::size_t>(t.config)].push_back(&t);

  out += "| # |";
  for (std::size_t k : columns) {
    out += ' ';
    out += md_cell(spec.vary[k].key);
    out += " |";
  }
  out +=
      " world | policy | trials | completed | steps mean ± sd | min | max | parity bound | "
      "mean / parity | time / trial |\n|---:|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---:|";
  out += "---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Configuration& c : configs) {
    const ConfigStats s = config_stats(by_config[static_cast<std::size_t>(c.index)]);
    out += "| " + std::to_string(c.index) + " |";
    for (std::size_t k : columns) {
      out += ' ';
      out += md_cell(c.values[k].display);
      out += " |";
    }
    out += std::string(" ") + world_name(c.world) + " | " + policy_name(c.policy) + " | " +
           std::to_string(s.trials) + " | " + std::to_string(s.completed) + "/" +
           std::to_string(s.episodes) +
           (s.episodes > 0 ? " (" + fixed(100.0 * s.completed / s.episodes, 0) + "%)" : "") + " | ";
    if (s.mean) {
      out += fixed(*s.mean, 1) + " ± " + fixed(*s.sd, 1) + " | " + fixed(*s.min, 0) + " | " +
             fixed(*s.max, 0) + " | ";
    } else {
      out += "- | - | - | ";
    }
    out += fixed(s.parity, 0) + " | " + (s.ratio ? fixed(*s.ratio, 2) : std::string("-")) + " | " +
           fixed(s.seconds_per_trial, 2) + " s |\n";
  }
  return out;
}

}  // namespace fieldcov::study
