# One test binary per layer; every *_test.cc in a folder joins its binary.
find_package(GTest REQUIRED)
include(GoogleTest)

function(objik_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${ARGN})
  target_link_libraries(${name} PRIVATE ${OBJIK_TEST_LIBS_${name}}
    GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "EGL_PLATFORM=surfaceless")
endfunction()

set(OBJIK_TEST_LIBS_objik_ik_tests objik_ik)
objik_test_binary(objik_ik_tests ik)
# the ik tests also test internal helpers (ik/src/*.h) on their own
target_include_directories(objik_ik_tests PRIVATE ${PROJECT_SOURCE_DIR}/ik/src)

set(OBJIK_TEST_LIBS_objik_sim_tests objik_sim)
objik_test_binary(objik_sim_tests sim sim/mujoco_fixture.cc)

if(TARGET objik_render)
  set(OBJIK_TEST_LIBS_objik_render_tests objik_render)
  objik_test_binary(objik_render_tests sim/render sim/mujoco_fixture.cc)
endif()

if(TARGET objik_cli)
  set(OBJIK_TEST_LIBS_objik_exp_tests objik_cli)
  objik_test_binary(objik_exp_tests experiments)
  # the drivers' shared helpers (experiments/src/*.h) are tested on their own
  target_include_directories(objik_exp_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/experiments/src)
endif()
