pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(fdc_test_support STATIC support/harness.c)
target_include_directories(fdc_test_support PUBLIC support ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fdc_test_support PUBLIC fdc PkgConfig::CMOCKA)
target_compile_options(fdc_test_support PRIVATE ${FDC_WARNINGS})

# An allocator that refuses large requests, preloaded into fdcrun to reach
# its out-of-memory exit (under the sanitizers, ASan's own
# max_allocation_size_mb does the same).
add_library(fdc_failmalloc SHARED support/failmalloc.c)
target_link_libraries(fdc_failmalloc PRIVATE ${CMAKE_DL_LIBS})
if(FDC_SANITIZE)
  set(FDC_FAILMALLOC "")
else()
  set(FDC_FAILMALLOC "$<TARGET_FILE:fdc_failmalloc>")
endif()

# Every tests/blocks/test_<Name>.c and tests/runtime/test_<what>.c is a test
# program; the source and build directories are passed so that tests can
# find diagrams and data.
file(GLOB FDC_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/blocks/test_*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/test_*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/model/test_*.c)
foreach(src IN LISTS FDC_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fdc_test_support)
  target_compile_options(${name} PRIVATE ${FDC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(${name} PRIVATE
    FDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FDC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FDCRUN="$<TARGET_FILE:fdcrun>" FDC_FAILMALLOC="${FDC_FAILMALLOC}")
  # Tests run fdcrun: build it with them.
  add_dependencies(${name} fdcrun fdc_failmalloc)
  add_test(NAME ${group}/${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The library under test is this tree's lib/, before an installed fdc's.
  set_tests_properties(${group}/${name} PROPERTIES ENVIRONMENT
                       "FDC_LIB_PATH=${PROJECT_SOURCE_DIR}/lib")
endforeach()

# Hardening: fuzz regressions replay and fdcrun under valgrind.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tests.cmake)

# Style: every C file as clang-format writes it (tools/install-deps.sh
# installs clang-format; without it the check is not registered).
find_program(FDC_CLANG_FORMAT clang-format)
if(FDC_CLANG_FORMAT)
  add_test(NAME style/clang-format
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${FDC_CLANG_FORMAT}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/tools/check_format.cmake)
endif()
