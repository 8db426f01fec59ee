# objik_sim: MuJoCo as the host of the IK layer (adapters, actuation, clips).
# objik_render: the GLFW viewer and offscreen (EGL / OSMesa) rendering.
find_package(mujoco REQUIRED)

file(GLOB OBJIK_SIM_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(objik_sim ${OBJIK_SIM_SOURCES})
target_include_directories(objik_sim PUBLIC include)
target_link_libraries(objik_sim PUBLIC objik_ik mujoco::mujoco)
target_compile_definitions(objik_sim PUBLIC
  OBJIK_SOURCE_DIR="${OBJIK_SOURCE_DIR}")

if(OBJIK_BUILD_VIEWER)
  file(GLOB OBJIK_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cc)
  if(OBJIK_RENDER_SOURCES)
    find_package(glfw3 REQUIRED)
    find_package(OpenGL REQUIRED)  # headers; GL itself is dlopen()ed
    find_package(PNG REQUIRED)
    add_library(objik_render ${OBJIK_RENDER_SOURCES})
    target_include_directories(objik_render PUBLIC include)
    target_link_libraries(objik_render PUBLIC objik_sim
      PRIVATE glfw PNG::PNG ${CMAKE_DL_LIBS})
  endif()
endif()
