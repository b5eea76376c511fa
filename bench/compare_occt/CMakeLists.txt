# Side-by-side import against Open CASCADE: built only when Debian's libocct-*-dev is found
# (AUTO), required (ON) or never (OFF). The libraries, the tests and CI never need it.
set(BREPSCOPE_COMPARE_OCCT AUTO CACHE STRING
    "Build bench/compare_occt against Open CASCADE: AUTO (when found), ON or OFF")
set_property(CACHE BREPSCOPE_COMPARE_OCCT PROPERTY STRINGS AUTO ON OFF)
# find_package(OpenCASCADE) gives the folders, but compare_occt links the few libraries it
# uses by path rather than through the package's imported targets: Debian's config refuses
# to load some components without the visualisation / OCAF dev packages, and its TKernel
# target names libtbb.so, which only libtbb-dev installs. The .so files carry their own
# dependencies.
set(BREPSCOPE_OCCT_LIBRARIES TKSTEP TKXSBase TKMesh TKBO TKPrim TKTopAlgo TKGeomAlgo TKBRep TKG3d TKMath TKernel)
if(NOT BREPSCOPE_COMPARE_OCCT STREQUAL "OFF")
  find_package(OpenCASCADE QUIET)
  find_path(BREPSCOPE_OCCT_INCLUDE_DIR STEPControl_Reader.hxx
            HINTS ${OpenCASCADE_INCLUDE_DIR} PATH_SUFFIXES opencascade)
  set(brepscope_occt_include "${BREPSCOPE_OCCT_INCLUDE_DIR}")
  set(brepscope_occt_libs)
  foreach(lib IN LISTS BREPSCOPE_OCCT_LIBRARIES)
    find_library(BREPSCOPE_OCCT_${lib} ${lib} HINTS ${OpenCASCADE_LIBRARY_DIR})
    if(BREPSCOPE_OCCT_${lib})
      list(APPEND brepscope_occt_libs ${BREPSCOPE_OCCT_${lib}})
    else()
      set(brepscope_occt_include "")
    endif()
  endforeach()
  if(brepscope_occt_include)
    message(STATUS "Open CASCADE found (${brepscope_occt_include}): building bench/compare_occt")
    add_executable(compare_occt compare_occt.cpp occt_queries.cpp occt_reference.cpp)
    target_include_directories(compare_occt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_include_directories(compare_occt SYSTEM PRIVATE ${brepscope_occt_include})
    target_link_libraries(compare_occt PRIVATE brepscope_step brepscope_analysis
                          brepscope_cli_commands ${brepscope_occt_libs})
    target_compile_definitions(compare_occt PRIVATE BREPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    brepscope_set_warnings(compare_occt)
    if(TARGET brepscope_fixtures)  # --cube-row: a generated part of any size
      target_link_libraries(compare_occt PRIVATE brepscope_fixtures)
      target_compile_definitions(compare_occt PRIVATE BREPSCOPE_HAVE_FIXTURES)
    endif()
  elseif(BREPSCOPE_COMPARE_OCCT STREQUAL "ON")
    message(FATAL_ERROR "BREPSCOPE_COMPARE_OCCT=ON but Open CASCADE was not found (install "
                        "libocct-data-exchange-dev and libocct-modeling-algorithms-dev)")
  else()
    message(STATUS "Open CASCADE not found: bench/compare_occt is skipped")
  endif()
endif()

