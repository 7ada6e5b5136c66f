# A tiny project that uses an installed pkmfe through its package config.
cmake_minimum_required(VERSION 3.20)
project(pkmfe_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(pkmfe CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pkmfe::pkmfe)
