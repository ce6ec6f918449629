// The `learning` law type: the self-learning fin controller and its network
// (control/neural_controller.h).

#include "law_types.h"
#include "seaway/control/neural_controller.h"

namespace seaway::casefile {
namespace {

void parseLearning(const YamlReader& r, const Case& c, ControllerSpec& s) {
  s.type = "learning";
  auto n = std::make_shared<NeuralControllerSpec>();
  if (auto nw = r.optional("network"))
    parseNetwork(*nw, c.folder, *n);
  s.settings = n;
  if (s.outputs.empty())
    s.outputs = roleCommands(c.appendages, SurfaceRole::kFin);
}

}  // namespace

// The learner's network keys (`network:` of a `learning` law and of the shorthand's
// roll_stabiliser).
const std::vector<ComponentKey>& networkKeys() {
  const std::optional<Quantity> none;
  const Quantity number = Quantity::kDimensionless;
  static const std::vector<ComponentKey> keys = {
      {"hidden", none, "tanh units per hidden layer, 1 to 4 layers", "[6]"},
      {"learning_rate", number, "per sample, on the normalised gradient", "0.05"},
      {"angle_weight", number, "of the roll angle against the rate in the cost", "0.2"},
      {"angle_scale", Quantity::kAngle, "normalisation of the roll angle", "5 deg"},
      {"rate_scale", Quantity::kAngularRate, "normalisation of the roll rate", "5 deg/s"},
      {"gradient_clip", number, "largest weight-step length per sample", "1"},
      {"initial_scale", number, "initial weights in +-scale / sqrt(fan-in)", "0.1"},
      {"seed", none, "of the initial weights", "1"},
      {"learn", none, "false: a trained network used as it is", "true"},
      {"weights_in", none, "a weights file to start from", "none"},
      {"weights_out", none, "where the weights are written at the end", "none"},
  };
  return keys;
}

// network: {hidden: [6], learning_rate, angle_weight, angle_scale, rate_scale, gradient_clip,
//           initial_scale, seed, learn, weights_in, weights_out}
void parseNetwork(const YamlReader& r, const std::string& folder, NeuralControllerSpec& n) {
  r.requireMap();
  r.allowKeys(keyNamesOf({}, networkKeys()));
  if (auto h = r.optional("hidden")) {
    if (!h->isSequence() || h->size() < 1 || h->size() > 4)
      throw h->error("expected a list of 1 to 4 layer sizes");
    n.hidden.clear();
    for (std::size_t i = 0; i < h->size(); ++i)
      n.hidden.push_back(h->at(i).integer(1, 256));
  }
  if (r.has("learning_rate"))
    n.learningRate = r["learning_rate"].nonNegative(Quantity::kDimensionless);
  if (r.has("angle_weight"))
    n.angleWeight = r["angle_weight"].nonNegative(Quantity::kDimensionless);
  if (r.has("angle_scale"))
    n.angleScale = r["angle_scale"].positive(Quantity::kAngle);
  if (r.has("rate_scale"))
    n.rateScale = r["rate_scale"].positive(Quantity::kAngularRate);
  if (r.has("gradient_clip"))
    n.gradientClip = r["gradient_clip"].positive(Quantity::kDimensionless);
  if (r.has("initial_scale"))
    n.initialScale = r["initial_scale"].nonNegative(Quantity::kDimensionless);
  if (r.has("seed"))
    n.seed = static_cast<std::uint32_t>(r["seed"].integer(0, 2147483647));
  if (r.has("learn"))
    n.learn = r["learn"].boolean();
  if (r.has("weights_in"))
    n.weightsIn = resolvePath(folder, r["weights_in"].text());
  if (r.has("weights_out"))
    n.weightsOut = resolvePath(folder, r["weights_out"].text());
}

const ControllerType& learningType() {
  static const ControllerType t{
      "learning",
      {{"network", std::nullopt, "the network and its learning (a map, doc/case-file.md)",
        "defaults"},
       {"outputs", std::nullopt, "the commands it writes", "every fin's .angle"}},
      parseLearning,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::LearningLaw>(s.name, s.settingsAs<NeuralControllerSpec>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &learning fin controller"),
      [](int index, const std::string&) {
        return "{type: learning, name: learning" + std::to_string(index) + "}";
      }};
  return t;
}

}  // namespace seaway::casefile
