// The physics soak (docs/soak.md): uniformly random motion primitives in the physics world on
// every library scenario (scenarios/, scenarios/large/) and on generated fields of each
// `[field.random]` kind, each with teams of 1 to 64 robots placed at random, checking after every
// joint step that no robot is outside the field, inside an obstacle or lost (bench/physics_soak.h).
// Every field and team runs three robot variants: today's holonomic robots, differential robots
// with every kind of noise, and a mixed fleet (holonomic and smaller differential robots) with
// noise (issue 15).
//
//   physics_soak [--primitives N] [--seed S] [--episode-steps K] [--root DIR]
//
// --primitives: about how many primitives in all (default 1000000), shared equally by the runs
// (field x team size x variant); --episode-steps: joint steps before a reset (default 200); --root:
// the source folder holding scenarios/ (default: the one this binary was built from). Prints one
// Markdown row per field and the totals; exits 1 when any count is not zero.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/physics_soak.h"
#include "core/io.h"

namespace {

namespace fs = std::filesystem;
using fieldcov::soak::Counts;
using fieldcov::soak::Field;

constexpr int kTeams[] = {1, 2, 4, 8, 16, 32, 64};

std::vector<Field> library_fields(const fs::path& root) {
  std::vector<Field> out;
  for (const char* folder : {"scenarios", "scenarios/large"}) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(root / folder)) {
      if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      const std::string name =
          (std::string(folder) == "scenarios" ? "" : "large/") + p.stem().string();
      out.push_back({name, fieldcov::core::read_file(p.string(), "scenario"), p.string()});
    }
  }
  return out;
}

std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f %%", 100.0 * share);
  return buf;
}

void print_row(const std::string& field, const std::string& drive, const std::string& cells,
               const std::string& teams, const Counts& c) {
  const auto ll = [](std::int64_t v) { return static_cast<long long>(v); };
  std::printf(
      "| %s | %s | %s | %s | %lld | %lld | %lld | %lld | %lld | %lld | %.1f | %lld | %lld | %lld | "
      "%lld "
      "| %.1f mm | %s | %s |\n",
      field.c_str(), drive.c_str(), cells.c_str(), teams.c_str(), ll(c.primitives),
      ll(c.joint_steps), ll(c.episodes), ll(c.failed), ll(c.wall_contacts), ll(c.robot_contacts),
      c.seconds, ll(c.checks), ll(c.outside), ll(c.inside), ll(c.lost), 1000.0 * c.min_gap_m,
      percent(c.max_overlap).c_str(), percent(c.max_robot_overlap).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t total = 1000000;
  std::uint64_t seed = 1;
  int episode_steps = 200;
  std::string root = FIELDCOV_SOURCE_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--primitives" && has_value) {
      total = std::atoll(argv[++i]);
    } else if (a == "--seed" && has_value) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--episode-steps" && has_value) {
      episode_steps = std::atoi(argv[++i]);
    } else if (a == "--root" && has_value) {
      root = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: physics_soak [--primitives N] [--seed S] [--episode-steps K] "
                   "[--root DIR]\n");
      return 2;
    }
  }
  if (total < 1 || episode_steps < 1) {
    std::fprintf(stderr, "physics_soak: --primitives and --episode-steps must be positive\n");
    return 2;
  }

  std::vector<Field> fields = library_fields(root);
  for (const std::string& kind : fieldcov::soak::generated_kinds()) {
    for (int side : {24, 64, 128}) fields.push_back(fieldcov::soak::generated_field(kind, side));
  }
  constexpr fieldcov::soak::Variant kVariants[] = {fieldcov::soak::Variant::Holonomic,
                                                   fieldcov::soak::Variant::DifferentialNoisy,
                                                   fieldcov::soak::Variant::MixedNoisy};
  const std::int64_t runs =
      static_cast<std::int64_t>(fields.size()) * std::size(kTeams) * std::size(kVariants);
  const std::int64_t per_run = (total + runs - 1) / runs;

  std::printf(
      "| field | robots' drive | cells | robots | primitives | joint steps | episodes | failed | "
      "wall "
      "contacts | robot contacts | seconds | robot checks | outside | inside | lost | closest to a "
      "wall | "
      "deepest overlap | deepest robot overlap |\n");
  std::printf(
      "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  Counts all;
  std::uint64_t run_seed = seed;
  for (const Field& field : fields) {
    for (const fieldcov::soak::Variant variant : kVariants) {
      Counts counts;
      std::string teams;
      std::string cells;
      for (int robots : kTeams) {
        ++run_seed;
        try {
          const fieldcov::core::Scenario s =
              fieldcov::soak::with_team(field.text, field.path, robots, run_seed, variant);
          const fieldcov::env::PhysicsCoverageWorld world(s);
          cells = std::to_string(world.map().cols) + " x " + std::to_string(world.map().rows);
          counts.add(fieldcov::soak::soak_world(world, per_run, episode_steps, run_seed));
          teams += (teams.empty() ? "" : ", ") + std::to_string(robots);
        } catch (const fieldcov::core::InputError& e) {
          // The field cannot hold this many robots (or this kind at this size): say so and go on.
          std::fprintf(stderr, "physics_soak: %s with %d robots skipped: %s\n", field.name.c_str(),
                       robots, e.what());
        }
      }
      print_row(field.name, fieldcov::soak::variant_name(variant), cells, teams, counts);
      std::fflush(stdout);
      all.add(counts);
    }
  }
  print_row("**all " + std::to_string(fields.size()) + " fields**", "all three", "", "1 to 64",
            all);
  std::printf(
      "\n(closest to a wall: the smallest gap between a robot disc and the static geometry, "
      "negative for an overlap; overlaps as a share of the robot radius; a robot counts as inside "
      "an obstacle beyond %s)\n",
      percent(fieldcov::soak::kOverlapTolerance).c_str());
  return all.clean() ? 0 : 1;
}
