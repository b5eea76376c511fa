# cmake -P script: install, then configure, build and run the consumer.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/brepscope/kernel/curve.hpp)
  message(FATAL_ERROR "installed tree lacks brepscope/kernel/curve.hpp")
endif()
# The kernel installs generic builders only; builders of particular parts belong to the
# fixtures library, which is not installed.
foreach(part rounded_box bladed_hub strut_casing)
  if(EXISTS ${prefix}/include/brepscope/kernel/topology/${part}.hpp)
    message(FATAL_ERROR "installed kernel carries the part builder ${part}.hpp")
  endif()
endforeach()
if(EXISTS ${prefix}/include/brepscope/fixtures)
  message(FATAL_ERROR "installed tree carries the fixtures library's headers")
endif()
# The analysis library's internal headers stay beside its sources, out of the install.
foreach(domain session complexity symmetry)
  file(GLOB internal RELATIVE ${ANALYSIS_SRC}/${domain} ${ANALYSIS_SRC}/${domain}/*.hpp)
  foreach(header IN LISTS internal)
    if(EXISTS ${prefix}/include/brepscope/analysis/${header})
      message(FATAL_ERROR "installed tree carries the internal header ${domain}/${header}")
    endif()
  endforeach()
endforeach()
# A sanitized build installs instrumented libraries: the consumer must link the runtimes.
set(flags "")
if(SANITIZE)
  set(flags "-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags}"
    -DBREPSCOPE_EXAMPLE=${EXAMPLE})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
if(NOT last_output MATCHES "consumer: circle length 6.2831853071[78]")
  message(FATAL_ERROR "consumer printed an unexpected result: ${last_output}")
endif()
message(STATUS "${last_output}")
# The example, built from the installed headers and libraries, as the in-tree test runs it.
run(${WORK_DIR}/build/analyze_part ${EXAMPLE_INPUT})
if(NOT last_output MATCHES
   "^solid 0: C 0\\.411705 \\(easy\\)\n(solid 0: cyclic group of 9 faces, step 40 deg, full circle\n)+$")
  message(FATAL_ERROR "the installed example printed an unexpected result: ${last_output}")
endif()
message(STATUS "example: ${last_output}")
