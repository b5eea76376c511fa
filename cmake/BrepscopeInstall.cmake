include(CMakePackageConfigHelpers)

set(BREPSCOPE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/brepscope)

install(EXPORT brepscopeTargets
        NAMESPACE brepscope::
        DESTINATION ${BREPSCOPE_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/brepscopeConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/brepscopeConfig.cmake
                              INSTALL_DESTINATION ${BREPSCOPE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/brepscopeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/brepscopeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/brepscopeConfigVersion.cmake
        DESTINATION ${BREPSCOPE_CMAKE_DIR})
