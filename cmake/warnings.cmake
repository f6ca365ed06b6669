add_library(twofacets_warnings INTERFACE)
target_compile_options(twofacets_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  $<$<BOOL:${TWOFACETS_WERROR}>:-Werror>)
add_library(twofacets::warnings ALIAS twofacets_warnings)
