# The objik CLI (build/bin/objik) and the experiment drivers.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

file(GLOB OBJIK_CLI_SOURCES CONFIGURE_DEPENDS src/*.cc)
list(REMOVE_ITEM OBJIK_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cc)
if(NOT TARGET objik_render)
  list(REMOVE_ITEM OBJIK_CLI_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/src/view_command.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/src/grasp_decorations.cc)
  list(APPEND OBJIK_CLI_SOURCES src/no_viewer/view_unavailable.cc)
endif()
add_library(objik_cli ${OBJIK_CLI_SOURCES})
target_include_directories(objik_cli PUBLIC include)
target_link_libraries(objik_cli PUBLIC objik_sim PRIVATE CLI11::CLI11
  nlohmann_json::nlohmann_json)
if(TARGET objik_render)
  target_link_libraries(objik_cli PUBLIC objik_render)
endif()

add_executable(objik src/main.cc)
target_link_libraries(objik PRIVATE objik_cli)

if(OBJIK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB OBJIK_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cc)
  add_executable(objik_bench ${OBJIK_BENCH_SOURCES})
  target_link_libraries(objik_bench PRIVATE objik_sim benchmark::benchmark)
endif()
