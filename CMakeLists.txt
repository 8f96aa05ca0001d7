cmake_minimum_required(VERSION 3.22)
project(tide VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(OpenCL REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake config for it names /usr/include/opencv4,
# which exists only with the (large) OpenCV headers installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(pugixml REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)

# Kernels are embedded at build time (cmake/embed_kernels.cmake); TIDE_KERNEL_DIR loads them
# from disk instead while developing.
file(GLOB_RECURSE TIDE_KERNEL_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/kernels/*.cl ${CMAKE_SOURCE_DIR}/kernels/*.h ${CMAKE_SOURCE_DIR}/kernels/*.inc)
set(TIDE_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp)
add_custom_command(
  OUTPUT ${TIDE_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR}/kernels -DOUT=${TIDE_EMBEDDED}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  DEPENDS ${TIDE_KERNEL_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  COMMENT "Embedding OpenCL kernels")

add_library(tide_core STATIC
  host/cl/device.cpp
  host/cl/program.cpp
  host/cl/kernel_cache.cpp
  host/bvh/bvh.cpp
  host/scene/scene.cpp
  host/scene/preview.cpp
  host/scene/builtin.cpp
  host/scene/materials.cpp
  host/scene/mesh.cpp
  host/scene/rough_coat.cpp
  host/scene/serialized_loader.cpp
  host/scene/obj_loader.cpp
  host/scene/ply_loader.cpp
  host/scene/mitsuba_loader.cpp
  host/scene/mitsuba_xml.cpp
  host/scene/mitsuba_ignored.cpp
  host/scene/mitsuba_plugins.cpp
  host/scene/mitsuba_sensor.cpp
  host/scene/mitsuba_emitters.cpp
  host/scene/mitsuba_textures.cpp
  host/scene/spectrum.cpp
  host/scene/cie_data.cpp
  host/scene/texture_io.cpp
  host/scene/device_scene.cpp
  host/scene/light_bvh.cpp
  host/render/wavefront.cpp
  host/render/megakernel.cpp
  host/render/sort_keys.cpp
  host/render/film.cpp
  host/render/image_io.cpp
  host/render/render.cpp
  host/render/memory_budget.cpp
  host/render/image_error.cpp
  host/render/z_test.cpp
  ${TIDE_EMBEDDED})
target_include_directories(tide_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR})
target_compile_definitions(tide_core PUBLIC
  CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS
  TIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(tide_core PUBLIC OpenCL::OpenCL glm::glm PkgConfig::OIIO
                      Threads::Threads tinyobjloader::tinyobjloader pugixml::pugixml
                      assimp::assimp ZLIB::ZLIB)
target_compile_options(tide_core PRIVATE -Wall -Wextra)

# The render options' table (host/app/render_args.h) and the checks of numeric options
# (host/app/option_values.h), for tide and for the tests of the table.
add_library(tide_render_args STATIC host/app/render_args.cpp host/app/option_values.cpp
                                    host/app/app_util.cpp host/app/partial.cpp)
target_link_libraries(tide_render_args PUBLIC tide_core CLI11::CLI11)
target_compile_options(tide_render_args PRIVATE -Wall -Wextra)

add_executable(tide host/app/main.cpp host/app/render_job.cpp host/app/cmd_render.cpp
                    host/app/cmd_info.cpp host/app/cmd_merge.cpp host/app/cmd_compare.cpp
                    host/app/cmd_batch.cpp host/app/cmd_bench.cpp host/app/output_check.cpp)
find_package(nlohmann_json REQUIRED)
# tide_throughput: bench/throughput (bench/CMakeLists.txt), behind `tide bench throughput`.
# tide_peers: bench/peers, behind `tide bench peers`.
target_link_libraries(tide PRIVATE tide_core tide_render_args tide_throughput tide_peers tide_convergence CLI11::CLI11
                      nlohmann_json::nlohmann_json)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
