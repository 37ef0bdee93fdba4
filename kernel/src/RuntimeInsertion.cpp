// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/RuntimeInsertion.hpp"

#include "sudodem/ParamError.hpp"
#include "sudodem/kernel/BodyBuilder.hpp"

namespace sudodem {

namespace {

/// One template opened by an engine: each emit builds a body into the running scene.
class RunningTemplate final : public GeneratorContext {
 public:
  RunningTemplate(ComponentFactory& f, Scene& scene, const std::map<std::string, int>& labels,
                  const std::vector<std::string>& shapeNames, const nlohmann::json& tmpl, std::string pointer, Rng& rng)
      : f_(f),
        scene_(scene),
        builder_(f, scene, labels, rng),
        template_(tmpl),
        pointer_(std::move(pointer)),
        rng_(rng) {
    builder_.setShapeNames(&shapeNames);
  }

  BodyId emit(const Vector3r& offset, const Variables& vars) override {
    // Several templates may share the evaluator: random expressions draw from this one's stream.
    f_.expression().setRng(&rng_);
    auto& diag = f_.diagnostics();
    const std::size_t before = diag.problems().size();
    const BodyId id = builder_.buildTemplate(template_, pointer_, offset, vars);
    f_.forgetBuilt();
    if (id >= 0) return id;
    std::string pointer = pointer_, message;
    for (std::size_t i = before; i < diag.problems().size(); ++i) {
      const Problem& p = diag.problems()[i];
      if (i == before) pointer = p.pointer;
      message += (message.empty() ? "" : "; ") + (p.pointer.empty() ? "" : p.pointer + ": ") + p.message;
    }
    if (message.empty()) message = "the body template cannot be built";
    throw ParamError(pointer, "a body built while the scene runs: " + message);
  }
  double lastBoundingRadius() const override { return builder_.lastBoundingRadius(); }
  void retractLast() override { builder_.retractLast(); }
  Rng& rng() override { return rng_; }
  int dimension() const override { return scene_.dimension; }

 private:
  ComponentFactory& f_;
  Scene& scene_;
  BodyBuilder builder_;
  const nlohmann::json& template_;
  std::string pointer_;
  Rng& rng_;
};

}  // namespace

RuntimeInsertion::RuntimeInsertion(const Registry& registry, Scene& scene, const Expression& variables,
                                   std::map<std::string, int> materialLabels)
    : scene_(scene),
      diag_(scene.sceneFile.string()),
      factory_(registry, diag_, expr_, scene.dimension),
      labels_(std::move(materialLabels)),
      shapeNames_(registry.namesOfKind(Kind::Shape)) {
  for (const auto& name : variables.variableNames()) expr_.setVariable(name, variables.variable(name));
}

std::unique_ptr<GeneratorContext> RuntimeInsertion::open(const nlohmann::json& bodyTemplate, const std::string& pointer,
                                                         Rng& rng) {
  return std::make_unique<RunningTemplate>(factory_, scene_, labels_, shapeNames_, bodyTemplate, pointer, rng);
}

}  // namespace sudodem
