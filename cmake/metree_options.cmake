# Compiler settings shared by every target of ours; third-party headers (CGAL, Boost, GMP, RapidCheck)
# come in as system headers. Warnings are errors only in the presets (CMAKE_COMPILE_WARNING_AS_ERROR in
# CMakePresets.json: dev, ci, asan-ubsan, fuzz), never in a user's plain build: gcc 12 at -O3 reports
# false -Wstringop-overflow and -Wrestrict warnings inside libstdc++, and a compiler's false warning must
# not fail an ordinary `cmake -DCMAKE_BUILD_TYPE=Release` build.
add_library(metree_warnings INTERFACE)
target_compile_options(metree_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wformat=2)

if(METREE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Expensive pre- and postconditions (CGAL style): on in tests and fuzzers.
option(METREE_EXPENSIVE_CHECKS "Enable expensive postcondition checks" OFF)
if(METREE_EXPENSIVE_CHECKS)
  add_compile_definitions(METREE_EXPENSIVE_CHECKS=1)
endif()
