add_executable(tide_bench bench_main.cpp)
target_link_libraries(tide_bench PRIVATE tide_core CLI11::CLI11)
add_executable(tide_sort_bench sort_bench.cpp)
target_link_libraries(tide_sort_bench PRIVATE tide_core CLI11::CLI11)

# Embeds the text file IN (relative to this directory) as the C++ string NAME in a generated
# source, whose path goes into OUT_VAR.
function(tide_embed_text OUT_VAR IN NAME COMMENT)
  set(out ${CMAKE_BINARY_DIR}/generated/${NAME}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${IN} -DOUT=${out} -DNAME=${NAME}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/throughput/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${IN} ${CMAKE_CURRENT_SOURCE_DIR}/throughput/embed_text.cmake
    COMMENT "${COMMENT}")
  set(${OUT_VAR} ${out} PARENT_SCOPE)
endfunction()

# `tide bench throughput` (throughput/throughput.h): linked into the tide executable.
find_package(embree 3 REQUIRED)
find_package(nlohmann_json REQUIRED)
tide_embed_text(TIDE_BENCH_KERNELS throughput/trace_counters.cl kTraceCountersCl
                "Embedding bench kernels")
add_library(tide_throughput STATIC
  throughput/scenes.cpp
  throughput/rays.cpp
  throughput/native.cpp
  throughput/embree.cpp
  throughput/opencl.cpp
  throughput/timing.cpp
  throughput/report.cpp
  throughput/render_profile.cpp
  throughput/pipelines.cpp
  throughput/throughput.cpp
  ${TIDE_BENCH_KERNELS})
target_include_directories(tide_throughput PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tide_throughput PUBLIC tide_core embree nlohmann_json::nlohmann_json)
# The native baseline is the same C++ as everything else here; built for this machine.
target_compile_options(tide_throughput PRIVATE -O3 -march=native -Wall -Wextra)
# GCC calls libm's fminf/fmaxf for std::fmin/fmax (it expands them inline only when NaNs and
# signed zeros need no care), which made the native traversal 2.5x slower than the same code on
# PoCL, whose LLVM expands them inline. The slab and triangle tests never see NaNs (zero
# direction components are replaced, kernels/shared/bvh.h) and no sign of zero decides
# anything, so the native traversal is built to expand them: the hits are checked against
# Embree on every run.
set_source_files_properties(throughput/native.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-ffinite-math-only;-fno-signed-zeros")

# `tide bench peers` (peers/peers.h): Tide against Mitsuba 3 through its Python package, run by
# peers/mitsuba_render.py, embedded here so that the binary runs the driver it was built with.
tide_embed_text(TIDE_PEERS_DRIVER peers/mitsuba_render.py kMitsubaRenderPy
                "Embedding the Mitsuba driver")
add_library(tide_peers STATIC
  peers/image_error.cpp
  peers/image_cache.cpp
  peers/mitsuba.cpp
  peers/report.cpp
  peers/peers.cpp
  ${TIDE_PEERS_DRIVER})
target_include_directories(tide_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tide_peers PUBLIC tide_core nlohmann_json::nlohmann_json)
target_compile_definitions(tide_peers PRIVATE TIDE_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_compile_options(tide_peers PRIVATE -Wall -Wextra)
# `tide bench convergence` (convergence/convergence.h): error against time, linked into tide.
tide_embed_text(TIDE_PLOT_PY convergence/plot.py kConvergencePlotPy
                "Embedding the convergence plot script")
add_library(tide_convergence STATIC
  convergence/configs.cpp
  convergence/reference.cpp
  convergence/report.cpp
  convergence/convergence.cpp
  ${TIDE_PLOT_PY})
target_include_directories(tide_convergence PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tide_convergence PUBLIC tide_core nlohmann_json::nlohmann_json)
target_compile_definitions(tide_convergence PRIVATE
                           TIDE_SOURCE_SCENE_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_compile_options(tide_convergence PRIVATE -Wall -Wextra)

if(BUILD_TESTING)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME bench_throughput_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/throughput/smoke_test.py
                     $<TARGET_FILE:tide> ${CMAKE_CURRENT_BINARY_DIR}/throughput-smoke)
    set_tests_properties(bench_throughput_smoke PROPERTIES TIMEOUT 120 ENVIRONMENT
                         "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;TIDE_CACHE_DIR=${CMAKE_BINARY_DIR}/tide-cache")
    # Runs where Mitsuba is not importable too (it asserts the skip message then):
    # TIDE_PEERS_PYTHON at configure time points it at a Python with Mitsuba (a venv's).
    set(TIDE_PEERS_PYTHON "$ENV{TIDE_PEERS_PYTHON}" CACHE STRING
        "Python with Mitsuba 3 for the bench_peers_smoke test (empty: python3)")
    add_test(NAME bench_peers_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/peers/smoke_test.py
                     $<TARGET_FILE:tide> ${CMAKE_CURRENT_BINARY_DIR}/peers-smoke)
    set_tests_properties(bench_peers_smoke PROPERTIES TIMEOUT 300 ENVIRONMENT
                         "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;TIDE_CACHE_DIR=${CMAKE_BINARY_DIR}/tide-cache;TIDE_PEERS_PYTHON=${TIDE_PEERS_PYTHON}")
    # A tiny run: files, rows, MSE falling with spp, the reference cache hit and rebuilt.
    add_test(NAME bench_convergence_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/convergence/smoke_test.py
                     $<TARGET_FILE:tide> ${CMAKE_CURRENT_BINARY_DIR}/convergence-smoke
                     ${CMAKE_SOURCE_DIR}/scenes/furnace.xml)
    set_tests_properties(bench_convergence_smoke PROPERTIES TIMEOUT 300 ENVIRONMENT
                         "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;TIDE_CACHE_DIR=${CMAKE_BINARY_DIR}/tide-cache")
  endif()
endif()
