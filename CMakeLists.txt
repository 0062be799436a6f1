cmake_minimum_required(VERSION 3.25)
project(adaptive_ssm LANGUAGES CXX)

# Native core of the Adaptive Soft Shadows engine (Guennebaud et al., EG 2007).
# Layout: native/core (pure C++, no GL), native/gl (EGL context, GL handles,
# shaders), native/render (the passes), native/python (pybind11 bindings).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# The static libraries end up inside the Python module: their symbols stay
# hidden there, so that calls within the module bind locally and the
# compiler may inline them (a default-visibility function in position-
# independent code could be interposed, which rules both out).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ASSM_WERROR "Treat warnings as errors" OFF)
option(ASSM_BUILD_TESTS "Build the GoogleTest suite" ON)
# The Python module is also built for newer x86-64 levels, as separate
# modules beside the baseline one (_native_v3, _native_v4; see the end of
# this file), and the add-on loads the best one the CPU runs
# (addon/adaptive_ssm/native_builds.py). ASSM_MODULE_ONLY is such a nested
# build: the module alone, named _native${ASSM_MODULE_SUFFIX}.
set(ASSM_CPU_LEVELS "x86-64-v3;x86-64-v4" CACHE STRING "x86-64 levels the module is also built for (empty: none)")
option(ASSM_MODULE_ONLY "Build only the Python module (a nested build for one CPU level)" OFF)
set(ASSM_MODULE_SUFFIX "" CACHE STRING "The module's name after _native (a CPU level's build)")
set(ASSM_CPU_LEVEL "x86-64" CACHE STRING "The CPU level the module is built for, as it reports it")
if(ASSM_MODULE_ONLY)
  set(ASSM_BUILD_TESTS OFF)
endif()
# No contraction into fused multiply-adds: the SIMD targets (occlusion_row.h,
# lambert_sum.h) and the newer levels' modules, which have FMA, then do the
# same operations as the baseline's scalar code, so every build and every
# CPU gives a frame the same bits.
add_compile_options(-ffp-contract=off)
# AddressSanitizer and UndefinedBehaviorSanitizer over the native code
# (tools/sanitize.sh builds the GL-free tests with it into build-sanitize/).
option(ASSM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(ASSM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO config names /usr/include/opencv4 even when OpenCV's
# headers are not installed (we do not use them): drop missing include paths.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_kept "")
foreach(_dir IN LISTS _oiio_inc)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_kept "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# Blender 3.4 on Debian uses the system interpreter: build for its ABI.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python whose ABI the module targets")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED)  # Highway: the contour walk's row test in SIMD  # oneTBB, the scheduler Blender and Cycles use

set(ASSM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ASSM_WERROR)
  list(APPEND ASSM_WARNINGS -Werror)
endif()

