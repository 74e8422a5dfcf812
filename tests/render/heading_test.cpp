// A robot's heading (SceneRobot::has_heading, drawn for differential-drive robots): a line from
// the disc's centre to its rim towards the heading; a robot without one is drawn as before.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "render/font.h"
#include "render/raster_canvas.h"
#include "render/scene.h"

namespace fieldcov::render {
namespace {

Font& font() {
  static Font f;
  return f;
}

Image draw(bool has_heading, double heading) {
  Scene s;
  s.width = 4.0;
  s.height = 4.0;
  s.show_ids = false;
  SceneRobot r{2.0, 2.0, 1.0, 1};
  r.has_heading = has_heading;
  r.heading = heading;
  s.robots.push_back(r);
  return raster_scene(s, 200, 200, font());
}

struct Centroid {
  double x = 0, y = 0;
  int n = 0;
};

// The centroid of the pixels where `a` and `b` differ (`b` empty: of `a`'s pixels unlike its
// corner, the background).
Centroid centroid(const Image& a, const Image* b) {
  Centroid c;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (b ? a.at(x, y) == b->at(x, y) : a.at(x, y) == a.at(0, 0)) continue;
      c.x += x;
      c.y += y;
      ++c.n;
    }
  }
  if (c.n > 0) {
    c.x /= c.n;
    c.y /= c.n;
  }
  return c;
}

TEST(SceneHeading, ALineFromTheCentreTowardsTheHeading) {
  const Image plain = draw(false, 0.0);
  EXPECT_GT(centroid(plain, nullptr).n, 100);  // the disc is drawn
  EXPECT_EQ(centroid(plain, &plain).n, 0);
  EXPECT_EQ(centroid(draw(false, 1.0), &plain).n, 0);  // no heading: the angle is unused
  const Centroid disc = centroid(plain, nullptr);
  const Centroid east = centroid(draw(true, 0.0), &plain);
  ASSERT_GT(east.n, 10);
  EXPECT_GT(east.x, disc.x + 10);  // right of the centre (a radius of about 50 pixels)
  EXPECT_NEAR(east.y, disc.y, 3);
  const Centroid north = centroid(draw(true, std::numbers::pi / 2), &plain);
  ASSERT_GT(north.n, 10);
  EXPECT_LT(north.y, disc.y - 10);  // above: rows count from the top
  EXPECT_NEAR(north.x, disc.x, 3);
}

}  // namespace
}  // namespace fieldcov::render
