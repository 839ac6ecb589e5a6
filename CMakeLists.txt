cmake_minimum_required(VERSION 3.20)
project(irme VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Incremental-recursive mechanistic-empirical pavement analysis")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IRME_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(IRME_BUILD_BENCHMARKS "Build the Google Benchmark suite (irme_bench)" ${PROJECT_IS_TOP_LEVEL})
option(IRME_WERROR "Treat compiler warnings as errors" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

include(cmake/irme_module.cmake)

# Under AddressSanitizer Eigen stops trusting glibc's 16-byte-aligned malloc and frees through
# its own aligned allocator (Eigen/src/Core/util/Memory.h tests __SANITIZE_ADDRESS__). Debian's
# libceres.a is built without the sanitizer and carries its own copies of Eigen's inline
# functions (PlainObjectBase::resize, ...); the linker may take those for ours, so one VectorXd
# would be allocated by plain malloc and freed by the sanitized aligned free: a
# heap-buffer-overflow report on correct code. A sanitized or fuzzing build therefore keeps
# Eigen's normal glibc allocation, the same as libceres.a's.
macro(irme_match_eigen_allocation_to_ceres)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endmacro()

# Sanitizers for the whole build (scripts/test.sh builds build-asan with "address;undefined").
set(IRME_SANITIZERS "" CACHE STRING "Sanitizers for every target, e.g. \"address;undefined\" (empty: none)")
if(IRME_SANITIZERS)
  list(JOIN IRME_SANITIZERS "," irme_sanitize)
  add_compile_options(-fsanitize=${irme_sanitize} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${irme_sanitize})
  irme_match_eigen_allocation_to_ceres()
endif()
# libFuzzer targets under fuzz/ (clang only): every library is instrumented for the fuzzer and
# built with AddressSanitizer and UndefinedBehaviorSanitizer. See CONTRIBUTING.md, "Fuzzing".
option(IRME_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(IRME_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "IRME_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
  irme_match_eigen_allocation_to_ceres()
endif()

add_subdirectory(src/irme)
add_subdirectory(src/cli)

if(IRME_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(IRME_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(IRME_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

option(IRME_BUILD_EXAMPLES "Build the C++ API example (irme_example_api)" ${PROJECT_IS_TOP_LEVEL})
if(IRME_BUILD_EXAMPLES)
  add_executable(irme_example_api examples/cpp-api/respond_api.cpp)
  target_link_libraries(irme_example_api PRIVATE irme::response)
  irme_warnings(irme_example_api)
  set_target_properties(irme_example_api PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# Installation: headers, libraries, the irme CLI, and a CMake package so that another project can
# find_package(irme) and link irme::irme (or one concern, e.g. irme::response).
include(CMakePackageConfigHelpers)
get_property(irme_module_targets GLOBAL PROPERTY IRME_MODULE_TARGETS)
install(TARGETS ${irme_module_targets} irme_all EXPORT irmeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS irme RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/irme DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT irmeTargets NAMESPACE irme:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/irme)
configure_package_config_file(cmake/irmeConfig.cmake.in ${PROJECT_BINARY_DIR}/irmeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/irme)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/irmeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/irmeConfig.cmake ${PROJECT_BINARY_DIR}/irmeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/irme)

option(IRME_BUILD_PYTHON "Build the Python module irme (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(IRME_BUILD_PYTHON)
  add_subdirectory(python)
else()
  set(IRME_PYTHON_EXECUTABLE "" CACHE INTERNAL "")  # scripts/test.sh then skips pytest, saying why
endif()
