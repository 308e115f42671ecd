# System B's build fragment of the reference path (included by the top-level CMakeLists.txt): the
# IGRF-14 table, data/magnetic/igrf/igrf14coeffs.txt embedded at build time (so binaries stand alone) with
# its parser, as the library rcac_igrf_table that the reference headers and the fast field read.
set(RCAC_IGRF14_FILE ${CMAKE_CURRENT_SOURCE_DIR}/data/magnetic/igrf/igrf14coeffs.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RCAC_IGRF14_FILE})
file(READ ${RCAC_IGRF14_FILE} RCAC_IGRF14_TEXT)
file(MD5 ${RCAC_IGRF14_FILE} RCAC_IGRF14_MD5)
configure_file(${CMAKE_CURRENT_LIST_DIR}/igrf14_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/igrf14_text.cpp @ONLY)
add_library(rcac_igrf_table STATIC ${CMAKE_CURRENT_LIST_DIR}/igrf_table.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/generated/igrf14_text.cpp)
target_include_directories(rcac_igrf_table PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/reference/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_reference_headers INTERFACE rcac_igrf_table)
list(APPEND RCAC_REFERENCE_OWN_LIBRARY_SOURCES ${CMAKE_CURRENT_LIST_DIR}/igrf_table.cpp)
list(APPEND RCAC_SYSTEM_LIBRARY_NAMES igrf_table)
