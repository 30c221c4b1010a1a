# SPDX-License-Identifier: MIT
# The PVTOL flat_bs law in a 1 kHz loop, in C++17 on the header-only templates (main.cpp). Copy
# this folder and point LAWGEN_GENERATED_DIR at your generated headers (lawgen generate SPEC --out DIR):
#   cmake -S . -B build -DLAWGEN_GENERATED_DIR=/path/to/generated && cmake --build build && build/embed_cpp
cmake_minimum_required(VERSION 3.16)
project(embed_cpp LANGUAGES CXX)

set(LAWGEN_GENERATED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../generated" CACHE PATH
    "folder of the generated C++ headers (pvtol/plant.hpp, pvtol/laws/flat_bs.hpp)")

add_executable(embed_cpp main.cpp)
set_target_properties(embed_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(embed_cpp PRIVATE ${LAWGEN_GENERATED_DIR})
target_compile_options(embed_cpp PRIVATE -Wall -Wextra -Werror -pedantic)
