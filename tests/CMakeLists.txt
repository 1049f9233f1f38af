pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(fdc_test_support STATIC support/harness.c)
target_include_directories(fdc_test_support PUBLIC support ${FDC_RUNTIME_INCLUDES})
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

# The results tests decode the PNG pictures they make.
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
foreach(t test_plot test_draw test_matfile test_progress)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE PkgConfig::PNG)
  endif()
endforeach()
# ... and reads MAT files back with libmatio itself.
foreach(t test_matfile test_batch)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE PkgConfig::MATIO)
  endif()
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

# Sizes: no runtime/ file over 800 lines and no function over 120, but what
# tools/check_sizes.py's commented allow-list names.
if(FDC_PYTHON3)
  add_test(NAME style/sizes
    COMMAND ${FDC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check_sizes.py ${PROJECT_SOURCE_DIR}/runtime)
endif()

# Both load libfdc.so into a program that is not instrumented (Python, a
# program built against the installed library), which an AddressSanitizer
# build of the library cannot be: they run in the ordinary build only.
if(NOT FDC_SANITIZE)
# The Python tests, one folder (python/tests): the package over the build
# tree's libfdc.so, and fdcrun's CSV and MAT files read by numpy and
# scipy.io.loadmat (skipped without scipy). The Python with numpy, scipy
# and pytest is Debian's (tools/install-deps.sh); another can be named with
# -DFDC_PYTHON=. pytest exits 5 when it collects no test, which
# ctest counts as a failure like any other non-zero exit.
find_program(FDC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FDC_PYTHON NAMES python3)
add_test(NAME python/pytest
  COMMAND ${FDC_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python/pytest PROPERTIES ENVIRONMENT
  "FDC_LIBRARY=$<TARGET_FILE:fdc_shared>;FDC_LIB_PATH=${PROJECT_SOURCE_DIR}/lib;FDCRUN=$<TARGET_FILE:fdcrun>")

# Installing: a temporary prefix, used by pkg-config, find_package, the
# installed fdcrun and the installed Python package, then moved
# (tests/install/run.sh).
add_test(NAME install/prefix
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${FDC_PYTHON})
endif()

# Static analysis: cppcheck over runtime/ and blocks/ with no finding but
# the commented ones in .ci/cppcheck-suppressions.txt (tools/cppcheck.sh;
# tools/install-deps.sh installs cppcheck; without it the check is not
# registered).
find_program(FDC_CPPCHECK cppcheck)
if(FDC_CPPCHECK)
  add_test(NAME style/cppcheck COMMAND ${PROJECT_SOURCE_DIR}/tools/cppcheck.sh)
endif()

# A one-node Slurm cluster started by the test itself (as root; otherwise
# skipped): a batch study as a job array and a dependent merge job.
add_test(NAME cluster/slurm
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm.sh $<TARGET_FILE:fdcrun>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster/slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
