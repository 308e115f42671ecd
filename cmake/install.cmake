# `cmake --install build --prefix DIR`: the headers, the static libraries and the CMake package
# rcac_attitude (targets rcac::reference, rcac::fast, rcac::testing, ...), a pkg-config file and
# the rcac executable. Every path below is relative to the prefix, so the tree can be installed
# anywhere (--prefix) and moved afterwards.
include(CMakePackageConfigHelpers)

set(RCAC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rcac_attitude)

# One include tree: every header an installed header includes lives in one of these five
# (tests/install/install_package.sh checks it).
install(DIRECTORY common/include/ scenario/include/ reference/include/ fast/include/ testing/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

list(TRANSFORM RCAC_LIBRARY_NAMES PREPEND rcac_ OUTPUT_VARIABLE RCAC_INSTALLED_LIBRARIES)
install(TARGETS ${RCAC_INSTALLED_LIBRARIES}
        EXPORT rcac_attitudeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS rcac RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT rcac_attitudeTargets NAMESPACE rcac:: DESTINATION ${RCAC_INSTALL_CMAKEDIR})
if(TARGET rcac_testing)
  set(RCAC_HAVE_TESTING_TARGET TRUE)
else()
  set(RCAC_HAVE_TESTING_TARGET FALSE)
endif()
configure_package_config_file(cmake/rcac_attitudeConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/rcac_attitudeConfig.cmake
                              INSTALL_DESTINATION ${RCAC_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rcac_attitudeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rcac_attitudeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rcac_attitudeConfigVersion.cmake
        DESTINATION ${RCAC_INSTALL_CMAKEDIR})

# pkg-config: prefix found from the .pc file's own place (${pcfiledir}), so --prefix works.
file(RELATIVE_PATH RCAC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" RCAC_PC_TO_PREFIX "${RCAC_PC_TO_PREFIX}")
configure_file(cmake/rcac_attitude.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rcac_attitude.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rcac_attitude.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
