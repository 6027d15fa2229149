# One core, two builds.
#   native (g++):       the core library, its GoogleTest suite (ctest), run under
#                       AddressSanitizer and UBSan when ROTCALC_SANITIZE is on.
#                       With ROTCALC_BENCH (scripts/bench: build/bench, Release,
#                       no tests, no sanitizers) the core is compiled with
#                       -O3 -march=native and bench/native_bench.cpp is built.
#   Emscripten (emcmake): the same core plus src/bindings into dist/rotcalc_wasm.mjs,
#                       a single-file ES module (the .wasm is embedded).
cmake_minimum_required(VERSION 3.20)
project(rotcalc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROTCALC_BENCH "Build the native benchmark harness with -O3 -march=native" OFF)
if(ROTCALC_BENCH AND NOT EMSCRIPTEN)
  # GCC 12 warns falsely inside its own AVX-512 intrinsics used by Eigen.
  add_compile_options(-O3 -march=native -Wno-maybe-uninitialized)
  add_link_options(-O3 -march=native)  # link-time optimisation compiles again
endif()

# Eigen is header-only. Under emcmake the toolchain confines find_package to
# its sysroot, so point at Debian's headers directly there.
if(EMSCRIPTEN)
  add_library(eigen INTERFACE)
  target_include_directories(eigen SYSTEM INTERFACE /usr/include/eigen3)
  set(EIGEN_TARGET eigen)
else()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  set(EIGEN_TARGET Eigen3::Eigen)
endif()

# Link-time optimisation in Release builds: the flat kernels of batch.cpp
# call functions of other files (nearest_rotation, add_to_mean, ...); LTO
# inlines across files where it pays (natively, quaternions to matrices
# went from 16 to 9 ns) and made the .wasm a fifth smaller. The per-element
# functions of the hot loops are inline in their headers, forced
# (ROTCALC_PER_ELEMENT in src/core/types.hpp), since LTO left them as calls.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND EMSCRIPTEN)
  # Debian's Emscripten 3.1.6 ships no LTO builds of its system libraries
  # (linking with -flto fails on its frozen cache), so compile our code to
  # bitcode and let wasm-ld optimise it at link time against the plain ones.
  add_compile_options(-flto)
elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ROTCALC_LTO OUTPUT lto_error LANGUAGES CXX)
  if(ROTCALC_LTO)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "rotcalc: no link-time optimisation: ${lto_error}")
  endif()
endif()

set(ROTCALC_CORE_SOURCES
  src/core/quaternion.cpp
  src/core/matrix.cpp
  src/core/angle_axis.cpp
  src/core/rotation_vector.cpp
  src/core/euler.cpp
  src/core/batch.cpp
  src/core/batch_simd.cpp
  src/core/mrp.cpp
  src/core/interpolation.cpp
  src/core/mean.cpp
  src/core/align.cpp
  src/core/random.cpp
  src/core/lie.cpp
  src/core/explain.cpp
  src/core/frames.cpp
  src/core/keyframes.cpp
  src/core/davenport.cpp
  src/core/groups.cpp)
