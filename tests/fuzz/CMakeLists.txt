# libFuzzer targets, built with ASan + UBSan (clang only). The reader sources are compiled
# again with instrumentation rather than linking the plain evo library.
set(EVO_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
set(EVO_BVH_READER_SOURCES ${EVO_SOURCES})
list(FILTER EVO_BVH_READER_SOURCES INCLUDE REGEX "/(core/.*|motion/(channel|skeleton|motion)|io/bvh(reader|writer))\\.cpp$")

add_executable(fuzz_bvh fuzz_bvh.cpp ${EVO_BVH_READER_SOURCES})
target_include_directories(fuzz_bvh PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_bvh PRIVATE Qt6::Core Eigen3::Eigen)
target_compile_options(fuzz_bvh PRIVATE ${EVO_FUZZ_FLAGS})
target_link_options(fuzz_bvh PRIVATE ${EVO_FUZZ_FLAGS})

# ctest runs it for a bounded time on a corpus seeded from the shared clips (the work
# corpus lives in the build tree and grows from run to run; a fixed -seed makes a clean
# checkout fuzz the same inputs every time, so CI is repeatable and a find reproducible).
set(EVO_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in ctest")
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus_bvh")
add_test(NAME fuzz_bvh
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1
          $<TARGET_FILE:fuzz_bvh> -max_total_time=${EVO_FUZZ_SECONDS} -max_len=8192 -rss_limit_mb=2048
          -timeout=10 -print_final_stats=1 -seed=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ "${corpus}"
          "${EVO_SHARED_MOTIONS}" "${CMAKE_CURRENT_SOURCE_DIR}/seeds" "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
set_tests_properties(fuzz_bvh PROPERTIES LABELS fuzz TIMEOUT 600)
file(MAKE_DIRECTORY "${corpus}")

# fuzz_project and fuzz_assimp share the whole engine, compiled once with coverage and
# sanitizers (fuzzer-no-link: the fuzzer's main is linked into the targets only). Assimp
# itself is the system library, not instrumented; fuzz_assimp.cpp says how its own faults are
# told from ours.
add_library(evo_fuzz STATIC ${EVO_SOURCES})
target_include_directories(evo_fuzz PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(evo_fuzz PUBLIC Qt6::Core Qt6::Concurrent Eigen3::Eigen assimp::assimp)
target_compile_options(evo_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer -g -O1)
# The Assimp scene conversion samples every joint at every frame through Eigen: a 40,000-frame,
# 24-joint glTF took 130 s at -O1 with comparison tracing (40 % of it in the tracing hooks),
# 23 s like this (1.1 s in a release build). Its comparisons guide no mutation worth having:
# the input is parsed by Assimp, which is not instrumented.
set_source_files_properties("${PROJECT_SOURCE_DIR}/libevo/io/assimpscene.cpp" TARGET_DIRECTORY evo_fuzz
                            PROPERTIES COMPILE_OPTIONS "-O2;-fno-sanitize-coverage=trace-cmp")

# evo_add_fuzz_test(NAME SECONDS MAX_LEN TIMEOUT [FRESH] [ARGS ...] [ENV VAR=value...] SEEDS dir...):
# the target NAME (NAME.cpp against evo_fuzz) and a ctest that runs it for SECONDS on a work
# corpus in the build tree seeded from the SEEDS folders (read-only), with Qt's hashing
# unseeded so a run's path does not depend on the process (with -seed=1, a run repeats
# as long as its timing lets it); one input taking more
# than TIMEOUT seconds is a failure. The work corpus grows from run to run unless FRESH: then
# each run starts from the seeds again (libFuzzer first runs the whole corpus, however long
# that takes, so a corpus of slow inputs would stretch every later run).
function(evo_add_fuzz_test name seconds max_len timeout)
  cmake_parse_arguments(ARG "FRESH" "" "ARGS;SEEDS;ENV" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE evo_fuzz)
  target_compile_options(${name} PRIVATE ${EVO_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${EVO_FUZZ_FLAGS})
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}")
  file(MAKE_DIRECTORY "${work}")
  set(fresh)
  if(ARG_FRESH)
    set(fresh sh -c "rm -rf \"$0\" && mkdir -p \"$0\" && exec \"$@\"" "${work}")
  endif()
  add_test(NAME ${name}
    COMMAND ${fresh} ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 QT_HASH_SEED=0 ${ARG_ENV}
            $<TARGET_FILE:${name}> -max_total_time=${seconds} -max_len=${max_len} -rss_limit_mb=2048
            -timeout=${timeout} -print_final_stats=1 -seed=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${ARG_ARGS}
            "${work}" ${ARG_SEEDS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

# The .motionevo reader, with the evolution state openSession() restores. Project JSON is
# large (the clip is embedded), hence the 256 KiB inputs.
set(EVO_FUZZ_PROJECT_SECONDS 45 CACHE STRING "Seconds fuzz_project runs in ctest")
evo_add_fuzz_test(fuzz_project ${EVO_FUZZ_PROJECT_SECONDS} 262144 10
  ARGS "-dict=${CMAKE_CURRENT_SOURCE_DIR}/project.dict"
  SEEDS "${PROJECT_SOURCE_DIR}/resources/samples" "${CMAKE_CURRENT_SOURCE_DIR}/../data/projects"
        "${CMAKE_CURRENT_SOURCE_DIR}/seeds-project" "${CMAKE_CURRENT_SOURCE_DIR}/regressions-project")

# The Assimp import (FBX, glTF/GLB, Collada); the shared clips above 1 MiB are truncated.
# One input may take 120 s: a clip near the importer's limits (1,000,000 frames) is sampled
# for over a minute under the sanitizers (a 40,000-frame, 24-joint glTF: 23 s, see above).
# Such an input still running when the time is up lengthens the run (up to ~20 s seen), so
# 35 s here keeps the three fuzz tests near 150 s. Leaks inside Assimp itself are suppressed
# (assimp.lsan.supp says which).
set(EVO_FUZZ_ASSIMP_SECONDS 35 CACHE STRING "Seconds fuzz_assimp runs in ctest")
evo_add_fuzz_test(fuzz_assimp ${EVO_FUZZ_ASSIMP_SECONDS} 1048576 120 FRESH
  ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/assimp.lsan.supp:print_suppressions=0"
  SEEDS "${EVO_SHARED_MOTIONS}" "${CMAKE_CURRENT_SOURCE_DIR}/seeds-assimp" "${CMAKE_CURRENT_SOURCE_DIR}/regressions-assimp")
