# Installs the build tree into a scratch prefix and builds a tiny consumer project against
# it with find_package(brepscope), proving the installed CMake package is usable: a kernel
# program, and the library's example (examples/) on the step and analysis libraries.
add_test(NAME "install: find_package(brepscope) consumer builds and runs"
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DSANITIZE=${BREPSCOPE_SANITIZE}
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/analyze_part.cpp
                 -DEXAMPLE_INPUT=${PROJECT_SOURCE_DIR}/fixtures/step/bossed_hub_9.step
                 -DANALYSIS_SRC=${PROJECT_SOURCE_DIR}/analysis/src
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties("install: find_package(brepscope) consumer builds and runs"
                     PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
