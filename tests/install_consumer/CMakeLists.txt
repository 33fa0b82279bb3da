# A user's program built against an installed finwing: find_package(finwing).
cmake_minimum_required(VERSION 3.22)
project(finwing_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(finwing REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE finwing::finwing)
