# ISO 10303-21 reading and writing; depends on the kernel only.
brepscope_library(brepscope_step step SOURCES
  src/diagnostic.cpp
  src/entity_table.cpp
  src/header.cpp
  src/id_index.cpp
  src/iso8859_tables.cpp
  src/mapped_file.cpp
  src/part21_writer.cpp
  src/pod_buffer.cpp
  src/replace_file.cpp
  src/reader.cpp
  src/reference_cycles.cpp
  src/schema.cpp
  src/string_codec.cpp
  src/symbol_table.cpp
)
target_link_libraries(brepscope_step PUBLIC brepscope_kernel)
# Parsing (src/parser.hpp): the lexer, simple values, the tape builder, the sections.
target_sources(brepscope_step PRIVATE
  src/parse/lexer.cpp
  src/parse/number_value.cpp
  src/parse/sections.cpp
  src/parse/tape_builder.cpp
)
# STEP → kernel B-Rep import (src/import/importer.hpp: which file maps what).
target_sources(brepscope_step PRIVATE
  src/import/assembly.cpp
  src/import/bspline_forms.cpp
  src/import/curves.cpp
  src/import/edges.cpp
  src/import/entity_classifier.cpp
  src/import/import_diagnostic.cpp
  src/import/import_result.cpp
  src/import/importer.cpp
  src/import/loops.cpp
  src/import/pcurves.cpp
  src/import/placements.cpp
  src/import/product_structure.cpp
  src/import/skipped_report.cpp
  src/import/solids.cpp
  src/import/surfaces.cpp
  src/import/units.cpp
)
# STEP export.
target_sources(brepscope_step PRIVATE src/export/exporter.cpp)
# The import as a brepscope native file (docs/native-format.md).
target_sources(brepscope_step PRIVATE src/native/native_document.cpp)
