# The fuzz targets by name, in the order they run: fuzz/targets.cpp has the same table (the
# replay test checks that they agree), fuzz/corpus.cmake a seed corpus for each.
set(TWOFACETS_FUZZ_TARGETS maze seeds shard set agent scenario plan claims sensitivity robustness stochastic game scale
    mechanism textbook cross
    csv csv_table epochs chunk manifest seal)
