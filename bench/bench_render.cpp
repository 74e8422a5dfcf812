// Rendering throughput at 640x640 on the paper field with 5 robots: frames rendered to RGBA per
// second (no encoding; target >= 500), PNG encoding, and the MP4 pipe to ffmpeg.
// `fieldcov bench` prints the same render and MP4 figures.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/grid_scene.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "render/renderer.h"
#include "render/video.h"

namespace {

namespace fr = fieldcov::render;

// Scenes of a 5-robot walk on the paper field: robots shift one cell a frame where they can.
std::vector<fr::Scene> paper_scenes() {
  fieldcov::core::Scenario s =
      fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml");
  s.robots.count = 5;
  const fieldcov::env::GridWorld world(s);
  fieldcov::env::GridState state;
  world.reset(state);
  std::vector<fr::Scene> scenes;
  std::vector<fieldcov::env::Action> act(5);
  std::vector<double> reward(5);
  fieldcov::app::GridSceneOptions options;
  options.sensing_fill = false;  // as in eval videos
  for (int i = 0; i < 64; ++i) {
    for (int r = 0; r < 5; ++r) act[r] = static_cast<fieldcov::env::Action>((i / 3 + r) % 4);
    world.step(state, act, reward);
    options.overlay = {"paper-12x12 · N = 5", "step " + std::to_string(i)};
    scenes.push_back(fieldcov::app::grid_scene(world, state, s.field.cell_size, options));
  }
  return scenes;
}

void BM_RenderPaperField640(benchmark::State& st) {
  const std::vector<fr::Scene> scenes = paper_scenes();
  fr::Renderer renderer;
  fr::Image frame;
  std::size_t i = 0;
  for (auto _ : st) {
    renderer.render(scenes[i++ % scenes.size()], 640, 640, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  st.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderPaperField640)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_EncodePng640(benchmark::State& st) {
  fr::Renderer renderer;
  const fr::Image frame = renderer.render(paper_scenes()[10], 640, 640);
  for (auto _ : st) benchmark::DoNotOptimize(fr::encode_png(frame));
}
BENCHMARK(BM_EncodePng640)->Unit(benchmark::kMillisecond);

void BM_Mp4OfFrames640(benchmark::State& st) {
  const int frames = static_cast<int>(st.range(0));
  const std::vector<fr::Scene> scenes = paper_scenes();
  fr::Renderer renderer;
  fr::Image frame;
  const auto file = std::filesystem::temp_directory_path() / "fieldcov-bench-render.mp4";
  for (auto _ : st) {
    fr::VideoConfig config;
    config.fps = 30;
    fr::VideoWriter video(file.string(), config);
    for (int i = 0; i < frames; ++i) {
      renderer.render(scenes[static_cast<std::size_t>(i) % scenes.size()], 640, 640, frame);
      video.write(frame);
    }
    video.close();
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_Mp4OfFrames640)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
