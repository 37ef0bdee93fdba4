// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sudodem/Schema.hpp"

namespace sudodem {

/// The keys of a scene object that is not a component: the document itself, a body, a
/// generator's body template, a stage, its `until`, `run` and `start`. They are declared
/// with the same `Schema` components use, so that ComponentFactory::validateObject checks
/// them with the code that checks component parameters and `--schema` exports them from
/// this one declaration (docs/user-guide.md, "The scene file").
/// The JSON Schema of a number or an expression string (shared with JsonSchemaExport).
nlohmann::json numberOrExpressionSchema();

class SceneSchema {
 public:
  /// A Json-typed key whose value is another scene object (or an array of them).
  struct Nested {
    const SceneSchema* schema = nullptr;
    bool list = false;
  };

  std::string name;      ///< "body": its JSON Schema definition is "#/$defs/scene.body"
  std::string what;      ///< how messages name it: "a body", "'run'"
  std::string keyWord;   ///< "body key", as in "unknown body key 'colour'"
  std::string expected;  ///< what it must be, when the keys alone do not say it
  Schema schema;
  std::map<std::string, Nested> nested;
  /// JSON Schema of Json-typed keys (and of keys that accept more than their ParamType says,
  /// such as 'ori' = "randomOrientation()"). "$ref"s name "#/$defs/scene.<name>",
  /// "#/$defs/kind.<Kind>" and "#/$defs/generate", which the export defines.
  std::map<std::string, nlohmann::json> jsonSchema;
  /// Exactly one of these keys must be present.
  std::vector<std::string> oneOf;
  std::string oneOfDoc;
  /// At least one key must be present.
  bool nonEmpty = false;
  /// Keys kept for features still to come (docs/user-guide.md, "Not supported yet"): their
  /// message replaces "unknown key".
  std::map<std::string, std::string> reserved;

  std::vector<std::string> keys() const;
  /// "an object with 'until' (and optionally 'label', ...)", or `expected`.
  std::string expectedShape() const;

  static const SceneSchema& scene();
  static const SceneSchema& body();
  /// A body template of a generator: like a body, but the generator places it.
  static const SceneSchema& bodyTemplate();
  static const SceneSchema& stage();
  static const SceneSchema& until();
  static const SceneSchema& run();
  static const SceneSchema& start();
  static std::vector<const SceneSchema*> all();
  /// Why a component type name that is not registered is refused, when it names a feature
  /// still to come (Clump, ...); nullptr for any other name.
  static const std::string* reservedType(const std::string& name);
};

}  // namespace sudodem
