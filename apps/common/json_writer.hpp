#pragma once

// A minimal streaming JSON writer for the apps' machine-readable output.
// Numbers are written with 17 significant digits so that a double survives a
// round trip through the text exactly (other tools compare against them).

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace uvms::apps {

/// Writes one JSON value to a stream, tracking commas and nesting.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// Starts a member of the current object; follow with a value.
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double number);
  JsonWriter& value(int number);
  JsonWriter& value(bool flag);
  /// JSON null (an absent record).
  JsonWriter& null();
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(const std::vector<std::string>& texts);
  JsonWriter& value(const Eigen::Ref<const Eigen::VectorXd>& numbers);
  /// A matrix as an array of rows.
  JsonWriter& rows(const Eigen::Ref<const Eigen::MatrixXd>& matrix);

 private:
  void separate();

  std::ostream& out_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace uvms::apps
