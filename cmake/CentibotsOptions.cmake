# One place for language level, warnings, sanitizers and ccache (STYLE.md, "Build").
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CENTIBOTS_WARNINGS_AS_ERRORS "Turn compiler warnings into errors (CI turns it on)" OFF)
option(CENTIBOTS_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CENTIBOTS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CENTIBOTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(CENTIBOTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Strict warnings for our own code only; generated DDS code gets none of them.
function(centibots_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(CENTIBOTS_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# centibots_add_library(<name> SOURCES ... DEPS ...) -> target centibots_<name>, alias centibots::<name>,
# public headers under <folder>/include.
function(centibots_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(centibots_${name} ${ARG_SOURCES})
  add_library(centibots::${name} ALIAS centibots_${name})
  target_include_directories(centibots_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(centibots_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(centibots_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  centibots_set_warnings(centibots_${name})
endfunction()

# centibots_add_executable(<name> SOURCES ... DEPS ...): every executable of the project.
function(centibots_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  centibots_set_warnings(${name})
endfunction()

# centibots_add_test(<name> SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
function(centibots_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_bin)
  centibots_set_warnings(${name})
  target_compile_definitions(${name} PRIVATE
    CENTIBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CENTIBOTS_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  include(GoogleTest)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
