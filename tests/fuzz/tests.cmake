# Included from tests/CMakeLists.txt: the hardening tests that need more
# than a test_*.c file (see docs/untrusted-diagrams.md).

# Every input the fuzzers ever found, replayed through the same entry
# functions (tests/fuzz/regressions/<target>/*), with gcc and no libFuzzer.
add_executable(fdc_fuzz_replay ${CMAKE_CURRENT_LIST_DIR}/replay.c
                               ${CMAKE_CURRENT_LIST_DIR}/fuzz_entries.c)
target_include_directories(fdc_fuzz_replay PRIVATE ${FDC_RUNTIME_INCLUDES})
target_compile_options(fdc_fuzz_replay PRIVATE ${FDC_WARNINGS})
target_link_libraries(fdc_fuzz_replay PRIVATE fdc)
add_test(NAME fuzz/regressions
         COMMAND fdc_fuzz_replay ${CMAKE_CURRENT_LIST_DIR}/regressions
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz/regressions PROPERTIES ENVIRONMENT
                     "FDC_LIB_PATH=${PROJECT_SOURCE_DIR}/lib")

# fdcrun under valgrind: no leak, no invalid access, on a small diagram.
# Skipped (77) without valgrind; not added under the sanitizers, which
# valgrind cannot run with.
if(NOT FDC_SANITIZE)
  add_test(NAME fuzz/valgrind_fdcrun
           COMMAND sh -c "command -v valgrind >/dev/null || exit 77; \
valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
--error-exitcode=1 \"$1\" \"$2\" -o \"$3\"" sh $<TARGET_FILE:fdcrun>
                   ${CMAKE_CURRENT_LIST_DIR}/valgrind_small.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/valgrind_small.csv
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz/valgrind_fdcrun PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT
                       "FDC_LIB_PATH=${PROJECT_SOURCE_DIR}/lib")
endif()
