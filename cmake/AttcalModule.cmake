# SPDX-License-Identifier: MIT
# attcal_module(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per module: target attcal_NAME, alias attcal::NAME (also its name in the
# installed CMake package). Public headers live in include/attcal/NAME/, sources and private
# headers in src/NAME/. The modules are compiled position-independent so that the shared
# library libattcal (AttcalInstall.cmake) is linked from the same objects.

add_library(attcal_build_flags INTERFACE)
target_compile_features(attcal_build_flags INTERFACE cxx_std_20)
target_compile_options(attcal_build_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<BOOL:${ATTCAL_WARNINGS_AS_ERRORS}>:-Werror>
  $<$<BOOL:${ATTCAL_SANITIZE}>:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all>)
target_link_options(attcal_build_flags INTERFACE
  $<$<BOOL:${ATTCAL_SANITIZE}>:-fsanitize=address,undefined>)

function(attcal_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(attcal_${name} STATIC ${ARG_SOURCES})
  add_library(attcal::${name} ALIAS attcal_${name})
  set_target_properties(attcal_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_compile_features(attcal_${name} PUBLIC cxx_std_20)
  target_include_directories(attcal_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # The project's warnings apply to its own code, never to a consumer of the installed package.
  target_link_libraries(attcal_${name}
    PUBLIC ${ARG_DEPS}
    PRIVATE $<BUILD_INTERFACE:attcal_build_flags> ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY ATTCAL_MODULES attcal_${name})
endfunction()
