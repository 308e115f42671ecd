# Fast path: double precision, fixed-size Eigen types, no allocation in the hot loops.
# -O3 only; no -march flags, so the library and its results are the same on every x86-64 (and
# other) machine it is built for. It reuses the reference templates at double wherever its own
# code would not be faster (docs/ARCHITECTURE.md), so it links the reference headers.

# An executable with the property RCAC_LINK_STATIC_DEPENDENCIES links the static archives of the
# libraries a system's fragment passes to rcac_prefer_archive (System B: GeographicLib and ERFA)
# instead of the shared ones (the rcac command: each shared library costs start-up time,
# docs/SPEED.md "Whole process"). Everything else links the shared ones.
function(rcac_prefer_archive target archive_name)
  find_library(RCAC_ARCHIVE_${archive_name} NAMES lib${archive_name}.a)
  if(NOT RCAC_ARCHIVE_${archive_name})
    return()
  endif()
  get_target_property(shared ${target} INTERFACE_LINK_LIBRARIES)
  set(static ${shared})
  list(TRANSFORM static REPLACE "^(.*/)?(lib)?${archive_name}(\\.so[.0-9]*)?$" "${RCAC_ARCHIVE_${archive_name}}")
  if(NOT static STREQUAL shared)
    set_property(TARGET ${target} PROPERTY INTERFACE_LINK_LIBRARIES
                 "$<IF:$<BOOL:$<TARGET_PROPERTY:RCAC_LINK_STATIC_DEPENDENCIES>>,${static},${shared}>")
  endif()
endfunction()
# Each system's build fragment (src/systems/<system>/build.cmake): the libraries of its own, which
# rcac_fast links (RCAC_FAST_SYSTEM_LIBRARIES).
set(RCAC_FAST_SYSTEM_LIBRARIES)
set(RCAC_PC_SYSTEM_REQUIRES)
set(RCAC_PC_SYSTEM_EXTERNAL_LIBS)
file(GLOB RCAC_FAST_SYSTEM_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/systems/*/build.cmake)
foreach(fragment ${RCAC_FAST_SYSTEM_FRAGMENTS})
  include(${fragment})
endforeach()
set(RCAC_PC_SYSTEM_REQUIRES ${RCAC_PC_SYSTEM_REQUIRES} PARENT_SCOPE)
set(RCAC_PC_SYSTEM_EXTERNAL_LIBS ${RCAC_PC_SYSTEM_EXTERNAL_LIBS} PARENT_SCOPE)

file(GLOB_RECURSE RCAC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_fast STATIC ${RCAC_FAST_SOURCES})
target_include_directories(rcac_fast PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_fast PUBLIC rcac_reference Eigen3::Eigen PRIVATE ${RCAC_FAST_SYSTEM_LIBRARIES})
if(NOT RCAC_SANITIZE)  # the instrumented build (docs/TOOLCHAINS.md) keeps its -O1
  target_compile_options(rcac_fast PRIVATE -O3)
endif()
rcac_precompile_headers(rcac_fast)
