// The learning fin controller: bounded commands, weights that save and reload exactly, clear
// errors, and online learning that damps a roll oscillator it was not told about.

#include "seaway/control/neural_controller.h"

#include <cmath>
#include <fstream>

#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::control {
namespace {

using test::ScratchFolderTest;

TEST(NeuralController, CommandsStayWithinTheFinLimit) {
  NeuralControllerSpec spec;
  spec.initialScale = 5.0;  // large weights: the output saturates
  NeuralController c(spec, deg2rad(25.0));
  for (double phi : {-0.5, 0.0, 0.5})
    for (double p : {-1.0, 0.0, 1.0})
      EXPECT_LE(std::abs(c.command(phi, p)), deg2rad(25.0));
  EXPECT_EQ(c.parameterCount(), 6 * 3 + 1 * 7);
}

TEST_F(ScratchFolderTest, WeightsSaveAndReloadExactly) {
  NeuralControllerSpec spec;
  spec.hidden = {5, 3};
  NeuralController a(spec, 0.4);
  for (int i = 0; i < 50; ++i) {
    a.learn(0.01 * std::sin(i * 0.3), 0.05 * std::cos(i * 0.3), 0.05);
    a.command(0.01 * std::sin(i * 0.3), 0.05 * std::cos(i * 0.3));
  }
  const std::string file = path("net.txt");
  a.save(file);
  NeuralControllerSpec other = spec;
  other.seed = 99;
  other.weightsIn = file;
  NeuralController b(other, 0.4);
  EXPECT_EQ(a.command(0.02, -0.03), b.command(0.02, -0.03));
  // A network of another shape refuses the file; a damaged file is named.
  NeuralControllerSpec wrong = spec;
  wrong.hidden = {4};
  wrong.weightsIn = file;
  EXPECT_THROW(NeuralController(wrong, 0.4), InputError);
  write("bad.txt", "seaway-mlp 1\n4 2 5 3 1\n0.1 0.2\n");
  NeuralControllerSpec bad = spec;
  bad.weightsIn = path("bad.txt");
  try {
    NeuralController n(bad, 0.4);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt"), std::string::npos) << e.what();
  }
}

// A roll oscillator (period 5 s, 3 % damping) driven at resonance, with a fin moment b delta
// (b > 0, the controller knows only its sign): learning online cuts the late roll amplitude
// against the untrained network (which starts near zero command), within the fin limit.
double lateRollAmplitude(bool learn) {
  NeuralControllerSpec spec;
  spec.learn = learn;
  spec.learningRate = 0.05;
  const double maxAngle = deg2rad(25.0);
  NeuralController c(spec, maxAngle);
  const double w0 = 2.0 * kPi / 5.0, zeta = 0.03, b = 0.5, m = 0.02, dt = 0.02;
  double phi = 0.0, p = 0.0, delta = 0.0, late = 0.0;
  for (int i = 0; i < 30000; ++i) {
    const double t = i * dt;
    const double acc = -w0 * w0 * phi - 2.0 * zeta * w0 * p + b * delta + m * std::sin(w0 * t);
    p += acc * dt;
    phi += p * dt;
    c.learn(phi, p, dt);
    delta = c.command(phi, p);
    EXPECT_LE(std::abs(delta), maxAngle);
    if (t > 500.0)
      late = std::max(late, std::abs(phi));
  }
  return late;
}

TEST(NeuralController, LearnsToDampARollOscillator) {
  const double untrained = lateRollAmplitude(false);
  const double trained = lateRollAmplitude(true);
  EXPECT_LT(trained, 0.5 * untrained) << "untrained " << untrained << " trained " << trained;
}

}  // namespace
}  // namespace seaway::control
