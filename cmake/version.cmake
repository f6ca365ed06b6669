# The git commit is read at build time (not configure time) so a manifest never names a stale
# commit; the header is rewritten only when its content changes.
set(TWOFACETS_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/twofacets/version_info.hpp)
add_custom_target(twofacets_version_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${TWOFACETS_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${TWOFACETS_VERSION_HEADER}
  COMMENT "Recording the git commit")
