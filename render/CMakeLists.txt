find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(ZLIB REQUIRED)  # the fast PNG encoder (render/image.cpp)

fieldcov_module(render
  SOURCES color.cpp figure.cpp font.cpp geometry2d.cpp gl_osmesa.cpp image.cpp raster_canvas.cpp
          renderer.cpp scene_draw.cpp stb_impl.cpp svg.cpp video.cpp
  DEPS fieldcov_core PkgConfig::OSMESA ZLIB::ZLIB)
# stb is third-party code: compiled here once, without the project's warnings.
set_source_files_properties(stb_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