# The spline's compensated Horner (keyframes.cpp) relies on each product and
# sum being rounded on its own: no fused multiply-add where -march allows one.
set_source_files_properties(src/core/keyframes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# WASM SIMD for the hand-written f64x2 kernels of batch.cpp (apply and
# quaternion -> matrix, two per step, enabled per function there) and
# batch_simd.cpp (convert's other kernels and slerp).
# ROTCALC_SIMD=OFF builds the scalar kernels alone (same results, bit for
# bit: scripts/simd-check) for engines without WASM SIMD.
if(EMSCRIPTEN)
  option(ROTCALC_SIMD "Build batch.cpp's hand-written WASM SIMD kernels" ON)
  if(ROTCALC_SIMD)
    # batch_simd.cpp holds only f64x2 kernels (convert()'s matrix check and
    # Shepperd, Euler angles, rotation vectors), so all of it is SIMD code.
    set_source_files_properties(src/core/batch_simd.cpp PROPERTIES COMPILE_OPTIONS -msimd128)
  endif()
endif()
# The core as a static library; built twice under Emscripten (the package's
# module, and the page's, compiled for size).
function(rotcalc_add_core name)
  add_library(${name} STATIC ${ROTCALC_CORE_SOURCES})
  target_include_directories(${name} PUBLIC src)
  target_link_libraries(${name} PUBLIC ${EIGEN_TARGET})
  # No heap in Eigen's fixed-size paths; make any accidental dynamic use loud.
  target_compile_definitions(${name} PUBLIC EIGEN_NO_MALLOC_IN_FIXED_SIZE=1)
  if(NOT MSVC)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
  if(EMSCRIPTEN AND ROTCALC_SIMD)
    target_compile_definitions(${name} PRIVATE ROTCALC_WASM_SIMD=1)
  endif()
endfunction()
rotcalc_add_core(rotcalc_core)

if(EMSCRIPTEN)
  # Both builds of the module: an ES6 factory with embind. Emscripten 3.1.6
  # (see shared TOOLCHAIN notes): the ES6 loader's Node branch needs
  # __dirname, so build for web/worker only. The module mallocs only while
  # embind registers, so the small emmalloc serves (5.6 KB less than dlmalloc).
  set(ROTCALC_WASM_LINK_OPTIONS
    --bind
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createRotcalcModule
    -sENVIRONMENT=web,worker -sASSERTIONS=0
    -sFILESYSTEM=0 -sALLOW_MEMORY_GROWTH=1 -sMALLOC=emmalloc
    -sEXPORTED_RUNTIME_METHODS=HEAPF64
    -sINCOMING_MODULE_JS_API=[])

  # Where the module goes: dist/ (the package's), or elsewhere for a second
  # build such as scripts/simd-check's scalar one.
  set(ROTCALC_DIST_DIR ${PROJECT_SOURCE_DIR}/dist CACHE PATH "Output directory of rotcalc_wasm.mjs")
  add_executable(rotcalc_wasm src/bindings/bindings.cpp)
  target_link_libraries(rotcalc_wasm PRIVATE rotcalc_core)
  # SINGLE_FILE embeds the wasm so Node, browsers and bundlers all find it
  # without fetch() on a path.
  target_link_options(rotcalc_wasm PRIVATE ${ROTCALC_WASM_LINK_OPTIONS} -sSINGLE_FILE=1)
  set_target_properties(rotcalc_wasm PROPERTIES
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY ${ROTCALC_DIST_DIR})

  # The calculator page's copy of the same module, without SINGLE_FILE:
  # dist/web/rotcalc_wasm.mjs + .wasm. scripts/build-page.mjs bundles the
  # .mjs with the page (web/wasm.mjs in place of the facade's import) and
  # writes the .wasm into the page's one file, which compiles it at once.
  # DYNAMIC_EXECUTION=0: embind registers its functions without crafting
  # each call wrapper with `new Function`; on the page's start-up that was
  # 6 ms less (12 -> 6 ms from instantiation to the facade's init, medians
  # of 24 loads here). Each call costs more (TOOLCHAIN notes: about 2.4x),
  # which the page's keystrokes do not feel (a few dozen calls each).
  # The page's core is compiled for size (-Oz): its .wasm is 39.5 -> 36.5 KB
  # of gzip, the page's budget is 100 KB, and a keystroke makes a few dozen
  # calls, each far from the hot loops the -O3 build is for.
  rotcalc_add_core(rotcalc_core_page)
  target_compile_options(rotcalc_core_page PRIVATE -Oz)
  add_executable(rotcalc_wasm_web src/bindings/bindings.cpp)
  target_link_libraries(rotcalc_wasm_web PRIVATE rotcalc_core_page)
  target_compile_options(rotcalc_wasm_web PRIVATE -Oz)
  target_link_options(rotcalc_wasm_web PRIVATE ${ROTCALC_WASM_LINK_OPTIONS} -sDYNAMIC_EXECUTION=0 -Oz)
  # The page uses neither keyframe interpolation (Slerp, RotationSpline),
  # convert(), Davenport angles nor rotation groups: without their bindings
  # the linker drops their code (6.4 KB of the page's gzip for the keyframes).
  target_compile_definitions(rotcalc_wasm_web PRIVATE ROTCALC_PAGE=1)
  set_target_properties(rotcalc_wasm_web PROPERTIES
    OUTPUT_NAME rotcalc_wasm
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_SOURCE_DIR}/dist/web)

  # The page's keyframes and Davenport angles (web/extras/worker.mjs): every
  # binding, the page's size-compiled core, no `new Function` (the page's
  # policy has no 'unsafe-eval'), in one file: the worker's own policy allows
  # no request, and the glue reads the embedded bytes when fetch() is refused.
  add_executable(rotcalc_wasm_extras src/bindings/bindings.cpp)
  target_link_libraries(rotcalc_wasm_extras PRIVATE rotcalc_core_page)
  target_compile_options(rotcalc_wasm_extras PRIVATE -Oz)
  target_link_options(rotcalc_wasm_extras PRIVATE ${ROTCALC_WASM_LINK_OPTIONS} -sDYNAMIC_EXECUTION=0 -sSINGLE_FILE=1 -Oz)
  set_target_properties(rotcalc_wasm_extras PROPERTIES
    OUTPUT_NAME rotcalc_wasm
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_SOURCE_DIR}/dist/web-extras)
else()
  option(ROTCALC_SANITIZE "Build the native tests with ASan and UBSan" ON)
  option(ROTCALC_TESTS "Build the native tests" ON)
  # The accuracy report (scripts/accuracy): a Release build of the core,
  # never sanitized, measured against a __float128 reference (libquadmath).
  option(ROTCALC_ACCURACY "Build the accuracy harness tests/accuracy" OFF)
  if(ROTCALC_ACCURACY)
    if(ROTCALC_SANITIZE)
      message(FATAL_ERROR "ROTCALC_ACCURACY measures the plain build: configure it with -DROTCALC_SANITIZE=OFF")
    endif()
    find_package(Threads REQUIRED)
    add_executable(rotcalc_accuracy tests/accuracy/accuracy.cpp)
    target_link_libraries(rotcalc_accuracy PRIVATE rotcalc_core quadmath Threads::Threads)
  endif()
  if(ROTCALC_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(rotcalc_native_tests
      tests/native/fixtures.cpp
      tests/native/test_quaternion.cpp
      tests/native/test_chapter.cpp
      tests/native/test_euler.cpp
      tests/native/test_batch.cpp
      tests/native/test_mrp.cpp
      tests/native/test_operations.cpp
      tests/native/test_align.cpp
      tests/native/test_random.cpp
      tests/native/test_lie.cpp
      tests/native/test_regressions.cpp
      tests/native/test_degrees.cpp
      tests/native/test_atan2.cpp
      tests/native/test_explain.cpp
      tests/native/test_frames.cpp
      tests/native/test_robust_numerics.cpp
      tests/native/test_keyframes.cpp
      tests/native/test_davenport.cpp
      tests/native/test_groups.cpp)
    target_link_libraries(rotcalc_native_tests PRIVATE rotcalc_core GTest::gtest_main)
    if(ROTCALC_SANITIZE)
      foreach(t rotcalc_core rotcalc_native_tests)
        target_compile_options(${t} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
        target_link_options(${t} PRIVATE -fsanitize=address,undefined)
      endforeach()
    endif()
    # One ctest entry for the whole binary: each discovered test would pay the
    # sanitizer start-up again (700+ processes, ~45 s on 2 cores).
    add_test(NAME rotcalc_native_tests COMMAND rotcalc_native_tests --gtest_brief=1)
  endif()
  if(ROTCALC_BENCH)
    add_executable(rotcalc_bench_native bench/native_bench.cpp)
    target_link_libraries(rotcalc_bench_native PRIVATE rotcalc_core)
  endif()
endif()
