add_executable(tide_bench bench_main.cpp)
target_link_libraries(tide_bench PRIVATE tide_core CLI11::CLI11)
add_executable(tide_sort_bench sort_bench.cpp)
target_link_libraries(tide_sort_bench PRIVATE tide_core CLI11::CLI11)

# `tide bench throughput` (throughput/throughput.h): linked into the tide executable.
find_package(embree 3 REQUIRED)
find_package(nlohmann_json REQUIRED)
set(TIDE_BENCH_KERNELS ${CMAKE_BINARY_DIR}/generated/trace_counters_cl.cpp)
add_custom_command(
  OUTPUT ${TIDE_BENCH_KERNELS}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/throughput/trace_counters.cl
          -DOUT=${TIDE_BENCH_KERNELS} -DNAME=kTraceCountersCl
          -P ${CMAKE_CURRENT_SOURCE_DIR}/throughput/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/throughput/trace_counters.cl
          ${CMAKE_CURRENT_SOURCE_DIR}/throughput/embed_text.cmake
  COMMENT "Embedding bench kernels")
add_library(tide_throughput STATIC
  throughput/scenes.cpp
  throughput/rays.cpp
  throughput/native.cpp
  throughput/embree.cpp
  throughput/opencl.cpp
  throughput/timing.cpp
  throughput/report.cpp
  throughput/throughput.cpp
  ${TIDE_BENCH_KERNELS})
target_include_directories(tide_throughput PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tide_throughput PUBLIC tide_core embree nlohmann_json::nlohmann_json)
# The native baseline is the same C++ as everything else here; built for this machine.
target_compile_options(tide_throughput PRIVATE -O3 -march=native -Wall -Wextra)
