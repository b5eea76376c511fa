#pragma once

#include <string>
#include <vector>

namespace brepscope::step {

/// One FILE_SCHEMA entry, e.g. `AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }`.
struct SchemaName {
    std::string name;               ///< `AUTOMOTIVE_DESIGN`
    std::string object_identifier;  ///< `{ 1 0 10303 214 1 1 1 1 }`, or empty
    std::string text;               ///< the whole string as written
};

/// The HEADER section's three mandatory entities, strings decoded to UTF-8.
struct Header {
    // FILE_DESCRIPTION(description, implementation_level)
    std::vector<std::string> description;
    std::string implementation_level;
    // FILE_NAME(name, time_stamp, author, organization, preprocessor_version,
    //           originating_system, authorization)
    std::string name;
    std::string time_stamp;
    std::vector<std::string> author;
    std::vector<std::string> organization;
    std::string preprocessor_version;
    std::string originating_system;
    std::string authorization;
    // FILE_SCHEMA(schema_identifiers)
    std::vector<SchemaName> schemas;

    bool has_file_description = false;
    bool has_file_name = false;
    bool has_file_schema = false;
};

/// Splits `NAME { 1 0 10303 214 }` into its name and object identifier.
SchemaName parse_schema_name(std::string_view text);

}  // namespace brepscope::step
