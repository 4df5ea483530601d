# One GoogleTest executable per stage, from every .cpp in tests/<stage>/.
find_package(GTest REQUIRED)
include(GoogleTest)

# zebc_test_suite(NAME DIR LIBS...): TEST_TIMEOUT bounds a whole test case.
function(zebc_test_suite name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_compile_options(${name} PRIVATE ${ZEBC_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ZEBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ZEBC_SHARED_DIR="${ZEBC_SHARED_DIR}"
    ZEBC_BINARY="$<TARGET_FILE:zebc>")
  add_dependencies(${name} zebc)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${dir})
endfunction()

zebc_test_suite(zebc_frontend_tests frontend zebc_frontend)
# tests/frontend/lexer_test.cpp compares the hand-written lexer with the
# generated one, which only the parser's implementation otherwise sees.
if(TARGET zebc_frontend_tests)
  target_link_libraries(zebc_frontend_tests PRIVATE zebc_grammar)
endif()
zebc_test_suite(zebc_ir_tests ir zebc_ir)
zebc_test_suite(zebc_backend_tests backend zebc_backend)
zebc_test_suite(zebc_cli_tests cli zebc_backend PkgConfig::HTTPLIB)

# The JavaScript clients (tests/js: three.js, the glTF validator, Playwright
# driving Chromium for the viewer) are installed with npm and run in this
# build-tree folder (tests/support/js_client.h).
foreach(suite zebc_backend_tests zebc_cli_tests)
  if(TARGET ${suite})
    target_compile_definitions(${suite} PRIVATE ZEBC_JS_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/js")
  endif()
endforeach()
