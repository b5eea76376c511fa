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

# Part 21 parse throughput against a raw read of the same files (has its own main for the
# summary table). Built along with brepscope_bench.
add_executable(brepscope_bench_part21 bench_part21.cpp)
target_link_libraries(brepscope_bench_part21 PRIVATE brepscope_step benchmark::benchmark)
target_compile_definitions(brepscope_bench_part21 PRIVATE
                           BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
brepscope_set_warnings(brepscope_bench_part21)
add_dependencies(brepscope_bench brepscope_bench_part21)

# Tessellation and mass properties per face on builder-made parts and corpus files.
add_executable(brepscope_bench_measures bench_measures.cpp)
target_link_libraries(brepscope_bench_measures PRIVATE brepscope_analysis brepscope_step
                      benchmark::benchmark_main)
target_compile_definitions(brepscope_bench_measures PRIVATE
                           BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
brepscope_set_warnings(brepscope_bench_measures)
add_dependencies(brepscope_bench brepscope_bench_measures)

# Containment, closest point and ray casting per query, and the index build, per part kind.
add_executable(brepscope_bench_queries bench_queries.cpp)
target_link_libraries(brepscope_bench_queries PRIVATE brepscope_step benchmark::benchmark_main)
target_compile_definitions(brepscope_bench_queries PRIVATE
                           BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
brepscope_set_warnings(brepscope_bench_queries)
add_dependencies(brepscope_bench brepscope_bench_queries)

# Base metrics (inverse topology count, Cartesian edges, sweep detection) per solid.
add_executable(brepscope_bench_complexity bench_complexity.cpp)
target_link_libraries(brepscope_bench_complexity PRIVATE brepscope_analysis brepscope_step
                      benchmark::benchmark_main)
target_compile_definitions(brepscope_bench_complexity PRIVATE
                           BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
brepscope_set_warnings(brepscope_bench_complexity)
add_dependencies(brepscope_bench brepscope_bench_complexity)

# STEP import (parse + kernel model) throughput per corpus file and on generated parts.
if(TARGET brepscope_fixtures)
  add_executable(brepscope_bench_import bench_import.cpp)
  target_link_libraries(brepscope_bench_import PRIVATE brepscope_step brepscope_fixtures
                        benchmark::benchmark)
  target_compile_definitions(brepscope_bench_import PRIVATE
                             BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  brepscope_set_warnings(brepscope_bench_import)
  add_dependencies(brepscope_bench brepscope_bench_import)
endif()

# Cyclic symmetry on generated blade rings and bolt circles of growing size.
add_executable(brepscope_bench_symmetry bench_symmetry.cpp)
target_link_libraries(brepscope_bench_symmetry PRIVATE brepscope_analysis benchmark::benchmark_main)
target_include_directories(brepscope_bench_symmetry PRIVATE ${PROJECT_SOURCE_DIR}/tests)
brepscope_set_warnings(brepscope_bench_symmetry)
add_dependencies(brepscope_bench brepscope_bench_symmetry)

# `sector` on blade hubs of growing size, beside the symmetry analysis that plans it.
if(TARGET brepscope_fixtures)
  add_executable(brepscope_bench_sector bench_sector.cpp)
  target_link_libraries(brepscope_bench_sector PRIVATE brepscope_analysis brepscope_fixtures
                        benchmark::benchmark_main)
  brepscope_set_warnings(brepscope_bench_sector)
  add_dependencies(brepscope_bench brepscope_bench_sector)
endif()
