# SPDX-License-Identifier: MIT
# attcal_allocator: what the programs that run whole field checks (the attcal executable and
# bench/trial_phases), and the readers' benchmark (bench/io_bench), link to allocate with. A 24 h trial makes some 20 million allocations and
# first-touches about 1.5 GB of pages; with gperftools' tcmalloc (Debian's libgoogle-perftools-dev)
# it runs about 15 % faster end to end than with glibc's malloc, for a few per cent more peak
# memory (bench/README.md, "The allocator, and the lag sums by FFT"). The library itself never chooses an allocator: a
# program that links it keeps its own.
#
# ATTCAL_TCMALLOC (ON unless the build is sanitized: AddressSanitizer brings its own allocator)
# links tcmalloc_minimal; OFF leaves glibc's malloc.
if(ATTCAL_SANITIZE OR ATTCAL_FUZZ)
  set(attcal_tcmalloc_default OFF)
else()
  set(attcal_tcmalloc_default ON)
endif()
option(ATTCAL_TCMALLOC "Link the attcal executable with tcmalloc (gperftools)" ${attcal_tcmalloc_default})
if(ATTCAL_TCMALLOC AND (ATTCAL_SANITIZE OR ATTCAL_FUZZ))
  message(FATAL_ERROR "ATTCAL_TCMALLOC cannot be combined with the sanitizers (ATTCAL_SANITIZE, ATTCAL_FUZZ): "
                      "AddressSanitizer replaces the allocator itself")
endif()

add_library(attcal_allocator INTERFACE)
if(ATTCAL_TCMALLOC)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC_MINIMAL libtcmalloc_minimal IMPORTED_TARGET)
  if(NOT TCMALLOC_MINIMAL_FOUND)
    message(FATAL_ERROR "tcmalloc_minimal not found: install Debian's libgoogle-perftools-dev "
                        "(scripts/install-deps.sh), or configure with -DATTCAL_TCMALLOC=OFF for glibc's malloc")
  endif()
  # Calls to malloc and operator new go to tcmalloc only if the compiler does not treat them as
  # builtins it may fold away (gperftools' README).
  target_compile_options(attcal_allocator INTERFACE -fno-builtin-malloc -fno-builtin-calloc -fno-builtin-realloc
                                                    -fno-builtin-free)
  target_link_libraries(attcal_allocator INTERFACE PkgConfig::TCMALLOC_MINIMAL)
endif()
