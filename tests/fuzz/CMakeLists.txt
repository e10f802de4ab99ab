# Fuzz targets for every parser and decoder (issue 15). With -DWAYMARK_FUZZ=ON (clang only) each is a
# libFuzzer program (scripts/fuzz runs them); in the normal build each is the same LLVMFuzzerTestOneInput
# behind regression_main.cpp, which ctest runs on the seed corpus and on every crash kept in
# regressions/<target>/, so that a crash once found stays fixed. Each links only the libraries it needs.

# No Q_OBJECT here: no moc steps.
add_library(waymark_fuzz_input STATIC fuzz_input.cpp)
set_target_properties(waymark_fuzz_input PROPERTIES AUTOMOC OFF)
target_link_libraries(waymark_fuzz_input PUBLIC Qt6::Core)
waymark_defaults(waymark_fuzz_input)

set(WAYMARK_FUZZ_TARGETS "" CACHE INTERNAL "")

# waymark_fuzz_target(<name> LIBS ...): <name>_fuzz.cpp as fuzz_<name>, its corpus in corpus/<name>.
function(waymark_fuzz_target name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    set(target fuzz_${name})
    add_executable(${target} ${name}_fuzz.cpp)
    set_target_properties(${target} PROPERTIES AUTOMOC OFF)
    if(WAYMARK_FUZZ)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    else()
        target_sources(${target} PRIVATE regression_main.cpp)
    endif()
    target_link_libraries(${target} PRIVATE waymark_fuzz_input ${ARG_LIBS})
    waymark_defaults(${target})
    set(replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(WAYMARK_FUZZ)
        # libFuzzer runs the folders' files once and stops.
        add_test(NAME fuzz_replay_${name} COMMAND ${target} -runs=0 ${replay})
    else()
        add_test(NAME fuzz_replay_${name} COMMAND ${target} ${replay})
    endif()
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 120 LABELS fuzz ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
    set(WAYMARK_FUZZ_TARGETS ${WAYMARK_FUZZ_TARGETS} ${target} CACHE INTERNAL "")
endfunction()

waymark_fuzz_target(map_yaml LIBS waymark_io)
waymark_fuzz_target(pgm_image LIBS waymark_io)
waymark_fuzz_target(map_image LIBS waymark_io)
waymark_fuzz_target(project_json LIBS waymark_io)
waymark_fuzz_target(pressure_csv LIBS waymark_io)
waymark_fuzz_target(vda5050_message LIBS waymark_io)
waymark_fuzz_target(link_frame LIBS waymark_io Qt6::WebSockets Qt6::Network)
waymark_fuzz_target(vcard LIBS waymark_model)
waymark_fuzz_target(doorplate_payload LIBS waymark_model)
waymark_fuzz_target(doorplate_templates LIBS waymark_io)
waymark_fuzz_target(camera_calibration LIBS waymark_io)
waymark_fuzz_target(camera_rig LIBS waymark_io)
waymark_fuzz_target(tum_trajectory LIBS waymark_io)
waymark_fuzz_target(image_list LIBS waymark_io)

# `ninja waymark_fuzz_targets` builds them all and nothing else (scripts/fuzz).
add_custom_target(waymark_fuzz_targets DEPENDS ${WAYMARK_FUZZ_TARGETS})
