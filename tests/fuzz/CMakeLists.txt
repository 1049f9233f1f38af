# libFuzzer targets (configure with CC=clang -DFDC_FUZZ=ON; see run.sh).
# The library itself is built with coverage instrumentation and ASan +
# UBSan, so everything that links it in this build carries them too.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FDC_FUZZ needs clang: configure with CC=clang")
endif()

set(FDC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
target_compile_options(fdc PRIVATE -fsanitize=fuzzer-no-link ${FDC_FUZZ_SANITIZERS})
target_link_options(fdc INTERFACE -fsanitize=address,undefined)

foreach(target diagram value oppoint)
  add_executable(fuzz_${target} fuzz_target.c fuzz_entries.c)
  target_include_directories(fuzz_${target} PRIVATE ${FDC_RUNTIME_INCLUDES})
  target_compile_definitions(fuzz_${target} PRIVATE FDC_FUZZ_ENTRY=fdc_fuzz_${target})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${FDC_FUZZ_SANITIZERS}
                                                ${FDC_WARNINGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${FDC_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${target} PRIVATE fdc)
endforeach()
