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
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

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

file(GLOB FDC_RUNTIME_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/*.c)
list(REMOVE_ITEM FDC_RUNTIME_SOURCES ${PROJECT_SOURCE_DIR}/runtime/main.c)

add_library(fdc ${FDC_RUNTIME_SOURCES} ${FDC_BLOCK_SOURCES} ${FDC_REGISTRY_C} ${FDC_SCHEMA_C})
target_include_directories(fdc
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/blocks/core
          ${PROJECT_SOURCE_DIR}/blocks/fdc)
target_compile_options(fdc PRIVATE ${FDC_WARNINGS})
target_compile_definitions(fdc PRIVATE FDC_VERSION="${PROJECT_VERSION}"
  FDC_LIBDIR_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/fdc/lib"
  FDC_LIBDIR_SOURCE="${PROJECT_SOURCE_DIR}/lib")
target_link_libraries(fdc PUBLIC PkgConfig::LIBXML2 SUNDIALS::arkode SUNDIALS::kinsol
  SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
  PkgConfig::LAPACKE PkgConfig::GSL m)
set_target_properties(fdc PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

add_executable(fdcrun runtime/main.c)
target_include_directories(fdcrun PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(fdcrun PRIVATE ${FDC_WARNINGS})
target_compile_definitions(fdcrun PRIVATE FDC_VERSION="${PROJECT_VERSION}")
target_link_libraries(fdcrun PRIVATE fdc)

install(TARGETS fdcrun fdc
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fdc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY lib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fdc/lib)
install(FILES docs/fdc.xsd DESTINATION ${CMAKE_INSTALL_DATADIR}/fdc)
configure_file(tools/fdc.pc.in ${PROJECT_BINARY_DIR}/fdc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fdc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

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
