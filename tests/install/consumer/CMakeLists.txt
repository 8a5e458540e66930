# A program outside the candela tree that finds the installed package, as a user's would.
cmake_minimum_required(VERSION 3.22)
project(candela_consumer LANGUAGES CXX)
find_package(candela 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE candela::candela)
