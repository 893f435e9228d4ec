find_package(GTest REQUIRED)
include(GoogleTest)

# Integration tests read the shared data: HLSM_SHARED if set when configuring, else ../shared
# beside the repository. Tests that need it say so and skip when it is absent.
if(DEFINED ENV{HLSM_SHARED})
  set(HLSM_TEST_SHARED "$ENV{HLSM_SHARED}")
else()
  get_filename_component(HLSM_TEST_SHARED "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
endif()

# The scene cache the integration tests share (HLSM_TEST_SCENES): the scenes.build test
# compiles the 120 floor plans into it once per CTest run (reused while the hlsm program and
# the inputs are unchanged), as the setup of the hlsm_scenes fixture. Without the shared data
# it is skipped, and the tests needing it skip as they do.
set(HLSM_TEST_SCENES "${CMAKE_BINARY_DIR}/test_scenes")
add_test(NAME scenes.build
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_scenes.sh $<TARGET_FILE:hlsm>
                 ${HLSM_TEST_SHARED} ${HLSM_TEST_SCENES})
set_tests_properties(scenes.build PROPERTIES FIXTURES_SETUP hlsm_scenes SKIP_RETURN_CODE 77)

add_library(hlsm_test_support INTERFACE)
target_include_directories(hlsm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# A test program of `sources` (GoogleTest, each test its own CTest test); `scenes`: its
# tests read the shared scene cache, so require the fixture that builds it.
function(hlsm_test_program name sources libs scenes)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${libs} hlsm_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set(environment "HLSM_SHARED=${HLSM_TEST_SHARED};HLSM_BIN=$<TARGET_FILE:hlsm>")
  set(fixture "")
  if(scenes)
    list(APPEND environment "HLSM_TEST_SCENES=${HLSM_TEST_SCENES}")
    set(fixture "FIXTURES_REQUIRED hlsm_scenes")
    add_dependencies(${name} hlsm)  # the fixture runs it
  endif()
  # The discovered tests' properties, set by a script CTest reads after the discovered list:
  # gtest_discover_tests' PROPERTIES would split the environment list into separate words
  # and so set its first variable only (CMake 3.25).
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(GENERATE OUTPUT ${script} CONTENT "if(${name}_TESTS)
  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT \"${environment}\" ${fixture})
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# Per module, one program of its unit tests (tests/<module>/*_test.cpp) and one of its
# integration tests on the shared data (*_integration_test.cpp), so that unit tests never
# wait for the scenes. SCENES: the integration tests read the compiled scenes, from the
# hlsm_scenes fixture.
function(hlsm_module_tests module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SCENES" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  file(GLOB integration CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_integration_test.cpp)
  if(integration)
    list(REMOVE_ITEM sources ${integration})
  endif()
  if(sources)
    hlsm_test_program(hlsm_${module}_tests "${sources}" "${arg_UNPARSED_ARGUMENTS}" OFF)
  endif()
  if(integration)
    hlsm_test_program(hlsm_${module}_integration_tests "${integration}"
                      "${arg_UNPARSED_ARGUMENTS}" ${arg_SCENES})
  endif()
endfunction()

hlsm_module_tests(core hlsm_core)
hlsm_module_tests(alfred hlsm_alfred)
hlsm_module_tests(language hlsm_language)
hlsm_module_tests(nn hlsm_nn)
hlsm_module_tests(training hlsm_training SCENES)
add_dependencies(hlsm_training_integration_tests hlsm)
hlsm_module_tests(env hlsm_env)
hlsm_module_tests(sim hlsm_sim nlohmann_json::nlohmann_json SCENES)
hlsm_module_tests(mapping hlsm_mapping)
hlsm_module_tests(perception hlsm_perception)
hlsm_module_tests(highlevel hlsm_highlevel hlsm_training hlsm_sim nlohmann_json::nlohmann_json SCENES)
hlsm_module_tests(lowlevel hlsm_lowlevel)
hlsm_module_tests(agent hlsm_agent)
hlsm_module_tests(learning hlsm_learning SCENES)
hlsm_module_tests(eval hlsm_eval hlsm_sim nlohmann_json::nlohmann_json SCENES)
hlsm_module_tests(app hlsm_alfred nlohmann_json::nlohmann_json SCENES)
add_dependencies(hlsm_app_tests hlsm)

# Every C++ file follows the repository's .clang-format.
find_program(CLANG_FORMAT_PROGRAM clang-format)
if(CLANG_FORMAT_PROGRAM)
  add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_style.sh)
endif()
