# A program of rdopt's users, built against an installed rdopt.
cmake_minimum_required(VERSION 3.22)
project(consumer LANGUAGES CXX)
find_package(rdopt 0.1 REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE rdopt::solver)
