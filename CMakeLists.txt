cmake_minimum_required(VERSION 3.20)
project(zebc VERSION 0.1.0 LANGUAGES CXX)

# zebc: the Zebedee toolchain. One library per pipeline stage, each depending
# only on the stages before it: grammar -> frontend -> ir -> backend -> tools.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(ZEBC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ZEBC_BUILD_TESTS "Build the test suite" ON)
option(ZEBC_BUILD_BENCH "Build the benchmarks" ON)

if(ZEBC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(antlr4-runtime REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# cpp-httplib (Debian's libcpp-httplib-dev): the `zebc view --watch` server.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_program(ANTLR4_TOOL antlr4 REQUIRED)

# The shared data some tests and benchmarks read (the CMU motion capture
# takes, the realism probe, the KDL anchor's targets): `../shared` beside
# the clone unless -DZEBC_SHARED_DIR=... says otherwise. Those tests are
# skipped, with a message naming what is missing, when it is absent, and
# those benchmarks say so (README, "Data").
set(ZEBC_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "the shared data folder (data/mocap/cmu-iclone, tools/realism.py, anchors/kdl-bench)")
get_filename_component(ZEBC_SHARED_DIR "${ZEBC_SHARED_DIR}" ABSOLUTE)

# Warnings for our own code only; generated ANTLR code is compiled without them.
set(ZEBC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)

# zebc_stage(NAME DIR LIBS...): one static library from every .cpp under DIR.
function(zebc_stage name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${ZEBC_WARNINGS})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    # A stage whose issue has not landed yet: headers only.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

add_compile_definitions(ZEBC_VERSION="${PROJECT_VERSION}")

add_subdirectory(grammar)
add_subdirectory(frontend)
add_subdirectory(ir)
add_subdirectory(backend)
add_subdirectory(tools)

if(ZEBC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ZEBC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
