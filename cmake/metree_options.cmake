# Compiler settings shared by every target of ours. Warnings are errors for our own code only:
# third-party headers (CGAL, Boost, GMP, RapidCheck) come in as system headers. is
# left out: gcc 12 reports false positives inside std::string as inlined from CLI11 at -O2.
add_library(metree_warnings INTERFACE)
target_compile_options(metree_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wformat=2 -Werror)

if(METREE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Expensive pre- and postconditions (CGAL style): on in tests and fuzzers.
option(METREE_EXPENSIVE_CHECKS "Enable expensive postcondition checks" OFF)
if(METREE_EXPENSIVE_CHECKS)
  add_compile_definitions(METREE_EXPENSIVE_CHECKS=1)
endif()
