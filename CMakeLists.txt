# ObjIK: object-based inverse kinematics on a MuJoCo-simulated humanoid.
cmake_minimum_required(VERSION 3.22)
project(objik VERSION 0.1.0 LANGUAGES C CXX)

option(OBJIK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OBJIK_BUILD_VIEWER "Build the GLFW viewer and offscreen rendering" ON)
option(OBJIK_BUILD_BENCH "Build objik_bench (Google Benchmark)" ON)
option(OBJIK_SANITIZE "Build with AddressSanitizer + UBSan" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)
if(OBJIK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the scenes live, so binaries and tests find them from any directory.
set(OBJIK_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

find_package(glm REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_subdirectory(ik)
add_subdirectory(sim)
add_subdirectory(experiments)
if(OBJIK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
