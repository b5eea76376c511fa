# The commands as a library, so the CLI tests link the same objects the executable runs.
# The report's page, script and style as string constants: read here, written into a source
# file whenever they change (CMake re-runs when one does).
set(BREPSCOPE_REPORT_ASSETS kPageHtml report/page.html kReportCss report/report.css
                            kReportJs report/report.js kIndexHtml report/index.html)
set(assets_cpp "#include \"report_assets.hpp\"\n\nnamespace brepscope::cli::report_assets {\n")
list(LENGTH BREPSCOPE_REPORT_ASSETS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET BREPSCOPE_REPORT_ASSETS ${i} name)
  list(GET BREPSCOPE_REPORT_ASSETS ${j} file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${file} text)
  if(text MATCHES "\\)brepscope_asset\"")
    message(FATAL_ERROR "${file} contains the raw string's end marker")
  endif()
  string(APPEND assets_cpp "extern const std::string_view ${name};\nconst std::string_view ${name} = R\"brepscope_asset(${text})brepscope_asset\";\n")
endforeach()
string(APPEND assets_cpp "\n}  // namespace brepscope::cli::report_assets\n")
# Written only when it changed (no @VAR@ substitution: the page's markers are @NAME@).
set(assets_out ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
set(assets_old "")
if(EXISTS ${assets_out})
  file(READ ${assets_out} assets_old)
endif()
if(NOT assets_old STREQUAL assets_cpp)
  file(WRITE ${assets_out} "${assets_cpp}")
endif()

add_library(brepscope_cli_commands STATIC
            analyze.cpp batch.cpp batch_record.cpp check.cpp complexity.cpp convert.cpp
            heap_reserve.cpp import_report.cpp info.cpp json.cpp query.cpp report.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
            sector.cpp solid_measures.cpp symmetry.cpp tessellate.cpp worker_pool.cpp)
target_include_directories(brepscope_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brepscope_cli_commands PUBLIC brepscope_kernel brepscope_step
                                                    brepscope_analysis)
# json.hpp, the commands' one JSON layer, is built on nlohmann::ordered_json.
target_link_libraries(brepscope_cli_commands PUBLIC nlohmann_json::nlohmann_json)
brepscope_set_warnings(brepscope_cli_commands)

add_executable(brepscope main.cpp demo.cpp)
target_link_libraries(brepscope PRIVATE brepscope_cli_commands)
brepscope_set_warnings(brepscope)
install(TARGETS brepscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
