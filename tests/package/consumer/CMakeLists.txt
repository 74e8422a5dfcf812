# A project outside fieldcov that uses its installed package (tests/package/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
project(fieldcov_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fieldcov REQUIRED)
message(STATUS "fieldcov ${fieldcov_VERSION} found in ${fieldcov_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fieldcov::fieldcov)
