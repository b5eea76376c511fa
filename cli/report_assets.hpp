// The report page's template, script and style, compiled in from cli/report/ (see
// cli/CMakeLists.txt) so that the program writes a page with nothing beside it.
#pragma once

#include <string_view>

namespace brepscope::cli::report_assets {

extern const std::string_view kPageHtml;
extern const std::string_view kReportCss;
extern const std::string_view kReportJs;
extern const std::string_view kIndexHtml;

}  // namespace brepscope::cli::report_assets
