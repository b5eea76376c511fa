# Programs that need neither Google Benchmark nor anything optional come first.

# Import, complexity and symmetry time against the face count on the fixtures' parametric
# parts, with fitted exponents, CSV and SVG.
if(TARGET brepscope_fixtures)
  add_executable(brepscope_scaling scaling.cpp svg_plot.cpp)
  target_link_libraries(brepscope_scaling PRIVATE brepscope_step brepscope_analysis
                        brepscope_fixtures)
  brepscope_set_warnings(brepscope_scaling)
else()
  message(STATUS "fixtures not built (BREPSCOPE_BUILD_FIXTURES=OFF): brepscope_scaling is skipped")
endif()

# Every face's area and volume share with its STEP #id, to take a disagreement apart.
add_executable(brepscope_face_areas face_areas.cpp)
target_link_libraries(brepscope_face_areas PRIVATE brepscope_step brepscope_analysis)
brepscope_set_warnings(brepscope_face_areas)

# Whether the quadrature's error bounds hold, against a far finer integration.
add_executable(brepscope_quadrature_check quadrature_check.cpp)
target_link_libraries(brepscope_quadrature_check PRIVATE brepscope_step brepscope_analysis)
brepscope_set_warnings(brepscope_quadrature_check)

# Side-by-side import against Open CASCADE, only when it is installed (its own folder, so
# that the directory-wide definitions OCCT's CMake package adds stay there).
add_subdirectory(compare_occt)

# The KiCad 3D model library (6,227 files, 4 GB, about an hour of OCCT) against Open
# CASCADE, never part of a default ctest run: the target `kicad_corpus`, and the same as the
# test `kicad_corpus`, which only `ctest -C kicad -L kicad` runs (a test restricted to a
# configuration is skipped when ctest is given none, as the presets and scripts/test do).
if(TARGET compare_occt AND TARGET brepscope)
  set(brepscope_kicad_command ${PROJECT_SOURCE_DIR}/scripts/kicad-corpus --build
                              ${PROJECT_BINARY_DIR})
  add_custom_target(kicad_corpus COMMAND ${brepscope_kicad_command}
                    DEPENDS brepscope compare_occt USES_TERMINAL
                    COMMENT "KiCad library: brepscope against Open CASCADE")
  enable_testing()  # the top level enables it only after this folder
  add_test(NAME kicad_corpus CONFIGURATIONS kicad COMMAND ${brepscope_kicad_command})
  set_tests_properties(kicad_corpus PROPERTIES LABELS kicad TIMEOUT 21600)
endif()

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: the bench/ suites are skipped")
  return()
endif()
add_executable(brepscope_bench bench_geometry.cpp)
target_link_libraries(brepscope_bench PRIVATE brepscope_kernel benchmark::benchmark_main)
brepscope_set_warnings(brepscope_bench)

# One Google Benchmark suite, built along with brepscope_bench: brepscope_bench_<name> from
# bench_<name>.cpp, linked with LIBS, told the source folder (where the corpus is found).
function(brepscope_bench_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  set(target brepscope_bench_${name})
  add_executable(${target} bench_${name}.cpp)
  target_link_libraries(${target} PRIVATE ${arg_LIBS})
  target_compile_definitions(${target} PRIVATE BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  brepscope_set_warnings(${target})
  add_dependencies(brepscope_bench ${target})
endfunction()

# Part 21 parse throughput against a raw read of the same files (has its own main for the
# summary table).
brepscope_bench_suite(part21 LIBS brepscope_step benchmark::benchmark)

# The suites below take their synthetic parts from the fixtures library.
if(NOT TARGET brepscope_fixtures)
  message(STATUS "fixtures not built (BREPSCOPE_BUILD_FIXTURES=OFF): the part benchmarks are skipped")
  return()
endif()

# Tessellation and mass properties per face on builder-made parts and corpus files.
brepscope_bench_suite(measures LIBS brepscope_analysis brepscope_step brepscope_fixtures
                      benchmark::benchmark_main)

# Containment, closest point and ray casting per query, and the index build, per part kind.
brepscope_bench_suite(queries LIBS brepscope_step brepscope_fixtures benchmark::benchmark_main)

# Base metrics (inverse topology count, Cartesian edges, sweep detection) per solid.
brepscope_bench_suite(complexity LIBS brepscope_analysis brepscope_step brepscope_fixtures
                      benchmark::benchmark_main)

# STEP import (parse + kernel model) throughput per corpus file and on generated parts.
brepscope_bench_suite(import LIBS brepscope_step brepscope_fixtures benchmark::benchmark)

# Cyclic symmetry on generated blade rings and bolt circles of growing size.
brepscope_bench_suite(symmetry LIBS brepscope_analysis brepscope_fixtures
                      benchmark::benchmark_main)

# `sector` on blade hubs of growing size, beside the symmetry analysis that plans it.
brepscope_bench_suite(sector LIBS brepscope_analysis brepscope_fixtures benchmark::benchmark_main)
