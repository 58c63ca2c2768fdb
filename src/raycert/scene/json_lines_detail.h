// JSON lines (one JSON document per line, blank lines skipped), as the reproducer files of
// the fuzzer and of raycert validate are written. Internal: it speaks nlohmann-json, which
// is no public dependency (the header is not installed).
#pragma once

#include <istream>
#include <string>

#include <nlohmann/json.hpp>

#include "raycert/core/error.h"

namespace raycert::detail {

// Calls f(json, where, line) for each line that holds a document; `where` is "file:LINE".
// A line that is not JSON is an InputError naming it.
template <class F>
void for_each_json_line(std::istream& in, const std::string& file, F&& f) {
  std::string text;
  long line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file + ":" + std::to_string(line_no);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(where, std::string("not a JSON line: ") + e.what());
    }
    f(j, where, line_no);
  }
}

}  // namespace raycert::detail
