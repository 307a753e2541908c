# A project outside shipfit that uses the installed package (tests/install/CMakeLists.txt).
cmake_minimum_required(VERSION 3.16)
project(shipfit_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(shipfit REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE shipfit::shipfit)
