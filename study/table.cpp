#include "study/table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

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

// The study metrics' columns of results.csv: name and the per-episode value whose mean over a
// trial's evaluation episodes the column holds.
struct DetailColumn {
  const char* name;
  double (*value)(const EpisodeDetail&);
};
constexpr DetailColumn kDetailColumns[] = {
    {"redundant_cells",
     [](const EpisodeDetail& d) { return static_cast<double>(d.redundant_cells); }},
    {"path_length", [](const EpisodeDetail& d) { return d.path_length; }},
    {"idle_steps", [](const EpisodeDetail& d) { return static_cast<double>(d.idle_steps); }},
    {"failed_blocked",
     [](const EpisodeDetail& d) { return static_cast<double>(d.move_failures.blocked); }},
    {"failed_robot",
     [](const EpisodeDetail& d) { return static_cast<double>(d.move_failures.robot); }},
    {"failed_corner",
     [](const EpisodeDetail& d) { return static_cast<double>(d.move_failures.corner); }},
    {"failed_stalled",
     [](const EpisodeDetail& d) { return static_cast<double>(d.move_failures.stalled); }},
    {"failed_timed_out",
     [](const EpisodeDetail& d) { return static_cast<double>(d.move_failures.timed_out); }},
    {"messages", [](const EpisodeDetail& d) { return static_cast<double>(d.messages); }},
    {"bytes", [](const EpisodeDetail& d) { return static_cast<double>(d.bytes); }},
    {"failed_robots", [](const EpisodeDetail& d) { return static_cast<double>(d.failed_robots); }},
    {"lost_cells", [](const EpisodeDetail& d) { return static_cast<double>(d.lost_cells); }},
};

// Which optional column groups a sweep's results have: any trial recording them.
struct ExtraColumns {
  bool detail = false;
  bool turning = false;
};
ExtraColumns extra_columns(const std::vector<TrialRecord>& trials) {
  ExtraColumns x;
  for (const TrialRecord& t : trials) {
    x.detail = x.detail || t.result.detail;
    x.turning = x.turning || t.result.turning;
  }
  return x;
}

std::string extra_header(const ExtraColumns& x) {
  std::string out;
  if (x.detail) {
    for (const DetailColumn& c : kDetailColumns) {
      out += ',';
      out += c.name;
    }
  }
  if (x.turning) out += ",turn_time_s,turn_energy_j";
  return out;
}

// A trial's values of the optional columns (empty fields for a trial without them).
std::string extra_fields(const ExtraColumns& x, const TrialResult& r) {
  std::string out;
  if (x.detail) {
    for (const DetailColumn& c : kDetailColumns) {
      out += ',';
      if (r.detail) {
        out += fmt_number(r.mean_of([&](const EvalEpisode& e) { return c.value(*e.detail); }));
      }
    }
  }
  if (x.turning) {
    out += ',';
    if (r.turning) out += fmt_number(r.mean_of([](const EvalEpisode& e) { return e.turn_time_s; }));
    out += ',';
    if (r.turning) {
      out += fmt_number(r.mean_of([](const EvalEpisode& e) { return e.turn_energy_j; }));
    }
  }
  return out;
}

// "mean ± sd" (population) of `values`, "-" when empty.
std::string mean_sd(const std::vector<double>& values) {
  if (values.empty()) return "-";
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double var = 0.0;
  for (double v : values) var += (v - mean) * (v - mean);
  return fixed(mean, 1) + " ± " + fixed(std::sqrt(var / static_cast<double>(values.size())), 1);
}

// One metric of the study table: its name, whether it is a turning figure (else a study
// metric), and a trial's value (the mean over its evaluation episodes).
struct TableMetric {
  std::string name;
  bool turning = false;
  std::function<double(const TrialResult&)> value;
};

std::vector<TableMetric> table_metrics(const ExtraColumns& x) {
  std::vector<TableMetric> metrics;
  if (x.detail) {
    for (const DetailColumn& c : kDetailColumns) {
      metrics.push_back({c.name, false, [&c](const TrialResult& r) {
                           return r.mean_of(
                               [&c](const EvalEpisode& e) { return c.value(*e.detail); });
                         }});
    }
  }
  if (x.turning) {
    metrics.push_back({"turn_time_s", true, [](const TrialResult& r) {
                         return r.mean_of([](const EvalEpisode& e) { return e.turn_time_s; });
                       }});
  }
  return metrics;
}

// The table of study metrics: per configuration, each metric's per-trial value, then mean ± sd
// over the trials (the seeds).
std::string extra_markdown(const ExtraColumns& x, const std::vector<Configuration>& configs,
                           const std::vector<std::vector<const TrialRecord*>>& by_config) {
  const std::vector<TableMetric> metrics = table_metrics(x);
  std::string out =
      "\nStudy metrics: per evaluation episode (summed over robots), mean ± standard deviation "
      "over the trials.\n\n| # |";
  std::string rule = "|---:|";
  for (const TableMetric& m : metrics) {
    out += ' ';
    out += m.name;
    out += " |";
    rule += "---:|";
  }
  out += '\n';
  out += rule;
  out += '\n';
  for (const Configuration& c : configs) {
    out += "| ";
    out += std::to_string(c.index);
    out += " |";
    for (const TableMetric& m : metrics) {
      std::vector<double> values;
      for (const TrialRecord* t : by_config[static_cast<std::size_t>(c.index)]) {
        if (m.turning ? t->result.turning : t->result.detail) values.push_back(m.value(t->result));
      }
      out += ' ';
      out += mean_sd(values);
      out += " |";
    }
    out += "\n";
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
  const ExtraColumns extra = extra_columns(trials);
  std::string out = "trial,config";
  for (std::size_t k : columns) {
    out += ',';
    out += csv_field(spec.vary[k].key);
  }
  out +=
      ",world,policy,seed,free_cells,bound_counting,bound_parity,steps,completed,coverage,"
      "train_steps_max,train_steps_min,train_steps_avg_after_500,q_states,sim_time_s";
  out += extra_header(extra) + "\n";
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
    out += opt(r.q_states) + "," + opt(r.sim_time_s()) + extra_fields(extra, r) + "\n";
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
  const ExtraColumns extra = extra_columns(trials);
  if (extra.detail || extra.turning) out += extra_markdown(extra, configs, by_config);
  return out;
}

}  // namespace fieldcov::study
