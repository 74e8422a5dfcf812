find_package(box2d REQUIRED)
fieldcov_module(physics
  SOURCES static_geometry.cpp controller.cpp world.cpp
  DEPS fieldcov_discretizer box2d::box2d)
