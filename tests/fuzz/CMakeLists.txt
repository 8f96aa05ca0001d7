# libFuzzer targets for the scene readers, built from the same sources as Tide with clang and
# -fsanitize=fuzzer,address,undefined. A project of its own because the main build uses g++:
# run.sh configures it with clang++ (the fuzz_readers CTest test does so).
cmake_minimum_required(VERSION 3.22)
project(tide_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

find_package(glm REQUIRED)
find_package(pugixml REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
# The Mitsuba reader loads bitmaps and environment maps through OpenImageIO (texture_io.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# UBSan findings abort like ASan's instead of printing and going on.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The readers and what they call, instrumented for coverage but without libFuzzer's main.
add_library(tide_readers STATIC
  ${ROOT}/host/scene/scene.cpp
  ${ROOT}/host/scene/builtin.cpp
  ${ROOT}/host/scene/materials.cpp
  ${ROOT}/host/scene/obj_loader.cpp
  ${ROOT}/host/scene/ply_loader.cpp
  ${ROOT}/host/scene/serialized_loader.cpp
  ${ROOT}/host/scene/mesh.cpp
  ${ROOT}/host/scene/mitsuba_loader.cpp
  ${ROOT}/host/scene/mitsuba_xml.cpp
  ${ROOT}/host/scene/mitsuba_ignored.cpp
  ${ROOT}/host/scene/mitsuba_plugins.cpp
  ${ROOT}/host/scene/mitsuba_sensor.cpp
  ${ROOT}/host/scene/mitsuba_emitters.cpp
  ${ROOT}/host/scene/mitsuba_textures.cpp
  ${ROOT}/host/scene/spectrum.cpp
  ${ROOT}/host/scene/cie_data.cpp
  ${ROOT}/host/scene/texture_io.cpp
  tinyobj_impl.cpp)
target_include_directories(tide_readers PUBLIC ${ROOT}/host ${ROOT})
target_compile_options(tide_readers PUBLIC -g -O1 ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(tide_readers PUBLIC ${SANITIZE})
target_link_libraries(tide_readers PUBLIC glm::glm pugixml::pugixml assimp::assimp PkgConfig::OIIO
                      ZLIB::ZLIB)

foreach(reader xml obj ply serialized)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE tide_readers)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
