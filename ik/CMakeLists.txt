# objik_ik: the method (SPEC §3-§8). GLM and Eigen only; never MuJoCo.
file(GLOB OBJIK_IK_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(objik_ik ${OBJIK_IK_SOURCES})
target_include_directories(objik_ik PUBLIC include PRIVATE src)
target_link_libraries(objik_ik PUBLIC glm::glm Eigen3::Eigen)
# glm/gtx headers (quaternion helpers) are "experimental" in GLM 0.9.9
target_compile_definitions(objik_ik PUBLIC GLM_ENABLE_EXPERIMENTAL)
# std::sqrt without the errno branch (nothing here reads errno)
target_compile_options(objik_ik PRIVATE -fno-math-errno)
# The analytic solve is one long dependency chain (ik/src/arm_ik_analytic.cc):
# GCC's scheduling before register allocation, off by default on x86, orders
# it for latency (about 7 % faster in BM_ArmIk/analytic; the same results).
set_source_files_properties(src/arm_ik_analytic.cc PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fschedule-insns>")
