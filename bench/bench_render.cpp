// Rendering throughput at 640x640 on the paper field with 5 robots: frames rendered to RGBA per
// second (no encoding; target >= 500), PNG encoding (stb's and the figures' fast one), the MP4
// pipe to ffmpeg, and the figures of a train run. The scenes are app/bench_scenes.h's, which
// `fieldcov bench` measures too.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "core/scenario.h"
#include "render/renderer.h"
#include "render/video.h"

namespace {

namespace fr = fieldcov::render;
namespace fb = fieldcov::app::bench;

fieldcov::core::Scenario paper() {
  return fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml");
}

// The render scenes, built once (the benchmark times drawing, not scene building).
const std::vector<fr::Scene>& paper_scenes() {
  static const std::vector<fr::Scene> scenes = [] {
    const fb::RenderScenes source(paper());
    std::vector<fr::Scene> out;
    for (std::size_t i = 0; i < source.states(); ++i) out.push_back(source.scene(i));
    return out;
  }();
  return scenes;
}

void BM_RenderPaperField640(benchmark::State& st) {
  const std::vector<fr::Scene>& scenes = paper_scenes();
  fr::Renderer renderer;
  fr::Image frame;
  std::size_t i = 0;
  for (auto _ : st) {
    renderer.render(scenes[i++ % scenes.size()], fb::kRenderSide, fb::kRenderSide, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  st.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderPaperField640)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Arg 0: stb's encoder (frames); 1: the fast one (train figures).
void BM_EncodePng640(benchmark::State& st) {
  fr::Renderer renderer;
  const fr::Image frame =
      renderer.render(paper_scenes()[10 % paper_scenes().size()], fb::kRenderSide, fb::kRenderSide);
  const auto compression =
      st.range(0) == 0 ? fr::PngCompression::Standard : fr::PngCompression::Fast;
  for (auto _ : st) benchmark::DoNotOptimize(fr::encode_png(frame, compression));
}
BENCHMARK(BM_EncodePng640)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Mp4OfFrames640(benchmark::State& st) {
  const int frames = static_cast<int>(st.range(0));
  const std::vector<fr::Scene>& scenes = paper_scenes();
  fr::Renderer renderer;
  fr::Image frame;
  const auto file = std::filesystem::temp_directory_path() /
                    ("fieldcov-bench-render-" + std::to_string(::getpid()) + ".mp4");
  for (auto _ : st) {
    fr::VideoConfig config;
    config.fps = 30;
    fr::VideoWriter video(file.string(), config);
    for (int i = 0; i < frames; ++i) {
      renderer.render(scenes[static_cast<std::size_t>(i) % scenes.size()], fb::kRenderSide,
                      fb::kRenderSide, frame);
      video.write(frame);
    }
    video.close();
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_Mp4OfFrames640)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1);

// The figures `fieldcov train scenarios/paper-12x12.toml` writes (learning curve PNG and SVG,
// coverage map PNG) with `write`, each time from scratch as a train run does.
void train_figures(benchmark::State& st, void (*write)(fb::TrainedPaperRun&, const std::string&)) {
  fb::TrainedPaperRun run(paper());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fieldcov-bench-figures-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (auto _ : st) write(run, dir.string());
  std::filesystem::remove_all(dir);
}

// As `train` draws them: on the CPU (render::RasterCanvas), a fresh font each time.
void BM_TrainFigures(benchmark::State& st) { train_figures(st, fb::write_figures_of); }
BENCHMARK(BM_TrainFigures)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with a fresh GL renderer (context and font) each time, for comparison.
void BM_TrainFiguresGl(benchmark::State& st) { train_figures(st, fb::write_gl_figures_of); }
BENCHMARK(BM_TrainFiguresGl)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
