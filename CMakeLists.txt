cmake_minimum_required(VERSION 3.25)
project(undex VERSION 0.1.0 DESCRIPTION "SPH hydrocode for underwater explosions" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(UNDEX_WERROR "Treat warnings as errors" OFF)
option(UNDEX_BUILD_TESTS "Build the unit and validation tests" ON)
option(UNDEX_BUILD_BENCH "Define the micro-benchmarks (target undex_bench, built by `make bench`)" ON)
option(UNDEX_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(UNDEX_FUZZ "Build the libFuzzer targets of fuzz/ (clang; the fuzz preset, docs/testing.md)" OFF)
option(UNDEX_NATIVE "Compile for this machine's CPU (-march=native): AVX2/AVX-512 and FMA in the neighbour loops" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Dependencies: all from Debian packages, nothing downloaded at build time.
# toml++ from its headers (not Debian's libtomlplusplus.so), with std::from_chars and
# std::to_chars for floating point (TOML_FLOAT_CHARCONV, off in that build for GCC): its
# fallback reads and prints each float through a std::stringstream, which takes a failed
# allocation for the end of the number, a syntax error or a number cut short in the resolved
# case (docs/testing.md, UNDEX_FAIL_ALLOC). In the fuzz build libFuzzer sees (and ASan
# checks) its parser so too.
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1 TOML_FLOAT_CHARCONV=1)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
enable_language(C)  # FindHDF5 compiles a C test program
find_package(HDF5 REQUIRED COMPONENTS C)  # checkpoints (src/io/checkpoint.cpp)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # the checkpoints' SHA-256 digests (src/io/sha256.cpp)
# Regions shaped by an STL surface: reading, orientation, signed distance, volume
# (src/geometry/stl_module/, the module undex_stl.so that src/geometry/closed_surface.cpp loads).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOGeometry)

add_library(undex_warnings INTERFACE)
target_compile_options(undex_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${UNDEX_WERROR}>:-Werror>)
# Every target links undex_warnings, so this instruments undex_lib, undex and undex_tests.
# float-cast-overflow is not part of GCC's `undefined`; -fno-sanitize-recover makes every UB
# finding abort the process (a failed test), not a line in its log (docs/testing.md).
if(UNDEX_SANITIZE)
  set(UNDEX_SANITIZERS address,undefined,float-cast-overflow)
  # toml++ is compiled from its headers (TOML_FLOAT_CHARCONV), so its formatter's float casts
  # are instrumented too: those two checks recover, so that fuzz/ubsan.supp (make sanitize's
  # UBSAN_OPTIONS) can leave toml_formatter.inl out; halt_on_error=1 still stops every other.
  target_compile_options(undex_warnings INTERFACE -fsanitize=${UNDEX_SANITIZERS} -fno-sanitize-recover=all
                         -fsanitize-recover=float-cast-overflow,signed-integer-overflow
                         -fno-sanitize=unreachable  # toml++ 3.3's, as in the fuzz build (docs/testing.md)
                         -fno-omit-frame-pointer)
  target_link_options(undex_warnings INTERFACE -fsanitize=${UNDEX_SANITIZERS})
  # src/app/allocation_faults.cpp leaves ASan its own operator new; the tests that need
  # UNDEX_FAIL_ALLOC skip.
  target_compile_definitions(undex_warnings INTERFACE UNDEX_SANITIZE=1)
endif()

if(UNDEX_FUZZ)  # libFuzzer's coverage in every target; the fuzz targets link its runtime
  target_compile_options(undex_warnings INTERFACE -fsanitize=fuzzer-no-link
                         # UBSan suppressions (fuzz/ubsan.supp: toml++'s formatter) apply only
                         # to checks that recover; UBSAN_OPTIONS=halt_on_error=1 (fuzz/run.sh)
                         # still stops the run on every report the file does not name
                         -fsanitize-recover=float-cast-overflow,signed-integer-overflow
                         # clang only: the sanitizers stop the simd loops vectorising, and it
                         # takes a capture used in one branch of an if constexpr for unused
                         -Wno-pass-failed -Wno-unused-lambda-capture
                         # toml++ 3.3 reaches a __builtin_unreachable() on most characters in
                         # U+00A1-U+0499 after a value (is_non_ascii_horizontal_whitespace), a
                         # report UBSan cannot be told to pass over; undex has none of its own
                         -fno-sanitize=unreachable)
endif()

configure_file(src/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/version.hpp @ONLY)

file(GLOB_RECURSE UNDEX_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER UNDEX_LIB_SOURCES EXCLUDE REGEX ".*/src/(app|geometry/stl_module)/.*")

# VTK in a module of its own, loaded (dlopen) only by a run with an STL region: linked in,
# its libraries took 18 MB of resident memory in every process. Beside the executables.
add_library(undex_stl MODULE ${CMAKE_SOURCE_DIR}/src/geometry/stl_module/vtk_surface.cpp)
target_include_directories(undex_stl PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(undex_stl PRIVATE ${VTK_LIBRARIES} undex_warnings)
set_target_properties(undex_stl PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                      CXX_VISIBILITY_PRESET hidden)

add_library(undex_lib STATIC ${UNDEX_LIB_SOURCES})
target_include_directories(undex_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(undex_lib PUBLIC tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX PRIVATE HDF5::HDF5 OpenSSL::Crypto ${CMAKE_DL_LIBS} undex_warnings)
add_dependencies(undex_lib undex_stl)  # whatever links the library can read STL surfaces
# sqrt and friends never set errno: lets the compiler keep the neighbour sums in registers
# (with errno, each sqrt carries a call path that spills them). Results are unchanged.
target_compile_options(undex_lib PUBLIC -fno-math-errno)
# The flat neighbour loops vectorise; for this machine's vector width they need -march.
# Results differ from a generic build only by round-off (contracted multiply-adds).
if(UNDEX_NATIVE)
  target_compile_options(undex_lib PUBLIC -march=native)
endif()

file(GLOB UNDEX_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(undex ${UNDEX_APP_SOURCES})
target_link_libraries(undex PRIVATE undex_lib CLI11::CLI11 undex_warnings)
# `undex validate` runs ${UNDEX_SOURCE_DIR}/validation/validate.py.
target_compile_definitions(undex PRIVATE UNDEX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(UNDEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UNDEX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(UNDEX_FUZZ)
  add_subdirectory(fuzz)
endif()
