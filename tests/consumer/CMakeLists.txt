# A project outside irme that uses it as an installed package: find_package(irme), link one
# concern (irme::response), build the README's C++ API example.
cmake_minimum_required(VERSION 3.20)
project(irme_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(irme 0.1 REQUIRED)
add_executable(consumer ${IRME_EXAMPLE_SOURCE})
target_link_libraries(consumer PRIVATE irme::response)
