#pragma once
// An offscreen OpenGL context behind a small interface: the renderer never names OSMesa, so an
// EGL (or any other) backend can be added here without touching callers.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace fieldcov::render {

/// A rendering failure that is not bad user input (no GL context, no font, ffmpeg failed).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An offscreen RGBA8 colour buffer with a current GL (compatibility profile) context.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes the context current on this thread with a `width` x `height` pixel buffer.
  virtual void bind(int width, int height) = 0;
  /// Finishes drawing and returns the RGBA pixels; row 0 is GL's window row 0 (the bottom).
  virtual const std::uint8_t* finish() = 0;
  /// Buffer width in pixels.
  virtual int width() const = 0;
  /// Buffer height in pixels.
  virtual int height() const = 0;
  /// Backend name and GL renderer string, for logs ("osmesa: llvmpipe ...").
  virtual std::string describe() const = 0;
};

/// Which backend to create.
enum class GlBackend : std::uint8_t { Auto, OsMesa };

/// Creates a context of `width` x `height` pixels; throws RenderError naming the backend and the
/// reason when none can be created.
std::unique_ptr<GlContext> make_gl_context(int width, int height,
                                           GlBackend backend = GlBackend::Auto);

}  // namespace fieldcov::render
