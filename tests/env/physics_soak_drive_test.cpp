// The reduced physics soak (bench/physics_soak.h) with issue 15's robots: differential robots with
// every kind of noise, and a mixed fleet of holonomic and smaller differential robots with noise,
// on map, metric and generated fields with 1 to 32 robots: no robot leaves the field, enters an
// obstacle or gets a NaN pose, heading or estimate.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/physics_soak.h"
#include "core/io.h"

namespace fieldcov::soak {
namespace {

std::string library(const std::string& name) {
  return std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/" + name + ".toml";
}

TEST(PhysicsSoakDrive, DifferentialAndMixedNoisyRobotsStayInside) {
  std::vector<Field> fields;
  for (const char* name : {"paper-12x12", "movingai-garden", "pond"}) {
    fields.push_back({name, core::read_file(library(name), "scenario"), library(name)});
  }
  fields.push_back(generated_field("maze", 24));
  Counts all;
  std::uint64_t seed = 21;
  for (const Variant variant : {Variant::DifferentialNoisy, Variant::MixedNoisy}) {
    for (const Field& field : fields) {
      for (const int robots : {1, 6, 32}) {
        SCOPED_TRACE(field.name + " " + variant_name(variant) + " " + std::to_string(robots));
        const core::Scenario s = with_team(field.text, field.path, robots, ++seed, variant);
        ASSERT_TRUE(s.noise.any());
        ASSERT_FALSE(s.robots.uniform_holonomic());
        const env::PhysicsCoverageWorld world(s);
        if (variant == Variant::MixedNoisy && robots > 1) {
          EXPECT_EQ(s.robots.model(0).drive, core::Drive::Holonomic);
          EXPECT_EQ(s.robots.model(robots - 1).drive, core::Drive::Differential);
          EXPECT_LT(s.robots.model(robots - 1).radius, s.robots.model(0).radius);
        }
        const Counts c = soak_world(world, 120, 30, seed);
        EXPECT_GE(c.primitives, 120);
        EXPECT_GT(c.checks, c.primitives);
        EXPECT_EQ(c.outside, 0);
        EXPECT_EQ(c.inside, 0);
        EXPECT_EQ(c.lost, 0);
        all.add(c);
      }
    }
  }
  EXPECT_GT(all.wall_contacts, 0);
  EXPECT_LT(all.max_overlap, kOverlapTolerance / 2);
}

}  // namespace
}  // namespace fieldcov::soak
