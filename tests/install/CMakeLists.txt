# A project of its own that uses the installed manitour package: plans a scene and prints the tour.
cmake_minimum_required(VERSION 3.25)
project(manitour_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(manitour 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE manitour::manitour)
