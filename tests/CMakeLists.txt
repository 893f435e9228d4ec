find_package(GTest REQUIRED)
include(GoogleTest)

# Integration tests read the shared data: HLSM_SHARED if set when configuring, else ../shared
# beside the repository. Tests that need it say so and skip when it is absent.
if(DEFINED ENV{HLSM_SHARED})
  set(HLSM_TEST_SHARED "$ENV{HLSM_SHARED}")
else()
  get_filename_component(HLSM_TEST_SHARED "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
endif()

add_library(hlsm_test_support INTERFACE)
target_include_directories(hlsm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# One test program per module, from tests/<module>/*_test.cpp.
function(hlsm_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(hlsm_${module}_tests ${sources})
  target_link_libraries(hlsm_${module}_tests PRIVATE ${ARGN} hlsm_test_support GTest::gtest_main)
  gtest_discover_tests(hlsm_${module}_tests
    PROPERTIES ENVIRONMENT "HLSM_SHARED=${HLSM_TEST_SHARED};HLSM_BIN=$<TARGET_FILE:hlsm>"
    DISCOVERY_TIMEOUT 60)
endfunction()

hlsm_module_tests(core hlsm_core)
hlsm_module_tests(alfred hlsm_alfred)
hlsm_module_tests(env hlsm_env)
hlsm_module_tests(sim hlsm_sim nlohmann_json::nlohmann_json)
hlsm_module_tests(mapping hlsm_mapping)
hlsm_module_tests(perception hlsm_perception)
hlsm_module_tests(highlevel hlsm_highlevel)
hlsm_module_tests(lowlevel hlsm_lowlevel)
hlsm_module_tests(agent hlsm_agent)
hlsm_module_tests(eval hlsm_eval hlsm_sim nlohmann_json::nlohmann_json)
hlsm_module_tests(app hlsm_alfred nlohmann_json::nlohmann_json)
add_dependencies(hlsm_app_tests hlsm)

# Every C++ file follows the repository's .clang-format.
find_program(CLANG_FORMAT_PROGRAM clang-format)
if(CLANG_FORMAT_PROGRAM)
  add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_style.sh)
endif()
