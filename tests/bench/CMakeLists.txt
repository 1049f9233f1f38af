# Benchmark programs: they print figures and are not tests (nothing here is
# registered with ctest). Build type RelWithDebInfo (the default) or
# Release gives the figures that matter.
add_executable(bench_beaver bench_beaver.c beaver_fused.c)
target_include_directories(bench_beaver PRIVATE ${FDC_RUNTIME_INCLUDES})
target_link_libraries(bench_beaver PRIVATE fdc m)
target_compile_options(bench_beaver PRIVATE ${FDC_WARNINGS})
target_compile_definitions(bench_beaver PRIVATE FDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_build bench_build.c)
target_include_directories(bench_build PRIVATE ${FDC_RUNTIME_INCLUDES})
target_link_libraries(bench_build PRIVATE fdc)
target_compile_options(bench_build PRIVATE ${FDC_WARNINGS})

add_executable(bench_f16 bench_f16.c f16_fused.c)
target_include_directories(bench_f16 PRIVATE ${FDC_RUNTIME_INCLUDES})
target_link_libraries(bench_f16 PRIVATE fdc m)
target_compile_options(bench_f16 PRIVATE ${FDC_WARNINGS})
target_compile_definitions(bench_f16 PRIVATE FDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_batch bench_batch.c)
target_include_directories(bench_batch PRIVATE ${FDC_RUNTIME_INCLUDES})
target_link_libraries(bench_batch PRIVATE fdc)
target_compile_options(bench_batch PRIVATE ${FDC_WARNINGS})
target_compile_definitions(bench_batch PRIVATE FDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FDCRUN="$<TARGET_FILE:fdcrun>")
add_dependencies(bench_batch fdcrun)
