// Errors for untrusted input: the message names the field (and, for files, the position).
#pragma once

#include <stdexcept>
#include <string>

namespace raycert {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& what)
      : std::runtime_error(field + ": " + what), field_(std::move(field)) {}
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace raycert
