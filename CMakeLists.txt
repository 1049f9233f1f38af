cmake_minimum_required(VERSION 3.18)
project(fdc VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FDC_WERROR "Treat compiler warnings as errors" OFF)
option(FDC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FDC_TESTS "Build the tests" ON)
option(FDC_BENCH "Build the benchmark programs" ON)
option(FDC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode kinsol nvecserial sunlinsoldense sunmatrixdense)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
# Results people can look at: plots (PLplot with its cairo driver), pictures
# of diagrams (Graphviz's layout library), MAT files (libmatio).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

set(FDC_WARNINGS -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
                 -Wno-unused-parameter)
if(FDC_WERROR)
  list(APPEND FDC_WARNINGS -Werror)
endif()
if(FDC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The block registry: every blocks/core/<Name>.c (generic blocks) and
# blocks/fdc/<Name>.c (FDC's aircraft blocks), its leading comment as help.
file(GLOB FDC_BLOCK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/blocks/core/*.c
     ${PROJECT_SOURCE_DIR}/blocks/fdc/*.c)
set(FDC_REGISTRY_C ${PROJECT_BINARY_DIR}/generated/registry_generated.c)
string(REPLACE ";" "|" FDC_BLOCK_SOURCE_LIST "${FDC_BLOCK_SOURCES}")
add_custom_command(
  OUTPUT ${FDC_REGISTRY_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${FDC_REGISTRY_C} "-DSOURCES=${FDC_BLOCK_SOURCE_LIST}"
          -P ${PROJECT_SOURCE_DIR}/tools/gen_registry.cmake
  DEPENDS ${FDC_BLOCK_SOURCES} ${PROJECT_SOURCE_DIR}/tools/gen_registry.cmake
  COMMENT "Generating the block registry" VERBATIM)

# The diagram schema, compiled in so that validation needs no installed file.
set(FDC_SCHEMA_C ${PROJECT_BINARY_DIR}/generated/schema_generated.c)
add_custom_command(
  OUTPUT ${FDC_SCHEMA_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${FDC_SCHEMA_C} -DIN=${PROJECT_SOURCE_DIR}/docs/fdc.xsd
          -P ${PROJECT_SOURCE_DIR}/tools/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/fdc.xsd ${PROJECT_SOURCE_DIR}/tools/embed_text.cmake
  COMMENT "Embedding the diagram schema" VERBATIM)

# The runtime, one folder per stage (docs/architecture.md): load (files,
# values, the netlist from XML), build (netlist -> model -> plan), solve,
# analyse (trim, lin), output (CSV, plots, MAT), batch (studies), cli
# (fdcrun); shared pieces at the top.
set(FDC_RUNTIME_INCLUDES ${PROJECT_SOURCE_DIR}/runtime)
foreach(stage load build solve analyse output batch cli api)
  list(APPEND FDC_RUNTIME_INCLUDES ${PROJECT_SOURCE_DIR}/runtime/${stage})
endforeach()
file(GLOB_RECURSE FDC_RUNTIME_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/*.c)
list(REMOVE_ITEM FDC_RUNTIME_SOURCES ${PROJECT_SOURCE_DIR}/runtime/cli/main.c)

# Where the installed library finds share/fdc/lib, relative to its own
# directory (runtime/install_dir.c), so an installation works from any prefix.
file(RELATIVE_PATH FDC_LIB_FROM_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/fdc/lib)
file(RELATIVE_PATH FDC_LIB_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/fdc/lib)
file(RELATIVE_PATH FDC_BIN_TO_LIBDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})

# libfdc is built twice: `fdc` static (what the tests, benchmarks and fuzzers
# link, compiled as the benchmarks measure it) and `fdc_shared`, the
# libfdc.so.<soname> that fdcrun and installed programs link. Compiling the
# sources twice keeps position-independent code out of the static library's
# hot path; it costs one more compile of the runtime.
set(FDC_LIBRARY_SOURCES ${FDC_RUNTIME_SOURCES} ${FDC_BLOCK_SOURCES} ${FDC_REGISTRY_C}
                        ${FDC_SCHEMA_C})
set(FDC_LIBRARY_DEFINITIONS FDC_VERSION="${PROJECT_VERSION}"
  FDC_LIBDIR_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/fdc/lib"
  FDC_LIBDIR_SOURCE="${PROJECT_SOURCE_DIR}/lib"
  FDC_LIB_FROM_LIBDIR="${FDC_LIB_FROM_LIBDIR}" FDC_LIB_FROM_BINDIR="${FDC_LIB_FROM_BINDIR}")
set(FDC_LIBRARY_DEPENDENCIES PkgConfig::LIBXML2 SUNDIALS::arkode SUNDIALS::kinsol
  SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
  PkgConfig::LAPACKE PkgConfig::GSL Threads::Threads PkgConfig::MUPARSER PkgConfig::PLPLOT PkgConfig::GRAPHVIZ ${CMAKE_DL_LIBS} m)
find_library(FDC_MATIO_LIBRARY matio HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
get_filename_component(FDC_MATIO_REAL ${FDC_MATIO_LIBRARY} REALPATH)
get_filename_component(FDC_MATIO_FILE ${FDC_MATIO_REAL} NAME)
string(REGEX REPLACE "^(lib[^.]*\\.so\\.[0-9]+).*$" "\\1" FDC_MATIO_SONAME ${FDC_MATIO_FILE})
foreach(lib IN ITEMS fdc fdc_shared)
  if(lib STREQUAL "fdc")
    add_library(${lib} STATIC ${FDC_LIBRARY_SOURCES})
    target_link_libraries(${lib} PUBLIC ${FDC_LIBRARY_DEPENDENCIES})
    set_target_properties(${lib} PROPERTIES EXPORT_NAME fdc_static)
  else()
    add_library(${lib} SHARED ${FDC_LIBRARY_SOURCES})
    # The shared library's users need none of its dependencies' headers
    # (include/fdc names none), so they stay private.
    target_link_libraries(${lib} PRIVATE ${FDC_LIBRARY_DEPENDENCIES})
    # Calls inside the library bind to its own functions, not through the
    # PLT: the right-hand side crosses files on every evaluation.
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
    target_link_options(${lib} PRIVATE -Wl,-Bsymbolic-functions)
    set_target_properties(${lib} PROPERTIES OUTPUT_NAME fdc EXPORT_NAME fdc
      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
  target_include_directories(${lib}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${FDC_RUNTIME_INCLUDES} ${PROJECT_SOURCE_DIR}/blocks/core
            ${PROJECT_SOURCE_DIR}/blocks/fdc)
  target_compile_options(${lib} PRIVATE ${FDC_WARNINGS})
  target_compile_definitions(${lib} PRIVATE ${FDC_LIBRARY_DEFINITIONS}
    FDC_MATIO_SONAME="${FDC_MATIO_SONAME}")
  # libmatio is opened at run time (runtime/matfile.c says why): its headers
  # at build time, its soname for dlopen.
  target_include_directories(${lib} PRIVATE ${MATIO_INCLUDE_DIRS})
endforeach()
add_library(fdc::fdc ALIAS fdc_shared)
add_library(fdc::fdc_static ALIAS fdc)

add_executable(fdcrun runtime/cli/main.c)
target_include_directories(fdcrun PRIVATE ${FDC_RUNTIME_INCLUDES})
target_compile_options(fdcrun PRIVATE ${FDC_WARNINGS})
target_compile_definitions(fdcrun PRIVATE FDC_VERSION="${PROJECT_VERSION}")
# fdcrun uses the runtime's internal headers, whose types name libxml2's.
target_include_directories(fdcrun PRIVATE ${LIBXML2_INCLUDE_DIRS})
target_link_libraries(fdcrun PRIVATE fdc_shared)
# Installed, fdcrun finds libfdc.so beside it wherever the prefix is.
set_target_properties(fdcrun PROPERTIES INSTALL_RPATH "$ORIGIN/${FDC_BIN_TO_LIBDIR}")

install(TARGETS fdcrun fdc fdc_shared EXPORT fdcTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fdc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY lib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fdc/lib)
install(FILES docs/fdc.xsd DESTINATION ${CMAKE_INSTALL_DATADIR}/fdc)

# pkg-config: the file finds its prefix from where it is installed.
file(RELATIVE_PATH FDC_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" FDC_PC_TO_PREFIX "${FDC_PC_TO_PREFIX}")
configure_file(tools/fdc.pc.in ${PROJECT_BINARY_DIR}/fdc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fdc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# CMake: find_package(fdc) gives fdc::fdc (shared) and fdc::fdc_static.
include(CMakePackageConfigHelpers)
set(FDC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fdc)
install(EXPORT fdcTargets NAMESPACE fdc:: DESTINATION ${FDC_CMAKE_DIR})
configure_package_config_file(tools/fdcConfig.cmake.in ${PROJECT_BINARY_DIR}/fdcConfig.cmake
  INSTALL_DESTINATION ${FDC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fdcConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fdcConfig.cmake ${PROJECT_BINARY_DIR}/fdcConfigVersion.cmake
  DESTINATION ${FDC_CMAKE_DIR})

# Python: the package fdc (python/fdc) over libfdc.so, in a
# site-packages-style directory under the prefix; PYTHONPATH=<prefix>/
# FDC_PYTHON_DIR makes it importable. _install.py tells it where the
# library is, relative to itself, so the prefix can move.
set(FDC_PYTHON_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package fdc is installed, relative to the prefix")
file(RELATIVE_PATH FDC_PY_TO_LIBDIR ${CMAKE_INSTALL_PREFIX}/${FDC_PYTHON_DIR}/fdc
     ${CMAKE_INSTALL_FULL_LIBDIR})
file(WRITE ${PROJECT_BINARY_DIR}/python/_install.py
     "# Written by cmake: the library directory, relative to this package.\n"
     "LIBDIR_FROM_PACKAGE = \"${FDC_PY_TO_LIBDIR}\"\n")
install(FILES python/fdc/__init__.py python/fdc/_capi.py python/fdc/batch.py python/fdc/plan.py
              ${PROJECT_BINARY_DIR}/python/_install.py
        DESTINATION ${FDC_PYTHON_DIR}/fdc)
install(FILES python/examples/beaver_elevator_step.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fdc/examples)

if(FDC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FDC_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
if(FDC_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
