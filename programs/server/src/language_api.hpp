// The language routes as plain functions, JSON in and JSON out: parse, validate, format
// and the vocabulary. No HTTP here; problems are thrown as ApiError.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "setplay/exec/semantics.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::server {

// Helpers shared by the routes: a required or optional field of a request object.
const std::string& required_string(const nlohmann::json& request, const char* field);
std::string optional_string(const nlohmann::json& request, const char* field,
                            const std::string& fallback);
// A known profile name, or ApiError 400.
std::string checked_profile(const nlohmann::json& request);
// The request's "document" field decoded, or ApiError 400 naming the bad field.
Document decode_document(const nlohmann::json& document_json);
// Parse errors of a text as a 422 ApiError; returns the parse result when clean.
ParseResult parse_cleanly(const std::string& text);

nlohmann::json diagnostics_json(const Diagnostics& diagnostics, const std::string& text);

// The request's optional "target" ("none" or "fcportugal"), or ApiError 400.
Target checked_target(const nlohmann::json& request);
// The request's optional "semantics" (exec's table: "thesis", the default, or
// "fcportugal"), or ApiError 400.
exec::SemanticsKind checked_semantics(const nlohmann::json& request);
// What the library listing tells of a file, remembered by the text's strong ETag: whether
// it exports for the FC Portugal library, and the profile its coordinates fit.
struct LibraryFileFacts {
  bool exports_fcportugal = false;
  std::string inferred_profile;
  std::string problem;  // why the file could not be checked (the memory bound); else empty
};

// What one language request (parse, validate, export, format of a text) and one listed
// file's check may allocate (support::MemoryBudget, issue 23); past it the request is a
// 413 and the file's entry has an "error". Tests lower it.
inline constexpr std::size_t kCheckMemoryBytes = std::size_t{512} << 20;
std::size_t check_memory_limit();
void set_check_memory_limit(std::size_t bytes);
LibraryFileFacts library_file_facts(const std::string& etag, const std::string& text);

nlohmann::json parse_route(const nlohmann::json& request);
nlohmann::json export_route(const nlohmann::json& request);
nlohmann::json validate_route(const nlohmann::json& request);
nlohmann::json format_route(const nlohmann::json& request);
const nlohmann::json& profiles_json();  // built once from core's tables

}  // namespace setplay::server
