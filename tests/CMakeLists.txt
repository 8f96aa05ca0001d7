find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tide_tests test_util.cpp shared_test.cpp program_test.cpp bvh_test.cpp
                          brdf_test.cpp render_test.cpp light_test.cpp estimator_test.cpp
                          obj_test.cpp mitsuba_test.cpp plugins_test.cpp ply_test.cpp scenes_test.cpp serialized_test.cpp
                          reference_test.cpp image_io_test.cpp hard_test.cpp
                          megakernel_test.cpp perturb_test.cpp principled_test.cpp
                          sobol_test.cpp options_test.cpp)
target_compile_definitions(tide_tests PRIVATE TIDE_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels"
                                             TIDE_SCENE_DIR="${CMAKE_SOURCE_DIR}/scenes"
                                             TIDE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references")
target_link_libraries(tide_tests PRIVATE tide_core tide_render_args GTest::gtest_main)

# PoCL's and Tide's kernel caches inside the build tree, so test runs never share state with a
# user's caches.
set(TIDE_TEST_ENV "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache"
                  "TIDE_CACHE_DIR=${CMAKE_BINARY_DIR}/tide-cache")

# A quick subset, label `quick` (`ctest -L quick`): the unit tests of the shared headers, the
# loaders and image I/O, a device BVH test, the BRDF weight test and its controls, a BRDF
# chi-square of one case per model and its control (the lecture's Phong density), determinism,
# a few small analytic renders, one reference scene (the Cornell box), the scene/reference
# list, and below the CLI's cheap tests and its bad-input test. Plain `ctest` runs everything.
# The binary is listed twice, with the patterns and without them, so every test is registered
# once.
set(TIDE_QUICK_TESTS
    # shared headers, program building, the BVH
    "Frame.*" "Watertight.*" "OffsetRayOrigin.*" "Rng.*" "Sampling.*" "Sphere.*"
    "SphericalTriangle.*" "Program.*" "KernelCache.CorruptEntriesAreRebuilt" "BvhBuild.*"
    "BvhDevice.ClosedMeshesLetNoRayEscapeFromInside"
    # BRDFs
    "FastMath.*" "PrincipledValues.*" "BrdfChiSquare.SamplesFollowPdfOneCasePerModel"
    "BrdfChiSquare.RejectsTheLecturesPhongDensity" "BrdfConsistency.*" "BrdfReciprocity.*"
    # renders: determinism, analytic answers, one reference scene
    "Determinism.SameSeedSameBitsWhateverThePoolSize"
    "Determinism.SplitSampleRangesMergeToTheSameBits" "Cornell.*" "Albedo/Furnace.*"
    "Camera.NearClipCutsAwayAnOccluder" "Camera.CropWindowMustFitTheFilm"
    "Estimators.CosineAndUniformHemisphereAgree" "EnvironmentMap.*"
    "LightPick.ContributionFrequenciesMatchTheirProbability" "Megakernel.RefusesASortMode"
    "Sobol.DimensionsZeroAndOneAreSobols" "Sobol.PointIsTheScrambledSobolPoint"
    "Sobol.OpenCLGivesTheCppValues" "ReferencesList.*" "PathPool.*"
    "Scenes/References.RenderMatchesTheReference/cornell_box"
    # loaders and image files
    "ObjLoader.*" "Mitsuba*" "PlyLoader.*" "ImageIo.*"
    "HardGeometry.NanVertexIsRejectedAtLoadNamingFileAndLine")
list(JOIN TIDE_QUICK_TESTS ":" TIDE_QUICK_FILTER)
gtest_discover_tests(tide_tests TEST_FILTER "${TIDE_QUICK_FILTER}" TEST_LIST tide_quick_tests
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(tide_tests TEST_FILTER "-${TIDE_QUICK_FILTER}" TEST_LIST tide_other_tests
                     DISCOVERY_TIMEOUT 60)
# Their properties are set by a file that CTest reads after the discovered lists: through
# gtest_discover_tests' PROPERTIES, a list value loses all but its first element (ENVIRONMENT
# kept POCL_CACHE_DIR and dropped TIDE_CACHE_DIR, and a LABELS after it was lost too).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/tide_tests_properties.cmake
     "if(tide_quick_tests OR tide_other_tests)
  set_tests_properties(\${tide_quick_tests} \${tide_other_tests}
                       PROPERTIES ENVIRONMENT \"${TIDE_TEST_ENV}\")
endif()
if(tide_quick_tests)
  set_tests_properties(\${tide_quick_tests} PROPERTIES LABELS quick)
endif()
# The BRDF tests build the same programs: one test at a time, so that with empty kernel caches
# the first compiles them and the others load them, rather than all compiling at once. Their
# chain (about 10 minutes cold) is the suite's longest: a COST starts it first where CTest has
# no timings of its own yet (a fresh build, CI).
foreach(t IN LISTS tide_quick_tests tide_other_tests)
  if(t MATCHES \"^(Brdf|FastMath)\")
    set_tests_properties(\${t} PROPERTIES RESOURCE_LOCK tide_brdf_programs COST 1000)
  endif()
endforeach()
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/tide_tests_properties.cmake)
# Each pattern above still matches a test (a renamed test must not leave the subset silently).
add_test(NAME quick_subset_patterns
         COMMAND ${CMAKE_COMMAND} -DTESTS=$<TARGET_FILE:tide_tests> -DPATTERNS=${TIDE_QUICK_FILTER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_patterns.cmake)
set_tests_properties(quick_subset_patterns PROPERTIES LABELS quick)

# tide info and tide render on the OBJ demo scene in scenes/.
add_test(NAME cli_info_obj COMMAND tide info ${CMAKE_SOURCE_DIR}/scenes/obj-demo.obj)
set_tests_properties(cli_info_obj PROPERTIES PASS_REGULAR_EXPRESSION
                     "14 triangles, 0 spheres, 3 materials.*2 emissive triangles.*shade_lambert shade_phong")
add_test(NAME cli_render_obj
         COMMAND tide render ${CMAKE_SOURCE_DIR}/scenes/obj-demo.obj --spp 2 --width 32 --height 24
                 --out ${CMAKE_CURRENT_BINARY_DIR}/obj-demo.exr)
# A PLY mesh (ASCII, with normals and uv): tide info on the file, tide render on the Mitsuba
# scene that lights it (the file alone has no light).
add_test(NAME cli_info_ply COMMAND tide info ${CMAKE_SOURCE_DIR}/scenes/ply-demo.ply)
set_tests_properties(cli_info_ply PROPERTIES PASS_REGULAR_EXPRESSION
                     "80 triangles, 0 spheres, 1 materials.*features: shading normals.*shade_lambert")
add_test(NAME cli_render_ply
         COMMAND tide render ${CMAKE_SOURCE_DIR}/scenes/ply-demo.xml -D spp=1 --width 16 --height 16
                 --out ${CMAKE_CURRENT_BINARY_DIR}/ply-demo.exr)
set_tests_properties(cli_render_ply PROPERTIES PASS_REGULAR_EXPRESSION "16x16, 1.00 spp")
# A Mitsuba scene through the CLI, its sample count from -D (the sampler's $spp).
add_test(NAME cli_render_xml
         COMMAND tide render ${CMAKE_SOURCE_DIR}/scenes/cornell-box.xml -D spp=3 --width 16
                 --height 16 --out ${CMAKE_CURRENT_BINARY_DIR}/cornell-xml.exr)
set_tests_properties(cli_render_xml PROPERTIES PASS_REGULAR_EXPRESSION "16x16, 3.00 spp")
set_tests_properties(cli_info_obj cli_render_obj cli_info_ply cli_render_ply cli_render_xml
                     PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}")

add_test(NAME cli_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:tide>)
set_tests_properties(cli_bad_input PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}")
set_tests_properties(cli_info_obj cli_info_ply cli_render_xml cli_bad_input PROPERTIES LABELS quick)

# Outputs that cannot be written (missing or read-only directory, no OpenImageIO writer) fail
# before any kernel build: tide render (--out, --checkpoint), merge -o, compare --diff and every
# job of tide batch before the first starts. The script uses kernel caches of its own.
add_test(NAME cli_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs.sh $<TARGET_FILE:tide>)

# A bare mesh (scenes/ply-demo.ply alone) in the preview light (in the EXR: lit parts merge,
# lit and unlit ones do not), black with --no-preview-light and a warning; the warning for an
# XML scene without an emitter; no light and no warning for obj-demo.obj (emissive MTL).
add_test(NAME cli_preview
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_preview.sh $<TARGET_FILE:tide> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_preview PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}")

# libFuzzer targets for the XML, OBJ and PLY readers (tests/fuzz, built with clang++ by run.sh),
# 20 s each from a seed corpus of scenes/: any crash, sanitizer report, leak or hang fails.
find_program(TIDE_FUZZ_CXX NAMES clang++-14 clang++)
if(TIDE_FUZZ_CXX)
  add_test(NAME fuzz_readers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fuzz 12)
  set_tests_properties(fuzz_readers PROPERTIES ENVIRONMENT "TIDE_FUZZ_CXX=${TIDE_FUZZ_CXX}"
                       TIMEOUT 900)
else()
  message(WARNING "clang++ not found: the fuzz_readers test is not registered")
endif()

# The README's plugin list is the loader's table (tide plugins).
add_test(NAME readme_plugins
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_plugins.sh $<TARGET_FILE:tide>
                 ${CMAKE_SOURCE_DIR}/README.md)
set_tests_properties(readme_plugins PROPERTIES LABELS quick)

add_test(NAME cli_cache_race
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_cache_race.sh $<TARGET_FILE:tide>
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_cache_race PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}")

# Every stage kernel vectorized by PoCL, but the exceptions listed (with reasons) in the script.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME vectorizer_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vectorizer_check.py
                   $<TARGET_FILE:tide> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(vectorizer_check PROPERTIES TIMEOUT 600)
else()
  message(WARNING "python3 not found: the vectorizer check is not registered")
endif()

find_program(OCLGRIND oclgrind)
if(OCLGRIND)
  add_test(NAME oclgrind_memory_safety
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oclgrind_check.sh ${OCLGRIND}
                   $<TARGET_FILE:tide> $<TARGET_FILE:tide_tests> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(oclgrind_memory_safety PROPERTIES TIMEOUT 1200)
else()
  message(WARNING "oclgrind not found: the memory-safety test is not registered")
endif()

# Partial renders: --samples and tide merge, --resume (after a time limit and after SIGTERM),
# checkpoints, merge's refusals, tide compare's exit codes; all bit for bit.
add_test(NAME cli_partial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_partial.sh $<TARGET_FILE:tide>)
set_tests_properties(cli_partial PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}" TIMEOUT 300)

# tide batch: good and bad jobs, the report, the exit status; jobs bitwise like tide render.
add_test(NAME cli_batch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_batch.sh $<TARGET_FILE:tide>)
set_tests_properties(cli_batch PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}" TIMEOUT 300)

# --memory: the pool within the budget, the sizes reported, errors naming the sizes.
add_test(NAME cli_memory COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_memory.sh $<TARGET_FILE:tide>)
set_tests_properties(cli_memory PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}")

# Split renders on existing engines, for real: GNU parallel, and a single-node Slurm cluster
# (munged, slurmctld, slurmd on loopback, started and stopped by the test). Skipped (exit 77)
# when GNU parallel or slurm-wlm and munge are not installed.
add_test(NAME cli_parallel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_parallel.sh $<TARGET_FILE:tide>
                                   ${CMAKE_SOURCE_DIR})
add_test(NAME cli_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_slurm.sh $<TARGET_FILE:tide>
                                ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_parallel cli_slurm PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}"
                     SKIP_RETURN_CODE 77 TIMEOUT 120)

# Mitsuba's render test (tests/mitsuba/README.md): one test per line of tests/mitsuba/cases.txt,
# label `mitsuba`, and mitsuba_refs_list: a reference for every case and no orphan reference.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/cases.txt tide_mitsuba_lines)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/cases.txt)
set(tide_mitsuba_tests mitsuba_refs_list)
foreach(line IN LISTS tide_mitsuba_lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  separate_arguments(words UNIX_COMMAND "${line}")
  list(GET words 0 name)
  add_test(NAME mitsuba_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/run_case.sh $<TARGET_FILE:tide>
                   ${CMAKE_SOURCE_DIR} ${words})
  list(APPEND tide_mitsuba_tests mitsuba_${name})
endforeach()
add_test(NAME mitsuba_refs_list COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/check_refs.sh)
set_tests_properties(${tide_mitsuba_tests} PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}"
                     LABELS mitsuba TIMEOUT 600)

# scripts/bundle.sh and scripts/device-check.sh (docs/gpu.md), label `bundle`: a bundle with
# small references, run from a copy outside the build tree with an empty environment, and
# device-check on it (here without a GPU: on PoCL, exit 3). Skipped (77) without gcc, binutils,
# xz or oiiotool.
add_test(NAME bundle_device_check
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bundle_check.sh $<TARGET_FILE:tide> ${CMAKE_SOURCE_DIR})
set_tests_properties(bundle_device_check PROPERTIES ENVIRONMENT "${TIDE_TEST_ENV}" LABELS bundle
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
