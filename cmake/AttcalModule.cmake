# SPDX-License-Identifier: MIT
# attcal_module(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per module: target attcal_NAME, alias attcal::NAME. Public headers live in
# include/attcal/NAME/, sources and private headers in src/NAME/.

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
  target_include_directories(attcal_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(attcal_${name}
    PUBLIC attcal_build_flags ${ARG_DEPS}
    PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()