# --- shaders embedded at build time (see native/shaders/embed.cmake) ---------
file(GLOB ASSM_SHADER_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/native/shaders/*.glsl ${CMAKE_SOURCE_DIR}/native/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/native/shaders/*.frag ${CMAKE_SOURCE_DIR}/native/shaders/*.comp
     ${CMAKE_SOURCE_DIR}/native/shaders/*.h)
set(ASSM_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
string(REPLACE ";" "|" ASSM_SHADER_LIST "${ASSM_SHADER_FILES}")
add_custom_command(
  OUTPUT ${ASSM_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ASSM_EMBEDDED} "-DFILES=${ASSM_SHADER_LIST}"
          -P ${CMAKE_SOURCE_DIR}/native/shaders/embed.cmake
  DEPENDS ${ASSM_SHADER_FILES} ${CMAKE_SOURCE_DIR}/native/shaders/embed.cmake
  COMMENT "Embedding GLSL sources" VERBATIM)

# --- pure C++ core: no GL, testable anywhere ----------------------------------
add_library(assm_core STATIC
  native/core/polygon_irradiance.cpp
  native/core/light_units.cpp
  native/core/light_frustum.cpp
  native/core/shadow_fit.cpp
  native/core/light_split.cpp
  native/core/scene.cpp
  native/core/contour.cpp
  native/core/radial_integration.cpp
  native/core/chain_integral.cpp
  native/core/hsm.cpp
  native/core/soft_visibility.cpp
  native/core/classification.cpp
  native/core/occlusion_row.cpp
  native/core/lambert_sum.cpp
  native/core/half_float.cpp
  native/core/light_wedges.cpp
  native/core/adaptive_visibility.cpp
  native/core/baselines.cpp
  native/core/screen_selection.cpp
  native/core/surface_lattice.cpp
  native/core/pull_push.cpp
  native/core/lighting.cpp
  native/render/light_params.cpp)
target_include_directories(assm_core PUBLIC ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(assm_core PUBLIC glm::glm PRIVATE hwy::hwy)
target_compile_options(assm_core PRIVATE ${ASSM_WARNINGS})

# Test and benchmark scenes (meshes built in code): not part of the module.
if(NOT ASSM_MODULE_ONLY)
  add_library(assm_primitives STATIC native/core/primitives.cpp)
  target_link_libraries(assm_primitives PUBLIC assm_core)
  target_compile_options(assm_primitives PRIVATE ${ASSM_WARNINGS})
endif()

# --- CPU backend: the per-pixel stages on every core (oneTBB) ---------------
add_library(assm_cpu STATIC
  native/cpu/tiles.cpp
  native/cpu/soft_shadow_pass.cpp
  native/cpu/light_passes.cpp
  native/cpu/map_raster.cpp
  native/cpu/gbuffer_raster.cpp)
target_include_directories(assm_cpu PUBLIC ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(assm_cpu PUBLIC assm_core TBB::tbb)
target_compile_options(assm_cpu PRIVATE ${ASSM_WARNINGS})

# --- GL renderer ----------------------------------------------------------------
add_library(assm_gl STATIC
  native/gl/egl_context.cpp
  native/gl/program.cpp
  native/gl/render_thread.cpp
  native/render/gpu_scene.cpp
  native/render/shadow_map_pass.cpp
  native/render/gbuffer_pass.cpp
  native/render/hard_visibility_pass.cpp
  native/render/shade_pass.cpp
  native/render/hsm_pass.cpp
  native/render/soft_visibility_pass.cpp
  native/render/discontinuity_pass.cpp
  native/render/receiver_window_pass.cpp
  native/render/penumbra_selection_pass.cpp
  native/render/pull_push_pass.cpp
  native/render/surface_reconstruction_pass.cpp
  native/render/reference_pass.cpp
  native/render/renderer.cpp
  native/render/settings.cpp
  native/render/renderer_gpu.cpp
  native/render/renderer_cpu.cpp
  native/render/renderer_light.cpp
  native/render/device.cpp
  native/render/driver_workarounds.cpp
  ${ASSM_EMBEDDED})
target_include_directories(assm_gl PUBLIC ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(assm_gl PUBLIC assm_cpu assm_core PkgConfig::EPOXY Threads::Threads)
target_compile_options(assm_gl PRIVATE ${ASSM_WARNINGS})

# --- Python module: adaptive_ssm._native, in the add-on staged in the build ---
# The build writes nothing into the source tree: BUILD/addon/adaptive_ssm
# holds the module beside links to the add-on's Python files, and that is
# the folder tools/blender, the tests and tools/package.sh use.
set(ASSM_STAGED_ADDON ${CMAKE_BINARY_DIR}/addon/adaptive_ssm CACHE PATH "The staged add-on the module is written into")
if(NOT ASSM_MODULE_ONLY)
  file(GLOB ASSM_ADDON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/addon/adaptive_ssm/*.py)
  file(MAKE_DIRECTORY ${ASSM_STAGED_ADDON})
  foreach(_file IN LISTS ASSM_ADDON_FILES)
    get_filename_component(_name ${_file} NAME)
    file(CREATE_LINK ${_file} ${ASSM_STAGED_ADDON}/${_name} SYMBOLIC)
  endforeach()
endif()
set(ASSM_MODULE _native${ASSM_MODULE_SUFFIX})
pybind11_add_module(${ASSM_MODULE}
  native/python/module.cpp
  native/python/bind_scene.cpp
  native/python/bind_context.cpp
  native/python/bind_settings.cpp)
target_link_libraries(${ASSM_MODULE} PRIVATE assm_gl)
target_compile_definitions(${ASSM_MODULE} PRIVATE ASSM_MODULE_NAME=${ASSM_MODULE} ASSM_CPU_LEVEL_NAME="${ASSM_CPU_LEVEL}")
# pybind11 links Release modules with -flto, whose link-time code generation
# then runs serially (and says so); GCC splits it over the make job server
# or the cores with -flto=auto, given last.
function(assm_parallel_lto target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_link_options(${target} PRIVATE $<$<CONFIG:Release,MinSizeRel>:-flto=auto>)
  endif()
endfunction()
assm_parallel_lto(${ASSM_MODULE})
target_compile_options(${ASSM_MODULE} PRIVATE ${ASSM_WARNINGS})
set_target_properties(${ASSM_MODULE} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ASSM_STAGED_ADDON})
if(ASSM_MODULE_ONLY)
  return()
endif()
# adaptive_ssm._cpu: the CPU's x86-64 levels, for the add-on's choice of build.
pybind11_add_module(_cpu native/python/cpu_levels.cpp)
assm_parallel_lto(_cpu)
target_compile_options(_cpu PRIVATE ${ASSM_WARNINGS})
set_target_properties(_cpu PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ASSM_STAGED_ADDON})

if(ASSM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Tests named *Test need no GL context; *GLTest need one (magnum's rule).
  add_executable(assm_core_tests
    tests/cpp/polygon_irradiance_test.cpp
    tests/cpp/light_units_test.cpp
    tests/cpp/lighting_test.cpp
    tests/cpp/light_frustum_test.cpp
    tests/cpp/shadow_fit_test.cpp
    tests/cpp/light_split_test.cpp
    tests/cpp/scene_test.cpp
    tests/cpp/contour_test.cpp
    tests/cpp/radial_integration_test.cpp
    tests/cpp/chain_integral_test.cpp
    tests/cpp/soft_visibility_test.cpp
    tests/cpp/light_levels_test.cpp
    tests/cpp/occlusion_row_test.cpp
    tests/cpp/light_wedges_test.cpp
    tests/cpp/bounded_lift_test.cpp
    tests/cpp/classify_test.cpp
    tests/cpp/large_buffer_test.cpp
    tests/cpp/half_float_test.cpp
    tests/cpp/screen_selection_test.cpp
    tests/cpp/pull_push_test.cpp)
  target_link_libraries(assm_core_tests PRIVATE assm_core assm_primitives hwy::hwy GTest::gtest_main)
  target_compile_options(assm_core_tests PRIVATE ${ASSM_WARNINGS})
  gtest_discover_tests(assm_core_tests)

  add_executable(assm_gl_tests
    tests/cpp/context_gltest.cpp
    tests/cpp/render_gltest.cpp
    tests/cpp/soft_visibility_gltest.cpp
    tests/cpp/screen_adaptive_gltest.cpp
    tests/cpp/shadow_fit_gltest.cpp
    tests/cpp/backend_gltest.cpp
    tests/cpp/map_raster_gltest.cpp
    tests/cpp/gbuffer_raster_gltest.cpp
    tests/cpp/cpu_passes_test.cpp)
  target_link_libraries(assm_gl_tests PRIVATE assm_gl assm_primitives OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_options(assm_gl_tests PRIVATE ${ASSM_WARNINGS})
  gtest_discover_tests(assm_gl_tests DISCOVERY_TIMEOUT 60)
endif()

# Benchmarks (not tests): print ratios measured side by side in one run.
add_executable(assm_bench_visibility native/bench/bench_visibility.cpp)
target_link_libraries(assm_bench_visibility PRIVATE assm_gl assm_primitives)
target_compile_options(assm_bench_visibility PRIVATE ${ASSM_WARNINGS})

# --- the module for newer x86-64 levels -------------------------------------
# The same sources compiled again with -march=x86-64-v3 (AVX2, FMA, BMI:
# CPUs since 2013) and -march=x86-64-v4 (AVX-512), each a nested build of
# this project into its own folder, written beside _native as _native_v3
# and _native_v4. GCC then vectorises the per-pixel code wider: the
# visibility stage takes about 4% and 7% less (docs/performance.md), and
# the images are the same to the bit (no contraction, above). The add-on
# loads the best one the CPU runs, the baseline module on any other CPU.
if(ASSM_CPU_LEVELS AND NOT ASSM_SANITIZE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(ExternalProject)
  foreach(_level IN LISTS ASSM_CPU_LEVELS)
    string(REGEX REPLACE "^x86-64-" "_" _suffix "${_level}")
    ExternalProject_Add(native${_suffix}
      SOURCE_DIR ${CMAKE_SOURCE_DIR}
      BINARY_DIR ${CMAKE_BINARY_DIR}/cpu${_suffix}
      CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_FLAGS=-march=${_level}
                 -DASSM_MODULE_ONLY=ON -DASSM_MODULE_SUFFIX=${_suffix} -DASSM_CPU_LEVEL=${_level}
                 -DASSM_STAGED_ADDON=${ASSM_STAGED_ADDON} -DASSM_WERROR=${ASSM_WERROR}
                 -DPython_EXECUTABLE=${Python_EXECUTABLE}
      BUILD_ALWAYS ON
      INSTALL_COMMAND "")
    # Building _native builds its newer levels too: the add-on would load a
    # stale one otherwise (configure with -DASSM_CPU_LEVELS= to build none).
    add_dependencies(_native native${_suffix})
  endforeach()
endif()
