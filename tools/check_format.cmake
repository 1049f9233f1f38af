# Fails when a C source or header of the project is not as clang-format
# (with the project's .clang-format) would write it; clang-format names
# each file and line. Run by the ctest test style/clang-format:
#   cmake -DCLANG_FORMAT=clang-format -DSOURCE_DIR=. -P tools/check_format.cmake
file(GLOB_RECURSE sources
  ${SOURCE_DIR}/blocks/*.c ${SOURCE_DIR}/blocks/*.h
  ${SOURCE_DIR}/include/*.h
  ${SOURCE_DIR}/runtime/*.c ${SOURCE_DIR}/runtime/*.h
  ${SOURCE_DIR}/tests/*.c ${SOURCE_DIR}/tests/*.h)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "these files are not clang-formatted: run\n"
    "  clang-format -i <file>\non each file named above")
endif()
