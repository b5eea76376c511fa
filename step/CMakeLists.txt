# ISO 10303-21 reading and writing; depends on the kernel only.
brepscope_library(brepscope_step step SOURCES
  src/schema.cpp
)
target_link_libraries(brepscope_step PUBLIC brepscope_kernel)
